/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

template<class Real>
inline Foam::Vector<Real> Foam::sphViscosityModels::artificial::accel
(
    const sphPairOf<Real>& q, const Vector<Real>& uab
) const
{
    // Approaching pairs only
    const Real ur = uab & q.rab;
    const Real PiAB =
        ur < 0
      ? -Real(alphaCh_)*ur/((q.r2 + Real(eta2_))*Real(0.5)*(q.rhoA + q.rhoB))
      : Real(0);
    return (-q.mb*PiAB*q.F)*q.rab;
}
