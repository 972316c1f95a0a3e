/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "wallPressureProbes.H"
#include "sphSampling.H"
#include "sphParallel.H"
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

    normals_.setSize(probes_.size(), Zero);
    patchOf_.setSize(probes_.size(), -1);
    scalarField d2(probes_.size(), GREAT);
    forAll(probes_, i)
    {
        for (const label id : ids)
        {
            const polyPatch& pp = pbm[id];
            forAll(pp, facei)
            {
                const scalar d = magSqr(pp.faceCentres()[facei] - probes_[i]);
                if (d < d2[i])
                {
                    d2[i] = d;
                    normals_[i] = pp.faceNormals()[facei];
                    patchOf_[i] = id;
                }
            }
        }
    }

    // The nearest face of all processors (the lowest processor of a tie)
    // gives its normal and patch to all: two reductions for all probes
    scalarField d2Min(d2);
    Pstream::listCombineGather(d2Min, minEqOp<scalar>());
    Pstream::listCombineScatter(d2Min);
    boolList nearest(probes_.size());
    List<Tuple2<vector, label>> face(probes_.size());
    forAll(probes_, i)
    {
        nearest[i] = d2[i] == d2Min[i] && patchOf_[i] >= 0;
        face[i] = Tuple2<vector, label>(normals_[i], patchOf_[i]);
    }
    const labelList from(sphParallel::fromLowest(nearest, face));
    forAll(probes_, i)
    {
        if (from[i] == labelMax)
        {
            FatalErrorInFunction
                << "No wall patch for the probes of function object "
                << name() << exit(FatalError);
        }
        normals_[i] = face[i].first();
        patchOf_[i] = face[i].second();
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
    sensorDiameter_ = sphCheck::inRange<scalar>(dict, "sensorDiameter", 0, 10, 0);
    normals_.clear();
    faces_.clear();
    return true;
}



Foam::List<Foam::vector> Foam::functionObjects::wallPressureProbes::facePoints
(
    const vector& n,
    const scalar spacing
) const
{
    // Offsets within the sensor's face, about dx/2 apart: along the
    // in-plane tangent in 2D, over the disc in 3D
    const scalar R = 0.5*sensorDiameter_;
    if (R <= 0) return List<vector>(1, Zero);
    const label nHalf = max(label(std::ceil(R/spacing)), 1);
    const scalar step = R/nHalf;

    const Vector<label>& solD = mesh_.solutionD();
    DynamicList<vector> pts;
    vector t1, t2;
    label emptyDir = -1;
    for (direction d = 0; d < 3; ++d) if (solD[d] < 0) emptyDir = d;
    if (emptyDir >= 0)
    {
        vector e(Zero);
        e[emptyDir] = 1;
        t1 = normalised(n ^ e);
        for (label i = -nHalf; i <= nHalf; ++i) pts.append((i*step)*t1);
    }
    else
    {
        const vector ref = mag(n.x()) < 0.9 ? vector(1, 0, 0) : vector(0, 1, 0);
        t1 = normalised(n ^ ref);
        t2 = n ^ t1;
        for (label i = -nHalf; i <= nHalf; ++i)
        {
            for (label j = -nHalf; j <= nHalf; ++j)
            {
                const vector o = (i*step)*t1 + (j*step)*t2;
                if (magSqr(o) <= R*R*(1 + 1e-9)) pts.append(o);
            }
        }
    }
    return List<vector>(std::move(pts));
}


bool Foam::functionObjects::wallPressureProbes::write()
{
    const sphCloud* cloudPtr = findCloud();
    if (!cloudPtr) return false;
    sphSampling sampling(*cloudPtr);
    if (normals_.empty())
    {
        findNormals();
        faces_.setSize(probes_.size());
        forAll(faces_, i)
        {
            faces_[i] = facePoints(normals_[i], 0.5*cloudPtr->parameters().dx);
        }
    }
    const scalar offset = sampling.supportOffset(offset_);

    // Every probe's face points in one batch: one reduction for the row
    const auto type = sphSampling::interpolationType(interpolation_);
    labelList first(probes_.size());
    forAll(probes_, i)
    {
        vector shift, aw;
        sampling.patchMotion(patchOf_[i], time_.value(), shift, aw);
        const point xc(probes_[i] + shift);
        pointField xw(faces_[i].size());
        forAll(faces_[i], k)
        {
            xw[k] = xc + faces_[i][k];
        }
        first[i] = sampling.wallPressure(xw, normals_[i], offset, type, aw);
    }
    sampling.share();

    if (openCsv("wallPressure.csv"))
    {
        file_() << "# wall pressure (Pa), "
                << sphSampling::interpolationNames[type]
                << " kernel interpolation of the fluid particles about "
                << offset << " inside the wall" << nl;
        if (sensorDiameter_ > 0)
        {
            file_() << "# p_i: mean over the sensor's face (diameter "
                    << sensorDiameter_ << ", "
                    << faces_[0].size() << " points); p_i_centre: at its centre" << nl;
        }
        writePointColumns("p", probes_, sensorDiameter_ > 0 ? "centre" : "");
    }

    file_() << time_.value();
    scalarList centre(probes_.size(), Zero);
    forAll(probes_, i)
    {
        scalar sum = 0;
        forAll(faces_[i], k)
        {
            const scalar p = sampling.values()[first[i] + k];
            sum += p;
            // The face points include the centre
            if (magSqr(faces_[i][k]) == 0) centre[i] = p;
        }
        file_() << ',' << sum/faces_[i].size();
    }
    if (sensorDiameter_ > 0)
    {
        for (const scalar pc : centre) file_() << ',' << pc;
    }
    file_() << endl;
    return true;
}
