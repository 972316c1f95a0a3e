/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

template<class Real>
inline Real Foam::sphDensityDiffusionModels::deltaSPH::kappa
(
    const Real rho,
    const Real invRho
) const
{
    // (rho0/c0^2) (rho/rho0)^(2 - gamma), by multiplication for Tait's
    // gamma 7 and the linear form's 1 (and gamma 2: constant)
    if (power_ == -5)
    {
        const Real x = Real(rho0_)*invRho;
        const Real x2 = x*x;
        return Real(kappa0_)*x2*x2*x;
    }
    if (power_ == 1)
    {
        return Real(kappa0_*invRho0_)*rho;
    }
    if (power_ == 0)
    {
        return Real(kappa0_);
    }
    return Real(kappa0_)*std::pow(Real(invRho0_)*rho, Real(2 - gamma_));
}


template<class Real>
inline Real Foam::sphDensityDiffusionModels::deltaSPH::term
(
    const sphPairOf<Real>& q
) const
{
    // psi . grad W = -2 (rho_b - rho_a - rhoH_ba) F, with
    // rhoH_ba = (kappa_a + kappa_b)/2 g.(x_b - x_a) = -kappaMean g.rab
    const Real gDotRab =
        Real(g_.x())*q.rab.x() + Real(g_.y())*q.rab.y()
      + Real(g_.z())*q.rab.z();
    const Real kappaMean =
        Real(0.5)*(kappa(q.rhoA, q.invRhoA) + kappa(q.rhoB, q.invRhoB));
    return
        Real(-2*coeff_)*(q.rhoB - q.rhoA + kappaMean*gDotRab)
       *q.F*q.mb*q.invRhoB;
}
