/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "neighbourList.H"
#include "labelPair.H"
#include "PstreamReduceOps.H"



Foam::neighbourList::neighbourList
(
    const boundBox& bb,
    const scalar radius,
    const scalar skin,
    const Vector<label>& active
)
:
    radius2_(radius*radius),
    skin_(skin),
    fluidCells_(bb, radius + skin, active),
    wallCells_(bb, radius + skin, active),
    nBuilds_(0)
{}


bool Foam::neighbourList::valid(const sphParticles& P, const scalar ahead) const
{
    const UList<point>& x = P.x;
    // Lists built for other particles (or forgotten) count as moved far
    scalar dMax = GREAT;
    if (x0_.size() == x.size())
    {
        const label n = P.nOwned();
        scalar d2Max = 0;
        #pragma omp parallel for schedule(static) reduction(max:d2Max)
        for (label i = 0; i < n; ++i)
        {
            const scalar d2 = magSqr(x[i] - x0_[i]);
            if (d2 > d2Max) d2Max = d2;
        }
        dMax = Foam::sqrt(d2Max) + ahead;
    }
    // Outside the OpenMP region: MPI runs single-threaded. Two particles
    // approach by at most twice the largest displacement
    reduce(dMax, maxOp<scalar>());
    return 2*dMax < skin_;
}


void Foam::neighbourList::build(const sphParticles& P, const bitSet& unlisted)
{
    const label n = P.size();
    const UList<point>& x = P.x;
    const UList<label>& kind = P.kind;

    // The two counting sorts are serial: one per thread
    #pragma omp parallel sections
    {
        #pragma omp section
        fluidCells_.build
        (
            x, [&kind](const label i) { return kind[i] == sphParticles::FLUID; },
            P.origId
        );
        #pragma omp section
        wallCells_.build
        (
            x, [&kind](const label i) { return kind[i] != sphParticles::FLUID; },
            P.origId
        );
    }

    start_.setSize(n + 1);
    wallStart_.setSize(n);

    // Two sweeps, count then fill, straight into the one list: no second
    // copy of the lists is ever held (thread-local buffers would double the
    // peak memory the lists take)
    auto sweep = [&](const label a, auto&& add)
    {
        label nAll = 0;
        if (unlisted.test(a))
        {
            return labelPair(0, 0);
        }
        fluidCells_.forEachNear
        (
            x[a], x,
            [&](const label b, const vector&, const scalar)
            {
                if (b != a) add(nAll++, b);
            }
        );
        const label nFluid = nAll;
        if (kind[a] == sphParticles::FLUID)
        {
            wallCells_.forEachNear
            (
                x[a], x,
                [&](const label b, const vector&, const scalar)
                {
                    add(nAll++, b);
                }
            );
        }
        return labelPair(nFluid, nAll);
    };

    #pragma omp parallel for schedule(dynamic, 256)
    for (label a = 0; a < n; ++a)
    {
        const labelPair c = sweep(a, [](const label, const label) {});
        wallStart_[a] = c.first();
        start_[a + 1] = c.second();
    }

    start_[0] = 0;
    for (label a = 0; a < n; ++a)
    {
        start_[a + 1] += start_[a];
    }
    nbr_.clear();               // free first: no old and new list at once
    nbr_.setSize(start_[n]);

    #pragma omp parallel for schedule(dynamic, 256)
    for (label a = 0; a < n; ++a)
    {
        label* list = nbr_.begin() + start_[a];
        sweep(a, [list](const label k, const label b) { list[k] = b; });
        wallStart_[a] += start_[a];
    }

    x0_.setSize(n);
    #pragma omp parallel for schedule(static)
    for (label a = 0; a < n; ++a)
    {
        x0_[a] = x[a];
    }
    ++nBuilds_;
}


// ************************************************************************* //
