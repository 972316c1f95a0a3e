/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "wallBoundary.H"

namespace Foam
{
    defineTypeNameAndDebug(wallBoundary, 0);
    defineRunTimeSelectionTable(wallBoundary, dictionary);
}


Foam::wallBoundary::wallBoundary(const sphParameters& params)
:
    params_(params)
{}


Foam::autoPtr<Foam::wallBoundary> Foam::wallBoundary::New
(
    const dictionary& dict,
    const fvMesh& mesh,
    const sphParameters& params,
    const sphKernel& kernel
)
{
    const word type(dict.getOrDefault<word>("wallBoundary", "dynamic"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown wallBoundary " << type << " in " << dict.name()
            << nl << nl << "Valid wallBoundary types are:" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    Info<< "wallBoundary: " << type << endl;

    return cstrIter()(dict, mesh, params, kernel);
}
