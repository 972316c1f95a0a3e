/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    Migration, ghosts and their refresh of sphDecomposition: migration and
    ghosts through PstreamBuffers (one all-to-all of the sizes, then point
    to point), the refresh point to point with the sizes known.
    Every call here is collective; none is inside an OpenMP region (MPI
    runs single-threaded, MPI_THREAD_SINGLE).

\*---------------------------------------------------------------------------*/

#include "sphDecomposition.H"
#include "sphParticlesPack.H"
#include "bitSet.H"
#include "PstreamBuffers.H"
#include "UIPstream.H"
#include "UOPstream.H"
#include "IndirectList.H"
#include "HashSet.H"
#include "SubField.H"

namespace
{
    using namespace Foam;

    //- Append the particles each other processor sent (in processor
    //  order) to P, and to R; the number from each
    labelList appendReceived
    (
        PstreamBuffers& pBufs,
        const labelList& recvSizes,
        sphParticles& P,
        sphRates& R
    )
    {
        labelList n(Pstream::nProcs(), 0);
        for (label proci = 0; proci < Pstream::nProcs(); ++proci)
        {
            if (proci != Pstream::myProcNo() && recvSizes[proci] > 0)
            {
                UIPstream is(proci, pBufs);
                const sphParticlesPack pack(is);
                pack.appendTo(P, R);
                n[proci] = pack.size();
            }
        }
        return n;
    }

    //- The bins within reach of bin b in every direction (clamped)
    template<class Func>
    void forEachBinNear
    (
        const linkedCellList& bins,
        const label b,
        const label reach,
        Func&& f
    )
    {
        const Vector<label>& n = bins.nCells();
        const label c[3] = {b % n.x(), (b/n.x()) % n.y(), b/(n.x()*n.y())};
        label lo[3], hi[3];
        for (direction d = 0; d < 3; ++d)
        {
            lo[d] = max(c[d] - reach, label(0));
            hi[d] = min(c[d] + reach, n[d] - 1);
        }
        for (label k = lo[2]; k <= hi[2]; ++k)
        for (label j = lo[1]; j <= hi[1]; ++j)
        for (label i = lo[0]; i <= hi[0]; ++i)
        {
            f(i + n.x()*(j + n.y()*k));
        }
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::sphDecomposition::findNeeds()
{
    const label me = Pstream::myProcNo();
    forAll(neededBy_, b)
    {
        neededBy_[b].clear();
    }
    auto add = [](labelList& l, const label proci)
    {
        if (!l.found(proci)) l.append(proci);
    };

    // Bins within two of another processor's bins; the ghost bins within
    // one of this one's are listed, as are the mesh sampling's
    listedBins_ = meshReadBins_;
    forAll(binOwner_, b)
    {
        if (binOwner_[b] != me) continue;
        forEachBinNear
        (
            bins_, b, 2,
            [&](const label c)
            {
                if (binOwner_[c] != me) add(neededBy_[b], binOwner_[c]);
            }
        );
        forEachBinNear(bins_, b, 1, [&](const label c) { listedBins_.set(c); });
    }

    // Bins about other processors' mesh cells: each tells the owners
    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    List<DynamicList<label>> toOwner(Pstream::nProcs());
    for (const label b : meshBins_)
    {
        if (binOwner_[b] != me) toOwner[binOwner_[b]].append(b);
    }
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        if (proci != me && toOwner[proci].size())
        {
            UOPstream os(proci, pBufs);
            os << labelList(toOwner[proci]);
        }
    }
    labelList recvSizes;
    pBufs.finishedSends(recvSizes);
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        if (proci != me && recvSizes[proci] > 0)
        {
            UIPstream is(proci, pBufs);
            const labelList wanted(is);
            for (const label b : wanted)
            {
                add(neededBy_[b], proci);
            }
        }
    }
    for (labelList& l : neededBy_)
    {
        Foam::sort(l);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphDecomposition::removeGhosts(sphParticles& P, sphRates& R)
{
    const label n = P.nOwned();
    P.setSize(n);
    P.nGhosts = 0;
    R.setSize(n);
}


void Foam::sphDecomposition::migrate
(
    sphParticles& P,
    sphRates& R,
    const bool withRates
)
{
    if (pendingOwner_.size())
    {
        binOwner_.transfer(pendingOwner_);
        findNeeds();
    }
    const label me = Pstream::myProcNo();
    const label n = P.size();
    List<DynamicList<label>> leaving(Pstream::nProcs());
    labelList keep(n);
    label nKeep = 0;
    for (label i = 0; i < n; ++i)
    {
        const label o = owner(P.x[i]);
        if (o == me)
        {
            keep[nKeep++] = i;
        }
        else
        {
            leaving[o].append(i);
        }
    }

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        if (leaving[proci].size())
        {
            UOPstream os(proci, pBufs);
            sphParticlesPack(P, R, leaving[proci], withRates).write(os);
        }
    }
    labelList recvSizes;
    pBufs.finishedSends(recvSizes);

    // Keep the staying ones in their order, then append the arrivals in
    // processor order
    keep.setSize(nKeep);
    P.reorder(keep);
    P.setSize(nKeep);
    if (withRates)
    {
        R.reorder(keep);
    }
    R.setSize(nKeep);
    P.nGhosts = 0;
    const label arrived = sum(appendReceived(pBufs, recvSizes, P, R));
    nMigrated_ += returnReduce(arrived, sumOp<label>());
}


void Foam::sphDecomposition::buildHalo(sphParticles& P, sphRates& R)
{
    const label n = P.size();
    List<DynamicList<label>> send(Pstream::nProcs());
    for (label i = 0; i < n; ++i)
    {
        for (const label proci : neededBy_[bins_.cellOf(P.x[i])])
        {
            send[proci].append(i);
        }
    }

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    forAll(send, proci)
    {
        sendIndex_[proci].transfer(send[proci]);
        if (sendIndex_[proci].size())
        {
            UOPstream os(proci, pBufs);
            sphParticlesPack(P, R, sendIndex_[proci], false).write(os);
        }
    }
    labelList recvSizes;
    pBufs.finishedSends(recvSizes);

    nRecv_ = appendReceived(pBufs, recvSizes, P, R);
    P.nGhosts = sum(nRecv_);
    if (debug)
    {
        checkHalo(P);
    }
}


void Foam::sphDecomposition::checkHalo(const sphParticles& P) const
{
    // Every processor's owned positions and ids, gathered
    List<pointField> xs(Pstream::nProcs());
    List<labelList> ids(Pstream::nProcs());
    xs[Pstream::myProcNo()] = SubField<point>(P.x, P.nOwned());
    ids[Pstream::myProcNo()] = SubList<label>(P.origId, P.nOwned());
    Pstream::gatherList(xs);
    Pstream::scatterList(xs);
    Pstream::gatherList(ids);
    Pstream::scatterList(ids);

    labelHashSet here;
    label twice = 0;
    forAll(P.origId, i)
    {
        if (!here.insert(P.origId[i])) ++twice;
    }
    const scalar reach2 = sqr(2*bins_.radius());
    label missing = 0, checked = 0;
    for (label i = 0; i < P.nOwned(); ++i)
    {
        forAll(xs, proci)
        {
            forAll(xs[proci], k)
            {
                if (magSqr(xs[proci][k] - P.x[i]) < reach2)
                {
                    ++checked;
                    if (!here.found(ids[proci][k])) ++missing;
                }
            }
        }
    }
    reduce(missing, sumOp<label>());
    reduce(twice, sumOp<label>());
    reduce(checked, sumOp<label>());
    Info<< "sphDecomposition ghost check: " << checked << " pairs within "
        << 2*bins_.radius() << " m, "
        << (missing || twice ? "MISSING " : "all held, ")
        << missing << " missing, " << twice << " held twice: "
        << (missing || twice ? "differ from" : "equal") << " a brute-force search"
        << endl;
}


void Foam::sphDecomposition::refresh(sphParticles& P) const
{
    // Point to point with the sizes known (the send lists and the counts
    // received are fixed between rebuilds): no all-to-all of the sizes,
    // which PstreamBuffers would do twice a step. The fields marked refresh
    // (x, U, rho: 7 scalars each)
    constexpr label width = sphParticles::refreshWidth();
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    List<scalarList> recv(nProcs), send(nProcs);
    const label request0 = UPstream::nRequests();
    for (label proci = 0; proci < nProcs; ++proci)
    {
        if (proci != me && nRecv_[proci] > 0)
        {
            recv[proci].setSize(width*nRecv_[proci]);
            UIPstream::read
            (
                Pstream::commsTypes::nonBlocking, proci,
                reinterpret_cast<char*>(recv[proci].begin()),
                recv[proci].byteSize()
            );
        }
    }
    forAll(sendIndex_, proci)
    {
        const labelList& idx = sendIndex_[proci];
        if (idx.empty()) continue;
        scalarList& buf = send[proci];
        buf.setSize(width*idx.size());
        forAll(idx, k)
        {
            P.packRefresh(idx[k], buf.begin() + width*k);
        }
        UOPstream::write
        (
            Pstream::commsTypes::nonBlocking, proci,
            reinterpret_cast<const char*>(buf.cbegin()), buf.byteSize()
        );
    }
    UPstream::waitRequests(request0);

    label start = P.nOwned();
    for (label proci = 0; proci < nProcs; ++proci)
    {
        const scalarList& buf = recv[proci];
        for (label k = 0; k < buf.size()/width; ++k)
        {
            P.unpackRefresh(start + k, buf.cbegin() + width*k);
        }
        start += buf.size()/width;
    }
}


Foam::bitSet Foam::sphDecomposition::unlistedGhosts
(
    const sphParticles& P
) const
{
    bitSet unlisted(P.size());
    for (label i = P.nOwned(); i < P.size(); ++i)
    {
        if (!listedBins_.test(bins_.cellOf(P.x[i])))
        {
            unlisted.set(i);
        }
    }
    return unlisted;
}


bool Foam::sphDecomposition::requireMeshHalo(const fvMesh& mesh)
{
    if (meshHalo_)
    {
        return false;
    }
    meshHalo_ = true;
    meshReadBins_.resize(bins_.size());
    for (const point& c : mesh.cellCentres())
    {
        forEachBinNear
        (
            bins_, bins_.cellOf(c), 1,
            [this](const label b) { meshReadBins_.set(b); }
        );
    }
    bitSet need(bins_.size());
    for (const label b : meshReadBins_)
    {
        forEachBinNear(bins_, b, 1, [&need](const label c) { need.set(c); });
    }
    meshBins_ = need.sortedToc();
    findNeeds();
    return true;
}


// ************************************************************************* //
