/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::linkedCellList

Description
    Cell-linked list neighbour search on a regular grid of cells one support
    radius wide over a bounding box. Particles outside the box are clamped
    into the edge cells, which keeps the search exact (clamping never moves
    two particles more than one cell apart) for splashes leaving the box.

    A direction with a single cell (the empty direction of a 2D case) has a
    stencil of one cell: 2D costs 9 cells, 3D 27.

    build() is a counting sort of particle indices by cell, O(N). cellOrder()
    returns that order, which sphCloud uses to permute all particle fields
    so that neighbours are close in memory.

    forEachNeighbour(i, x, f) calls f(j, rij, r2) for every j != i with
    |x_i - x_j| < radius; it reads only, so it is safe inside OpenMP loops.
    forEachNear(p, x, f) does the same for any point p (a cell centre),
    with rij = p - x_j.

SourceFiles
    linkedCellList.C

\*---------------------------------------------------------------------------*/

#ifndef linkedCellList_H
#define linkedCellList_H

#include "boundBox.H"
#include "labelList.H"
#include "pointField.H"
#include "Vector.H"

namespace Foam
{

class linkedCellList
{
    scalar radius_;
    scalar radius2_;
    point origin_;
    vector invCell_;
    Vector<label> n_;

    //- Cell of each particle
    labelList cellOf_;

    //- Start of each cell's entries in order_, size nCells + 1
    labelList cellStart_;

    //- Particle indices sorted by cell
    labelList order_;

    inline label clampIndex(const scalar s, const label nCmpt) const
    {
        const label c = label(s);
        return s < 0 ? 0 : (c >= nCmpt ? nCmpt - 1 : c);
    }

public:

    //- Bytes per particle (cellOf_, order_; cellStart_ is per grid cell)
    static constexpr label bytesPerParticle()
    {
        return 2*sizeof(label);
    }

    //- Grid over bb with cells at least radius wide. Directions flagged
    //  false in active get one cell (2D empty direction).
    linkedCellList
    (
        const boundBox& bb,
        const scalar radius,
        const Vector<label>& active = Vector<label>(1, 1, 1)
    );

    scalar radius() const { return radius_; }
    const Vector<label>& nCells() const { return n_; }
    label size() const { return n_.x()*n_.y()*n_.z(); }

    inline Vector<label> cellIndex(const point& p) const
    {
        return Vector<label>
        (
            clampIndex((p.x() - origin_.x())*invCell_.x(), n_.x()),
            clampIndex((p.y() - origin_.y())*invCell_.y(), n_.y()),
            clampIndex((p.z() - origin_.z())*invCell_.z(), n_.z())
        );
    }

    inline label cellLabel(const Vector<label>& c) const
    {
        return c.x() + n_.x()*(c.y() + n_.y()*c.z());
    }

    //- Sort particles into cells
    void build(const UList<point>& x);

    //- Sort particles into cells, each cell's in ascending key (origId):
    //  the sweeps then visit neighbours in an order that depends neither
    //  on the particles' order in memory nor on the processor they are
    //  on, so that serial and parallel runs sum in the same order
    void buildSorted(const UList<point>& x, const labelUList& key);

    //- Build from the particles for which include(i) is true only; the
    //  others are in no cell (cellOrder() then lists the included ones).
    //  With a key, each cell's entries are in ascending key.
    template<class Include>
    void build
    (
        const UList<point>& x,
        Include&& include,
        const labelUList& key = labelUList::null()
    );

    //- Grid cell of point p (cellLabel(cellIndex(p)))
    label cellOf(const point& p) const { return cellLabel(cellIndex(p)); }

    //- Centre of grid cell c
    point cellCentre(const label c) const;

    //- Particle indices in cell order (a permutation)
    const labelList& cellOrder() const { return order_; }

    //- The particles sorted by the Morton (Z-order) key of their cell, ties
    //  by index: cells close in space are close in the order in every
    //  direction, where cellOrder() puts a cell's neighbours across z a
    //  whole plane of cells away (used for 3D sorts)
    labelList mortonOrder(const UList<point>& x) const;

    template<class Func>
    inline void forEachNeighbour
    (
        const label i,
        const UList<point>& x,
        Func&& f
    ) const;

    template<class Func>
    inline void forEachNear
    (
        const point& p,
        const UList<point>& x,
        Func&& f
    ) const;

    //- All neighbour pairs of i by brute force, for testing
    static labelList bruteForce
    (
        const label i,
        const UList<point>& x,
        const scalar radius
    );
};


template<class Include>
void Foam::linkedCellList::build
(
    const UList<point>& x,
    Include&& include,
    const labelUList& key
)
{
    const label nP = x.size();
    const label nC = size();
    cellOf_.setSize(nP);

    cellStart_ = 0;
    label nIn = 0;
    for (label i = 0; i < nP; ++i)
    {
        if (include(i))
        {
            const label c = cellLabel(cellIndex(x[i]));
            cellOf_[i] = c;
            ++cellStart_[c + 1];
            ++nIn;
        }
        else
        {
            cellOf_[i] = -1;
        }
    }
    for (label c = 0; c < nC; ++c)
    {
        cellStart_[c + 1] += cellStart_[c];
    }

    order_.setSize(nIn);
    labelList next(SubList<label>(cellStart_, nC));
    for (label i = 0; i < nP; ++i)
    {
        if (cellOf_[i] >= 0)
        {
            order_[next[cellOf_[i]]++] = i;
        }
    }

    if (key.size() == nP && nP > 0)
    {
        // Insertion sort of each cell's few entries
        #pragma omp parallel for schedule(static)
        for (label c = 0; c < nC; ++c)
        {
            for (label k = cellStart_[c] + 1; k < cellStart_[c + 1]; ++k)
            {
                const label i = order_[k];
                label j = k;
                for (; j > cellStart_[c] && key[order_[j - 1]] > key[i]; --j)
                {
                    order_[j] = order_[j - 1];
                }
                order_[j] = i;
            }
        }
    }
}


template<class Func>
inline void Foam::linkedCellList::forEachNeighbour
(
    const label i,
    const UList<point>& x,
    Func&& f
) const
{
    forEachNear
    (
        x[i], x,
        [i, &f](const label j, const vector& rij, const scalar r2)
        {
            if (j != i) f(j, rij, r2);
        }
    );
}


template<class Func>
inline void Foam::linkedCellList::forEachNear
(
    const point& p,
    const UList<point>& x,
    Func&& f
) const
{
    const Vector<label> c = cellIndex(p);

    const label x0 = c.x() > 0 ? c.x() - 1 : 0;
    const label x1 = c.x() < n_.x() - 1 ? c.x() + 1 : c.x();
    const label y0 = c.y() > 0 ? c.y() - 1 : 0;
    const label y1 = c.y() < n_.y() - 1 ? c.y() + 1 : c.y();
    const label z0 = c.z() > 0 ? c.z() - 1 : 0;
    const label z1 = c.z() < n_.z() - 1 ? c.z() + 1 : c.z();

    for (label cz = z0; cz <= z1; ++cz)
    {
        for (label cy = y0; cy <= y1; ++cy)
        {
            // Cells x0..x1 of one row are contiguous in order_
            const label row = n_.x()*(cy + n_.y()*cz);
            const label kEnd = cellStart_[row + x1 + 1];
            for (label k = cellStart_[row + x0]; k < kEnd; ++k)
            {
                const label j = order_[k];
                const vector rpj = p - x[j];
                const scalar r2 = magSqr(rpj);
                if (r2 < radius2_)
                {
                    f(j, rpj, r2);
                }
            }
        }
    }
}

} // End namespace Foam

#endif
