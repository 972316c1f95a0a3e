/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

inline Foam::vector Foam::sphViscosityModels::laminarArtificial::accel
(
    const scalar mb, const scalar rhoA, const scalar rhoB,
    const vector& rab, const vector& uab, const scalar r2, const scalar F
) const
{
    return
        lam_.accel(mb, rhoA, rhoB, rab, uab, r2, F)
      + art_.accel(mb, rhoA, rhoB, rab, uab, r2, F);
}
