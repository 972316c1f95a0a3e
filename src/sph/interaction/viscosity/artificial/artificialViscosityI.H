/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

inline Foam::vector Foam::sphViscosityModels::artificial::accel
(
    const sphPair& q, const vector& uab
) const
{
    // Approaching pairs only
    const scalar ur = uab & q.rab;
    const scalar PiAB =
        ur < 0 ? -alphaCh_*ur/((q.r2 + eta2_)*0.5*(q.rhoA + q.rhoB)) : 0;
    return (-q.mb*PiAB*q.F)*q.rab;
}
