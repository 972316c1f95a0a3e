/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "linkedCellList.H"
#include <algorithm>
#include <cstdint>
#include <utility>

Foam::linkedCellList::linkedCellList
(
    const boundBox& bb,
    const scalar radius,
    const Vector<label>& active
)
:
    radius_(radius),
    radius2_(radius*radius),
    origin_(bb.min()),
    invCell_(Zero),
    n_(1, 1, 1)
{
    const vector span = bb.span();
    for (direction d = 0; d < 3; ++d)
    {
        if (active[d] > 0)
        {
            // Cells at least one radius wide; bounded so huge boxes stay sane
            n_[d] = max(label(1), min(label(span[d]/radius), label(1 << 20)));
            invCell_[d] = span[d] > 0 ? n_[d]/span[d] : 0;
        }
    }
    cellStart_.setSize(size() + 1, 0);
}


void Foam::linkedCellList::build(const UList<point>& x)
{
    build(x, [](const label) { return true; });
}


void Foam::linkedCellList::buildSorted(const UList<point>& x, const labelUList& key)
{
    build(x, [](const label) { return true; }, key);
}


Foam::point Foam::linkedCellList::cellCentre(const label c) const
{
    const label ix = c % n_.x();
    const label iy = (c/n_.x()) % n_.y();
    const label iz = c/(n_.x()*n_.y());
    const label idx[3] = {ix, iy, iz};
    point p(origin_);
    for (direction d = 0; d < 3; ++d)
    {
        // A direction of one cell and no extent (2D) keeps the origin
        p[d] += invCell_[d] > 0 ? (idx[d] + 0.5)/invCell_[d] : 0;
    }
    return p;
}


namespace
{
    // The lowest 21 bits of v spread to every third bit
    inline uint64_t spreadBits(uint64_t v)
    {
        v &= 0x1fffff;
        v = (v | v << 32) & 0x1f00000000ffffULL;
        v = (v | v << 16) & 0x1f0000ff0000ffULL;
        v = (v | v << 8) & 0x100f00f00f00f00fULL;
        v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
        v = (v | v << 2) & 0x1249249249249249ULL;
        return v;
    }
}


Foam::labelList Foam::linkedCellList::mortonOrder(const UList<point>& x) const
{
    const label n = x.size();
    List<std::pair<uint64_t, label>> keys(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        const Vector<label> c = cellIndex(x[i]);
        keys[i] = std::make_pair
        (
            spreadBits(c.x()) | spreadBits(c.y()) << 1 | spreadBits(c.z()) << 2,
            i
        );
    }
    std::sort(keys.begin(), keys.end());
    labelList order(n);
    forAll(order, i)
    {
        order[i] = keys[i].second;
    }
    return order;
}


Foam::labelList Foam::linkedCellList::bruteForce
(
    const label i,
    const UList<point>& x,
    const scalar radius
)
{
    DynamicList<label> nbrs;
    forAll(x, j)
    {
        if (j != i && magSqr(x[i] - x[j]) < radius*radius)
        {
            nbrs.append(j);
        }
    }
    return labelList(std::move(nbrs));
}
