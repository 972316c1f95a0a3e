/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

inline Foam::vector Foam::sphXsphModels::XSPH::term
(
    const scalar mb, const scalar rhoA, const scalar rhoB,
    const vector& uab, const scalar W
) const
{
    return (-2*mb*W/(rhoA + rhoB))*uab;
}
