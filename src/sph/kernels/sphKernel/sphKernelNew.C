/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphKernel.H"
#include "dictionary.H"
#include "error.H"

Foam::autoPtr<Foam::sphKernel> Foam::sphKernel::New
(
    const word& kernelType,
    const scalar h,
    const label nDim,
    const dictionary& dict
)
{
    auto cstrIter = dimensionConstructorTablePtr_->cfind(kernelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown kernel " << kernelType << " for keyword 'kernel'"
            << nl << nl << "Valid kernels are:" << nl
            << dimensionConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return cstrIter()(h, nDim);
}
