/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    Reading and writing the cloud as an OpenFOAM lagrangian cloud:

        <time>/lagrangian/<name>/positions    (x y z) celli, v1706 format
        <time>/lagrangian/<name>/U, rho, p, mass, kind, patch, origId, origProcId
        <time>/uniform/lagrangian/<name>/cloudProperties  (geometry positions,
                        initial fluidHeight, stepIndex, particleCount, fields)

    Positions are written from the particle coordinates directly, so a
    binary write and read back are bit-identical (ascii keeps
    writePrecision digits). Particles outside the mesh (the wall layers)
    carry the nearest cell.

    Crash safety (sphCloudFiles.H): cloudProperties is removed first, each
    file is written atomically, and cloudProperties is written last, so it
    marks a complete cloud. Readers (Cloud<passiveParticle>, foamToVTK,
    ParaView) read these files as before.

\*---------------------------------------------------------------------------*/

#include "sphCloud.H"
#include "sphCloudFiles.H"
#include "sphPositionsIO.H"
#include "atomicWrite.H"
#include "vtpSeriesWriter.H"
#include "IOField.H"
#include "treeDataCell.H"
#include "indexedOctree.H"

namespace
{
    template<class Type, class ListType>
    void writeField
    (
        const Foam::cloud& c,
        const Foam::word& name,
        const ListType& values,
        Foam::IOstream::streamFormat fmt,
        Foam::IOstream::versionNumber ver,
        Foam::IOstream::compressionType cmp
    )
    {
        using namespace Foam;
        IOField<Type> f
        (
            IOobject
            (
                name, c.time().timeName(), c,
                IOobject::NO_READ, IOobject::NO_WRITE, false
            ),
            values.size()
        );
        forAll(values, i)
        {
            f[i] = values[i];
        }
        sphIO::writeAtomic(f, fmt, ver, cmp);
    }

    template<class Type>
    Foam::IOField<Type> readField(const Foam::cloud& c, const Foam::word& name)
    {
        using namespace Foam;
        IOobject io
        (
            name, c.time().timeName(), c,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        );
        if (!io.typeHeaderOk<IOField<Type>>(false))
        {
            FatalErrorInFunction
                << "Cannot read particle field " << io.objectPath()
                << " needed to restart cloud " << c.name()
                << exit(FatalError);
        }
        return IOField<Type>(io);
    }
}


bool Foam::sphCloud::readParticles()
{
    // Fatal unless the start time's cloud is complete or the case has
    // never written one
    if (sphCloudFiles(time().path(), name()).checkStart(time().timeName()))
    {
        return false;
    }
    readParticles(*this);
    return true;
}


void Foam::sphCloud::readParticles(const cloud& c)
{
    readCloud(c, particles_, params_.fluidHeight, stepIndex_);
}


void Foam::sphCloud::readCloud
(
    const cloud& c,
    sphParticles& P,
    scalar& fluidHeight,
    label& stepIndex
)
{
    sphPositionsIO positions
    (
        IOobject
        (
            "positions", c.time().timeName(), c,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    );
    if (!positions.headerOk())
    {
        FatalErrorInFunction
            << "Cannot read " << positions.objectPath() << exit(FatalError);
    }

    const pointField x(positions.readPositions());
    const label n = x.size();
    Info<< "sphCloud " << c.name() << ": reading " << n << " particles from "
        << positions.objectPath() << endl;

    const IOField<vector> U(readField<vector>(c, "U"));
    const IOField<scalar> rho(readField<scalar>(c, "rho"));
    const IOField<scalar> p(readField<scalar>(c, "p"));
    const IOField<scalar> m(readField<scalar>(c, "mass"));
    const IOField<label> kind(readField<label>(c, "kind"));
    const IOField<label> patch(readField<label>(c, "patch"));
    const IOField<label> origId(readField<label>(c, "origId"));

    if
    (
        U.size() != n || rho.size() != n || m.size() != n
     || p.size() != n
     || kind.size() != n || patch.size() != n || origId.size() != n
    )
    {
        FatalErrorInFunction
            << "Particle fields of cloud " << c.name() << " at time "
            << c.time().timeName() << " differ in size from positions ("
            << n << ")" << exit(FatalError);
    }

    P.setSize(n);
    P.x = x;
    P.U = U;
    P.rho = rho;
    P.m = m;
    P.kind = kind;
    P.patch = patch;
    P.origId = origId;
    // The written pressure (the wall model's for walls), which a restart
    // recomputes and sphReconstructPar passes on
    P.p = p;

    // The initial fluid height sets c0 and the wall force: keep it, not the
    // height of the fluid now, so that a restart continues the same run
    IOobject propsIO
    (
        "cloudProperties", c.time().timeName(),
        "uniform"/cloud::prefix/c.name(), c.db(),
        IOobject::MUST_READ, IOobject::NO_WRITE, false
    );
    if (propsIO.typeHeaderOk<IOdictionary>(false))
    {
        const IOdictionary props(propsIO);
        fluidHeight = props.getOrDefault<scalar>("fluidHeight", 0);
        // The reorder schedule goes on where it was, so that a restart
        // sums in the order the straight run does
        stepIndex = props.getOrDefault<label>("stepIndex", 0);
    }
}


bool Foam::sphCloud::writeObject
(
    IOstream::streamFormat fmt,
    IOstream::versionNumber ver,
    IOstream::compressionType cmp,
    const bool valid
) const
{
    writeCloud
    (
        *this, mesh_, particles_, params_.fluidHeight, stepIndex_,
        fmt, ver, cmp
    );
    vtp_->write(particles_);
    lastWriteTime_ = time().timeName();
    return true;
}


void Foam::sphCloud::writeCloud
(
    const cloud& cld,
    const fvMesh& mesh,
    const sphParticles& P,
    const scalar fluidHeight,
    const label stepIndex,
    IOstream::streamFormat fmt,
    IOstream::versionNumber ver,
    IOstream::compressionType cmp
)
{
    const Time& runTime = cld.time();
    const label n = P.nOwned();
    // Cell of each particle; wall layers lie outside the mesh. The
    // search's tet base points are made on first use by a collective
    // call: make them on every processor, one with no particle too
    (void)mesh.tetBasePtIs();
    labelList cells(n);
    const indexedOctree<treeDataCell>& tree = mesh.cellTree();
    const scalar span2 = magSqr(mesh.bounds().span());
    forAll(cells, i)
    {
        label c = tree.findInside(P.x[i]);
        if (c < 0)
        {
            c = tree.shapes().cellLabels()[tree.findNearest(P.x[i], span2).index()];
        }
        cells[i] = c;
    }

    // The marker goes first and comes back last: a cloud rewritten in part
    // is never taken for a complete one
    const sphCloudFiles files(runTime.path(), cld.name());
    const fileName marker(files.markerPath(runTime.timeName()));
    if (isFile(marker, false) && !rm(marker))
    {
        FatalErrorInFunction
            << "Cannot remove " << marker << " before rewriting the cloud"
            << exit(FatalError);
    }

    sphPositionsIO positions
    (
        IOobject
        (
            "positions", runTime.timeName(), cld,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        ),
        SubField<point>(P.x, n),
        cells
    );
    sphIO::writeAtomic(positions, fmt, ver, cmp);

    // The owned particles (the ghosts are the other processors')
    writeField<vector>(cld, "U", SubList<vector>(P.U, n), fmt, ver, cmp);
    writeField<scalar>(cld, "rho", SubList<scalar>(P.rho, n), fmt, ver, cmp);
    writeField<scalar>(cld, "p", SubList<scalar>(P.p, n), fmt, ver, cmp);
    writeField<scalar>(cld, "mass", SubList<scalar>(P.m, n), fmt, ver, cmp);
    writeField<label>(cld, "kind", SubList<label>(P.kind, n), fmt, ver, cmp);
    writeField<label>(cld, "patch", SubList<label>(P.patch, n), fmt, ver, cmp);
    writeField<label>
    (
        cld, "origId", SubList<label>(P.origId, n), fmt, ver, cmp
    );
    writeField<label>
    (
        cld, "origProcId", labelList(n, Pstream::myProcNo()), fmt, ver, cmp
    );


    // Positions format, read by Cloud<passiveParticle> and ParaView; the
    // completeness marker
    IOdictionary props
    (
        IOobject
        (
            "cloudProperties", runTime.timeName(),
            "uniform"/cloud::prefix/cld.name(), cld.db(),
            IOobject::NO_READ, IOobject::NO_WRITE, false
        )
    );
    props.add("geometry", word("positions"));
    props.add("fluidHeight", fluidHeight);
    props.add("stepIndex", stepIndex);
    props.add("fields", sphCloudFiles::fieldNames);
    // Every processor's count, as Cloud::writeCloudUniformProperties
    labelList counts(Pstream::nProcs(), 0);
    counts[Pstream::myProcNo()] = n;
    Pstream::gatherList(counts);
    Pstream::scatterList(counts);
    forAll(counts, proci)
    {
        props.subDictOrAdd("processor" + Foam::name(proci))
            .add("particleCount", counts[proci]);
    }
    props.add("nProcs", Pstream::nProcs());
    sphIO::writeAtomic(props, IOstream::ASCII, ver, IOstream::UNCOMPRESSED);
}
