/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    Ownership and load balance of sphDecomposition: the bin-to-processor
    map, from a geometric decomposition method on the weighted bins.

\*---------------------------------------------------------------------------*/

#include "sphDecomposition.H"
#include "sphCheck.H"
#include "decompositionMethod.H"
#include "IOdictionary.H"
#include "Time.H"
#include "IFstream.H"

namespace Foam
{
    defineTypeNameAndDebug(sphDecomposition, 0);
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::dictionary Foam::sphDecomposition::readMethod
(
    const fvMesh& mesh,
    const dictionary& parDict
) const
{
    const label nProcs = Pstream::nProcs();
    const wordList geometric({"simple", "hierarchical"});

    dictionary method;
    method.add("numberOfSubdomains", nProcs);

    if (parDict.found("method"))
    {
        const word type(parDict.get<word>("method"));
        if (!geometric.found(type))
        {
            FatalIOErrorInFunction(parDict)
                << "Invalid parallel/method " << type << " in "
                << parDict.name() << nl
                << "    allowed: simple or hierarchical (the particles' bins"
                << " are points: no mesh method applies)" << exit(FatalIOError);
        }
        method.add("method", type);
        method.add("coeffs", parDict.subOrEmptyDict("coeffs"));
        return method;
    }

    // decomposeParDict's, where it is geometric
    const fileName file(mesh.time().globalPath()/"system"/"decomposeParDict");
    if (isFile(file))
    {
        IFstream is(file);
        const dictionary dp(is);
        const word type(dp.getOrDefault<word>("method", "none"));
        if (geometric.found(type))
        {
            method.add("method", type);
            dictionary coeffs
            (
                dp.found("coeffs") ? dp.subDict("coeffs")
              : dp.subOrEmptyDict(type + "Coeffs")
            );
            method.add("coeffs", coeffs);
            return method;
        }
    }
    // Hierarchical, each prime factor along the longest remaining extent
    // (the mesh's: the particles' at this point are not yet anywhere)
    vector span(mesh.bounds().span());
    for (direction d = 0; d < 3; ++d)
    {
        if (mesh.solutionD()[d] < 0) span[d] = 0;
    }
    Vector<label> n(1, 1, 1);
    label left = nProcs;
    for (label f = 2; left > 1; )
    {
        if (left % f == 0)
        {
            direction d = 0;
            for (direction k = 1; k < 3; ++k)
            {
                if (span[k]/n[k] > span[d]/n[d]) d = k;
            }
            n[d] *= f;
            left /= f;
        }
        else
        {
            ++f;
        }
    }
    method.add("method", word("hierarchical"));
    dictionary coeffs;
    coeffs.add("n", n);
    method.add("coeffs", coeffs);
    return method;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphDecomposition::sphDecomposition
(
    const fvMesh& mesh,
    const dictionary& sphDict,
    const boundBox& bb,
    const scalar binWidth,
    const Vector<label>& active
)
:
    bins_(bb, binWidth, active),
    binOwner_(bins_.size(), 0),
    neededBy_(bins_.size()),
    meshHalo_(false),
    weighted_(true),
    balanceInterval_(100),
    maxImbalance_(1.2),
    sendIndex_(Pstream::nProcs()),
    nRecv_(Pstream::nProcs(), 0),
    nMigrated_(0),
    nBalances_(0)
{
    const dictionary& parDict = sphDict.subOrEmptyDict("parallel");
    balanceInterval_ =
        sphCheck::inRange<label>(parDict, "balanceInterval", 1, 1000000, 100);
    maxImbalance_ =
        sphCheck::inRange<scalar>(parDict, "maxImbalance", 1, 100, 1.2);
    methodDict_ = readMethod(mesh, parDict);
    const word weights(parDict.getOrDefault<word>("weights", "particles"));
    if (weights != "particles" && weights != "uniform")
    {
        FatalIOErrorInFunction(parDict)
            << "Invalid parallel/weights " << weights << " in "
            << parDict.name() << nl << "    allowed: particles or uniform"
            << exit(FatalIOError);
    }
    weighted_ = weights == "particles";

    // The method's own checks (n's product against the processors) now,
    // before any work
    method_ = decompositionMethod::New(methodDict_);

    Info<< "sphDecomposition: " << Pstream::nProcs() << " processors, "
        << bins_.size() << " bins " << bins_.nCells() << ", method "
        << methodDict_.get<word>("method") << " "
        << methodDict_.subDict("coeffs") .getOrDefault<Vector<label>>
           ("n", Vector<label>(0, 0, 0))
        << ", rebalance every " << balanceInterval_ << " steps above "
        << maxImbalance_ << " x the mean load" << endl;
}


Foam::sphDecomposition::~sphDecomposition()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphDecomposition::decompose
(
    const sphParticles& P,
    const bool pending
)
{
    const label nBins = bins_.size();
    scalarField w(nBins, 0);
    if (weighted_)
    {
        for (label i = 0; i < P.nOwned(); ++i)
        {
            w[bins_.cellOf(P.x[i])] += load(P, i);
        }
        Pstream::listCombineGather(w, plusEqOp<scalar>());
    }

    labelList owner;
    if (Pstream::master())
    {
        // A small weight for empty bins, so that they are dealt too
        pointField centres(nBins);
        forAll(centres, b)
        {
            centres[b] = bins_.cellCentre(b);
            w[b] += 1e-3;
        }
        // The method runs serially on the master: in parallel a geometric
        // method takes its points as distributed over the processors
        const bool parRun = Pstream::parRun();
        Pstream::parRun() = false;
        owner = method_->decompose(centres, w);
        Pstream::parRun() = parRun;
    }
    Pstream::scatter(owner);
    if (pending)
    {
        // The current deal stays until the particles move to the new one
        pendingOwner_.transfer(owner);
    }
    else
    {
        binOwner_.transfer(owner);
        findNeeds();
    }
    ++nBalances_;
}


Foam::scalar Foam::sphDecomposition::imbalance(const sphParticles& P) const
{
    scalar mine = 0;
    for (label i = 0; i < P.nOwned(); ++i)
    {
        mine += load(P, i);
    }
    const scalar largest = returnReduce(mine, maxOp<scalar>());
    const scalar total = returnReduce(mine, sumOp<scalar>());
    return total > 0 ? largest*Pstream::nProcs()/total : 1;
}


bool Foam::sphDecomposition::balance(const sphParticles& P, const label step)
{
    if (!weighted_)
    {
        // A split of space does not change
        return false;
    }
    const scalar before = imbalance(P);
    if (!(before > maxImbalance_) && maxImbalance_ > 1)
    {
        return false;
    }
    decompose(P, true);
    Info<< "sphDecomposition: step " << step << ", load imbalance " << before
        << " above " << maxImbalance_ << ": bins dealt again, particles"
        << " move at the next rebuild" << endl;
    return true;
}


// ************************************************************************* //
