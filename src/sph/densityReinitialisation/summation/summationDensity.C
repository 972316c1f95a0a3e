/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "summationDensity.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace densityReinitialisations
{
    defineTypeNameAndDebug(summation, 0);
    addToRunTimeSelectionTable(densityReinitialisation, summation, dictionary);
}
}


Foam::densityReinitialisations::summation::summation
(
    const dictionary& dict,
    const sphKernel& kernel,
    const scalar rho0
)
:
    densityReinitialisation(dict),
    kernel_(kernel),
    rho0_(rho0)
{
    Info<< "densityReinitialisation summation every " << interval_
        << " steps" << endl;
}


void Foam::densityReinitialisations::summation::correct
(
    sphParticles& P,
    const linkedCellList& search
) const
{
    const scalar W0 = kernel_.W(0);
    const scalar invRho0 = 1/rho0_;
    replaceFluidDensities
    (
        P,
        [&](const label a)
        {
            scalar sum = P.m[a]*W0;
            search.forEachNeighbour
            (
                a, P.x,
                [&](const label b, const vector&, const scalar r2)
                {
                    const scalar mb =
                        P.kind[b] == sphParticles::FLUID
                      ? P.m[b]
                      : P.rho[b]*P.m[b]*invRho0;
                    sum += mb*kernel_.W(Foam::sqrt(r2));
                }
            );
            return max(sum, rho0_);
        }
    );
}
