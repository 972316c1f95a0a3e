/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphWallForceModels::none

Description
    No repulsive wall force: the dynamic boundary particles push back
    through their pressure alone. Selected automatically when a case has no
    wall particles.

Usage
    \verbatim
        wallForce   none;
    \endverbatim

SourceFiles
    noWallForceI.H

\*---------------------------------------------------------------------------*/

#ifndef sphWallForce_noWallForce_H
#define sphWallForce_noWallForce_H

#include "dictionary.H"
#include "sphParameters.H"
#include "sphCheck.H"

namespace Foam
{
namespace sphWallForceModels
{

struct none
{
    static const char* typeName() { return "none"; }
    static constexpr bool enabled = false;

    none(const dictionary&, const sphParameters&) {}

    template<class Real>
    inline Vector<Real> accel(const Vector<Real>&, const Real) const
    {
        return Vector<Real>(Zero);
    }
};

} // End namespace sphWallForceModels
} // End namespace Foam


#endif
