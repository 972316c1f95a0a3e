/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphCloud

Description
    A cloud of SPH particles on a background mesh: the particles (structure
    of arrays), the neighbour search, and the run-time selected models, all
    configured from constant/sphProperties.

    On construction it reads the cloud of the start time
    (<time>/lagrangian/<name>/) or, in a case that has never written one,
    generates the particles from the mesh patches and the fluid regions,
    sets the hydrostatic density and writes them at the start time. A
    start time whose cloud is incomplete is a fatal error (sphCloudFiles).

    It is an OpenFOAM cloud (an objectRegistry under lagrangian/<name>), so
    runTime.write() writes it: one IOField per particle field plus the
    positions file (v1706 format) and uniform/.../cloudProperties, which
    foamToVTK, the ParaView OpenFOAM reader and the restart all read. Each
    write also adds a compressed .vtp to VTK/<name>.pvd.

Usage
    constant/sphProperties, the essentials:
    \verbatim
        cloudName        sphCloud;
        particleSpacing  0.00365;
        smoothingRatio   1.3;               // h/dx, 1 to 3
        kernel           cubicSpline;
        walls            { patches (leftWall rightWall lowerWall); layers 4; }
        wallBoundary     Adami;             // dynamic | Adami (wallBoundary)
                                            // + motion { <patch> {...} } (wallMotion)
        fluid            { source setFieldsDict; }
        reorderInterval  20;                // steps between sorts by cell
        neighbourSkin    0.3;               // Verlet skin, times h
        maxParticles     2000000;           // optional: refuse larger cases
        maxDensityVariation 0.2;            // divergence stop, |rho/rho0-1|
        maxMach          1;                 // divergence stop, max|U|/c0
        openTop          true;              // fluid above the mesh is spray
        frameAcceleration { ... }           // a shaken tank (frameAcceleration)
        timeStep         { advectionCoeff 0.25; }   // dual-criteria stepping
    \endverbatim

    The divergence stop (checkState), after every step and on the state
    read or generated at the start time, stops the run with a diagnosis
    (the particle, the quantity, the likely cause) when a fluid particle
    has a non-finite position, velocity or density, has left the mesh
    through a wall (outside its bounding box, or behind a wall patch's
    plane within the patch's bounding box: a slope),
    moves faster than maxMach c0, or has |rho/rho0 - 1| above
    maxDensityVariation. The last written time is kept and sphFoam exits
    with a non-zero status.

    Dual-criteria time stepping (Zhang, Rezavand & Hu 2020, as SPHinXsys),
    on when timeStep/advectionCoeff > 0: runTime's time step is the
    advection step, advectionCoeff h over the fastest particle speed (or
    sqrt(h |a|) where that is larger), and the cloud fills it with acoustic
    sub-steps of the selected integrator, each at the acoustic, force and
    viscous limit. The particles are sorted by cell (and so their neighbour
    lists rebuilt) once per advection step; function objects and writes see
    the advection steps only. The sub-steps re-evaluate the kernels at the
    particles' positions: SPHinXsys freezes the kernel values and gradients
    of the advection step instead, at 16 bytes per pair of memory and a
    configuration error of order of the advection step's displacement.

    Where the entries comprise:
    \table
        Property               | Description                                      | Required | Default value
        cloudName              | Name of the cloud                                | no       | sphCloud
        particleSpacing        | Initial spacing dx (m), below half the mesh size | yes      |
        smoothingRatio         | h/dx, 1 to 3                                     | no       | 1.3
        kernel                 | cubicSpline, wendlandC2 or quinticSpline         | no       | cubicSpline
        walls/patches          | Planar patches with wall particles behind them   | no       | none
        walls/layers           | Wall layers, 1 to 10                             | no       | support/dx, rounded up (3: cubicSpline, h/dx 1.3)
        walls/motion           | Prescribed motion per patch (wallMotion)         | no       | none
        wallBoundary           | Wall model: dynamic or Adami (wallBoundary)      | no       | dynamic
        densityReinitialisation| {type none or Shepard; interval N}               | no       | none
        fluid/source           | setFieldsDict, regions or alpha                  | no       | setFieldsDict
        reorderInterval        | Steps between sorts by cell, 1 to 100000         | no       | 20
        neighbourSkin          | Skin of the neighbour lists / h, 0 to 2          | no       | 0.3
        pairPrecision          | Pair arithmetic: double or single (sphInteraction) | no     | double
        maxDensityVariation    | Divergence stop on abs(rho/rho0 - 1), 1e-3 to 10 | no       | 0.2
        maxMach                | Divergence stop on max abs(U)/c0, 0.1 to 10      | no       | 1
        openTop                | Fluid above the mesh's top is spray, not a leak  | no       | true
        frameAcceleration      | The tank's acceleration (frameAcceleration)      | no       | none
        maxParticles           | Refuse a case estimated larger                   | no       | none
        timeStep/acousticCoeff | Ca of the acoustic limit, 1e-3 to 1              | no       | 0.25
        timeStep/forceCoeff    | Cf of the force limit, 1e-3 to 1                 | no       | 0.25
        timeStep/viscousCoeff  | Cv of the viscous limit, 1e-3 to 1               | no       | 0.125
        timeStep/advectionCoeff | > 0: dual-criteria stepping, 0 to 1             | no       | 0
        timeStep/maxAcousticSubSteps | Sub-steps per advection step, at most      | no       | 1000
        reportInterval         | Steps between log lines (sphFoam)                | no       | 100
    \endtable

SourceFiles
    sphCloud.C
    sphCloudIO.C
    sphCloudFiles.C
    sphCloudMemory.C
    sphCloudCheck.C
    sphCloudParallel.C

\*---------------------------------------------------------------------------*/

#ifndef sphCloud_H
#define sphCloud_H

#include "cloud.H"
#include "Pair.H"
#include "fvMesh.H"
#include "IOdictionary.H"
#include "sphParticles.H"
#include "sphRates.H"
#include "sphParameters.H"
#include "sphKernel.H"
#include "linkedCellList.H"
#include "equationOfState.H"
#include "sphInteraction.H"
#include "wallBoundary.H"
#include "densityReinitialisation.H"
#include "sphTimeIntegration.H"
#include "wallMotion.H"
#include "frameAcceleration.H"
#include "sphCloudSurvey.H"

namespace Foam
{

class vtpSeriesWriter;
class sphDecomposition;

class sphCloud
:
    public cloud
{
    const fvMesh& mesh_;
    IOdictionary dict_;
    sphParameters params_;

    sphParticles particles_;
    sphRates rates_;
    bool ratesCurrent_;

    autoPtr<sphKernel> kernel_;
    autoPtr<equationOfState> eos_;
    autoPtr<wallBoundary> boundary_;
    autoPtr<densityReinitialisation> densityReinit_;
    autoPtr<sphInteraction> interaction_;
    autoPtr<sphTimeIntegration> integrator_;
    autoPtr<linkedCellList> search_;
    autoPtr<neighbourList> neighbours_;
    autoPtr<vtpSeriesWriter> vtp_;
    autoPtr<wallMotion> motion_;
    autoPtr<frameAcceleration> frame_;

    //- Ownership, ghosts and balance of a parallel run (null in serial)
    autoPtr<sphDecomposition> decomp_;

    //- The owned particles are sorted by cell at the next rebuild
    bool reorderDue_;

    //- Inside an integrator step: no rebuild, the integrator holds copies
    bool midStep_;

    //- Largest speed and acceleration of any particle at the last limits
    //  (all processors): how far the next step can move them
    scalar uMaxAll_;
    scalar aMaxAll_;

    //- Gravity felt at the last evaluation: params_.g (constant/g), less
    //  the frame's acceleration of a shaken tank
    vector g_;

    //- Where the fluid may be (the leak check)
    sphCloudSurvey::domain domain_;
    label wallLayers_;
    label reorderInterval_;
    scalar neighbourSkin_;
    //- Steps of this run
    label nSteps_;
    label nEvaluations_;
    //- Wall time of this processor's particle work (neighbour lists,
    //  equation of state, wall model, pair loops: no communication inside,
    //  so that in parallel the processors' times show the balance), and
    //  its owned fluid and wall particles summed over the evaluations
    scalar computeTime_;
    scalar fluidEvaluations_;
    scalar wallEvaluations_;
    labelPair ownedKinds_;
    label nAdvectionSteps_;
    //- Steps since the particles were generated (kept across restarts)
    label stepIndex_;
    scalar acousticCoeff_;
    scalar forceCoeff_;
    scalar viscousCoeff_;
    scalar advectionCoeff_;
    label maxAcousticSubSteps_;
    scalar maxDensityVariation_;
    scalar maxMach_;

    //- For the diagnosis: the last step, the stability limit (acoustic,
    //  force, viscous) of its start, the largest Mach number of the steps
    //  so far and the last time written
    scalar lastDt_;
    scalar stepLimit_;
    scalar maxMachRun_;
    mutable word lastWriteTime_;

    // Private Member Functions

        //- Validated resolution entries of sphProperties
        void readResolution();

        //- Generate the particles on mesh (the undecomposed one in a
        //  parallel run), after the memory guard
        void generate(const fvMesh& mesh);

        //- Parallel start: each processor reads its cloud, or the master
        //  reads the undecomposed case's cloud or generates it, to be
        //  distributed (sphCloudParallel.C). True for a restart.
        bool readOrGenerateParallel();

        //- At a step's start (never inside one): migrate, rebalance and
        //  sort the owned particles as due, ship the ghosts, build the
        //  neighbour lists
        void rebuild();

        //- After the owned particles changed: the ghosts copy them
        void refreshGhosts();

        //- Fatal when the estimated particles exceed maxParticles or need
        //  more memory than the machine has available (sphCloudMemory.C)
        void checkMemory(const scalar nFluid, const scalar nWall) const;

        //- Entries of a bulk fluid particle's neighbour list, estimated
        scalar neighbourEntries() const;

        //- Recompute p, the neighbour grid, the wall state at time t and
        //  the rates
        void evaluate(const scalar t);

        //- The time-step limits of the current state (evaluated at time t
        //  first if the rates are not current): first the acoustic, force
        //  and viscous limit (eq. 10), second the advection limit,
        //  advectionCoeff h over the fastest speed, within one to
        //  maxAcousticSubSteps acoustic limits
        Pair<scalar> stepLimits(const scalar t);

        //- One integrator step from t0 to t0 + dt, with the divergence check
        void acousticStep(const scalar t0, const scalar dt);

        //- Whether the end of step 'step' schedules a sort by cell
        bool sortScheduledAfter(const label step) const;

        //- Sort all particle fields by cell (at the next rebuild)
        void reorder();

        //- Stop with a diagnosis if the state is not finite, has leaked
        //  or diverged (sphCloudCheck.C); also on the start time's state
        void checkState() const;

        //- What probably made the run fail, for checkState's message
        string likelyCause(const word& failure, const sphCloudSurvey& s) const;

        //- Read the cloud of the current time; false when the case has
        //  never written one. Fatal when it is incomplete (sphCloudFiles).
        bool readParticles();

        //- Read the cloud registered as c (this one, or the undecomposed
        //  case's on the master of a parallel run), complete
        void readParticles(const cloud& c);

public:

    TypeName("sphCloud");

    //- The cloudName entry of constant/sphProperties (default sphCloud)
    static word cloudName(const fileName& caseDir);

    //- Bytes per particle held during a step: state, rates, the
    //  integrator's copy, the neighbour search
    static label bytesPerParticle();

    //- Bytes per particle at the peak: a step plus a write
    static label peakBytesPerParticle();

    //- Read or generate the cloud of the start time
    sphCloud(const fvMesh& mesh);

    ~sphCloud();

    // Access

        const sphParticles& particles() const { return particles_; }
        const sphParameters& parameters() const { return params_; }
        const sphKernel& kernel() const { return *kernel_; }
        const equationOfState& eos() const { return *eos_; }
        const wallBoundary& boundary() const { return *boundary_; }
        const IOdictionary& dict() const { return dict_; }

        //- Gravity felt now: constant/g, less a frameAcceleration
        const vector& gravity() const { return g_; }

        //- Where the fluid may be: the leak check's mesh bounds and walls
        const sphCloudSurvey::domain& domain() const { return domain_; }

        //- Prescribed wall motion, null when every wall is fixed
        const wallMotion* motion() const { return motion_.get(); }
        label nSteps() const { return nSteps_; }

        //- Force evaluations (every particle's rates) since the start
        label nEvaluations() const { return nEvaluations_; }

        //- This processor's time in particle work since the start (s)
        scalar computeTime() const { return computeTime_; }

        //- This processor's owned fluid and wall particles, averaged over
        //  the evaluations
        Pair<scalar> meanOwned() const
        {
            const scalar n = max(nEvaluations_, label(1));
            return Pair<scalar>(fluidEvaluations_/n, wallEvaluations_/n);
        }

        //- Advection steps (dual-criteria time stepping; else 0)
        label nAdvectionSteps() const { return nAdvectionSteps_; }

        //- Neighbour-list builds since the start
        label nNeighbourBuilds() const { return neighbours_->nBuilds(); }

        //- The decomposition of a parallel run, null in serial
        const sphDecomposition* decomposition() const { return decomp_.get(); }

        //- Does this processor evaluate samples at p: always in serial;
        //  in parallel the owner of p's bin, which holds every particle
        //  within the kernel's reach of p
        bool samplesAt(const point& p) const;

        //- Particles of all processors, of all kinds or of kind k
        label nParticlesGlobal() const;
        label nParticlesGlobal(const sphParticles::kindType k) const;

        //- Give the processors the particles about their mesh cells too
        //  (sphToMesh); collective, outside a step
        void requireMeshHalo();

    // Evolution

        //- Largest stable time step of the current state (eq. 10), or with
        //  dual-criteria stepping the advection step
        scalar maxDeltaT();

        //- Advance all particles by the time step of runTime: one
        //  integrator step, or acoustic sub-steps filling the advection step
        void evolve();

        //- Log line: particles, max |U|, max |rho/rho0 - 1| (one survey)
        void report(Ostream& os) const;

    // IO

        //- Write the positions, fields and the .vtp of the current time
        virtual bool writeObject
        (
            IOstream::streamFormat fmt,
            IOstream::versionNumber ver,
            IOstream::compressionType cmp,
            const bool valid
        ) const;
};

} // End namespace Foam

#endif
