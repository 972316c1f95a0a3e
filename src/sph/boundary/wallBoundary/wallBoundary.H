/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::wallBoundary

Description
    Run-time selectable model of the wall particles: what pressure, density
    and velocity they present to the fluid sweep.

    The cloud calls it at each evaluation, between the equation of state
    and the fluid sweep (correct: the wall pass), and after each stage of
    the integrator (constrain), so that neither the pair loop nor the
    integrators know which wall model runs:

      - dynamic: wall particles evolve a density by the continuity equation
        and take their pressure from the equation of state (Crespo et al.
        2007; the paper's walls). No wall pass.
      - Adami: the wall pressure is extrapolated from the fluid, with gravity
        and the wall's own acceleration (Adami, Hu & Adams 2012), and the
        wall velocity the viscous term sees mirrors the fluid's (no-slip
        or free-slip).

    A Lennard-Jones force (wallForce) may be added to either.

Usage
    \verbatim
        wallBoundary    Adami;          // dynamic | Adami
        AdamiCoeffs
        {
            slip                 noSlip;  // noSlip | freeSlip
            clipNegativePressure yes;
        }
    \endverbatim

SourceFiles
    wallBoundary.C

\*---------------------------------------------------------------------------*/

#ifndef wallBoundary_H
#define wallBoundary_H

#include "runTimeSelectionTables.H"
#include "sphParticles.H"
#include "sphParameters.H"
#include "neighbourList.H"
#include "equationOfState.H"
#include "sphKernel.H"
#include "wallMotion.H"
#include "fvMesh.H"

namespace Foam
{

class wallBoundary
{
protected:

    const sphParameters& params_;

public:

    TypeName("wallBoundary");

    declareRunTimeSelectionTable
    (
        autoPtr,
        wallBoundary,
        dictionary,
        (
            const dictionary& dict,
            const fvMesh& mesh,
            const sphParameters& params,
            const sphKernel& kernel
        ),
        (dict, mesh, params, kernel)
    );

    wallBoundary(const sphParameters& params);

    //- The model of keyword wallBoundary (default dynamic, the paper's)
    static autoPtr<wallBoundary> New
    (
        const dictionary& dict,
        const fvMesh& mesh,
        const sphParameters& params,
        const sphKernel& kernel
    );

    virtual ~wallBoundary() = default;

    //- Most bytes per particle any model holds (the memory guard)
    static constexpr label bytesPerParticle()
    {
        return sizeof(vector);
    }

    //- Whether the wall particles evolve a density (continuity equation)
    virtual bool evolvesWallDensity() const = 0;

    //- The wall pass, after the equation of state has set p from rho and
    //  the lists hold every pair at the current positions: set the pressure, density
    //  and velocity the wall particles present to the fluid at time t,
    //  with g the gravity felt in the walls' frame
    virtual void correct
    (
        sphParticles& P,
        const neighbourList& nbrs,
        const equationOfState& eos,
        const vector& g,
        const wallMotion* motion,
        const scalar t
    ) = 0;

    //- Velocity of each wall particle in the fluid sweep's viscous term
    //  only (the pressure, continuity and Riemann terms take the wall
    //  particle's own velocity: pairSweep.H); fluid entries are not read
    virtual const UList<vector>& velocity(const sphParticles& P) const = 0;

    //- After each stage of the integrator
    virtual void constrain(sphParticles& P) const = 0;
};

} // End namespace Foam

#endif
