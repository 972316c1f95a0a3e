/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "symplectic.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphTimeIntegrations
{
    defineTypeNameAndDebug(symplectic, 0);
    addToRunTimeSelectionTable(sphTimeIntegration, symplectic, dictionary);
}
}


void Foam::sphTimeIntegrations::symplectic::advance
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
        const scalar e = -R.drhodt[i]/P.rho[i]*dt;
        P.rho[i] = rho0_[i]*(2 - e)/(2 + e);
        if (P.kind[i] == sphParticles::FLUID)
        {
            P.U[i] = U0_[i] + dt*R.dUdt[i];
            P.x[i] += hdt*(P.U[i] + R.xsph[i]);
        }
    }
}
