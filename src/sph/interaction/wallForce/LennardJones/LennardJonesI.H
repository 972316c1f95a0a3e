/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

inline Foam::scalar Foam::sphWallForceModels::LennardJones::ipow(scalar x, label n)
{
    scalar v = 1;
    while (n--) v *= x;
    return v;
}


inline Foam::vector Foam::sphWallForceModels::LennardJones::accel
(
    const vector& rab,
    const scalar r2
) const
{
    if (r2 >= r02_ || r2 <= 0) return Zero;
    const scalar q = r0_/Foam::sqrt(r2);
    return (D_*(ipow(q, p1_) - ipow(q, p2_))/r2)*rab;
}
