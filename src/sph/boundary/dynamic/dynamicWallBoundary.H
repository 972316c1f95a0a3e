/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphWallBoundaries::dynamic

Description
    Dynamic boundary particles (Crespo, Gomez-Gesteira & Dalrymple 2007),
    the paper's walls: wall particles evolve a density by the continuity
    equation over their fluid neighbours, take their pressure from the
    equation of state, and present their own (prescribed) velocity to the
    fluid. Their density is kept at or above rho0 after each stage, so that
    a wall never pulls the fluid (as DualSPHysics does).

    The fluid has to compress against the wall before it pushes back, so
    the first fluid row settles about 1.5 dx from the wall plane instead of
    dx/2 (doc/validation.md).

Usage
    \verbatim
        wallBoundary    dynamic;
    \endverbatim

SourceFiles
    dynamicWallBoundary.C

\*---------------------------------------------------------------------------*/

#ifndef sphWallBoundaries_dynamic_H
#define sphWallBoundaries_dynamic_H

#include "wallBoundary.H"

namespace Foam
{
namespace sphWallBoundaries
{

class dynamic
:
    public wallBoundary
{
public:

    TypeName("dynamic");

    dynamic
    (
        const dictionary& dict,
        const fvMesh& mesh,
        const sphParameters& params,
        const sphKernel& kernel
    );

    virtual bool evolvesWallDensity() const { return true; }

    //- Nothing to do: the equation of state has set the wall pressures
    virtual void correct
    (
        sphParticles&,
        const neighbourList&,
        const equationOfState&,
        const vector&,
        const wallMotion*,
        const scalar
    )
    {}

    virtual const UList<vector>& velocity(const sphParticles& P) const
    {
        return P.U;
    }

    //- Wall densities at or above rho0
    virtual void constrain(sphParticles& P) const;
};

} // End namespace sphWallBoundaries
} // End namespace Foam

#endif
