/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphXsphModels::none

Description
    No XSPH correction: enabled = false (XSPH { epsilon 0; } or no XSPH
    entry).

Usage
    \verbatim
        XSPH        { epsilon 0; }
    \endverbatim

SourceFiles
    noXSPHI.H

\*---------------------------------------------------------------------------*/

#ifndef sphXsph_noXSPH_H
#define sphXsph_noXSPH_H

#include "dictionary.H"
#include "sphParameters.H"
#include "sphCheck.H"

namespace Foam
{
namespace sphXsphModels
{

struct none
{
    static const char* typeName() { return "none"; }
    static constexpr bool enabled = false;

    none(const dictionary&, const sphParameters&) {}

    scalar epsilon() const { return 0; }

    template<class Real>
    inline Vector<Real> term
    (
        const Real, const Real, const Real, const Vector<Real>&, const Real
    ) const
    {
        return Vector<Real>(Zero);
    }
};

} // End namespace sphXsphModels
} // End namespace Foam


#endif
