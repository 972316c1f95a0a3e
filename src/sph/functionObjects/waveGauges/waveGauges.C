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
    fvMeshFunctionObject(name, runTime, dict)
{
    read(dict);
}


bool Foam::functionObjects::waveGauges::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    cloudName_ = dict.getOrDefault<word>("cloud", "sphCloud");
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


bool Foam::functionObjects::waveGauges::execute()
{
    return true;
}


bool Foam::functionObjects::waveGauges::write()
{
    const sphCloud* cloudPtr = sphSampling::findCloud(mesh_, cloudName_);
    if (!cloudPtr) return false;

    const sphParameters& par = cloudPtr->parameters();
    const vector up = mag(par.g) > 0 ? -par.g/mag(par.g) : vector(0, 1, 0);
    const scalar ds = resolution_*par.dx;
    const label nSamples = label(height_/ds) + 1;
    const sphSampling sampling(*cloudPtr);

    if (!file_.valid())
    {
        file_ = sphSampling::newCsv(time_, name(), "waveGauges.csv");
        file_() << "# surface elevation above datum " << datum_
                << " along " << up << nl;
        forAll(points_, gi)
        {
            file_() << "# eta_" << gi << " at " << points_[gi] << nl;
        }
        file_() << 't';
        forAll(points_, gi)
        {
            file_() << ",eta_" << gi;
        }
        file_() << nl;
    }

    file_() << time_.value();
    forAll(points_, gi)
    {
        const point& base = points_[gi];
        scalar surface = 0;
        scalar phiBelow = sampling.fluidFraction(base);
        for (label k = 1; k < nSamples; ++k)
        {
            const scalar phi = sampling.fluidFraction(base + (k*ds)*up);
            if (phiBelow >= 0.5 && phi < 0.5)
            {
                surface = (k - 1 + (phiBelow - 0.5)/(phiBelow - phi))*ds;
            }
            phiBelow = phi;
        }
        file_() << ',' << (base & up) + surface - datum_;
    }
    file_() << endl;
    return true;
}
