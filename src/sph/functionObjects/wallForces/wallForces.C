/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "wallForces.H"
#include "sphPatchGeometry.H"
#include "sphSampling.H"
#include "sphCheck.H"
#include "addToRunTimeSelectionTable.H"
#include <cmath>

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(wallForces, 0);
    addToRunTimeSelectionTable(functionObject, wallForces, dictionary);
}
}


void Foam::functionObjects::wallForces::makePoints(const scalar dx)
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    const Vector<label>& sol = mesh_.solutionD();
    vector eDir(Zero);
    for (direction d = 0; d < 3; ++d)
    {
        if (sol[d] < 0) eDir[d] = 1;
    }
    const bool twoD = mag(eDir) > 0;
    const scalar mid = 0.5*(mesh_.bounds().min() + mesh_.bounds().max()) & eDir;

    const label np = patchNames_.size();
    patchIds_.setSize(np);
    points_.setSize(np);
    areas_.setSize(np);
    normals_.setSize(np);

    forAll(patchNames_, pi)
    {
        const label id = pbm.findPatchID(patchNames_[pi]);
        if (id < 0 || returnReduce(pbm[id].size(), sumOp<label>()) == 0)
        {
            FatalErrorInFunction
                << "Unknown or empty patch " << patchNames_[pi]
                << " for keyword 'patches' of function object " << name()
                << nl << "    patches of the mesh: " << pbm.names()
                << exit(FatalError);
        }
        const polyPatch& pp = pbm[id];
        patchIds_[pi] = id;

        // Of all processors: one may hold none of the patch's faces
        vector n = returnReduce(sum(pp.faceAreas()), sumOp<vector>());
        n /= mag(n);
        if (returnReduce(min(pp.faceNormals() & n), minOp<scalar>()) < 1 - 1e-6)
        {
            FatalErrorInFunction
                << "Patch " << pp.name() << " of function object " << name()
                << " is not planar" << exit(FatalError);
        }
        normals_[pi] = n;

        // In-plane frame as the wall particle generator's
        vector t1, t2;
        if (twoD)
        {
            t1 = eDir ^ n;
            t2 = Zero;
        }
        else
        {
            t1 = mag(n.x()) < 0.6 ? vector(1, 0, 0) : vector(0, 1, 0);
            t1 -= (t1 & n)*n;
            t2 = n ^ t1;
        }
        t1 /= mag(t1);
        if (!twoD) t2 /= mag(t2);

        const point o = sphPatchGeometry::firstFaceCentre(pp);
        scalar lo1 = GREAT, hi1 = -GREAT, lo2 = GREAT, hi2 = -GREAT;
        for (const point& p : pp.localPoints())
        {
            lo1 = min(lo1, (p - o) & t1); hi1 = max(hi1, (p - o) & t1);
            lo2 = min(lo2, (p - o) & t2); hi2 = max(hi2, (p - o) & t2);
        }
        reduce(lo1, minOp<scalar>());
        reduce(lo2, minOp<scalar>());
        reduce(hi1, maxOp<scalar>());
        reduce(hi2, maxOp<scalar>());
        const label n1 = max(label(1), label(std::round((hi1 - lo1)/dx)));
        const label n2 = twoD ? 1 : max(label(1), label(std::round((hi2 - lo2)/dx)));
        const scalar ds1 = (hi1 - lo1)/n1;
        const scalar ds2 = twoD ? 1 : (hi2 - lo2)/n2;

        pointField grid(n1*n2);
        boolList inside(grid.size(), true);
        for (label j = 0; j < n2; ++j)
        for (label i = 0; i < n1; ++i)
        {
            point& p = grid[i + n1*j];
            p = o + (lo1 + (i + 0.5)*ds1)*t1;
            if (twoD)
            {
                p -= (p & eDir)*eDir;
                p += mid*eDir;
            }
            else
            {
                p += (lo2 + (j + 0.5)*ds2)*t2;
                inside[i + n1*j] = mesh_.findCell(p - 1e-3*dx*n) >= 0;
            }
        }
        // Over the wall's face: in some processor's cell (3D; one
        // reduction for the patch)
        if (!twoD)
        {
            Pstream::listCombineGather(inside, orEqOp<bool>());
            Pstream::listCombineScatter(inside);
        }
        DynamicList<point> pts(grid.size());
        forAll(grid, k)
        {
            if (inside[k]) pts.append(grid[k]);
        }
        points_[pi].transfer(pts);
        areas_[pi].setSize(points_[pi].size(), ds1*ds2);

        Info<< "wallForces " << name() << ": patch " << pp.name() << ", "
            << points_[pi].size() << " points, area " << sum(areas_[pi])
            << (twoD ? " (per unit width)" : "") << endl;
    }
}


Foam::functionObjects::wallForces::wallForces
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


bool Foam::functionObjects::wallForces::read(const dictionary& dict)
{
    sphCloudFunctionObject::read(dict);
    patchNames_ = dict.get<wordList>("patches");
    spacing_ = sphCheck::inRange<scalar>(dict, "spacing", 0.1, 10, 1);
    interpolation_ = sphSampling::readInterpolation(dict);
    offset_ = sphCheck::inRange<scalar>(dict, "offset", 0, 10, -1);
    points_.clear();
    return true;
}



bool Foam::functionObjects::wallForces::write()
{
    const sphCloud* cloudPtr = findCloud();
    if (!cloudPtr) return false;

    if (points_.empty())
    {
        makePoints(spacing_*cloudPtr->parameters().dx);
    }
    sphSampling sampling(*cloudPtr);
    const auto type = sphSampling::interpolationType(interpolation_);
    const scalar offset = sampling.supportOffset(offset_);

    // Every patch's points in one batch: one reduction for the row
    labelList first(patchIds_.size());
    forAll(patchIds_, pi)
    {
        vector shift, aw;
        sampling.patchMotion(patchIds_[pi], time_.value(), shift, aw);
        first[pi] = sampling.wallPressure
        (
            pointField(points_[pi] + shift), normals_[pi], offset, type, aw
        );
    }
    sampling.share();

    if (openCsv("wallForces.csv"))
    {
        file_() << "# pressure force of the fluid on each patch, "
                << (mesh_.nSolutionD() == 2 ? "N/m (per unit width)" : "N")
                << nl << 't';
        for (const word& p : patchNames_)
        {
            file_() << ',' << p << "_Fx," << p << "_Fy," << p << "_Fz";
        }
        file_() << nl;
    }

    file_() << time_.value();
    forAll(patchIds_, pi)
    {
        scalar F = 0;
        forAll(points_[pi], i)
        {
            F += sampling.values()[first[pi] + i]*areas_[pi][i];
        }
        const vector Fv = F*normals_[pi];
        file_() << ',' << Fv.x() << ',' << Fv.y() << ',' << Fv.z();
    }
    file_() << endl;
    return true;
}
