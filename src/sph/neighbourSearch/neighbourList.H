/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::neighbourList

Description
    Verlet neighbour lists for the pair loops: for every particle, the
    indices of the particles within the interaction radius plus a skin,
    found once by two cell lists (fluid and wall particles kept apart) and
    reused while no particle has moved more than half the skin since (two
    particles then cannot have closed the skin between them). A rebuild
    costs two cell-list sweeps (count, fill); an evaluation reads only the
    lists, which hold fewer candidates than the 9 (2D) or 27 (3D) cells of
    width R: pi (R + s)^2/(9 R^2) of them in 2D, 0.46 at s = 0.3 h.

    What each particle holds, which is what the physics needs:
    - a fluid particle: its fluid neighbours, then its wall neighbours
      (forEachFluidNeighbour, forEachWallNeighbour), so the pair loops need
      no test of the neighbour's kind;
    - a wall particle: its fluid neighbours only. Walls never interact
      with walls, and a wall particle with no fluid within R + s (a dry
      wall) has an empty list and costs nothing until the next rebuild.

    forEachFluidNeighbour(a, x, f) and forEachWallNeighbour(a, x, f) call
    f(b, rab, r2) with rab = x[a] - x[b] for every listed b with r2 < R^2,
    in the order of the cell sweep: cell by cell, each cell's particles
    in ascending origId, so that the sums do not depend on where the
    particles are in memory or on which processor.

SourceFiles
    neighbourList.C

\*---------------------------------------------------------------------------*/

#ifndef neighbourList_H
#define neighbourList_H

#include "linkedCellList.H"
#include "sphParticles.H"
#include "bitSet.H"

namespace Foam
{

class neighbourList
{
    //- Square of the interaction radius
    scalar radius2_;

    //- Extra reach of the lists
    scalar skin_;

    //- Cell lists at radius + skin: fluid particles, wall particles
    linkedCellList fluidCells_;
    linkedCellList wallCells_;

    //- List of particle a: nbr_[start_[a] .. start_[a + 1]), its wall
    //  neighbours from wallStart_[a]
    labelList start_;
    labelList wallStart_;
    labelList nbr_;

    //- Positions at the last build
    List<point> x0_;

    label nBuilds_;


public:

    //- Bytes per particle held here besides the lists themselves
    static constexpr label bytesPerParticle()
    {
        return 2*sizeof(label) + sizeof(point)
          + 2*linkedCellList::bytesPerParticle();
    }

    neighbourList
    (
        const boundBox& bb,
        const scalar radius,
        const scalar skin,
        const Vector<label>& active
    );

    //- Builds since construction
    label nBuilds() const { return nBuilds_; }

    //- True when the lists hold every pair within the radius, and will
    //  after every particle has moved a further distance ahead: built for
    //  as many particles, none moved half the skin. Over the owned
    //  particles of all processors (collective), so that every processor
    //  and a serial run rebuild at the same steps.
    bool valid(const sphParticles& P, const scalar ahead) const;

    //- Forget the lists (after the particles are permuted)
    void invalidate() { x0_.clear(); }

    //- Build the lists at the particles' current positions; the particles
    //  in unlisted (ghosts that only lend their state) get empty lists
    void build(const sphParticles& P, const bitSet& unlisted = bitSet());

    //- Fluid neighbours (of a fluid or a wall particle)
    template<class Func>
    inline void forEachFluidNeighbour
    (
        const label a, const UList<point>& x, Func&& f
    ) const
    {
        forEachIn(start_[a], wallStart_[a], a, x, f);
    }

    //- Wall neighbours of a fluid particle (none for a wall particle)
    template<class Func>
    inline void forEachWallNeighbour
    (
        const label a, const UList<point>& x, Func&& f
    ) const
    {
        forEachIn(wallStart_[a], start_[a + 1], a, x, f);
    }

private:

    template<class Func>
    inline void forEachIn
    (
        const label begin, const label end,
        const label a, const UList<point>& x, Func&& f
    ) const
    {
        const point xa = x[a];
        for (label k = begin; k < end; ++k)
        {
            const label b = nbr_[k];
            const vector rab = xa - x[b];
            const scalar r2 = magSqr(rab);
            if (r2 < radius2_)
            {
                f(b, rab, r2);
            }
        }
    }
};

} // End namespace Foam

#endif
