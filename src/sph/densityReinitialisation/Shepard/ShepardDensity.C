/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "ShepardDensity.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace densityReinitialisations
{
    defineTypeNameAndDebug(Shepard, 0);
    addToRunTimeSelectionTable(densityReinitialisation, Shepard, dictionary);
}
}


Foam::densityReinitialisations::Shepard::Shepard
(
    const dictionary& dict,
    const sphKernel& kernel,
    const scalar
)
:
    densityReinitialisation(dict),
    kernel_(kernel)
{
    Info<< "densityReinitialisation Shepard every " << interval_ << " steps"
        << endl;
}


void Foam::densityReinitialisations::Shepard::correct
(
    sphParticles& P,
    const linkedCellList& search
) const
{
    const scalar W0 = kernel_.W(0);
    replaceFluidDensities
    (
        P,
        [&](const label a)
        {
            scalar mW = P.m[a]*W0;
            scalar VW = P.m[a]/P.rho[a]*W0;
            search.forEachNeighbour
            (
                a, P.x,
                [&](const label b, const vector&, const scalar r2)
                {
                    const scalar W = kernel_.W(Foam::sqrt(r2));
                    mW += P.m[b]*W;
                    VW += P.m[b]/P.rho[b]*W;
                }
            );
            return mW/VW;
        }
    );
}
