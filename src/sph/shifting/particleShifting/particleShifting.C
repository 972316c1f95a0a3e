/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "particleShifting.H"

namespace Foam
{
    defineTypeNameAndDebug(particleShifting, 0);
    defineRunTimeSelectionTable(particleShifting, dictionary);
}


Foam::autoPtr<Foam::particleShifting> Foam::particleShifting::New
(
    const dictionary& dict,
    const sphParameters& params,
    const sphKernel& kernel
)
{
    const word type(dict.getOrDefault<word>("shifting", "none"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown shifting " << type << " in " << dict.name()
            << nl << nl << "Valid shifting types are:" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return cstrIter()(dict.optionalSubDict(type + "Coeffs"), params, kernel);
}


// ************************************************************************* //
