/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphRunCounters

Description
    What a run of sphCloud did, counted as it goes, and the end-of-run
    summary sphFoam prints (the cloudInfo counterpart):

    - steps (integrator steps, acoustic sub-steps included), force
      evaluations (every particle's rates once) and advection steps (dual
      criteria time stepping; else 0);
    - the wall time of this processor's particle work: the neighbour
      lists, the equation of state, the wall model and the pair loops,
      which hold no communication, so that in parallel the processors'
      times show the balance;
    - the fluid and wall particles this processor owned, summed over the
      evaluations (their mean is what it carried).

    The summary is the End line (steps, CPU and loop time, evaluations,
    neighbour-list builds, throughput, advection steps) and then either
    the particle work of the serial run, or the decomposition's deals,
    migrations and ghosts and each processor's work and owned particles
    against the mean (up to 16 processors listed).

SourceFiles
    sphRunCounters.C

\*---------------------------------------------------------------------------*/

#ifndef sphRunCounters_H
#define sphRunCounters_H

#include "Pair.H"
#include "labelPair.H"
#include "scalar.H"
#include "word.H"
#include <chrono>

namespace Foam
{

class sphCloud;

class sphRunCounters
{
    // Steps

        //- Integrator steps of this run
        label nSteps_;

        //- Advection steps (dual-criteria time stepping; else 0)
        label nAdvectionSteps_;

        //- Force evaluations (every particle's rates once)
        label nEvaluations_;

    // Particle work of this processor

        //- Wall time in the neighbour lists, equation of state, wall
        //  model and pair loops (s)
        scalar computeTime_;

        //- Owned fluid and wall particles, summed over the evaluations
        scalar fluidEvaluations_;
        scalar wallEvaluations_;

        //- Owned fluid and wall particles since the last migration
        labelPair ownedKinds_;

    // Private Member Functions

        //- Each processor's work and mean owned particles, the busiest
        //  against the mean (collective; the master prints)
        void writeBalance() const;

public:

    //- Nothing counted yet
    sphRunCounters();

    //- The log line of cloudName's processes and OpenMP threads each
    static void writeProcesses(const word& cloudName);

    // Counting

        //- Run f, adding its wall time to the particle work
        template<class F>
        void work(F&& f)
        {
            const auto t0 = std::chrono::steady_clock::now();
            f();
            computeTime_ += std::chrono::duration<double>
            (
                std::chrono::steady_clock::now() - t0
            ).count();
        }

        //- What this processor owns from now on (fluid, wall)
        void setOwned(const labelPair& kinds) { ownedKinds_ = kinds; }

        //- One force evaluation of the owned particles
        void evaluated()
        {
            fluidEvaluations_ += ownedKinds_.first();
            wallEvaluations_ += ownedKinds_.second();
            ++nEvaluations_;
        }

        void stepped() { ++nSteps_; }
        void advectionStepped() { ++nAdvectionSteps_; }

    // Access

        label nSteps() const { return nSteps_; }
        label nAdvectionSteps() const { return nAdvectionSteps_; }
        label nEvaluations() const { return nEvaluations_; }

        //- This processor's time in particle work since the start (s)
        scalar computeTime() const { return computeTime_; }

        //- This processor's owned fluid and wall particles, averaged over
        //  the evaluations
        Pair<scalar> meanOwned() const
        {
            const scalar n = max(nEvaluations_, label(1));
            return Pair<scalar>(fluidEvaluations_/n, wallEvaluations_/n);
        }

    // Output

        //- The end-of-run summary of cloud's run, after a time loop of
        //  loopTime s wall and cpuTime s CPU (collective)
        void writeSummary
        (
            const sphCloud& cloud,
            const scalar cpuTime,
            const scalar loopTime
        ) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
