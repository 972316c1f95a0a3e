/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "densityReinitialisation.H"
#include "sphCheck.H"

namespace Foam
{
    defineTypeNameAndDebug(densityReinitialisation, 0);
    defineRunTimeSelectionTable(densityReinitialisation, dictionary);
}


Foam::densityReinitialisation::densityReinitialisation(const dictionary& dict)
:
    interval_(sphCheck::inRange<label>(dict, "interval", 1, 10000, 30))
{}


Foam::autoPtr<Foam::densityReinitialisation>
Foam::densityReinitialisation::New
(
    const dictionary& dict,
    const sphKernel& kernel,
    const scalar rho0
)
{
    dictionary none;
    none.add("type", "none");
    const dictionary& d =
        dict.found("densityReinitialisation")
      ? dict.subDict("densityReinitialisation")
      : none;
    const word type(d.getOrDefault<word>("type", "none"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown densityReinitialisation type " << type << " in "
            << dict.name() << nl << nl
            << "Valid densityReinitialisation types are:" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return cstrIter()(d, kernel, rho0);
}
