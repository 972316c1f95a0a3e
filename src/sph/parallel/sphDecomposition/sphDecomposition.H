/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphDecomposition

Description
    The domain decomposition of a parallel run (mpirun -np N sphFoam
    -parallel): who owns which particle, the ghosts each processor holds,
    and the load balance, all through OpenFOAM's Pstream.

    Ownership: the neighbour grid's cells (bins, at least the interaction
    radius plus the skin wide, one lattice over the global bounding box)
    are dealt to the processors by one of OpenFOAM's geometric
    decomposition methods (simple, hierarchical), weighted by the particles
    in each bin; every processor holds the whole bin-to-processor map. A
    particle belongs to the owner of its bin at the last rebuild, and moves
    (migrate) when that changes. The mesh's own decomposition does not
    decide: the background mesh is mostly empty air, and a collapsing
    column empties the processors a mesh split would give it.

    Ghosts: copies of the particles in the bins within two bins of a
    processor's own (a 5x5 or 5x5x5 stencil). One bin of reach gives an
    owned particle its neighbours; the second gives those neighbours
    theirs, which a wall neighbour's Adami pressure (a sum over its own
    fluid neighbours) needs. A particle moves less than half the skin
    between rebuilds (neighbourList), so the set stays complete until the
    next rebuild. With a mesh halo (sphToMesh), a processor also gets the
    particles within two bins of the bins its mesh cells' centres lie in
    (one for the sampling's sums, one more for the wall pressures of the
    wall particles those read).

    Each rebuild: migrate, sort the owned particles, build the send lists
    and ship the ghosts (x U rho p m kind origId patch); each evaluation
    and step end: refresh the ghosts (x U rho). The pair loops rate the
    owned particles only; neighbour lists and the wall model cover the
    ghosts within one bin of the owned bins (and those the mesh sampling
    reads); the other ghosts only lend their state.

    Load balance: every balanceInterval steps, when the largest
    processor's load (fluid particles plus 0.05 per wall particle) is
    more than maxImbalance times the mean, the bins are dealt again with
    the current weights and the particles migrate.

Usage
    Optional in constant/sphProperties:
    \verbatim
        parallel
        {
            method          hierarchical;   // simple | hierarchical
            coeffs          { n (2 1 1); }  // product = processors
            balanceInterval 100;            // steps between checks
            maxImbalance    1.2;            // largest load / mean load
            weights         particles;      // particles | uniform (space)
        }
    \endverbatim
    By default the method and coefficients of system/decomposeParDict,
    where it names simple or hierarchical; otherwise (scotch, ...)
    hierarchical, each factor of the processor count along the longest
    remaining extent of the particles.

SourceFiles
    sphDecomposition.C
    sphDecompositionHalo.C

\*---------------------------------------------------------------------------*/

#ifndef sphDecomposition_H
#define sphDecomposition_H

#include "linkedCellList.H"
#include "sphParticles.H"
#include "sphRates.H"
#include "fvMesh.H"
#include "bitSet.H"

namespace Foam
{

class decompositionMethod;

class sphDecomposition
{
    //- The bins: geometry only (never built)
    const linkedCellList bins_;

    //- Owner of every bin, the same on every processor
    labelList binOwner_;

    //- A new deal of a rebalance, which the next migration applies: the
    //  neighbour lists are rebuilt when they would be anyway, and a run
    //  that rebalances sums as one that does not
    labelList pendingOwner_;

    //- Processors other than this one that need the particles of each
    //  bin this processor owns (empty elsewhere)
    labelListList neededBy_;

    //- When a function object samples the particles onto the mesh: the
    //  bins it reads (those of the local cells' centres and the next),
    //  and the bins within two of those, whose particles the wall model
    //  of the read ones sums over
    bitSet meshReadBins_;
    labelList meshBins_;
    bool meshHalo_;

    //- Bins of the ghosts that need neighbour lists: within one of an
    //  owned bin (an owned particle's neighbours, whose wall pressures
    //  Adami's model sums over their own neighbours), or read by the mesh
    //  sampling. The other ghosts only lend their state
    bitSet listedBins_;

    dictionary methodDict_;
    autoPtr<decompositionMethod> method_;
    //- Bins weighted by their particles (else all alike: a split of space)
    bool weighted_;
    label balanceInterval_;
    scalar maxImbalance_;

    //- Owned particles sent as ghosts to each processor, in order
    labelListList sendIndex_;

    //- Ghosts received from each processor, stored in processor order
    labelList nRecv_;

    //- Counters since construction
    label nMigrated_;
    label nBalances_;

    // Private Member Functions

        //- The decomposeParDict-style dictionary of the bin decomposition
        dictionary readMethod
        (
            const fvMesh& mesh,
            const dictionary& parDict
        ) const;

        //- For each processor, the bins it needs of this one's, and the
        //  ghost bins this one lists (after binOwner_ or meshBins_ change)
        void findNeeds();

        //- A particle's share of a processor's work, measured
        //  (tests/benchmark/wallWeight): a wall particle's pairs are summed
        //  by its fluid neighbours, and a dry one has none; its own wall
        //  model sum and its share of the lists cost 0.04 of a fluid
        //  particle (dry walls alone), 0.0 to 0.1 among wet ones
        static scalar load(const sphParticles& P, const label i)
        {
            return P.isFluid(i) ? 1 : 0.05;
        }

        //- Debug check after buildHalo: every particle of any processor
        //  within two bin widths of an owned one is held here, once
        void checkHalo(const sphParticles& P) const;

public:

    ClassName("sphDecomposition");

    //- Bin of a particle: a cell of the neighbour grid over bb
    sphDecomposition
    (
        const fvMesh& mesh,
        const dictionary& sphDict,
        const boundBox& bb,
        const scalar binWidth,
        const Vector<label>& active
    );

    ~sphDecomposition();

    // Access

        label owner(const point& p) const
        {
            return binOwner_[bins_.cellOf(p)];
        }

        //- Does this processor own the bin of p (samples are evaluated by
        //  it, with the ghosts around)
        bool owns(const point& p) const
        {
            return owner(p) == Pstream::myProcNo();
        }

        label nMigrated() const { return nMigrated_; }
        label nBalances() const { return nBalances_; }
        label balanceInterval() const { return balanceInterval_; }
        const labelList& binOwner() const { return binOwner_; }

        //- Ghosts each processor would send this one (the halo's size)
        const labelList& nReceived() const { return nRecv_; }

        //- Owned particles this one sends as ghosts, to each processor
        const labelListList& sendIndex() const { return sendIndex_; }

        //- The ghosts that need no neighbour list of their own: neither
        //  an owned particle's neighbour nor read by the mesh sampling
        bitSet unlistedGhosts(const sphParticles& P) const;

    // Collective operations (every processor calls them)

        //- Deal the bins to the processors, weighted by the particles:
        //  applied at once, or, pending, at the next migrate
        void decompose(const sphParticles& P, const bool pending = false);

        //- Largest load over the mean load (see load())
        scalar imbalance(const sphParticles& P) const;

        //- Deal the bins again (pending) if the imbalance exceeds the
        //  limit; true if it did
        bool balance(const sphParticles& P, const label step);

        //- Drop the ghosts
        static void removeGhosts(sphParticles& P, sphRates& R);

        //- Apply a pending deal, then send every owned particle whose bin
        //  another processor owns to it, with its rates if withRates (no
        //  ghosts held)
        void migrate(sphParticles& P, sphRates& R, const bool withRates);

        //- Find and receive the ghosts (none held): appended to P, their
        //  rates zero
        void buildHalo(sphParticles& P, sphRates& R);

        //- Copy the owners' x, U, rho to the ghosts
        void refresh(sphParticles& P) const;

        //- Include the particles about the local mesh cells in the halo
        //  from the next buildHalo on; true if this changed the halo
        bool requireMeshHalo(const fvMesh& mesh);
};

} // End namespace Foam

#endif
