/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "MLS.H"
#include "sphCheck.H"
#include "addToRunTimeSelectionTable.H"
#include "kernelFit.H"

namespace Foam
{
namespace sphMeshInterpolations
{
    defineTypeNameAndDebug(MLS, 0);
    addToRunTimeSelectionTable(sphMeshInterpolation, MLS, dictionary);
}
}


Foam::sphMeshInterpolations::MLS::MLS
(
    const word& type,
    const dictionary& dict
)
:
    sphMeshInterpolation(type, dict),
    minRcond_(sphCheck::inRange<scalar>(coeffs_, "minRcond", 1e-12, 1, 1e-3))
{}


void Foam::sphMeshInterpolations::MLS::coefficients
(
    const scalar S,
    const vector& m,
    const symmTensor& Q,
    scalar& c0,
    vector& c,
    bool& fallback
) const
{
    // No fluid in the support: nothing to fit, not a fallback
    fallback =
        !sphKernelFit::linear(S, m, Q, Zero, solutionD_, minRcond_, c0, c)
     && S > VSMALL;
}
