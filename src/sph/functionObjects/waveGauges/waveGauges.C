/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "waveGauges.H"
#include "sphSampling.H"
#include "sphCheck.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(waveGauges, 0);
    addToRunTimeSelectionTable(functionObject, waveGauges, dictionary);
}
}


Foam::functionObjects::waveGauges::waveGauges
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    sphCloudFunctionObject(name, runTime, dict)
{
    read(dict);
}


bool Foam::functionObjects::waveGauges::read(const dictionary& dict)
{
    sphCloudFunctionObject::read(dict);
    points_ = dict.get<pointField>("points");
    if (points_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "No gauge in 'points' of " << dict.name()
            << exit(FatalIOError);
    }
    height_ = sphCheck::positive<scalar>(dict, "height");
    datum_ = dict.getOrDefault<scalar>("datum", 0);
    resolution_ = sphCheck::inRange<scalar>(dict, "resolution", 0.01, 1, 0.25);
    return true;
}



bool Foam::functionObjects::waveGauges::write()
{
    const sphCloud* cloudPtr = findCloud();
    if (!cloudPtr) return false;

    const sphParameters& par = cloudPtr->parameters();
    const vector up = mag(par.g) > 0 ? -par.g/mag(par.g) : vector(0, 1, 0);
    const scalar ds = resolution_*par.dx;
    // Every gauge's samples in one batch: one reduction for the row
    sphSampling sampling(*cloudPtr);
    List<sphSampling::line> lines(points_.size());
    labelList first(points_.size());
    forAll(points_, gi)
    {
        lines[gi] = {points_[gi], up, height_, ds, Zero, 0};
        first[gi] = sampling.wetFraction(lines[gi]);
    }
    sampling.share();

    if (openCsv("waveGauges.csv"))
    {
        file_() << "# surface elevation above datum " << datum_
                << " along " << up << nl;
        writePointColumns("eta", points_);
    }

    file_() << time_.value();
    forAll(points_, gi)
    {
        const point& base = points_[gi];
        const scalar surface = sampling.level(lines[gi], first[gi]);
        file_() << ',' << (base & up) + surface - datum_;
    }
    file_() << endl;
    return true;
}
