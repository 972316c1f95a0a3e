/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphRunCounters.H"
#include "sphCloud.H"
#include "sphDecomposition.H"

#ifdef _OPENMP
#include <omp.h>
#endif

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphRunCounters::sphRunCounters()
:
    nSteps_(0),
    nAdvectionSteps_(0),
    nEvaluations_(0),
    computeTime_(0),
    fluidEvaluations_(0),
    wallEvaluations_(0),
    ownedKinds_(0, 0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphRunCounters::writeProcesses(const word& cloudName)
{
    #ifdef _OPENMP
    const int threadsPerProcess = omp_get_max_threads();
    #else
    const int threadsPerProcess = 1;
    #endif
    Info<< "sphCloud " << cloudName << ": " << Pstream::nProcs()
        << (Pstream::parRun() ? " processes" : " process") << " x "
        << threadsPerProcess << " OpenMP threads" << nl << endl;
}


void Foam::sphRunCounters::writeBalance() const
{
    // The balance as measured: each processor's particle work (no waits in
    // it) and what it owned, the busiest against the mean; every processor
    // listed up to 16 of them
    List<scalar> work(Pstream::nProcs());
    List<Pair<scalar>> owned(Pstream::nProcs());
    work[Pstream::myProcNo()] = computeTime();
    owned[Pstream::myProcNo()] = meanOwned();
    Pstream::gatherList(work);
    Pstream::gatherList(owned);
    if (!Pstream::master())
    {
        return;
    }
    Info<< "Particle work (lists, wall model, pair loops): busiest processor "
        << max(work) << " s, mean " << average(work) << " s ("
        << max(work)/max(average(work), VSMALL) << " x the mean)" << nl;
    if (Pstream::nProcs() <= 16)
    {
        forAll(work, proci)
        {
            Info<< "    processor" << proci << ": " << work[proci] << " s, "
                << owned[proci].first() << " fluid and "
                << owned[proci].second() << " wall particles owned (mean)"
                << nl;
        }
    }
    Info<< endl;
}


void Foam::sphRunCounters::writeSummary
(
    const sphCloud& cloud,
    const scalar cpuTime,
    const scalar loopTime
) const
{
    // A particle-step is one force evaluation of one particle: an
    // integrator that evaluates twice per time step counts two
    const label nGlobal = cloud.nParticlesGlobal();
    const scalar np = nGlobal;
    Info<< nl << "End: " << nSteps_ << " steps, "
        << cpuTime << " s CPU, time loop " << loopTime
        << " s wall, " << nEvaluations_ << " force evaluations, "
        << cloud.neighbourhood().nBuilds() << " neighbour-list builds, "
        << scalar(nEvaluations_)*np/max(loopTime, VSMALL)
        << " particle-steps/s, "
        << scalar(nSteps_)*np/max(loopTime, VSMALL)
        << " particle-time-steps/s, " << nAdvectionSteps_
        << " advection steps" << nl << endl;

    const sphDecomposition* decomp = cloud.decomposition();
    if (decomp)
    {
        Info<< "Parallel: " << Pstream::nProcs() << " processors, "
            << decomp->nBalances() << " deals of the bins, "
            << decomp->nMigrated() << " particle migrations, "
            << returnReduce(cloud.particles().nGhosts, sumOp<label>())
            << " ghosts held (all processors) for "
            << nGlobal << " particles" << endl;
        writeBalance();
    }
    else
    {
        Info<< "Particle work (lists, wall model, pair loops): "
            << computeTime_ << " s of the time loop's " << loopTime
            << " s" << nl << endl;
    }
}


// ************************************************************************* //
