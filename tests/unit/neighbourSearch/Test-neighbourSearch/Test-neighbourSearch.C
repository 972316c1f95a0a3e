/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
Application
    Test-neighbourSearch

Description
    linkedCellList gives exactly the brute-force neighbour sets on random
    points in 2D and 3D, on points lying on cell edges (a lattice whose
    spacing is the cell size) and on points outside the grid box (clamped
    into the edge cells); cellOrder() is a permutation that sorts by cell,
    and so is mortonOrder() (each cell's particles in one run).
    neighbourList gives the brute-force sets split into fluid and wall
    neighbours (walls list fluid only), stays exact and valid after moves
    below half its skin, and rebuilds after a larger one.

\*---------------------------------------------------------------------------*/

#include "linkedCellList.H"
#include "neighbourList.H"
#include "Random.H"
#include "HashSet.H"
#include "sphTest.H"
#include <algorithm>

using namespace Foam;

void compare(const pointField& x, const boundBox& bb, const scalar R, const Vector<label>& active)
{
    linkedCellList search(bb, R, active);
    search.build(x);
    label mismatches = 0;
    forAll(x, i)
    {
        labelList fast;
        search.forEachNeighbour
        (
            i, x, [&](const label j, const vector&, const scalar) { fast.append(j); }
        );
        labelList slow(linkedCellList::bruteForce(i, x, R));
        std::sort(fast.begin(), fast.end());
        std::sort(slow.begin(), slow.end());
        if (fast != slow) ++mismatches;
    }
    SPH_CHECK(mismatches == 0);

    // cellOrder is a permutation
    labelList order(search.cellOrder());
    std::sort(order.begin(), order.end());
    bool perm = order.size() == x.size();
    forAll(order, i) perm = perm && order[i] == i;
    SPH_CHECK(perm);

    // mortonOrder is a permutation that keeps each cell's particles
    // together and visits every cell once
    const labelList morton(search.mortonOrder(x));
    labelList sorted(morton);
    std::sort(sorted.begin(), sorted.end());
    bool mperm = sorted.size() == x.size();
    forAll(sorted, i) mperm = mperm && sorted[i] == i;
    SPH_CHECK(mperm);
    labelHashSet seen;
    label runs = 0;
    forAll(morton, k)
    {
        const label c = search.cellLabel(search.cellIndex(x[morton[k]]));
        if (k == 0 || c != search.cellLabel(search.cellIndex(x[morton[k - 1]])))
        {
            ++runs;
            seen.insert(c);
        }
    }
    SPH_CHECK(runs == seen.size());
}


// neighbourList against brute force: a fluid particle's fluid neighbours
// and wall neighbours, a wall particle's fluid neighbours only (none for a
// dry wall), every one within R; still exact after moves below half the
// skin without a rebuild, and no longer valid after a larger one
label listMismatches(const sphParticles& P, const neighbourList& nbrs, const scalar R)
{
    label bad = 0;
    forAll(P.x, a)
    {
        labelList fluid, wall;
        nbrs.forEachFluidNeighbour
        (
            a, P.x, [&](const label b, const vector&, const scalar) { fluid.append(b); }
        );
        nbrs.forEachWallNeighbour
        (
            a, P.x, [&](const label b, const vector&, const scalar) { wall.append(b); }
        );
        labelList fluidRef, wallRef;
        for (const label b : linkedCellList::bruteForce(a, P.x, R))
        {
            if (P.isFluid(b)) fluidRef.append(b);
            else if (P.isFluid(a)) wallRef.append(b);
        }
        std::sort(fluid.begin(), fluid.end());
        std::sort(wall.begin(), wall.end());
        std::sort(fluidRef.begin(), fluidRef.end());
        std::sort(wallRef.begin(), wallRef.end());
        if (fluid != fluidRef || wall != wallRef) ++bad;
    }
    return bad;
}


void checkNeighbourList(const pointField& x, const boundBox& bb, const scalar R, const Vector<label>& active, Random& rnd)
{
    // Walls: the points below y = 0.15 and a far corner that stays dry
    sphParticles P;
    forAll(x, i)
    {
        const bool wall = x[i].y() < 0.15 || (x[i].x() > 0.9 && x[i].y() > 0.6);
        P.append(x[i], Zero, 1000, 1, wall ? sphParticles::WALL : sphParticles::FLUID, wall ? 0 : -1);
    }
    const scalar skin = 0.2*R;
    neighbourList nbrs(bb, R, skin, active);
    nbrs.build(P);
    SPH_CHECK(listMismatches(P, nbrs, R) == 0);
    SPH_CHECK(nbrs.valid(P, 0));

    // Fluid moved by less than half the skin: valid, still exact
    const label dim = active.z() > 0 ? 3 : 2;
    forAll(P.x, i)
    {
        if (!P.isFluid(i)) continue;
        vector d(rnd.sample01<scalar>() - 0.5, rnd.sample01<scalar>() - 0.5, dim == 3 ? rnd.sample01<scalar>() - 0.5 : 0);
        P.x[i] += (0.45*skin/max(mag(d), SMALL))*d;
    }
    SPH_CHECK(nbrs.valid(P, 0));
    SPH_CHECK(listMismatches(P, nbrs, R) == 0);
    SPH_CHECK(nbrs.nBuilds() == 1);
    // ... but not for a step that may move them a tenth of the skin more
    SPH_CHECK(!nbrs.valid(P, 0.1*skin));

    // One particle moved by more than half the skin: a rebuild
    label f = 0;
    while (!P.isFluid(f)) ++f;
    P.x[f] += vector(0.6*skin, 0, 0);
    SPH_CHECK(!nbrs.valid(P, 0));
    nbrs.build(P);
    SPH_CHECK(nbrs.valid(P, 0) && nbrs.nBuilds() == 2);
    SPH_CHECK(listMismatches(P, nbrs, R) == 0);
}


int main()
{
    Random rnd(1234);
    const scalar R = 0.1;

    for (const label nDim : {2, 3})
    {
        const Vector<label> active(1, 1, nDim == 3 ? 1 : -1);
        const boundBox bb(point(0, 0, 0), point(1, 0.7, nDim == 3 ? 0.5 : 0.01));

        // Random points, some outside the box
        pointField x(nDim == 3 ? 3000 : 2000);
        for (point& p : x)
        {
            p = point(rnd.sample01<scalar>()*1.2 - 0.1, rnd.sample01<scalar>()*0.8 - 0.05,
                      nDim == 3 ? rnd.sample01<scalar>()*0.5 : 0.005);
        }
        compare(x, bb, R, active);
        checkNeighbourList(x, bb, R, active, rnd);

        // Points exactly on cell edges
        DynamicList<point> lattice;
        for (label i = 0; i <= 10; ++i)
        for (label j = 0; j <= 7; ++j)
        for (label k = 0; k <= (nDim == 3 ? 5 : 0); ++k)
        {
            lattice.append(point(i*R, j*R, nDim == 3 ? k*R : 0.005));
        }
        compare(pointField(lattice), bb, R, active);
        Info<< nDim << "D done" << endl;
    }
    return sphTest::summary("Test-neighbourSearch");
}
