/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

template<class Real>
inline Foam::Vector<Real> Foam::sphViscosityModels::laminar::accel
(
    const sphPairOf<Real>& q, const Vector<Real>& uab
) const
{
    // (mu_a + mu_b)/(rho_a rho_b) = nu (1/rho_a + 1/rho_b)
    return (q.mb*Real(nu_)*(q.invRhoA + q.invRhoB)*q.F)*uab;
}
