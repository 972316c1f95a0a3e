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
};

} // End namespace sphViscosityModels
} // End namespace Foam


#endif
