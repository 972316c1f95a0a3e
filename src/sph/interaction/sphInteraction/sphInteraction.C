/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphInteraction.H"
#include "sphCheck.H"

namespace Foam
{
    defineTypeNameAndDebug(sphInteraction, 0);
    defineRunTimeSelectionTable(sphInteraction, dictionary);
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
        FatalIOErrorInFunction(dict)
            << "Unknown combination kernel " << kernel << ", viscosity "
            << viscosity << ", XSPH " << (xsph ? "on" : "off")
            << ", wallForce " << wallForce
            << ", densityDiffusion " << diffusion << nl
            << "    kernel:    " << wordList({"cubicSpline", "wendlandC2", "quinticSpline"}) << nl
            << "    viscosity: " << wordList({"none", "laminar", "artificial", "laminarArtificial"}) << nl
            << "    wallForce: " << wordList({"none", "LennardJones"}) << nl
            << "    densityDiffusion: " << wordList({"none", "deltaSPH"}) << nl
            << nl << "Compiled combinations:" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    Info<< "sphInteraction: " << name << endl;

    return cstrIter()(dict, params);
}
