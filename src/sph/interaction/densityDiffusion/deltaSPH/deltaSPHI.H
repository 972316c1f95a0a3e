/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

inline Foam::scalar Foam::sphDensityDiffusionModels::deltaSPH::term
(
    const sphPair& q
) const
{
    // psi . grad W = -2 (rho_b - rho_a - rhoH_ba) F, rhoH_ba = -rhoHGrad.rab
    return -2*coeff_*(q.rhoB - q.rhoA + (rhoHGrad_ & q.rab))*q.F*q.mb*q.invRhoB;
}
