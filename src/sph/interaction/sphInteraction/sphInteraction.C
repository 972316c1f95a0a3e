/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphInteraction.H"
#include "sphCheck.H"
#include "OStringStream.H"
#include "XSPH.H"
#include "deltaSPH.H"

namespace Foam
{
    defineTypeNameAndDebug(sphInteraction, 0);
    defineRunTimeSelectionTable(sphInteraction, dictionary);
}


Foam::sphInteraction::sphInteraction(const dictionary& dict)
:
    singlePrecision_
    (
        sphCheck::oneOf(dict, "pairPrecision", {"double", "single"}, "double")
     == "single"
    )
{}


void Foam::sphInteraction::prepare(const sphParticles& P) const
{
    const label n = P.size();
    invRho_.setSize(n);
    pOverRho2_.setSize(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        const scalar inv = 1/P.rho[i];
        invRho_[i] = inv;
        pOverRho2_[i] = P.p[i]*inv*inv;
    }
}


Foam::wordList Foam::sphInteraction::parts(const word& key)
{
    // formulation<kernel,viscosity,XSPH,wallForce,densityDiffusion>
    wordList w(1, word(key.substr(0, key.find('<'))));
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
    static const char* families[6] =
    {
        "formulation", "kernel", "viscosity", "XSPH", "wallForce",
        "densityDiffusion"
    };

    const wordList keys(dictionaryConstructorTablePtr_->sortedToc());

    // The names each family has, from the compiled combinations
    List<DynamicList<word>> names(6);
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
    for (label k = 0; k < 6; ++k)
    {
        os  << "    " << families[k] << ": " << names[k] << nl;
    }

    os  << nl << "The compiled combinations nearest to it (" << nearest
        << " model(s) apart; the list is interaction/combinations/ (one .C per kernel or family)):"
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
    const sphParameters& params,
    const word& kernel,
    const bool haveWalls
)
{
    const word formulation
    (
        dict.getOrDefault<word>("formulation", "weaklyCompressible")
    );
    const word viscosity(dict.getOrDefault<word>("viscosity", "laminar"));

    // epsilon 0 or delta 0: the loop without the term
    const bool xsph = sphXsphModels::XSPH::readEpsilon(dict) > 0;

    word wallForce(dict.getOrDefault<word>("wallForce", "LennardJones"));
    if (!haveWalls && wallForce != "none")
    {
        Info<< "sphInteraction: no wall particles, wallForce " << wallForce
            << " not needed: using none" << endl;
        wallForce = "none";
    }

    word diffusion(dict.getOrDefault<word>("densityDiffusion", "none"));
    if
    (
        diffusion == "deltaSPH"
     && sphDensityDiffusionModels::deltaSPH::readDelta(dict) == 0
    )
    {
        diffusion = "none";
    }

    const word name
    (
        formulation + '<' + kernel + ',' + viscosity + ','
      + (xsph ? "XSPH" : "none") + ',' + wallForce + ',' + diffusion + '>'
    );

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(name);

    if (!cstrIter.found())
    {
        const wordList asked
        ({
            formulation, kernel, viscosity, word(xsph ? "XSPH" : "none"), wallForce,
            diffusion
        });
        OStringStream choices;
        printChoices(choices, asked);
        FatalIOErrorInFunction(dict)
            << "Unknown combination formulation " << formulation
            << ", kernel " << kernel << ", viscosity "
            << viscosity << ", XSPH " << (xsph ? "on" : "off")
            << ", wallForce " << wallForce
            << ", densityDiffusion " << diffusion << " in " << dict.name()
            << nl << choices.str().c_str() << exit(FatalIOError);
    }

    Info<< "sphInteraction: " << name << endl;

    return cstrIter()(dict, params);
}
