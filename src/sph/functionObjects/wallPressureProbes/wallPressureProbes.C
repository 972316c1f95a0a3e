/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "wallPressureProbes.H"
#include "sphSampling.H"
#include "sphCheck.H"
#include "wallPolyPatch.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(wallPressureProbes, 0);
    addToRunTimeSelectionTable(functionObject, wallPressureProbes, dictionary);
}
}


void Foam::functionObjects::wallPressureProbes::findNormals()
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    labelList ids;
    if (patchNames_.empty())
    {
        forAll(pbm, patchi)
        {
            if (isA<wallPolyPatch>(pbm[patchi])) ids.append(patchi);
        }
    }
    else
    {
        for (const word& name : patchNames_)
        {
            const label id = pbm.findPatchID(name);
            if (id < 0)
            {
                FatalErrorInFunction
                    << "Unknown patch " << name << " for keyword 'patches'"
                    << " of function object " << this->name() << nl
                    << "    patches of the mesh: " << pbm.names()
                    << exit(FatalError);
            }
            ids.append(id);
        }
    }

    normals_.setSize(probes_.size());
    patchOf_.setSize(probes_.size(), -1);
    forAll(probes_, i)
    {
        scalar d2 = GREAT;
        for (const label id : ids)
        {
            const polyPatch& pp = pbm[id];
            forAll(pp, facei)
            {
                const scalar d = magSqr(pp.faceCentres()[facei] - probes_[i]);
                if (d < d2)
                {
                    d2 = d;
                    normals_[i] = pp.faceNormals()[facei];
                    patchOf_[i] = id;
                }
            }
        }
        if (patchOf_[i] < 0)
        {
            FatalErrorInFunction
                << "No wall patch for the probes of function object "
                << name() << exit(FatalError);
        }
    }
}


Foam::functionObjects::wallPressureProbes::wallPressureProbes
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


bool Foam::functionObjects::wallPressureProbes::read(const dictionary& dict)
{
    sphCloudFunctionObject::read(dict);
    probes_ = dict.get<pointField>("probes");
    if (probes_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "No probe in 'probes' of " << dict.name()
            << exit(FatalIOError);
    }
    interpolation_ = sphSampling::readInterpolation(dict);
    patchNames_ = dict.getOrDefault<wordList>("patches", wordList());
    offset_ = sphCheck::inRange<scalar>(dict, "offset", 0, 10, -1);
    normals_.clear();
    return true;
}



bool Foam::functionObjects::wallPressureProbes::write()
{
    const sphCloud* cloudPtr = findCloud();
    if (!cloudPtr) return false;
    const sphSampling sampling(*cloudPtr);
    if (normals_.empty())
    {
        findNormals();
    }
    const scalar offset = sampling.supportOffset(offset_);

    if (openCsv("wallPressure.csv"))
    {
        file_() << "# wall pressure (Pa), "
                << sphSampling::interpolationNames
                   [sphSampling::interpolationType(interpolation_)]
                << " kernel interpolation of the fluid particles about "
                << offset << " inside the wall" << nl;
        writePointColumns("p", probes_);
    }

    file_() << time_.value();
    forAll(probes_, i)
    {
        vector shift, aw;
        sampling.patchMotion(patchOf_[i], time_.value(), shift, aw);
        file_() << ','
            << sampling.wallPressure
               (
                   probes_[i] + shift, normals_[i], offset,
                   sphSampling::interpolationType(interpolation_), aw
               );
    }
    file_() << endl;
    return true;
}
