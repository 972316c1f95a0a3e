/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "leapfrog.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphTimeIntegrations
{
    defineTypeNameAndDebug(leapfrog, 0);
    addToRunTimeSelectionTable(sphTimeIntegration, leapfrog, dictionary);
}
}


void Foam::sphTimeIntegrations::leapfrog::advance
(
    sphParticles& P,
    sphRates& R,
    const std::function<void(const scalar)>& evaluate,
    const scalar dt
)
{
    const label n = P.size();
    const scalar hdt = 0.5*dt;
    rho0_.setSize(n);
    drho0_.setSize(n);
    U0_.setSize(n);

    // U0_ holds the half-step velocity u'
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        rho0_[i] = P.rho[i];
        drho0_[i] = R.drhodt[i];
        P.rho[i] += dt*R.drhodt[i];
        if (P.kind[i] == sphParticles::FLUID)
        {
            U0_[i] = P.U[i] + hdt*R.dUdt[i];
            P.x[i] += dt*(U0_[i] + R.xsph[i]);
            P.U[i] = U0_[i] + hdt*R.dUdt[i];
        }
    }

    evaluate(dt);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        P.rho[i] = rho0_[i] + hdt*(drho0_[i] + R.drhodt[i]);
        if (P.kind[i] == sphParticles::FLUID)
        {
            P.U[i] = U0_[i] + hdt*R.dUdt[i];
        }
    }
}
