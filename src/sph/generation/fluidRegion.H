/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::fluidRegion

Description
    One region to fill with fluid particles, read from a setFields-style
    entry. boxToCell, sphereToCell and cylinderToCell are used as exact
    shapes (so a column a wide holds a/dx particles); any other
    topoSetSource (surfaceToCell for STL, zoneToCell, ...) selects mesh
    cells and the lattice points inside those cells are filled. A region of
    cells can also come from a volScalarField above 0.5 (0/alpha.water).

SourceFiles
    fluidRegion.C

\*---------------------------------------------------------------------------*/

#ifndef fluidRegion_H
#define fluidRegion_H

#include "boundBox.H"
#include "bitSet.H"
#include "polyMesh.H"

namespace Foam
{

class fluidRegion
{
public:

    enum shapeType { BOX, SPHERE, CYLINDER, CELLS };

private:

    word name_;
    shapeType shape_;
    List<boundBox> boxes_;
    point p1_;
    point p2_;
    scalar radius_;
    bitSet cells_;
    boundBox bounds_;

public:

    //- From a setFields region entry (keyword = topoSetSource type)
    fluidRegion(const polyMesh& mesh, const word& type, const dictionary& dict);

    //- From a cell selection
    fluidRegion(const word& name, const bitSet& cells, const polyMesh& mesh);

    const word& name() const { return name_; }
    shapeType shape() const { return shape_; }

    //- Bounding box of the region (not clipped to the mesh)
    const boundBox& bounds() const { return bounds_; }

    //- Inside test; celli is the mesh cell holding p (-1 outside the mesh)
    bool contains(const point& p, const label celli) const;

    //- Volume of the shape, not clipped to the mesh (overlapping boxes
    //  counted twice): an upper bound for the particle-count estimate
    scalar volume(const polyMesh& mesh) const;
};

} // End namespace Foam

#endif
