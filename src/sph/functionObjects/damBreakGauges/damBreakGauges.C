/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "damBreakGauges.H"
#include "sphCloud.H"
#include "sphCheck.H"
#include "addToRunTimeSelectionTable.H"
#include "OSspecific.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(damBreakGauges, 0);
    addToRunTimeSelectionTable(functionObject, damBreakGauges, dictionary);
}
}


Foam::functionObjects::damBreakGauges::damBreakGauges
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


bool Foam::functionObjects::damBreakGauges::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    cloudName_ = dict.getOrDefault<word>("cloud", "sphCloud");
    a_ = sphCheck::positive<scalar>(dict, "a");
    wall_ = dict.getOrDefault<scalar>("wall", 0);
    floor_ = dict.getOrDefault<scalar>("floor", 0);
    band_ = sphCheck::positive<scalar>(dict, "band", 2);
    return true;
}


bool Foam::functionObjects::damBreakGauges::execute()
{
    return true;
}


bool Foam::functionObjects::damBreakGauges::write()
{
    const sphCloud* cloudPtr = mesh_.findObject<sphCloud>(cloudName_);
    if (!cloudPtr)
    {
        WarningInFunction
            << "No sphCloud " << cloudName_ << " registered" << endl;
        return false;
    }
    const sphParticles& P = cloudPtr->particles();
    const sphParameters& par = cloudPtr->parameters();
    const scalar dx = par.dx;
    const scalar band = band_*dx;

    scalar front = wall_, top = floor_;
    forAll(P.x, i)
    {
        if (P.kind[i] != sphParticles::FLUID) continue;
        const point& x = P.x[i];
        if (x.y() - floor_ < band) front = max(front, x.x() + 0.5*dx);
        if (x.x() - wall_ < band) top = max(top, x.y() + 0.5*dx);
    }

    if (!file_.valid())
    {
        const fileName dir
        (
            time_.globalPath()/"postProcessing"/name()
          / time_.timeName(time_.startTime().value())
        );
        mkDir(dir);
        file_.reset(new OFstream(dir/"damBreak.csv"));
        file_() << "t,T,Z_a,H_2a" << nl;
    }

    const scalar t = time_.value();
    const scalar T = t*Foam::sqrt(2*mag(par.g)/a_);
    file_().precision(8);
    file_() << t << ',' << T << ',' << (front - wall_)/a_ << ','
            << (top - floor_)/(2*a_) << endl;
    return true;
}
