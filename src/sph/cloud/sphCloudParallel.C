/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    The start of a parallel run. Every processor reads its own cloud
    (processorN/<time>/lagrangian/<cloud>), or, where none has one, the
    master reads the undecomposed case's cloud of the start time or
    generates it on the undecomposed mesh: the wall layers are made from
    whole patches and the hydrostatic start needs whole columns. The
    sphDecomposition then sends every particle to its owner.

    v1912's decomposePar and reconstructPar move each particle onto the
    mesh (the wall layers outside it collapse onto the wall faces), so
    sphFoam splits and joins its clouds itself: a processor cloud with
    `coordinates` but no `positions` is refused.

\*---------------------------------------------------------------------------*/

#include "sphCloud.H"
#include "sphCloudFiles.H"
#include "Time.H"
#include "OSspecific.H"

bool Foam::sphCloud::readOrGenerateParallel()
{
    const word t(time().timeName());
    const sphCloudFiles files(time().path(), name());
    const fileName dir(files.cloudDir(t));
    if (isFile(dir/"coordinates") && !isFile(dir/"positions"))
    {
        FatalErrorInFunction
            << "The cloud " << name() << " of " << dir << " has coordinates"
            << " but no positions: it was written by decomposePar, which"
            << " moves every particle onto the mesh (the wall layers"
            << " collapse onto the wall faces)." << nl
            << "    Remove processor*/" << t << "/lagrangian and"
            << " processor*/" << t << "/uniform/lagrangian: sphFoam"
            << " -parallel distributes the undecomposed cloud itself"
            << exit(FatalError);
    }

    // Fatal where this processor's cloud is incomplete; true where the
    // processor has never written one
    const bool none = files.checkStart(t);
    const label nWith = returnReduce(label(!none), sumOp<label>());
    if (nWith == Pstream::nProcs())
    {
        readParticles(*this);
        return true;
    }
    if (nWith > 0)
    {
        FatalErrorInFunction
            << "Processor clouds " << name() << " at time " << t << " on "
            << nWith << " of " << Pstream::nProcs() << " processors: the"
            << " others have none (a decomposition of another run, or"
            << " removed in part)." << nl
            << "    Remove processor*/" << t << "/lagrangian and"
            << " processor*/" << t << "/uniform/lagrangian to start from the"
            << " undecomposed case's cloud, or restore them"
            << exit(FatalError);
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
                Time::controlDictName, time().rootPath(),
                time().globalCaseName(), "system", "constant", false, false
            );
            serialTime.setTime(time());
            fvMesh serialMesh
            (
                IOobject
                (
                    polyMesh::defaultRegion, serialTime.timeName(),
                    serialTime, IOobject::MUST_READ
                )
            );
            const sphCloudFiles serialFiles(serialTime.path(), name());
            restart = !serialFiles.checkStart(t);
            if (restart)
            {
                const cloud serialCloud(serialMesh, name());
                readParticles(serialCloud);
            }
            else
            {
                generate(serialMesh);
            }
        }
        Pstream::parRun() = parRun;
    }
    Pstream::scatter(restart);
    Pstream::scatter(params_.fluidHeight);
    Pstream::scatter(stepIndex_);
    return restart;
}


// ************************************************************************* //
