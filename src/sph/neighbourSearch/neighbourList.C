/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "neighbourList.H"

#ifdef _OPENMP
#include <omp.h>
#endif


Foam::neighbourList::neighbourList
(
    const boundBox& bb,
    const scalar radius,
    const scalar skin,
    const Vector<label>& active
)
:
    radius_(radius),
    radius2_(radius*radius),
    skin_(skin),
    fluidCells_(bb, radius + skin, active),
    wallCells_(bb, radius + skin, active),
    nBuilds_(0)
{}


Foam::label Foam::neighbourList::bytes() const
{
    return
        nbr_.size()*sizeof(label)
      + (start_.size() + wallStart_.size() + wetWalls_.size())*sizeof(label)
      + x0_.size()*sizeof(point);
}


bool Foam::neighbourList::valid(const UList<point>& x) const
{
    if (x0_.size() != x.size())
    {
        return false;
    }
    const label n = x.size();
    scalar d2Max = 0;
    #pragma omp parallel for schedule(static) reduction(max:d2Max)
    for (label i = 0; i < n; ++i)
    {
        const scalar d2 = magSqr(x[i] - x0_[i]);
        if (d2 > d2Max) d2Max = d2;
    }
    // Two particles approach by at most twice the largest displacement
    return 4*d2Max < sqr(skin_);
}


void Foam::neighbourList::build(const sphParticles& P)
{
    const label n = P.size();
    const UList<point>& x = P.x;
    const UList<label>& kind = P.kind;

    fluidCells_.build
    (
        x, [&kind](const label i) { return kind[i] == sphParticles::FLUID; }
    );
    wallCells_.build
    (
        x, [&kind](const label i) { return kind[i] != sphParticles::FLUID; }
    );

    start_.setSize(n + 1);
    wallStart_.setSize(n);
    start_[0] = 0;

    // One sweep: each thread lists a contiguous block of particles into its
    // own buffer (counts into start_[a + 1]); the buffers are then copied
    // into place after a prefix sum
    #ifdef _OPENMP
    const label nThreads = omp_get_max_threads();
    #else
    const label nThreads = 1;
    #endif
    List<DynamicList<label>> local(nThreads);
    labelList blockStart(nThreads + 1);
    forAll(blockStart, t)
    {
        blockStart[t] = (n*t)/nThreads;
    }

    #pragma omp parallel num_threads(nThreads)
    {
        #ifdef _OPENMP
        const label t = omp_get_thread_num();
        #else
        const label t = 0;
        #endif
        DynamicList<label>& L = local[t];
        L.reserve(32*(blockStart[t + 1] - blockStart[t]));
        for (label a = blockStart[t]; a < blockStart[t + 1]; ++a)
        {
            const label s = L.size();
            fluidCells_.forEachNear
            (
                x[a], x,
                [&](const label b, const vector&, const scalar)
                {
                    if (b != a) L.append(b);
                }
            );
            wallStart_[a] = L.size() - s;
            if (kind[a] == sphParticles::FLUID)
            {
                wallCells_.forEachNear
                (
                    x[a], x,
                    [&](const label b, const vector&, const scalar)
                    {
                        L.append(b);
                    }
                );
            }
            start_[a + 1] = L.size() - s;
        }
    }

    for (label a = 0; a < n; ++a)
    {
        start_[a + 1] += start_[a];
    }
    nbr_.setSize(start_[n]);

    #pragma omp parallel for num_threads(nThreads) schedule(static, 1)
    for (label t = 0; t < nThreads; ++t)
    {
        const DynamicList<label>& L = local[t];
        std::copy(L.begin(), L.end(), nbr_.begin() + start_[blockStart[t]]);
    }
    forAll(wallStart_, a)
    {
        wallStart_[a] += start_[a];
    }

    DynamicList<label> wet;
    for (label a = 0; a < n; ++a)
    {
        if (kind[a] != sphParticles::FLUID && start_[a + 1] > start_[a])
        {
            wet.append(a);
        }
    }
    wetWalls_.transfer(wet);

    x0_ = x;
    ++nBuilds_;
}


bool Foam::neighbourList::update(const sphParticles& P)
{
    if (valid(P.x))
    {
        return false;
    }
    build(P);
    return true;
}


// ************************************************************************* //
