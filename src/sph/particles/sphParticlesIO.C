/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphParticlesIO.H"
#include "sphCloudFiles.H"
#include "sphPositionsIO.H"
#include "atomicWrite.H"
#include "IOField.H"
#include "IOdictionary.H"
#include "SubField.H"
#include "treeDataCell.H"
#include "indexedOctree.H"

namespace
{
    template<class Type>
    void writeField
    (
        const Foam::cloud& c,
        const Foam::word& name,
        const Foam::UList<Type>& values,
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

    void writePositions
    (
        const Foam::cloud& c,
        const Foam::word& name,
        const Foam::UList<Foam::point>& x,
        const Foam::label n,
        const Foam::labelUList& cells,
        Foam::IOstream::streamFormat fmt,
        Foam::IOstream::versionNumber ver,
        Foam::IOstream::compressionType cmp
    )
    {
        using namespace Foam;
        // Named: sphPositionsIO holds a reference to the list
        const SubField<point> owned(x, n);
        sphPositionsIO positions
        (
            IOobject
            (
                name, c.time().timeName(), c,
                IOobject::NO_READ, IOobject::NO_WRITE, false
            ),
            owned,
            cells
        );
        sphIO::writeAtomic(positions, fmt, ver, cmp);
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


void Foam::sphParticlesIO::read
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

    // Every field of the list, each of the positions' size. The pressure
    // is the written one (the wall model's for walls), which a restart
    // recomputes and sphReconstructPar passes on
    P.setSize(n);
    P.forAllFields
    (
        [&](const sphFieldInfo& info, auto& f)
        {
            typedef typename std::decay_t<decltype(f)>::value_type Type;
            if constexpr (std::is_same<Type, point>::value)
            {
                if (info.has(sphField::positions))
                {
                    f = x;
                    return;
                }
            }
            IOField<Type> read(readField<Type>(c, info.name));
            if (read.size() != n)
            {
                FatalErrorInFunction
                    << "Particle field " << info.name << " of cloud "
                    << c.name() << " at time " << c.time().timeName()
                    << " differs in size (" << read.size()
                    << ") from positions (" << n << ")" << exit(FatalError);
            }
            f.transfer(read);
        }
    );

    // The initial fluid height sets c0 and the wall force: keep it, not the
    // height of the fluid now, so that a restart continues the same run
    IOobject propsIO
    (
        sphCloudFiles::markerName, c.time().timeName(),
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


void Foam::sphParticlesIO::write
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
            const label nearest = tree.findNearest(P.x[i], span2).index();
            c = tree.shapes().cellLabels()[nearest];
        }
        cells[i] = c;
    }

    dictionary properties;
    properties.add("geometry", word("positions"));
    properties.add("fluidHeight", fluidHeight);
    properties.add("stepIndex", stepIndex);

    const sphCloudFiles files(runTime.path(), cld.name());
    files.write
    (
        cld, n, properties, ver,
        [&]()
        {
            // The owned particles (the ghosts are the other processors')
            P.forAllFields
            (
                [&](const sphFieldInfo& info, const auto& f)
                {
                    typedef typename std::decay_t<decltype(f)>::value_type
                        Type;
                    if constexpr (std::is_same<Type, point>::value)
                    {
                        if (info.has(sphField::positions))
                        {
                            writePositions
                            (
                                cld, info.name, f, n, cells, fmt, ver, cmp
                            );
                            return;
                        }
                    }
                    writeField<Type>
                    (
                        cld, info.name, SubList<Type>(f, n), fmt, ver, cmp
                    );
                }
            );
            writeField<label>
            (
                cld, "origProcId", labelList(n, Pstream::myProcNo()),
                fmt, ver, cmp
            );
        }
    );
}
