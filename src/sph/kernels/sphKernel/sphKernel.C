/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphKernel.H"

namespace Foam
{
    defineTypeNameAndDebug(sphKernel, 0);
    defineRunTimeSelectionTable(sphKernel, dimension);
}


Foam::sphKernel::sphKernel(const scalar h, const label nDim)
:
    h_(h),
    nDim_(nDim)
{}
