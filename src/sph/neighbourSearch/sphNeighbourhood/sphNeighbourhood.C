/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphNeighbourhood.H"
#include "sphDecomposition.H"
#include "sphRunCounters.H"
#include "sphCheck.H"
#include "Time.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphNeighbourhood::sphNeighbourhood
(
    const fvMesh& mesh,
    const dictionary& dict,
    sphRunCounters& counters
)
:
    mesh_(mesh),
    dict_(dict),
    reorderInterval_
    (
        sphCheck::inRange<label>(dict, "reorderInterval", 1, 100000, 20)
    ),
    skinRatio_
    (
        sphCheck::inRange<scalar>(dict, "neighbourSkin", 0, 2, 0.3)
    ),
    sortDue_(false),
    midStep_(false),
    counters_(counters)
{}


Foam::sphNeighbourhood::~sphNeighbourhood()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphNeighbourhood::setGrid
(
    const sphParticles& P,
    const scalar radius,
    const scalar h
)
{
    // Grid over the mesh and the wall layers behind it, of all processors:
    // one lattice, so that serial and parallel runs sweep alike
    boundBox bb(mesh_.points(), true);
    bb.add(boundBox(P.x, true));
    bb.inflate(1e-6);
    search_.reset(new linkedCellList(bb, radius, mesh_.solutionD()));
    lists_.reset
    (
        new neighbourList(bb, radius, skinRatio_*h, mesh_.solutionD())
    );
    if (Pstream::parRun())
    {
        // Bins of the neighbour lists' cells: the same lattice
        decomp_.reset
        (
            new sphDecomposition
            (
                mesh_, dict_, bb, radius + skinRatio_*h, mesh_.solutionD()
            )
        );
        decomp_->decompose(P);
    }
}


void Foam::sphNeighbourhood::scheduleSort()
{
    sortDue_ = true;
    if (lists_)
    {
        lists_->invalidate();
    }
}


void Foam::sphNeighbourhood::startFrom
(
    const bool restart,
    const label stepIndex,
    const bool dual
)
{
    // Read particles keep the order they were written in unless the step
    // they were written at scheduled a sort (the straight run sorts them
    // before its next step), so that a restarted run writes its files
    // byte for byte as the straight run does
    if (!restart || sortScheduledAfter(stepIndex, dual))
    {
        scheduleSort();
    }
}


void Foam::sphNeighbourhood::rebuild
(
    sphParticles& P,
    sphRates& R,
    const bool withRates
)
{
    if (decomp_)
    {
        sphDecomposition::removeGhosts(P, R);
        decomp_->migrate(P, R, withRates);
    }
    if (sortDue_)
    {
        search_->build(P.x);
        // 3D: Morton order of the cells (2D keeps the row order; a row of
        // cells fits in cache there)
        const labelList order
        (
            mesh_.nSolutionD() == 3
          ? search_->mortonOrder(P.x)
          : search_->cellOrder()
        );
        P.reorder(order);
        if (withRates)
        {
            // An integrator that reuses the end-of-step rates keeps them
            R.reorder(order);
        }
        sortDue_ = false;
    }
    if (decomp_)
    {
        decomp_->buildHalo(P, R);
        const bitSet unlisted(decomp_->unlistedGhosts(P));
        counters_.work([&]{ lists_->build(P, unlisted); });
    }
    else
    {
        counters_.work([&]{ lists_->build(P); });
    }
    // What this processor owns until the next migration
    const label nFluid = P.count(sphParticles::FLUID);
    counters_.setOwned(labelPair(nFluid, P.nOwned() - nFluid));
}


void Foam::sphNeighbourhood::update
(
    sphParticles& P,
    sphRates& R,
    const bool withRates,
    const scalar drift
)
{
    // Every processor decides alike, so that a serial run rebuilds at the
    // same steps
    if (!lists_->valid(P, drift))
    {
        rebuild(P, R, withRates);
    }
}


void Foam::sphNeighbourhood::ensureValid
(
    sphParticles& P,
    sphRates& R,
    const bool withRates
)
{
    if (lists_->valid(P, 0))
    {
        return;
    }
    if (!midStep_)
    {
        rebuild(P, R, withRates);
    }
    else if (decomp_)
    {
        // The ghosts were chosen for the lists' reach: moving further
        // inside a step than the start-of-step check allowed for
        FatalErrorInFunction
            << "Particles moved more than half the neighbour skin ("
            << skinRatio_ << " h) within one step at time "
            << mesh_.time().timeName() << ": the ghosts may be incomplete."
            << " Increase neighbourSkin in " << dict_.name()
            << exit(FatalError);
    }
    else
    {
        counters_.work([&]{ lists_->build(P); });
    }
}


void Foam::sphNeighbourhood::refresh(sphParticles& P) const
{
    if (decomp_)
    {
        decomp_->refresh(P);
    }
}


void Foam::sphNeighbourhood::balance
(
    const sphParticles& P,
    const label stepBefore,
    const label step
)
{
    // A new deal takes effect at the next rebuild that is due anyway (the
    // same steps as a serial run's: the same sums)
    if (decomp_)
    {
        const label every = decomp_->balanceInterval();
        if (step/every != stepBefore/every)
        {
            decomp_->balance(P, (step/every)*every);
        }
    }
}


void Foam::sphNeighbourhood::requireMeshHalo
(
    sphParticles& P,
    sphRates& R,
    const bool withRates
)
{
    if (decomp_ && decomp_->requireMeshHalo(mesh_))
    {
        // The new ghosts reorder the particles within the time step
        sampleSearch_.clear();
        // Called at a write, after which the lists are rebuilt anyway: at
        // the same positions, so the same lists and sums as without it
        rebuild(P, R, withRates);
    }
}


const Foam::linkedCellList& Foam::sphNeighbourhood::sortedSearch
(
    const sphParticles& P
)
{
    search_->buildSorted(P.x, P.origId);
    return *search_;
}


const Foam::linkedCellList& Foam::sphNeighbourhood::sampleSearch
(
    const sphParticles& P,
    const scalar radius,
    const label timeIndex
) const
{
    if (!sampleSearch_ || sampleSearchIndex_ != timeIndex)
    {
        // The mesh and the particles, of all processors (one reduction):
        // the serial run's lattice, the same sums
        boundBox bb(mesh_.points(), false);
        bb.add(boundBox(P.x, false));
        reduce
        (
            bb,
            [](boundBox a, const boundBox& b) { a.add(b); return a; }
        );
        bb.inflate(1e-6);
        sampleSearch_.reset
        (
            new linkedCellList(bb, radius, mesh_.solutionD())
        );
        sampleSearch_->buildSorted(P.x, P.origId);
        sampleSearchIndex_ = timeIndex;
    }
    return *sampleSearch_;
}


bool Foam::sphNeighbourhood::owns(const point& p) const
{
    return !decomp_ || decomp_->owns(p);
}


// ************************************************************************* //
