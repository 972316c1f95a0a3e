/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    The start of a parallel run (sphInitialState). Every processor reads
    its own cloud (processorN/<time>/lagrangian/<cloud>), or, where none
    has one, the master reads the undecomposed case's cloud of the start
    time or generates it on the undecomposed mesh: the wall layers are
    made from whole patches and the hydrostatic start needs whole columns.
    The sphDecomposition then sends every particle to its owner.

    v1912's decomposePar and reconstructPar move each particle onto the
    mesh (the wall layers outside it collapse onto the wall faces), so
    sphFoam splits and joins its clouds itself: a processor cloud with
    `coordinates` but no `positions` (decomposePar's) is never read; the
    undecomposed cloud of that time is distributed instead, and without
    one the run stops.

\*---------------------------------------------------------------------------*/

#include "sphInitialState.H"
#include "sphCloud.H"
#include "sphCloudFiles.H"
#include "Time.H"
#include "OSspecific.H"

bool Foam::sphInitialState::readOrGenerateParallel()
{
    const word t(cloud_.time().timeName());
    const sphCloudFiles files(cloud_.time().path(), cloud_.name());
    const sphCloudFiles serialFiles(cloud_.time().globalPath(), cloud_.name());

    // decomposePar's cloud (coordinates, no positions: the particles
    // moved onto the mesh) is not read: the undecomposed cloud it came
    // from is distributed instead, the usual decomposePar -latestTime flow
    const bool byDecomposePar =
        returnReduce(files.byDecomposePar(t), orOp<bool>());
    wordList missing;
    if
    (
        byDecomposePar
     && serialFiles.state(t, missing) != sphCloudFiles::COMPLETE
    )
    {
        FatalErrorInFunction
            << "The processor clouds " << cloud_.name() << " of time " << t
            << " have coordinates but no positions: written by decomposePar,"
            << " which moves every particle onto the mesh (the wall layers"
            << " collapse onto the wall faces), and the undecomposed case"
            << " holds no complete cloud of time " << t << " to distribute"
            << " instead." << nl
            << "    Restore " << serialFiles.cloudDir(t) << ", or remove"
            << " processor*/" << t << "/lagrangian to generate the particles"
            << exit(FatalError);
    }

    // Fatal where this processor's cloud is incomplete; true where the
    // processor has never written one
    const bool none = byDecomposePar || files.checkStart(t);
    const label nWith = returnReduce(label(!none), sumOp<label>());
    if (nWith == Pstream::nProcs())
    {
        cloud_.readParticles(cloud_);
        return true;
    }
    if (nWith > 0)
    {
        FatalErrorInFunction
            << "Processor clouds " << cloud_.name() << " at time " << t
            << " on " << nWith << " of " << Pstream::nProcs()
            << " processors: the others have none (a decomposition of"
            << " another run, or removed in part)." << nl
            << "    Remove processor*/" << t << "/lagrangian to start from the"
            << " undecomposed case's cloud, or restore them"
            << exit(FatalError);
    }
    if (byDecomposePar)
    {
        Info<< "sphCloud " << cloud_.name() << ": the processor clouds of " << t
            << " were written by decomposePar (particles moved onto the"
            << " mesh): the undecomposed cloud is distributed instead" << endl;
    }

    bool restart = false;
    if (Pstream::master())
    {
        // The undecomposed case, read serially on the master (as
        // redistributePar's loadOrCreateMesh does)
        const bool parRun = Pstream::parRun();
        Pstream::parRun() = false;
        {
            Time serialTime
            (
                Time::controlDictName, cloud_.time().rootPath(),
                cloud_.time().globalCaseName(), "system", "constant",
                false, false
            );
            serialTime.setTime(cloud_.time());
            fvMesh serialMesh
            (
                IOobject
                (
                    polyMesh::defaultRegion, serialTime.timeName(),
                    serialTime, IOobject::MUST_READ
                )
            );
            restart = !serialFiles.checkStart(t);
            if (restart)
            {
                const cloud serialCloud(serialMesh, cloud_.name());
                cloud_.readParticles(serialCloud);
            }
            else
            {
                generate(serialMesh);
            }
        }
        Pstream::parRun() = parRun;
    }
    Pstream::scatter(restart);
    Pstream::scatter(cloud_.params_.fluidHeight);
    Pstream::scatter(cloud_.stepIndex_);
    return restart;
}


// ************************************************************************* //
