/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    Wall layers: rows of particles at depths (k + 1/2) dx behind each
    selected planar patch, on a lattice aligned with it, corners closed, and
    the clearance of fluid from inclined walls.

\*---------------------------------------------------------------------------*/

#include "particleGenerator.H"
#include "sphGenerationTools.H"
#include "sphCheck.H"
#include "mathematicalConstants.H"

using Foam::sphGeneration::pointHash;
using Foam::sphGeneration::perpendicular;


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
    if (empty_.dir() >= 0) eDir[empty_.dir()] = 1;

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
        if (empty_.dir() >= 0)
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
            if (empty_.dir() < 0 && mag(s2 - lo2) < tol) extend[2] = true;
            if (empty_.dir() < 0 && mag(s2 - hi2) < tol) extend[3] = true;
        }

        const label n1 = max(label(1), label(std::round((hi1 - lo1)/dx_)));
        const scalar ds1 = (hi1 - lo1)/n1;
        const label n2 =
            empty_.dir() >= 0 ? 1 : max(label(1), label(std::round((hi2 - lo2)/dx_)));
        const scalar ds2 = empty_.dir() >= 0 ? 0 : (hi2 - lo2)/n2;

        const label i0 = extend[0] ? -label(std::ceil(layers*dx_/ds1)) : 0;
        const label i1 = n1 + (extend[1] ? label(std::ceil(layers*dx_/ds1)) : 0);
        const label j0 = (empty_.dir() < 0 && extend[2]) ? -label(std::ceil(layers*dx_/ds2)) : 0;
        const label j1 = n2 + ((empty_.dir() < 0 && extend[3]) ? label(std::ceil(layers*dx_/ds2)) : 0);

        label added = 0;
        for (label k = 0; k < layers; ++k)
        for (label j = j0; j < j1; ++j)
        for (label i = i0; i < i1; ++i)
        {
            point p =
                o + (lo1 + (i + 0.5)*ds1)*t1 + (lo2 + (j + 0.5)*ds2)*t2
              + ((k + 0.5)*dx_)*n;
            p = empty_.onPlane(p);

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
