/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

template<class Real>
inline Foam::Vector<Real> Foam::sphViscosityModels::laminarArtificial::accel
(
    const sphPairOf<Real>& q, const Vector<Real>& uab
) const
{
    return lam_.accel(q, uab) + art_.accel(q, uab);
}
