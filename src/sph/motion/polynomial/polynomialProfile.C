/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "polynomialProfile.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphMotionProfiles
{
    defineTypeNameAndDebug(polynomial, 0);
    addToRunTimeSelectionTable(motionProfile, polynomial, dictionary);
}
}


Foam::sphMotionProfiles::polynomial::polynomial
(
    const word& entryName,
    const dictionary& dict
)
:
    motionProfile(entryName)
{
    // Read as Function1's Polynomial does: the type word, then the list
    ITstream& is = coeffsDict(entryName, dict).lookup(entryName);
    const word type(is);
    is >> coeffs_;
    if (coeffs_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "polynomial '" << entryName << "' in " << dict.name()
            << " has no coefficients" << nl
            << "    e.g. " << entryName << " polynomial ((0.1 2) (-0.01 3));"
            << "  // (coefficient exponent)" << exit(FatalIOError);
    }
}


Foam::scalar Foam::sphMotionProfiles::polynomial::value(const scalar t) const
{
    scalar s = 0;
    for (const auto& c : coeffs_)
    {
        s += c.first()*Foam::pow(t, c.second());
    }
    return s;
}


Foam::scalar Foam::sphMotionProfiles::polynomial::derivative(const scalar t) const
{
    scalar ds = 0;
    for (const auto& c : coeffs_)
    {
        if (c.second() != 0)
        {
            ds += c.first()*c.second()*Foam::pow(t, c.second() - 1);
        }
    }
    return ds;
}


Foam::scalar
Foam::sphMotionProfiles::polynomial::secondDerivative(const scalar t) const
{
    scalar d2s = 0;
    for (const auto& c : coeffs_)
    {
        const scalar e = c.second();
        if (e != 0 && e != 1)
        {
            d2s += c.first()*e*(e - 1)*Foam::pow(t, e - 2);
        }
    }
    return d2s;
}
