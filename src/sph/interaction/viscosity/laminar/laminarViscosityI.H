/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

inline Foam::vector Foam::sphViscosityModels::laminar::accel
(
    const scalar mb, const scalar rhoA, const scalar rhoB,
    const vector&, const vector& uab, const scalar, const scalar F
) const
{
    // (mu_a + mu_b)/(rho_a rho_b) = nu (1/rho_a + 1/rho_b)
    return (mb*nu_*(1/rhoA + 1/rhoB)*F)*uab;
}
