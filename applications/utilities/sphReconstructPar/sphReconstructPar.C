/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Application
    sphReconstructPar

Group
    grpParallelUtilities

Description
    Joins the processor clouds of a parallel sphFoam run into the
    undecomposed case's cloud: processorN/<time>/lagrangian/<cloud> to
    <time>/lagrangian/<cloud>, every particle with its exact position and
    fields, sorted by origId (the serial run's order of generation), with
    its cell in the undecomposed mesh. A serial run restarts from the
    result, and its cloud equals a serial run's to the bit.

    v1912's reconstructPar would move each particle onto the mesh and
    collapse the wall layers outside it onto the wall faces: run
    `reconstructPar -noLagrangian` for the mesh fields (sphToMesh) and this
    for the cloud.

Usage
    \verbatim
        sphReconstructPar [-latestTime | -time ranges] [-case dir]
    \endverbatim

    A time whose processor clouds are incomplete (a run killed while
    writing) or hold an origId twice is a fatal error; nothing is written
    for it.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "timeSelector.H"
#include "sphCloud.H"
#include "sphCloudFiles.H"
#include "sphParticlesIO.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Join the processor clouds of a parallel sphFoam run into the"
        " undecomposed case"
    );
    argList::noParallel();
    timeSelector::addOptions(true, true);

    #include "setRootCase.H"
    #include "createTime.H"

    const word cloudName(sphCloud::cloudName(runTime.path()));
    const label nProcs = fileHandler().nProcs(args.path());
    if (nProcs == 0)
    {
        FatalErrorInFunction
            << "No processor directories in " << args.path()
            << exit(FatalError);
    }

    PtrList<Time> procTimes(nProcs);
    forAll(procTimes, proci)
    {
        procTimes.set
        (
            proci,
            new Time
            (
                Time::controlDictName, args.rootPath(),
                args.caseName()/("processor" + Foam::name(proci)),
                "system", "constant", false, false
            )
        );
    }
    const instantList times
    (
        timeSelector::select(procTimes[0].times(), args)
    );

    #include "createMesh.H"
    PtrList<fvMesh> procMeshes(nProcs);

    label nJoined = 0;
    for (const instant& t : times)
    {
        const word& tn = t.name();
        // Every processor's cloud complete at this time, or skip it
        bool complete = true;
        forAll(procTimes, proci)
        {
            wordList missing;
            const sphCloudFiles files(procTimes[proci].path(), cloudName);
            if (files.byDecomposePar(tn))
            {
                Info<< "Time = " << tn << ": processor" << proci << "'s"
                    << " cloud was written by decomposePar, not sphFoam:"
                    << " skipped" << endl;
                complete = false;
                break;
            }
            const sphCloudFiles::stateType s = files.state(tn, missing);
            if (s == sphCloudFiles::ABSENT)
            {
                complete = false;
                break;
            }
            if (s == sphCloudFiles::INCOMPLETE)
            {
                FatalErrorInFunction
                    << "Cloud " << cloudName << " of processor" << proci
                    << " at time " << tn << " is incomplete (a run killed"
                    << " while writing?): missing " << missing << nl
                    << "    Select complete times with -time"
                    << exit(FatalError);
            }
        }
        if (!complete) continue;

        Info<< "Time = " << tn << endl;
        runTime.setTime(t, 0);

        sphParticles all;
        scalar fluidHeight = 0;
        label stepIndex = 0;
        forAll(procTimes, proci)
        {
            procTimes[proci].setTime(t, 0);
            if (!procMeshes.set(proci))
            {
                procMeshes.set
                (
                    proci,
                    new fvMesh
                    (
                        IOobject
                        (
                            polyMesh::defaultRegion, procTimes[proci].timeName(),
                            procTimes[proci], IOobject::MUST_READ
                        )
                    )
                );
            }
            const cloud c(procMeshes[proci], cloudName);
            sphParticles P;
            sphParticlesIO::read(c, P, fluidHeight, stepIndex);
            all.append(P);
        }

        // The serial order, and no particle twice
        labelList order;
        sortedOrder(all.origId, order);
        all.reorder(order);
        for (label i = 1; i < all.size(); ++i)
        {
            if (all.origId[i] == all.origId[i - 1])
            {
                FatalErrorInFunction
                    << "Particle origId " << all.origId[i] << " is in more"
                    << " than one processor cloud at time " << tn
                    << ": the processor directories mix runs" << nl
                    << "    Nothing written for this time"
                    << exit(FatalError);
            }
        }

        const cloud out(mesh, cloudName);
        sphParticlesIO::write
        (
            out, mesh, all, fluidHeight, stepIndex,
            runTime.writeFormat(), runTime.writeVersion(),
            runTime.writeCompression()
        );
        Info<< "    " << all.size() << " particles of " << nProcs
            << " processors joined into " << out.objectPath() << nl << endl;
        ++nJoined;
    }

    if (nJoined == 0)
    {
        WarningInFunction
            << "No time with every processor's cloud " << cloudName
            << " complete" << endl;
    }
    Info<< "End" << nl << endl;
    return 0;
}


// ************************************************************************* //
