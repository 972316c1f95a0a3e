/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

template<class Real>
inline Real Foam::sphDensityDiffusionModels::deltaSPH::term
(
    const sphPairOf<Real>& q
) const
{
    // psi . grad W = -2 (rho_b - rho_a - rhoH_ba) F, rhoH_ba = -rhoHGrad.rab
    const Real rhoH =
        Real(rhoHGrad_.x())*q.rab.x() + Real(rhoHGrad_.y())*q.rab.y()
      + Real(rhoHGrad_.z())*q.rab.z();
    return
        Real(-2*coeff_)*(q.rhoB - q.rhoA + rhoH)*q.F*q.mb*q.invRhoB;
}
