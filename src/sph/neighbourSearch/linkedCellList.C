/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "linkedCellList.H"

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
