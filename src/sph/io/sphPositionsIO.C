/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphPositionsIO.H"
#include "IOstreams.H"

namespace
{
    //- Leading members of particle::positionsCompat1706
    struct rawPosition
    {
        Foam::vector position;
        Foam::label celli;
    };
    const std::size_t rawSize =
        offsetof(rawPosition, celli) + sizeof(Foam::label);
}


const Foam::word& Foam::sphPositionsIO::type() const
{
    static const word name("Cloud<passiveParticle>");
    return name;
}


Foam::sphPositionsIO::sphPositionsIO(const IOobject& io)
:
    regIOobject(io),
    xPtr_(nullptr),
    cellsPtr_(nullptr)
{}


Foam::sphPositionsIO::sphPositionsIO
(
    const IOobject& io,
    const UList<point>& x,
    const labelUList& cells
)
:
    regIOobject(io),
    xPtr_(&x),
    cellsPtr_(&cells)
{}


bool Foam::sphPositionsIO::headerOk()
{
    return typeHeaderOk<sphPositionsIO>(false);
}


Foam::pointField Foam::sphPositionsIO::readPositions()
{
    Istream& is = readStream(word::null);

    const label n = readLabel(is);
    pointField x(n);
    is.readBeginList(FUNCTION_NAME);
    for (label i = 0; i < n; ++i)
    {
        if (is.format() == IOstream::ASCII)
        {
            label celli;
            is >> x[i] >> celli;
        }
        else
        {
            rawPosition r;
            is.read(reinterpret_cast<char*>(&r.position), rawSize);
            x[i] = r.position;
        }
    }
    is.readEndList(FUNCTION_NAME);
    is.check(FUNCTION_NAME);
    close();
    return x;
}


bool Foam::sphPositionsIO::writeData(Ostream& os) const
{
    const UList<point>& x = *xPtr_;
    const labelUList& cells = *cellsPtr_;

    os  << x.size() << nl << token::BEGIN_LIST << nl;
    forAll(x, i)
    {
        if (os.format() == IOstream::ASCII)
        {
            os  << x[i] << token::SPACE << cells[i];
        }
        else
        {
            rawPosition r;
            r.position = x[i];
            r.celli = cells[i];
            os.write(reinterpret_cast<const char*>(&r.position), rawSize);
        }
        os  << nl;
    }
    os  << token::END_LIST << endl;
    return os.good();
}
