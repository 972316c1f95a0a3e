/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "dynamicWallBoundary.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphWallBoundaries
{
    defineTypeNameAndDebug(dynamic, 0);
    addToRunTimeSelectionTable(wallBoundary, dynamic, dictionary);
}
}


Foam::sphWallBoundaries::dynamic::dynamic
(
    const dictionary&,
    const fvMesh&,
    const sphParameters& params,
    const sphKernel&
)
:
    wallBoundary(params)
{}


void Foam::sphWallBoundaries::dynamic::constrain(sphParticles& P) const
{
    const scalar rhoMin = params_.rho0;
    const label n = P.size();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (P.kind[i] != sphParticles::FLUID && P.rho[i] < rhoMin)
        {
            P.rho[i] = rhoMin;
        }
    }
}
