/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "motionProfile.H"
#include "error.H"

namespace Foam
{
    defineTypeNameAndDebug(motionProfile, 0);
    defineRunTimeSelectionTable(motionProfile, dictionary);
}


const Foam::dictionary& Foam::motionProfile::coeffsDict
(
    const word& entryName,
    const dictionary& dict
)
{
    // As Function1::New: a dictionary entry holds its own coefficients
    const entry* eptr = dict.findEntry(entryName, keyType::LITERAL);
    if (eptr && eptr->isDict())
    {
        return eptr->dict();
    }
    return dict.optionalSubDict(entryName + "Coeffs");
}


Foam::autoPtr<Foam::motionProfile> Foam::motionProfile::New
(
    const word& entryName,
    const dictionary& dict
)
{
    const entry* eptr = dict.findEntry(entryName, keyType::LITERAL);
    if (!eptr)
    {
        FatalIOErrorInFunction(dict)
            << "Missing entry '" << entryName << "' in " << dict.name()
            << nl << "    a Function1 of time, supported types: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    // The Function1 type, found the way Function1::New finds it
    word type("constant");
    if (eptr->isDict())
    {
        type = eptr->dict().get<word>("type");
    }
    else
    {
        ITstream& is = eptr->stream();
        token first(is);
        if (first.isWord())
        {
            type = first.wordToken();
        }
        is.rewind();
    }

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unsupported Function1 type " << type << " for '" << entryName
            << "' in " << dict.name() << ": a wall motion needs the exact"
            << " derivative of the displacement" << nl
            << "    supported types: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return cstrIter()(entryName, dict);
}
