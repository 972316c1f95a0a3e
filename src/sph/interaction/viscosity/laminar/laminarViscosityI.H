/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

inline Foam::vector Foam::sphViscosityModels::laminar::accel
(
    const sphPair& q, const vector& uab
) const
{
    // (mu_a + mu_b)/(rho_a rho_b) = nu (1/rho_a + 1/rho_b)
    return (q.mb*nu_*(q.invRhoA + q.invRhoB)*q.F)*uab;
}
