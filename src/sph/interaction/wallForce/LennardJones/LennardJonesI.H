/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

template<class Real>
inline Real Foam::sphWallForceModels::LennardJones::ipow(Real x, label n)
{
    Real v = 1;
    while (n--) v *= x;
    return v;
}


template<class Real>
inline Foam::Vector<Real> Foam::sphWallForceModels::LennardJones::accel
(
    const Vector<Real>& rab,
    const Real r2
) const
{
    if (r2 >= Real(r02_) || r2 <= 0) return Vector<Real>(Zero);
    const Real q = Real(r0_)/std::sqrt(r2);
    return (Real(D_)*(ipow(q, p1_) - ipow(q, p2_))/r2)*rab;
}
