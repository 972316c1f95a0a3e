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
        const Foam::sphCloud& c,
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
    Foam::IOField<Type> readField(const Foam::sphCloud& c, const Foam::word& name)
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

    sphPositionsIO positions
    (
        IOobject
        (
            "positions", time().timeName(), *this,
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
    Info<< "sphCloud " << name() << ": reading " << n << " particles from "
        << positions.objectPath() << endl;

    const IOField<vector> U(readField<vector>(*this, "U"));
    const IOField<scalar> rho(readField<scalar>(*this, "rho"));
    const IOField<scalar> m(readField<scalar>(*this, "mass"));
    const IOField<label> kind(readField<label>(*this, "kind"));
    const IOField<label> patch(readField<label>(*this, "patch"));
    const IOField<label> origId(readField<label>(*this, "origId"));

    if
    (
        U.size() != n || rho.size() != n || m.size() != n
     || kind.size() != n || patch.size() != n || origId.size() != n
    )
    {
        FatalErrorInFunction
            << "Particle fields of cloud " << name() << " at time "
            << time().timeName() << " differ in size from positions ("
            << n << ")" << exit(FatalError);
    }

    particles_.setSize(n);
    particles_.x = x;
    particles_.U = U;
    particles_.rho = rho;
    particles_.m = m;
    particles_.kind = kind;
    particles_.patch = patch;
    particles_.origId = origId;
    particles_.p = Zero;

    // The initial fluid height sets c0 and the wall force: keep it, not the
    // height of the fluid now, so that a restart continues the same run
    IOobject propsIO
    (
        "cloudProperties", time().timeName(),
        "uniform"/cloud::prefix/name(), db(),
        IOobject::MUST_READ, IOobject::NO_WRITE, false
    );
    if (propsIO.typeHeaderOk<IOdictionary>(false))
    {
        const IOdictionary props(propsIO);
        params_.fluidHeight = props.getOrDefault<scalar>("fluidHeight", 0);
        // The reorder schedule goes on where it was, so that a restart
        // sums in the order the straight run does
        stepIndex_ = props.getOrDefault<label>("stepIndex", 0);
    }
    return true;
}


bool Foam::sphCloud::writeObject
(
    IOstream::streamFormat fmt,
    IOstream::versionNumber ver,
    IOstream::compressionType cmp,
    const bool valid
) const
{
    const sphParticles& P = particles_;
    const label n = P.size();

    // Cell of each particle; wall layers lie outside the mesh
    labelList cells(n);
    const indexedOctree<treeDataCell>& tree = mesh_.cellTree();
    const scalar span2 = magSqr(mesh_.bounds().span());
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
    const sphCloudFiles files(time().path(), name());
    const fileName marker(files.markerPath(time().timeName()));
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
            "positions", time().timeName(), *this,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        ),
        P.x,
        cells
    );
    sphIO::writeAtomic(positions, fmt, ver, cmp);

    writeField<vector>(*this, "U", P.U, fmt, ver, cmp);
    writeField<scalar>(*this, "rho", P.rho, fmt, ver, cmp);
    writeField<scalar>(*this, "p", P.p, fmt, ver, cmp);
    writeField<scalar>(*this, "mass", P.m, fmt, ver, cmp);
    writeField<label>(*this, "kind", P.kind, fmt, ver, cmp);
    writeField<label>(*this, "patch", P.patch, fmt, ver, cmp);
    writeField<label>(*this, "origId", P.origId, fmt, ver, cmp);
    writeField<label>
    (
        *this, "origProcId", labelList(n, Pstream::myProcNo()), fmt, ver, cmp
    );

    vtp_->write(P);

    // Positions format, read by Cloud<passiveParticle> and ParaView; the
    // completeness marker
    IOdictionary props
    (
        IOobject
        (
            "cloudProperties", time().timeName(),
            "uniform"/cloud::prefix/name(), db(),
            IOobject::NO_READ, IOobject::NO_WRITE, false
        )
    );
    props.add("geometry", word("positions"));
    props.add("fluidHeight", params_.fluidHeight);
    props.add("stepIndex", stepIndex_);
    props.add("fields", sphCloudFiles::fieldNames);
    props.subDictOrAdd("processor0").add("particleCount", n);
    sphIO::writeAtomic(props, IOstream::ASCII, ver, IOstream::UNCOMPRESSED);
    lastWriteTime_ = time().timeName();

    return true;
}
