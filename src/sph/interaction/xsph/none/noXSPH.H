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

    inline vector term
    (
        const scalar, const scalar, const scalar, const vector&, const scalar
    ) const;
};

} // End namespace sphXsphModels
} // End namespace Foam

#include "noXSPHI.H"

#endif
