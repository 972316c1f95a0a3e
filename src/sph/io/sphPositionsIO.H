/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphPositionsIO

Description
    The lagrangian "positions" file in the v1706 format that
    Cloud<passiveParticle>, foamToVTK and ParaView's OpenFOAM reader read:

        N ( (x y z) celli ... )

    ascii, or in binary each particle as the raw bytes of (x y z celli)
    exactly as particle::writePosition writes them.

SourceFiles
    sphPositionsIO.C

\*---------------------------------------------------------------------------*/

#ifndef sphPositionsIO_H
#define sphPositionsIO_H

#include "regIOobject.H"
#include "pointField.H"
#include "labelList.H"

namespace Foam
{

class sphPositionsIO
:
    public regIOobject
{
    const UList<point>* xPtr_;
    const labelUList* cellsPtr_;

public:

    //- The class name written in the header
    virtual const word& type() const;

    //- For reading
    explicit sphPositionsIO(const IOobject& io);

    //- For writing the given positions and cells
    sphPositionsIO
    (
        const IOobject& io,
        const UList<point>& x,
        const labelUList& cells
    );

    //- True if the file exists
    bool headerOk();

    //- Read the positions (cells are discarded)
    pointField readPositions();

    virtual bool writeData(Ostream& os) const;
};

} // End namespace Foam

#endif
