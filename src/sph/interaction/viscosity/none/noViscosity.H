/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphViscosityModels::none

Description
    No viscous term: enabled = false, so the pair loop has none at all.

Usage
    \verbatim
        viscosity   none;
    \endverbatim

SourceFiles
    noViscosityI.H

\*---------------------------------------------------------------------------*/

#ifndef sphViscosity_noViscosity_H
#define sphViscosity_noViscosity_H

#include "dictionary.H"
#include "sphParameters.H"
#include "sphPair.H"
#include "sphCheck.H"

namespace Foam
{
namespace sphViscosityModels
{

struct none
{
    static const char* typeName() { return "none"; }
    static constexpr bool enabled = false;

    none(const dictionary&, const sphParameters&) {}

    scalar nu() const { return 0; }

    template<class Real>
    inline Vector<Real> accel
    (
        const sphPairOf<Real>&, const Vector<Real>&
    ) const
    {
        return Vector<Real>(Zero);
    }

    //- Whether the wall pairs take accel with the wall model's velocity
    //  (then the sweep calls accel itself: bytes as before the option)
    bool wallMirror() const { return true; }

    //- The term in a fluid-wall pair: uabMirror with the wall model's
    //  velocity (the no-slip mirror for Adami), uabWall with the wall
    //  particle's own
    template<class Real>
    inline Vector<Real> accelWall
    (
        const sphPairOf<Real>& q,
        const Vector<Real>& uabMirror,
        const Vector<Real>&
    ) const
    {
        return accel(q, uabMirror);
    }
};

} // End namespace sphViscosityModels
} // End namespace Foam


#endif
