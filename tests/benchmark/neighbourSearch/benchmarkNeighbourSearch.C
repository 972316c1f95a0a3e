/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
Application
    benchmarkNeighbourSearch

Description
    Cost of the cell-linked-list neighbour search per particle for
    N = 10k, 100k, 1M particles in 2D and 3D: a jittered lattice at spacing
    dx with the solver's support radius 2.6 dx (cubic spline, h = 1.3 dx).
    Times build() (counting sort) and one sweep visiting every neighbour
    pair, sorted by cell as the solver keeps them, median of 5 repeats.
    Prints a table and writes benchmarkNeighbourSearch.csv.

    benchmarkNeighbourSearch [-max N]

\*---------------------------------------------------------------------------*/

#include "linkedCellList.H"
#include "Random.H"
#include "clockValue.H"
#include "OFstream.H"
#include "IOmanip.H"
#include "DynamicList.H"
#include <algorithm>
#include <vector>
#include <cstdlib>

using namespace Foam;

int main(int argc, char* argv[])
{
    label nMax = 1000000;
    if (argc > 2 && std::string(argv[1]) == "-max") nMax = std::atol(argv[2]);

    OFstream csv("benchmarkNeighbourSearch.csv");
    csv << "dim,N,build_ns_per_particle,sweep_ns_per_particle,neighbours_per_particle" << nl;
    Info<< "dim        N   build ns/p   sweep ns/p   neighbours/p" << nl;

    for (const label nDim : {2, 3})
    {
        for (const label N : {10000, 100000, 1000000})
        {
            if (N > nMax) continue;
            const scalar dx = 1;
            const label side = label(std::round(std::pow(N, 1.0/nDim)));
            DynamicList<point> x(N);
            Random rnd(7);
            for (label k = 0; k < (nDim == 3 ? side : 1); ++k)
            for (label j = 0; j < side; ++j)
            for (label i = 0; i < side; ++i)
            {
                x.append(point(i + 0.2*rnd.sample01<scalar>(), j + 0.2*rnd.sample01<scalar>(),
                               nDim == 3 ? k + 0.2*rnd.sample01<scalar>() : 0));
            }
            const label n = x.size();
            boundBox bb(x, false);
            bb.inflate(1e-6);
            const Vector<label> active(1, 1, nDim == 3 ? 1 : -1);
            linkedCellList search(bb, 2.6*dx, active);

            // Sort by cell, as the solver does every reorderInterval steps
            search.build(x);
            pointField sorted(UIndirectList<point>(x, search.cellOrder()));

            std::vector<double> tb, ts;
            label pairs = 0;
            for (int rep = 0; rep < 5; ++rep)
            {
                clockValue t0(true);
                search.build(sorted);
                tb.push_back(t0.elapsed());

                clockValue t1(true);
                label count = 0;
                #pragma omp parallel for schedule(static) reduction(+:count)
                for (label i = 0; i < n; ++i)
                {
                    scalar s = 0;
                    search.forEachNeighbour
                    (
                        i, sorted, [&](const label, const vector&, const scalar r2) { s += r2; ++count; }
                    );
                    if (s < 0) ++count;
                }
                ts.push_back(t1.elapsed());
                pairs = count;
            }
            std::sort(tb.begin(), tb.end());
            std::sort(ts.begin(), ts.end());
            const scalar b = 1e9*tb[2]/n, s = 1e9*ts[2]/n, nb = scalar(pairs)/n;
            Info<< nDim << "D " << setw(10) << n << setw(13) << b << setw(13) << s
                << setw(15) << nb << endl;
            csv << nDim << ',' << n << ',' << b << ',' << s << ',' << nb << nl;
        }
    }
    Info<< "wrote benchmarkNeighbourSearch.csv" << endl;
    return 0;
}
