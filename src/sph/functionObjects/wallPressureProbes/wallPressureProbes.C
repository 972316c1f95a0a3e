/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "wallPressureProbes.H"
#include "sphSampling.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(wallPressureProbes, 0);
    addToRunTimeSelectionTable(functionObject, wallPressureProbes, dictionary);
}
}


Foam::functionObjects::wallPressureProbes::wallPressureProbes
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


bool Foam::functionObjects::wallPressureProbes::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    cloudName_ = dict.getOrDefault<word>("cloud", "sphCloud");
    probes_ = dict.get<pointField>("probes");
    if (probes_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "No probe in 'probes' of " << dict.name()
            << exit(FatalIOError);
    }
    interpolation_ = sphSampling::readInterpolation(dict);
    return true;
}


bool Foam::functionObjects::wallPressureProbes::execute()
{
    return true;
}


bool Foam::functionObjects::wallPressureProbes::write()
{
    const sphCloud* cloudPtr = sphSampling::findCloud(mesh_, cloudName_);
    if (!cloudPtr) return false;
    const sphSampling sampling(*cloudPtr);

    if (!file_.valid())
    {
        file_ = sphSampling::newCsv(time_, name(), "wallPressure.csv");
        file_() << "# wall pressure (Pa), "
                << sphSampling::interpolationNames
                   [sphSampling::interpolationType(interpolation_)]
                << " kernel interpolation of the fluid particles" << nl;
        forAll(probes_, i)
        {
            file_() << "# p_" << i << " at " << probes_[i] << nl;
        }
        file_() << 't';
        forAll(probes_, i)
        {
            file_() << ",p_" << i;
        }
        file_() << nl;
    }

    file_() << time_.value();
    for (const point& x : probes_)
    {
        file_() << ','
            << sampling.pressure
               (
                   x, sphSampling::interpolationType(interpolation_)
               );
    }
    file_() << endl;
    return true;
}
