/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "Tait.H"
#include "sphCheck.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphEquationsOfState
{
    defineTypeNameAndDebug(Tait, 0);
    addToRunTimeSelectionTable(equationOfState, Tait, dictionary);
}
}


Foam::sphEquationsOfState::Tait::Tait(const dictionary& dict, const sphParameters& params)
:
    equationOfState(typeName, dict, params),
    gamma_(sphCheck::inRange<scalar>(coeffs_, "gamma", 1, 10, 7)),
    B_(rho0_*sqr(c0_)/gamma_)
{}


Foam::scalar Foam::sphEquationsOfState::Tait::p(const scalar rho) const
{
    return B_*(Foam::pow(rho/rho0_, gamma_) - 1);
}


Foam::scalar Foam::sphEquationsOfState::Tait::rho(const scalar p) const
{
    return rho0_*Foam::pow(1 + p/B_, 1/gamma_);
}


Foam::scalar Foam::sphEquationsOfState::Tait::elasticEnergy
(
    const scalar rho
) const
{
    const scalar r = rho/rho0_;
    const scalar gm1 = gamma_ - 1;
    // gamma = 1 is the limit (r^(gamma-1) - 1)/(gamma - 1) -> ln r
    const scalar compression =
        mag(gm1) < 1e-9 ? Foam::log(r) : (Foam::pow(r, gm1) - 1)/gm1;
    return B_/rho0_*(compression + 1/r - 1);
}


Foam::scalar Foam::sphEquationsOfState::Tait::c(const scalar rho) const
{
    return c0_*Foam::pow(rho/rho0_, 0.5*(gamma_ - 1));
}


void Foam::sphEquationsOfState::Tait::pressure
(
    const UList<scalar>& rho,
    UList<scalar>& p
) const
{
    const scalar invRho0 = 1/rho0_;
    const label n = rho.size();
    const bool integerGamma = (gamma_ == 7);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        const scalar r = rho[i]*invRho0;
        if (integerGamma)
        {
            // pow(r, 7) by multiplication: the common case, 10x cheaper
            const scalar r2 = r*r;
            p[i] = B_*(r2*r2*r2*r - 1);
        }
        else
        {
            p[i] = B_*(Foam::pow(r, gamma_) - 1);
        }
    }
}
