/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

template<class Real>
inline Foam::Vector<Real> Foam::sphXsphModels::XSPH::term
(
    const Real mb, const Real rhoA, const Real rhoB,
    const Vector<Real>& uab, const Real W
) const
{
    return (Real(-2)*mb*W/(rhoA + rhoB))*uab;
}
