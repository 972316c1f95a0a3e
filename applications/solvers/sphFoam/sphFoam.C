/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Application
    sphFoam

Group
    grpLagrangianSolvers

Description
    Weakly compressible SPH solver for free-surface flow. The background
    mesh (blockMesh) bounds the domain and gives the wall patches; the
    particles and their physics are configured in constant/sphProperties
    and written as the lagrangian cloud of each output time.

Usage
    \verbatim
        blockMesh
        sphFoam [-case dir]
    \endverbatim

    In parallel (doc/parallel.md): decomposePar, then
    \verbatim
        mpirun -np N sphFoam -parallel
        sphReconstructPar            # the cloud; reconstructPar -noLagrangian
    \endverbatim                     # for mesh fields

    Threads: OMP_NUM_THREADS. Restart: startFrom latestTime in controlDict.

    The time step is the cloud's stability limit (constant/sphProperties
    timeStep) unless controlDict says otherwise, as interFoam's do:
    \verbatim
        adjustTimeStep  no;     // default yes: deltaT is the fixed step
        maxDeltaT       1e-4;   // default: none
    \endverbatim
    A fixed step above the limit is the user's choice; the divergence stop
    names it as the likely cause when the run fails.

    A restart reads the cloud of the start time and never regenerates it:
    a start time whose cloud is incomplete (a run killed while writing) is
    a fatal error naming the missing files and the last complete time.
    -fallbackToLastComplete moves the incomplete times after it aside (to
    <time>.incomplete) so that startFrom latestTime restarts from it.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "sphCloud.H"
#include "sphCloudFiles.H"
#include "clockTime.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Weakly compressible SPH solver for free-surface flow"
    );

    argList::addBoolOption
    (
        "fallbackToLastComplete",
        "Restart from the last time whose cloud is complete: incomplete later"
        " times are moved aside to <time>.incomplete"
    );

    #include "setRootCaseLists.H"

    // Before Time reads the start time, so that latestTime finds it
    if (args.found("fallbackToLastComplete"))
    {
        const fileName caseDir(args.path());   // processorN in parallel
        sphCloudFiles(caseDir, sphCloud::cloudName(args.globalPath()))
            .setAsideIncomplete();
    }

    #include "createTime.H"
    #include "createMesh.H"

    sphCloud cloud(mesh);

    const label reportInterval =
        cloud.dict().getOrDefault<label>("reportInterval", 100);
    const scalar startTime = runTime.value();
    clockTime wallClock;

    Info<< "\nStarting time loop\n" << endl;

    const bool adjustTimeStep =
        runTime.controlDict().getOrDefault<bool>("adjustTimeStep", true);
    const scalar maxDeltaT =
        runTime.controlDict().getOrDefault<scalar>("maxDeltaT", GREAT);
    if (!(maxDeltaT > 0))
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "Invalid maxDeltaT " << maxDeltaT << " in "
            << runTime.controlDict().name() << nl
            << "    allowed range: maxDeltaT > 0" << exit(FatalIOError);
    }
    if (!adjustTimeStep)
    {
        Info<< "Fixed time step deltaT " << runTime.deltaTValue()
            << " (adjustTimeStep no)" << endl;
    }

    while (runTime.run())
    {
        // The limit is computed (and recorded for the diagnosis) either way
        const scalar dtLimit = cloud.maxDeltaT();
        if (adjustTimeStep)
        {
            // Time lands the steps on the write times (adjustableRunTime,
            // and function objects'): it rounds the steps left to the next
            // one, which can stretch the step up to 1.5 times the limit
            // (the provoked c0TooLow run's last step was 1.11 times it).
            // A stretched step asks again for one shrunk by the stretch,
            // until Time's rounding takes one more step instead: at most
            // 0.1 % above the limit
            const scalar dt = min(dtLimit, maxDeltaT);
            scalar asked = dt;
            runTime.setDeltaT(asked);
            for
            (
                label i = 0;
                i < 200 && runTime.deltaTValue() > (1 + 1e-3)*dt;
                ++i
            )
            {
                asked *= dt/runTime.deltaTValue();
                runTime.setDeltaT(asked);
            }
        }
        ++runTime;

        cloud.evolve();

        const bool writing = runTime.writeTime();
        if (writing || cloud.counters().nSteps() % reportInterval == 1)
        {
            const scalar wall = wallClock.elapsedTime();
            const scalar done = runTime.value() - startTime;
            const scalar left = runTime.endTime().value() - runTime.value();
            Info<< "Time = " << runTime.timeName()
                << "  deltaT = " << runTime.deltaTValue()
                << "  step " << cloud.counters().nSteps() << "  ";
            cloud.report(Info);
            Info<< "  wall " << wall << " s  ETA "
                << (done > 0 ? wall*left/done : 0) << " s" << endl;
        }

        runTime.write();
    }

    // The End line, and each processor's particle work (sphRunCounters)
    cloud.counters().writeSummary
    (
        cloud, runTime.elapsedCpuTime(), wallClock.elapsedTime()
    );

    return 0;
}
