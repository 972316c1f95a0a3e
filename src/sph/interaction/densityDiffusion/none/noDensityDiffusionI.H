/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

inline Foam::scalar Foam::sphDensityDiffusionModels::none::term
(
    const sphPair&
) const
{
    return 0;
}
