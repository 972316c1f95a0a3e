/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "predictorCorrector.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphTimeIntegrations
{
    defineTypeNameAndDebug(predictorCorrector, 0);
    addToRunTimeSelectionTable(sphTimeIntegration, predictorCorrector, dictionary);
}
}


void Foam::sphTimeIntegrations::predictorCorrector::advance
(
    sphParticles& P,
    sphRates& R,
    const std::function<void(const scalar)>& evaluate,
    const scalar dt
)
{
    const label n = P.size();
    const scalar hdt = 0.5*dt;
    halfStep(P, R, dt);

    evaluate(hdt);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        P.rho[i] = rho0_[i] + dt*R.drhodt[i];
        if (P.kind[i] == sphParticles::FLUID)
        {
            P.x[i] = x0_[i] + dt*(P.U[i] + R.xsph[i]);
            P.U[i] = U0_[i] + dt*R.dUdt[i];
        }
    }
}
