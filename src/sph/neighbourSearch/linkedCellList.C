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
    const label nP = x.size();
    const label nC = size();
    cellOf_.setSize(nP);
    order_.setSize(nP);

    cellStart_ = 0;
    for (label i = 0; i < nP; ++i)
    {
        const label c = cellLabel(cellIndex(x[i]));
        cellOf_[i] = c;
        ++cellStart_[c + 1];
    }
    for (label c = 0; c < nC; ++c)
    {
        cellStart_[c + 1] += cellStart_[c];
    }

    // Stable fill, keeps particles in their current order within a cell
    labelList next(SubList<label>(cellStart_, nC));
    for (label i = 0; i < nP; ++i)
    {
        order_[next[cellOf_[i]]++] = i;
    }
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
