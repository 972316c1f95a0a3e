/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "particleGenerator.H"
#include "equationOfState.H"
#include "sphCheck.H"
#include "volFields.H"
#include "IOdictionary.H"
#include "treeDataCell.H"
#include "indexedOctree.H"
#include <unordered_map>
#include <map>
#include <cmath>
#include "mathematicalConstants.H"

namespace
{
    using namespace Foam;

    //- Spatial hash that finds points placed closer than tol
    class pointHash
    {
        scalar cell_;
        scalar tol2_;
        std::unordered_map<long long, std::vector<point>> bins_;

        long long key(const label i, const label j, const label k) const
        {
            return (((long long)(i) + (1 << 20)) << 42)
                 | (((long long)(j) + (1 << 20)) << 21)
                 | ((long long)(k) + (1 << 20));
        }

    public:

        pointHash(const scalar cell, const scalar tol)
        :
            cell_(cell), tol2_(tol*tol)
        {}

        bool near(const point& p) const
        {
            const label i = floor(p.x()/cell_);
            const label j = floor(p.y()/cell_);
            const label k = floor(p.z()/cell_);
            for (label a = i - 1; a <= i + 1; ++a)
            for (label b = j - 1; b <= j + 1; ++b)
            for (label c = k - 1; c <= k + 1; ++c)
            {
                auto it = bins_.find(key(a, b, c));
                if (it == bins_.end()) continue;
                for (const point& q : it->second)
                {
                    if (magSqr(p - q) < tol2_) return true;
                }
            }
            return false;
        }

        void insert(const point& p)
        {
            bins_[key(floor(p.x()/cell_), floor(p.y()/cell_), floor(p.z()/cell_))]
                .push_back(p);
        }
    };

    //- Unit vector perpendicular to n
    vector perpendicular(const vector& n)
    {
        const vector trial =
            mag(n.x()) < 0.6 ? vector(1, 0, 0)
          : mag(n.y()) < 0.6 ? vector(0, 1, 0) : vector(0, 0, 1);
        vector t = trial - (trial & n)*n;
        return t/mag(t);
    }
}


Foam::particleGenerator::particleGenerator(const fvMesh& mesh, const scalar dx)
:
    mesh_(mesh),
    dx_(dx),
    nDim_(mesh.nSolutionD()),
    emptyDir_(-1),
    midPlane_(0),
    meshBounds_(mesh.points(), false)
{
    const Vector<label>& sol = mesh.solutionD();
    for (direction d = 0; d < 3; ++d)
    {
        if (sol[d] < 0)
        {
            emptyDir_ = d;
            midPlane_ = 0.5*(meshBounds_.min()[d] + meshBounds_.max()[d]);
        }
    }
    if (nDim_ < 2)
    {
        FatalErrorInFunction
            << "The background mesh has " << nDim_ << " solution direction(s);"
            << " sphFoam needs 2 (one empty direction) or 3"
            << exit(FatalError);
    }
    // Build the octree once, up front
    (void)mesh_.cellTree();
}


Foam::label Foam::particleGenerator::findCell(const point& p) const
{
    point q(p);
    if (emptyDir_ >= 0) q[emptyDir_] = midPlane_;
    return mesh_.findCell(q);
}


Foam::scalar Foam::particleGenerator::mass(const scalar rho0) const
{
    return rho0*Foam::pow(dx_, nDim_);
}


Foam::PtrList<Foam::fluidRegion> Foam::particleGenerator::readRegions
(
    const dictionary& fluidDict
) const
{
    const word source
    (
        sphCheck::oneOf
        (
            fluidDict, "source", {"setFieldsDict", "regions", "alpha"},
            "setFieldsDict"
        )
    );

    PtrList<fluidRegion> regions;

    if (source == "alpha")
    {
        const word fieldName(fluidDict.getOrDefault<word>("field", "alpha.water"));
        IOobject io
        (
            fieldName, mesh_.time().timeName(), mesh_,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        );
        if (!io.typeHeaderOk<volScalarField>(true))
        {
            FatalIOErrorInFunction(fluidDict)
                << "fluid source alpha: cannot read " << io.objectPath()
                << " (keyword 'field' " << fieldName << ')'
                << exit(FatalIOError);
        }
        const volScalarField alpha(io, mesh_);
        bitSet cells(mesh_.nCells());
        forAll(alpha, celli)
        {
            if (alpha[celli] > 0.5) cells.set(celli);
        }
        regions.append(new fluidRegion(fieldName + " > 0.5", cells, mesh_));
        return regions;
    }

    autoPtr<IOdictionary> setFieldsPtr;
    const dictionary* regionsDict = &fluidDict;
    if (source == "setFieldsDict")
    {
        const word dictName(fluidDict.getOrDefault<word>("dict", "setFieldsDict"));
        IOobject io
        (
            dictName, mesh_.time().system(), mesh_,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        );
        if (!io.typeHeaderOk<IOdictionary>(false))
        {
            FatalIOErrorInFunction(fluidDict)
                << "fluid source setFieldsDict: cannot read "
                << io.objectPath() << " (keyword 'dict' " << dictName << ')'
                << nl << "    allowed sources: (setFieldsDict regions alpha)"
                << exit(FatalIOError);
        }
        setFieldsPtr.reset(new IOdictionary(io));
        regionsDict = setFieldsPtr.get();
    }

    PtrList<entry> entries(regionsDict->lookup("regions"));
    for (const entry& e : entries)
    {
        if (!e.isDict()) continue;
        const dictionary& rd = e.dict();

        // Regions that set a phase fraction below 0.5 are not fluid
        bool isFluid = true;
        if (rd.found("fieldValues"))
        {
            ITstream& is = rd.lookup("fieldValues");
            token tok;
            while (is.read(tok).good())
            {
                if (tok.isWord() && tok.wordToken().starts_with("alpha"))
                {
                    token v(is);
                    isFluid = v.isNumber() && v.number() >= 0.5;
                }
            }
        }
        if (isFluid)
        {
            regions.append(new fluidRegion(mesh_, e.keyword(), rd));
        }
    }

    if (regions.empty())
    {
        FatalIOErrorInFunction(*regionsDict)
            << "No fluid region in " << regionsDict->name()
            << ": 'regions' needs at least one entry such as" << nl
            << "    boxToCell { box (xmin ymin zmin) (xmax ymax zmax); }"
            << exit(FatalIOError);
    }
    return regions;
}


Foam::label Foam::particleGenerator::fluid
(
    const dictionary& fluidDict,
    const scalar rho0,
    sphParticles& particles
) const
{
    const PtrList<fluidRegion> regions(readRegions(fluidDict));
    const scalar m = mass(rho0);
    pointHash placed(dx_, 0.5*dx_);
    const label n0 = particles.size();

    for (const fluidRegion& region : regions)
    {
        const boundBox& rb = region.bounds();
        boundBox bb(max(rb.min(), meshBounds_.min()), min(rb.max(), meshBounds_.max()));

        if (emptyDir_ >= 0 && region.shape() != fluidRegion::CELLS)
        {
            const label e = emptyDir_;
            if (region.shape() == fluidRegion::SPHERE)
            {
                FatalIOErrorInFunction(fluidDict)
                    << "Fluid region " << region.name() << " is a 3D shape but"
                    << " the mesh is 2D (empty direction " << e << ")" << nl
                    << "    use boxToCell or cylinderToCell with its axis"
                    << " along the empty direction" << exit(FatalIOError);
            }
            const scalar tol = 1e-9*mag(meshBounds_.span());
            if
            (
                rb.min()[e] > meshBounds_.min()[e] + tol
             || rb.max()[e] < meshBounds_.max()[e] - tol
            )
            {
                FatalIOErrorInFunction(fluidDict)
                    << "Fluid region " << region.name() << " with bounds " << rb
                    << " does not span the empty direction " << e
                    << " of the 2D mesh (" << meshBounds_.min()[e] << " to "
                    << meshBounds_.max()[e] << "): a 3D region in a 2D case"
                    << nl << "    allowed: min <= " << meshBounds_.min()[e]
                    << " and max >= " << meshBounds_.max()[e]
                    << " in that direction" << exit(FatalIOError);
            }
        }

        if (!bb.valid())
        {
            FatalIOErrorInFunction(fluidDict)
                << "Fluid region " << region.name() << " with bounds " << rb
                << " lies outside the mesh, whose bounds are " << meshBounds_
                << exit(FatalIOError);
        }

        Vector<label> n(1, 1, 1);
        for (direction d = 0; d < 3; ++d)
        {
            if (label(d) != emptyDir_)
            {
                n[d] = label(bb.span()[d]/dx_ + 1e-6);
            }
        }

        label added = 0;
        for (label k = 0; k < n.z(); ++k)
        for (label j = 0; j < n.y(); ++j)
        for (label i = 0; i < n.x(); ++i)
        {
            point p = bb.min() + dx_*vector(i + 0.5, j + 0.5, k + 0.5);
            if (emptyDir_ >= 0) p[emptyDir_] = midPlane_;

            const label celli = findCell(p);
            if (celli < 0 || !region.contains(p, celli) || placed.near(p))
            {
                continue;
            }
            placed.insert(p);
            particles.append(p, Zero, rho0, m, sphParticles::FLUID, -1);
            ++added;
        }

        if (added == 0)
        {
            FatalIOErrorInFunction(fluidDict)
                << "Fluid region " << region.name() << " with bounds " << rb
                << " holds no particle inside the mesh (bounds "
                << meshBounds_ << ") at particleSpacing " << dx_
                << exit(FatalIOError);
        }
        Info<< "    fluid region " << region.name() << ": " << added
            << " particles" << endl;
    }

    return particles.size() - n0;
}


Foam::label Foam::particleGenerator::walls
(
    const dictionary& wallsDict,
    const label layers,
    const scalar rho0,
    sphParticles& particles
) const
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    const wordList names(wallsDict.get<wordList>("patches"));
    const scalar m = mass(rho0);
    const scalar tol = 1e-6*mag(meshBounds_.span());

    labelList patchIds(names.size());
    forAll(names, i)
    {
        patchIds[i] = pbm.findPatchID(names[i]);
        if (patchIds[i] < 0)
        {
            FatalIOErrorInFunction(wallsDict)
                << "Unknown patch " << names[i] << " for keyword 'patches' in "
                << wallsDict.name() << nl << "    patches of the mesh: "
                << pbm.names() << exit(FatalIOError);
        }
        if (pbm[patchIds[i]].empty())
        {
            FatalIOErrorInFunction(wallsDict)
                << "Patch " << names[i] << " has no faces" << exit(FatalIOError);
        }
    }

    pointHash placed(dx_, 0.5*dx_);
    pointHash clearance(dx_, 0.9*dx_);
    const label n0 = particles.size();
    vector eDir(Zero);
    if (emptyDir_ >= 0) eDir[emptyDir_] = 1;

    forAll(patchIds, pi)
    {
        const polyPatch& pp = pbm[patchIds[pi]];

        // Points of the other selected patches, to find shared edges
        labelHashSet others;
        forAll(patchIds, qi)
        {
            if (qi != pi) others.insert(pbm[patchIds[qi]].meshPoints());
        }

        // Outward normal of a planar patch
        vector n = sum(pp.faceAreas());
        n /= mag(n);
        const vectorField nf(pp.faceNormals());
        if (min(nf & n) < 1 - 1e-6)
        {
            FatalIOErrorInFunction(wallsDict)
                << "Patch " << pp.name() << " is not planar (face normals"
                << " differ by up to " << (180/constant::mathematical::pi)*Foam::acos(min(scalar(1), min(nf & n)))
                << " degrees); wall particles need planar patches: split it"
                << " into planar patches in blockMeshDict" << exit(FatalIOError);
        }

        // Tangent frame: in 2D t1 lies in the plane of the case
        vector t1, t2;
        if (emptyDir_ >= 0)
        {
            t1 = eDir ^ n;
            t1 /= mag(t1);
            t2 = Zero;
        }
        else
        {
            t1 = perpendicular(n);
            t2 = n ^ t1;
        }

        const pointField& pts = pp.localPoints();
        const labelList& meshPts = pp.meshPoints();
        const point o = pp.faceCentres()[0];
        scalar lo1 = GREAT, hi1 = -GREAT, lo2 = GREAT, hi2 = -GREAT;
        for (const point& p : pts)
        {
            lo1 = min(lo1, (p - o) & t1); hi1 = max(hi1, (p - o) & t1);
            lo2 = min(lo2, (p - o) & t2); hi2 = max(hi2, (p - o) & t2);
        }

        // Extend a side that touches another selected patch
        FixedList<bool, 4> extend(false);
        forAll(pts, i)
        {
            if (!others.found(meshPts[i])) continue;
            const scalar s1 = (pts[i] - o) & t1, s2 = (pts[i] - o) & t2;
            if (mag(s1 - lo1) < tol) extend[0] = true;
            if (mag(s1 - hi1) < tol) extend[1] = true;
            if (emptyDir_ < 0 && mag(s2 - lo2) < tol) extend[2] = true;
            if (emptyDir_ < 0 && mag(s2 - hi2) < tol) extend[3] = true;
        }

        const label n1 = max(label(1), label(std::round((hi1 - lo1)/dx_)));
        const scalar ds1 = (hi1 - lo1)/n1;
        const label n2 =
            emptyDir_ >= 0 ? 1 : max(label(1), label(std::round((hi2 - lo2)/dx_)));
        const scalar ds2 = emptyDir_ >= 0 ? 0 : (hi2 - lo2)/n2;

        const label i0 = extend[0] ? -label(std::ceil(layers*dx_/ds1)) : 0;
        const label i1 = n1 + (extend[1] ? label(std::ceil(layers*dx_/ds1)) : 0);
        const label j0 = (emptyDir_ < 0 && extend[2]) ? -label(std::ceil(layers*dx_/ds2)) : 0;
        const label j1 = n2 + ((emptyDir_ < 0 && extend[3]) ? label(std::ceil(layers*dx_/ds2)) : 0);

        label added = 0;
        for (label k = 0; k < layers; ++k)
        for (label j = j0; j < j1; ++j)
        for (label i = i0; i < i1; ++i)
        {
            point p =
                o + (lo1 + (i + 0.5)*ds1)*t1 + (lo2 + (j + 0.5)*ds2)*t2
              + ((k + 0.5)*dx_)*n;
            if (emptyDir_ >= 0) p[emptyDir_] = midPlane_;

            if (findCell(p) >= 0 || placed.near(p)) continue;

            placed.insert(p);
            clearance.insert(p);
            particles.append(p, Zero, rho0, m, sphParticles::WALL, patchIds[pi]);
            ++added;
        }
        Info<< "    wall patch " << pp.name() << ": " << added << " particles in "
            << layers << " layers" << endl;
    }

    // An inclined wall cuts the fluid lattice: fluid closer than 0.9 dx to
    // a wall particle would start deep in the wall's repulsion. Aligned
    // walls keep their fluid at exactly dx.
    labelList keep(particles.size());
    label nKeep = 0, nDropped = 0;
    forAll(particles.x, i)
    {
        if
        (
            i < n0 && particles.kind[i] == sphParticles::FLUID
         && clearance.near(particles.x[i])
        )
        {
            ++nDropped;
            continue;
        }
        keep[nKeep++] = i;
    }
    if (nDropped)
    {
        keep.setSize(nKeep);
        particles.reorder(keep);
        particles.setSize(nKeep);
        Info<< "    " << nDropped << " fluid particles closer than 0.9 dx"
            << " to a wall particle removed" << endl;
    }

    return particles.size() - (n0 - nDropped);
}


Foam::scalar Foam::particleGenerator::fluidHeight
(
    const sphParticles& particles,
    const vector& g,
    const scalar dx
)
{
    const vector up = mag(g) > 0 ? -g/mag(g) : vector(0, 1, 0);
    scalar lo = GREAT, hi = -GREAT;
    forAll(particles.x, i)
    {
        if (particles.kind[i] != sphParticles::FLUID) continue;
        const scalar e = particles.x[i] & up;
        lo = min(lo, e);
        hi = max(hi, e);
    }
    return hi >= lo ? hi - lo + dx : 0;
}


void Foam::particleGenerator::hydrostatic
(
    sphParticles& particles,
    const vector& g,
    const scalar dx,
    const label nWallLayers,
    const equationOfState& eos
)
{
    const scalar gMag = mag(g);
    if (gMag <= 0) return;

    const vector up = -g/gMag;
    const vector t1 = perpendicular(up);
    const vector t2 = up ^ t1;

    typedef std::pair<label, label> binKey;
    auto bin = [&](const point& p)
    {
        return binKey(floor((p & t1)/dx), floor((p & t2)/dx));
    };

    // Free-surface elevation of each fluid column
    std::map<binKey, scalar> top;
    forAll(particles.x, i)
    {
        if (particles.kind[i] != sphParticles::FLUID) continue;
        const binKey k = bin(particles.x[i]);
        const scalar e = (particles.x[i] & up) + 0.5*dx;
        auto it = top.find(k);
        if (it == top.end() || it->second < e) top[k] = e;
    }

    const label reach = nWallLayers + 2;
    forAll(particles.x, i)
    {
        const binKey k = bin(particles.x[i]);
        auto it = top.find(k);
        scalar surface = -GREAT;
        if (it != top.end())
        {
            surface = it->second;
        }
        else if (particles.kind[i] != sphParticles::FLUID)
        {
            // Wall beside the fluid: the nearest column within the layers
            for (label d = 1; d <= reach && surface == -GREAT; ++d)
            for (label a = -d; a <= d; ++a)
            for (label b = -d; b <= d; ++b)
            {
                auto jt = top.find(binKey(k.first + a, k.second + b));
                if (jt != top.end()) surface = max(surface, jt->second);
            }
        }
        const scalar depth = surface - (particles.x[i] & up);
        if (depth > 0)
        {
            particles.rho[i] = eos.rho(eos.rho0()*gMag*depth);
        }
    }
}
