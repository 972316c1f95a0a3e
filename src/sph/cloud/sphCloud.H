/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphCloud

Description
    A cloud of SPH particles on a background mesh, configured from
    constant/sphProperties: the particles (structure of arrays) and their
    rates, the run-time selected models, the gravity felt, the step index,
    and the order of a step. What the step needs besides is delegated, as
    OpenFOAM's KinematicCloud delegates to cloudSolution, its injection
    models and cloud function objects:

    - sphInitialState: the start time's state, read or generated;
    - sphNeighbourhood: the neighbour search and lists, the sort schedule
      and, in parallel, the decomposition (ownership, ghosts, balance);
    - sphTimeStepControl: the stability limits and the acoustic sub-steps;
    - sphDivergenceCheck: the divergence stop and its diagnosis;
    - sphRunCounters: the counters, timers and end-of-run summary.

    A step (evolve): runTime's step is one integrator step (acousticStep),
    or with dual-criteria time stepping the advection step, filled with
    acoustic sub-steps. Each acoustic step keeps or rebuilds the lists at
    its start, evaluates the rates (evaluate: the equation of state, the
    wall model, the pair loop) at each integrator stage, moves the walls,
    refreshes the ghosts, re-initialises the density when due and checks
    the state.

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
        shifting         none;              // none | Fickian (particleShifting)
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

    The divergence stop (sphDivergenceCheck) and dual-criteria time
    stepping (sphTimeStepControl) are described with their classes. The
    sub-steps re-evaluate the kernels at the particles' positions:
    SPHinXsys freezes the kernel values and gradients of the advection step
    instead, at 16 bytes per pair of memory and a configuration error of
    order of the advection step's displacement.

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
        shifting               | Particle shifting: none or Fickian (particleShifting) | no  | none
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
    sphCloudSettings.C
    sphCloudIO.C
    sphCloudMemory.C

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
#include "equationOfState.H"
#include "sphInteraction.H"
#include "wallBoundary.H"
#include "densityReinitialisation.H"
#include "particleShifting.H"
#include "sphTimeIntegration.H"
#include "wallMotion.H"
#include "frameAcceleration.H"
#include "sphCloudSurvey.H"
#include "sphRunCounters.H"
#include "sphNeighbourhood.H"
#include "sphDivergenceCheck.H"
#include "sphTimeStepControl.H"

namespace Foam
{

class vtpSeriesWriter;
class sphDecomposition;

class sphCloud
:
    public cloud
{
    // Configuration

        const fvMesh& mesh_;
        IOdictionary dict_;

        //- dx, h, nDim, g and the wall layers, then (the equation of
        //  state's) rho0 and c0, and the initial fluid height
        sphParameters params_;

        autoPtr<sphKernel> kernel_;

    // What the cloud delegates to (each reads its own entries)

        sphRunCounters counters_;
        sphNeighbourhood neighbourhood_;

        sphDivergenceCheck check_;
        sphTimeStepControl timeStep_;

    // State

        sphParticles particles_;
        sphRates rates_;

        //- The rates are those of the particles' current state
        bool ratesCurrent_;

        //- Gravity felt at the last evaluation: params_.g (constant/g),
        //  less the frame's acceleration of a shaken tank
        vector g_;

        //- Steps since the particles were generated (kept across restarts)
        label stepIndex_;

        //- Fluid particles removed by this run (not kept across restarts)
        //  after they went over the top of a wall, and their mass
        label nOverTheTop_;
        scalar massOverTheTop_;

    // Models

        autoPtr<equationOfState> eos_;
        autoPtr<wallBoundary> boundary_;
        autoPtr<densityReinitialisation> densityReinit_;
        autoPtr<particleShifting> shifting_;
        autoPtr<sphInteraction> interaction_;
        autoPtr<sphTimeIntegration> integrator_;
        autoPtr<wallMotion> motion_;
        autoPtr<frameAcceleration> frame_;

    // Output (sphCloudIO.C)

        autoPtr<vtpSeriesWriter> vtp_;

        //- The last time written: the divergence stop keeps it
        mutable word lastWriteTime_;

    //- Sets the particles, the fluid height and the step index
    friend class sphInitialState;

    // Private Member Functions

        //- The validated resolution entries of sphProperties (dx, h, nDim,
        //  wall layers into params_) and the kernel
        autoPtr<sphKernel> readResolution();

        //- constant/g (zero without one) into params_.g, returned
        vector readGravity();

        //- The equation of state, and with it rho0 and c0
        void setEquationOfState();

        //- The wall motion, the frame's gravity and the leak domain; the
        //  moving walls placed at the start time (restart: as read)
        void setMotion(const bool restart);

        //- The wall model, density re-initialisation, pair loop and
        //  integrator, once the parameters are complete
        void setModels();

        //- The log lines of the cloud's size, resolution and processes
        void writeSettings() const;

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
        //  and viscous limit (eq. 10), second the advection limit
        Pair<scalar> stepLimits(const scalar t);

        //- One integrator step from t0 to t0 + dt, with the divergence check
        void acousticStep(const scalar t0, const scalar dt);

        //- Remove the owned fluid particles that have gone over the top of
        //  a wall (the leak check's domain), log them, and have the lists
        //  rebuilt and the rates evaluated; collective: every processor
        //  calls it when any has such particles
        void removeOverTheTop();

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
        const sphCloudSurvey::domain& domain() const
        {
            return check_.domain();
        }

        //- Prescribed wall motion, null when every wall is fixed
        const wallMotion* motion() const { return motion_.get(); }

        //- Steps, evaluations, particle work of this run
        const sphRunCounters& counters() const { return counters_; }

        //- The mass of the fluid (of all processors) removed by this run
        //  after it went over the top of a wall (kg; per m of width in 2D)
        scalar massOverTheTop() const { return massOverTheTop_; }

        //- The search, the lists and the decomposition
        const sphNeighbourhood& neighbourhood() const
        {
            return neighbourhood_;
        }

        //- The time-step coefficients and the last limits
        const sphTimeStepControl& timeStepControl() const
        {
            return timeStep_;
        }

        //- The last time written (the start time before any write)
        const word& lastWriteTime() const { return lastWriteTime_; }

        //- The decomposition of a parallel run, null in serial
        const sphDecomposition* decomposition() const
        {
            return neighbourhood_.decomposition();
        }

        //- Does this processor evaluate samples at p: always in serial;
        //  in parallel the owner of p's bin, which holds every particle
        //  within the kernel's reach of p
        bool samplesAt(const point& p) const
        {
            return neighbourhood_.owns(p);
        }

        //- The particles by cell of a lattice over the mesh and their
        //  current positions (of all processors), each cell's in origId
        //  order so that serial and parallel runs sum alike, for the
        //  samplers: built on the first use in a time step and shared by
        //  every function object of it (sphNeighbourhood::sampleSearch).
        //  Collective when it builds.
        const linkedCellList& sampleSearch() const;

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
