/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphInteraction

Description
    Run-time selectable pair interaction: one sweep over all particle pairs
    giving dU/dt, drho/dt and the XSPH correction. The concrete classes are
    compile-time compositions of a kernel and per-pair policies (viscosity,
    XSPH, wall force, density diffusion), the way thermophysics composes
    thermoType, so a term a case switches off is not in its loop at all.
    Every formulation is the one sweep pairSweep with its pair flux as a
    policy: weaklyCompressible (monaghanFlux: Monaghan's pressure
    gradient, artificial viscosity available) or Riemann
    (acousticRiemannFlux: Zhang, Hu & Adams 2017). New() composes the name

        formulation<kernel,viscosity,XSPH|none,wallForce,densityDiffusion>

    from constant/sphProperties and looks it up; combinations/ (one .C per
    kernel, delta-SPH and formulation) is the one list of compiled
    combinations (one line each), and a combination not listed is a fatal
    error naming the nearest listed ones.

Usage
    \verbatim
        formulation weaklyCompressible;  // weaklyCompressible | Riemann |
                                         // correctedWeaklyCompressible
        kernel      cubicSpline;
        viscosity   laminar;
        XSPH        { epsilon 0.03; }
        wallForce   LennardJones;
        densityDiffusion deltaSPH;     // default none
        pairPrecision    double;       // double | single: pair arithmetic
    \endverbatim

SourceFiles
    sphInteraction.C

\*---------------------------------------------------------------------------*/

#ifndef sphInteraction_H
#define sphInteraction_H

#include "runTimeSelectionTables.H"
#include "sphParticles.H"
#include "sphRates.H"
#include "sphParameters.H"
#include "neighbourList.H"
#include "kernelEvaluator.H"
#include "sphPair.H"

namespace Foam
{

class sphInteraction
{
protected:

    //- pairPrecision single: the pair arithmetic in float
    const bool singlePrecision_;

    //- v rounded to the pair arithmetic type
    template<class Real>
    static Vector<Real> toReal(const vector& v)
    {
        return Vector<Real>(v.x(), v.y(), v.z());
    }

    //- Per-particle 1/rho and p/rho^2 of the current evaluation
    mutable List<scalar> invRho_;
    mutable List<scalar> pOverRho2_;

    //- Fill invRho_ and pOverRho2_ from the particles
    void prepare(const sphParticles& P) const;

    // What every formulation's pair loop shares

        //- A wall particle's rates: the dynamic walls' continuity rate (or
        //  none), no acceleration
        template<class Kernel>
        static void wallParticleRates
        (
            const label a,
            const sphParticles& P,
            const neighbourList& nbrs,
            const kernelEvaluator<Kernel>& kernel,
            const bool wallDensity,
            sphRates& R
        )
        {
            R.drhodt[a] = wallDensity ? wallDensityRate(a, P, nbrs, kernel) : 0;
            R.dUdt[a] = Zero;
        }

        //- Neighbour b's part of pair q (rab and r2 in double, rounded)
        template<class Real>
        void setNeighbour
        (
            sphPairOf<Real>& q,
            const sphParticles& P,
            const label b,
            const vector& rab,
            const scalar r2
        ) const
        {
            q.mb = P.m[b];
            q.rhoB = P.rho[b];
            q.invRhoB = invRho_[b];
            q.rab = toReal<Real>(rab);
            q.r2 = r2;
        }

        //- Store fluid particle a's sums: drho/dt, dU/dt (with g) and,
        //  with XSPH, eps times its sum
        template<bool WithXsph, class Real>
        static void storeRates
        (
            const label a,
            const Real drho,
            const Vector<Real>& acc,
            const Vector<Real>& dx,
            const vector& g,
            const scalar eps,
            sphRates& R
        )
        {
            R.drhodt[a] = drho;
            R.dUdt[a] = vector(acc.x(), acc.y(), acc.z()) + g;
            if constexpr (WithXsph)
            {
                R.xsph[a] = eps*vector(dx.x(), dx.y(), dx.z());
            }
        }

    //- drho/dt of wall particle a over its fluid neighbours (dynamic
    //  walls, either formulation: wall-wall pairs of one rigid wall have
    //  u_ab = 0)
    template<class Kernel>
    static scalar wallDensityRate
    (
        const label a,
        const sphParticles& P,
        const neighbourList& nbrs,
        const kernelEvaluator<Kernel>& kernel
    )
    {
        const vector& ua = P.U[a];
        scalar drho = 0;
        nbrs.forEachFluidNeighbour
        (
            a, P.x,
            [&](const label b, const vector& rab, const scalar r2)
            {
                const scalar F = kernel.gradFactor(Foam::sqrt(r2));
                drho += P.m[b]*((ua - P.U[b]) & rab)*F;
            }
        );
        return drho;
    }

public:

    TypeName("sphInteraction");

    declareRunTimeSelectionTable
    (
        autoPtr,
        sphInteraction,
        dictionary,
        (const dictionary& dict, const sphParameters& params),
        (dict, params)
    );

    //- formulation, kernel, viscosity, XSPH, wallForce, densityDiffusion
    //  of a key of the selection table
    static wordList parts(const word& key);

    //- The names of each family and the compiled combinations fewest
    //  models away from asked (the six parts)
    static void printChoices(Ostream& os, const wordList& asked);

    //- The combination the dictionary selects, with the kernel the cloud
    //  read (kernel is read once, by the cloud's sphKernel)
    static autoPtr<sphInteraction> New
    (
        const dictionary& dict,
        const sphParameters& params,
        const word& kernel,
        const bool haveWalls
    );

    //- Reads pairPrecision (double | single) from dict
    explicit sphInteraction(const dictionary& dict);

    virtual ~sphInteraction() = default;

    //- Support radius of the kernel
    virtual scalar radius() const = 0;

    //- Kinematic viscosity (for the viscous time-step limit)
    virtual scalar nu() const = 0;

    //- Bytes per particle of the per-evaluation arrays
    static constexpr label bytesPerParticle()
    {
        return 2*sizeof(scalar);
    }

    //- Rates of the owned particles (a ghost's are left to its owner);
    //  every particle's p must be up to date, and the wall
    //  particles' p, rho set by the wall model. Uwall: the velocity each
    //  wall particle presents to the viscous term only; the pressure,
    //  continuity and Riemann terms take its own velocity U (pairSweep.H
    //  says why); wallDensity: whether wall particles evolve a density.
    virtual void rates
    (
        const sphParticles& particles,
        const neighbourList& nbrs,
        const vector& g,
        const UList<vector>& Uwall,
        const bool wallDensity,
        sphRates& r
    ) const = 0;
};

} // End namespace Foam

#endif
