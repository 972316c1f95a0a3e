/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

inline Foam::vector Foam::sphViscosityModels::artificial::accel
(
    const scalar mb, const scalar rhoA, const scalar rhoB,
    const vector& rab, const vector& uab, const scalar r2, const scalar F
) const
{
    const scalar ur = uab & rab;
    if (ur >= 0) return Zero;
    const scalar PiAB = -alphaCh_*ur/((r2 + eta2_)*0.5*(rhoA + rhoB));
    return (-mb*PiAB*F)*rab;
}
