/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphInteraction.H"
#include "sphCheck.H"
#include "OStringStream.H"

namespace Foam
{
    defineTypeNameAndDebug(sphInteraction, 0);
    defineRunTimeSelectionTable(sphInteraction, dictionary);
}


Foam::wordList Foam::sphInteraction::parts(const word& key)
{
    // weaklyCompressible<kernel,viscosity,XSPH,wallForce,densityDiffusion>
    wordList w;
    std::string cur;
    for (const char c : key.substr(key.find('<') + 1))
    {
        if (c == ',' || c == '>') { w.append(word(cur)); cur.clear(); }
        else cur += c;
    }
    return w;
}


void Foam::sphInteraction::printChoices(Ostream& os, const wordList& asked)
{
    static const char* families[5] =
        {"kernel", "viscosity", "XSPH", "wallForce", "densityDiffusion"};

    const wordList keys(dictionaryConstructorTablePtr_->sortedToc());

    // The names each family has, from the compiled combinations
    List<DynamicList<word>> names(5);
    label nearest = labelMax;
    for (const word& key : keys)
    {
        const wordList w(parts(key));
        label d = 0;
        forAll(w, k)
        {
            if (!names[k].found(w[k])) names[k].append(w[k]);
            d += (w[k] != asked[k]);
        }
        nearest = min(nearest, d);
    }
    for (label k = 0; k < 5; ++k)
    {
        os  << "    " << families[k] << ": " << names[k] << nl;
    }

    os  << nl << "The compiled combinations nearest to it (" << nearest
        << " model(s) apart; the list is interaction/combinations/*.C):"
        << nl;
    for (const word& key : keys)
    {
        const wordList w(parts(key));
        label d = 0;
        forAll(w, k) d += (w[k] != asked[k]);
        if (d == nearest) os << "    " << key.c_str() << nl;
    }
}


Foam::autoPtr<Foam::sphInteraction> Foam::sphInteraction::New
(
    const dictionary& dict,
    sphParameters& params,
    const bool haveWalls
)
{
    const word kernel(dict.getOrDefault<word>("kernel", "cubicSpline"));
    const word viscosity(dict.getOrDefault<word>("viscosity", "laminar"));

    bool xsph = false;
    if (dict.found("XSPH"))
    {
        xsph =
            sphCheck::inRange<scalar>(dict.subDict("XSPH"), "epsilon", 0, 0.5)
          > 0;
    }

    word wallForce(dict.getOrDefault<word>("wallForce", "LennardJones"));
    if (!haveWalls && wallForce != "none")
    {
        Info<< "sphInteraction: no wall particles, wallForce " << wallForce
            << " not needed: using none" << endl;
        wallForce = "none";
    }

    // delta 0 is no diffusion: select the loop without the term
    word diffusion(dict.getOrDefault<word>("densityDiffusion", "none"));
    if
    (
        diffusion == "deltaSPH"
     && sphCheck::inRange<scalar>
        (
            dict.optionalSubDict("deltaSPHCoeffs"), "delta", 0, 1, 0.1
        ) == 0
    )
    {
        diffusion = "none";
    }

    const word name
    (
        "weaklyCompressible<" + kernel + ',' + viscosity + ','
      + (xsph ? "XSPH" : "none") + ',' + wallForce + ',' + diffusion + '>'
    );

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(name);

    if (!cstrIter.found())
    {
        const wordList asked
        ({
            kernel, viscosity, word(xsph ? "XSPH" : "none"), wallForce,
            diffusion
        });
        OStringStream choices;
        printChoices(choices, asked);
        FatalIOErrorInFunction(dict)
            << "Unknown combination kernel " << kernel << ", viscosity "
            << viscosity << ", XSPH " << (xsph ? "on" : "off")
            << ", wallForce " << wallForce
            << ", densityDiffusion " << diffusion << " in " << dict.name()
            << nl << choices.str().c_str() << exit(FatalIOError);
    }

    Info<< "sphInteraction: " << name << endl;

    return cstrIter()(dict, params);
}
