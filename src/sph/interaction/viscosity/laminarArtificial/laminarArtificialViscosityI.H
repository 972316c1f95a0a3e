/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

inline Foam::vector Foam::sphViscosityModels::laminarArtificial::accel
(
    const sphPair& q, const vector& uab
) const
{
    return lam_.accel(q, uab) + art_.accel(q, uab);
}
