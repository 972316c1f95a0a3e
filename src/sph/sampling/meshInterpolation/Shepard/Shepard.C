/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "Shepard.H"
#include "kernelFit.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphMeshInterpolations
{
    defineTypeNameAndDebug(Shepard, 0);
    addToRunTimeSelectionTable(sphMeshInterpolation, Shepard, dictionary);
}
}


Foam::sphMeshInterpolations::Shepard::Shepard
(
    const word& type,
    const dictionary& dict
)
:
    sphMeshInterpolation(type, dict)
{}


void Foam::sphMeshInterpolations::Shepard::coefficients
(
    const scalar S,
    const vector&,
    const symmTensor&,
    scalar& c0,
    vector& c,
    bool& fallback
) const
{
    sphKernelFit::shepard(S, c0, c);
    fallback = false;
}
