/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

inline Foam::vector Foam::sphViscosityModels::none::accel
(
    const sphPair&, const vector&
) const
{
    return Zero;
}
