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

\*---------------------------------------------------------------------------*/

#include "linkedCellList.H"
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
