/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphNeighbourhood

Description
    Who neighbours whom in sphCloud, and on which processor (the polyMesh
    topology and globalMeshData counterpart): the cell search, the Verlet
    neighbour lists, the sort schedule and, in a parallel run, the
    sphDecomposition (ownership, migration, ghosts, balance). The cloud's
    physics never asks whether the run is parallel; it asks for valid
    lists and fresh ghosts.

    One lattice over the mesh and the wall layers behind it, of all
    processors, for the search, the lists and the decomposition's bins, so
    that serial and parallel runs sweep alike.

    The lists are rebuilt at a step's start (never inside one: the
    integrator holds copies of the fields) when a particle may have moved
    more than half the skin by the step's end. The owned particles are
    sorted by cell at the rebuild after a sort was scheduled: every
    reorderInterval steps, or after every advection step with dual-criteria
    time stepping. 3D sorts in the Morton order of the cells (2D keeps the
    row order; a row of cells fits in cache there).

Usage
    \verbatim
        reorderInterval  20;   // steps between sorts by cell, 1 to 100000
        neighbourSkin    0.3;  // Verlet skin of the lists, times h, 0 to 2
    \endverbatim

SourceFiles
    sphNeighbourhood.C

\*---------------------------------------------------------------------------*/

#ifndef sphNeighbourhood_H
#define sphNeighbourhood_H

#include "fvMesh.H"
#include "autoPtr.H"
#include "linkedCellList.H"
#include "neighbourList.H"
#include "sphParticles.H"
#include "sphRates.H"

namespace Foam
{

class sphDecomposition;
class sphRunCounters;

class sphNeighbourhood
{
    // Settings

        const fvMesh& mesh_;

        //- sphProperties: the decomposition's entries, the messages
        const dictionary& dict_;

        //- Steps between sorts by cell
        const label reorderInterval_;

        //- Skin of the lists / h
        const scalar skinRatio_;

    // The search

        autoPtr<linkedCellList> search_;
        autoPtr<neighbourList> lists_;

        //- Ownership, ghosts and balance of a parallel run (null in serial)
        autoPtr<sphDecomposition> decomp_;

        //- The samplers' cell list and the time index it was built at
        mutable autoPtr<linkedCellList> sampleSearch_;
        mutable label sampleSearchIndex_ = -1;

    // The schedule

        //- The owned particles are sorted by cell at the next rebuild
        bool sortDue_;

        //- Inside an integrator step: no rebuild, the integrator holds copies
        bool midStep_;

        //- The particle work's timer, and what the rebuild left owned
        sphRunCounters& counters_;

public:

    //- Read reorderInterval and neighbourSkin; the grid comes with setGrid
    sphNeighbourhood
    (
        const fvMesh& mesh,
        const dictionary& dict,
        sphRunCounters& counters
    );

    ~sphNeighbourhood();

    // Setting up

        //- The grid over the mesh and P's particles, for pairs within
        //  radius plus the skin; in parallel, the decomposition, which
        //  deals P's particles to their owners at the first rebuild
        void setGrid
        (
            const sphParticles& P,
            const scalar radius,
            const scalar h
        );

    // The sort schedule

        //- Whether the end of step 'step' schedules a sort by cell (after
        //  every advection step with dual criteria; else every
        //  reorderInterval)
        bool sortScheduledAfter(const label step, const bool dual) const
        {
            return dual || step % reorderInterval_ == 0;
        }

        //- Sort all particle fields by cell at the next rebuild
        void scheduleSort();

        //- The sort at the start: generated particles (not restart) are
        //  sorted before the first write, read ones as the straight run
        //  would after step stepIndex
        void startFrom
        (
            const bool restart,
            const label stepIndex,
            const bool dual
        );

        //- A step's integrator stages run between these: no rebuild
        void startStep() { midStep_ = true; }
        void endStep() { midStep_ = false; }

    // Keeping the lists valid

        //- At a step's start (never inside one): migrate, rebalance and
        //  sort the owned particles as due, ship the ghosts, build the
        //  lists. The rates R go along when withRates.
        void rebuild(sphParticles& P, sphRates& R, const bool withRates);

        //- At a step's start: rebuild unless the lists last a move of drift
        void update
        (
            sphParticles& P,
            sphRates& R,
            const bool withRates,
            const scalar drift
        );

        //- Before an evaluation: lists for the particles where they are.
        //  Inside a step the lists are rebuilt in place (serial) or it is
        //  fatal (parallel: the ghosts were chosen for the lists' reach).
        void ensureValid(sphParticles& P, sphRates& R, const bool withRates);

        //- After the owned particles changed: the ghosts copy them
        void refresh(sphParticles& P) const;

        //- The lists are rebuilt before the next evaluation
        void invalidate() { lists_->invalidate(); }

        //- The load balance, checked when the step count passes a
        //  multiple of the interval from stepBefore to step
        void balance
        (
            const sphParticles& P,
            const label stepBefore,
            const label step
        );

        //- Give the processors the particles about their mesh cells too
        //  (sphToMesh); collective, outside a step
        void requireMeshHalo
        (
            sphParticles& P,
            sphRates& R,
            const bool withRates
        );

    // Access

        const neighbourList& lists() const { return *lists_; }

        //- The search sorted by cell, each cell's particles in ascending
        //  origId (density re-initialisation)
        const linkedCellList& sortedSearch(const sphParticles& P);

        //- The samplers' search: P's particles by cell of a lattice over
        //  the mesh and their current positions (of all processors; the
        //  cloud's own box is fixed at the start and would change the
        //  cells, so the sums, once walls move or water splashes past it),
        //  each cell's in origId order so that serial and parallel runs
        //  sum alike. Built at the first use in time step timeIndex and
        //  shared by every function object of it; collective when it builds.
        const linkedCellList& sampleSearch
        (
            const sphParticles& P,
            const scalar radius,
            const label timeIndex
        ) const;

        //- Skin of the lists / h (neighbourSkin)
        scalar skinRatio() const { return skinRatio_; }

        //- Neighbour-list builds since the start
        label nBuilds() const { return lists_->nBuilds(); }

        //- The decomposition of a parallel run, null in serial
        const sphDecomposition* decomposition() const { return decomp_.get(); }

        //- Does this processor evaluate samples at p: always in serial;
        //  in parallel the owner of p's bin, which holds every particle
        //  within the kernel's reach of p
        bool owns(const point& p) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
