/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphDensityDiffusionModels::none

Description
    No density diffusion: continuity alone (the paper's set).

Usage
    \verbatim
        densityDiffusion   none;
    \endverbatim

SourceFiles
    noDensityDiffusionI.H

\*---------------------------------------------------------------------------*/

#ifndef sphDensityDiffusion_noDensityDiffusion_H
#define sphDensityDiffusion_noDensityDiffusion_H

#include "dictionary.H"
#include "sphParameters.H"
#include "sphPair.H"
#include "sphCheck.H"

namespace Foam
{
namespace sphDensityDiffusionModels
{

struct none
{
    static const char* typeName() { return "none"; }
    static constexpr bool enabled = false;

    none(const dictionary&, const sphParameters&) {}
    none(const none&, const vector&) {}

    template<class Real>
    inline Real term
    (
        const sphPairOf<Real>&
    ) const
    {
        return 0;
    }
};

} // End namespace sphDensityDiffusionModels
} // End namespace Foam


#endif
