/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::particleGenerator

Description
    Initial particles of a case from its blockMesh background mesh:

    - Fluid: a lattice at spacing dx (first point dx/2 inside the region's
      clipped bounds) filling setFields-style regions (system/setFieldsDict
      or an inline list) or the cells where 0/alpha.water > 0.5.
    - Walls: for each selected planar patch, `layers` rows of particles at
      depths (k + 1/2) dx behind the patch, on a lattice aligned with the
      patch (inclined walls get straight rows, not staircases). A patch edge
      shared with another selected patch is extended by the layer depth so
      corners are closed; points inside the mesh and duplicates of corner
      points already placed are dropped. Fluid particles closer than
      0.9 dx to a wall particle (where an inclined wall cuts the fluid
      lattice) are removed.
    - Hydrostatic density (the paper's eq. 13, any equation of state): each
      particle gets p = rho0 |g| d, d its depth below the local free surface
      of its fluid column, and rho = eos.rho(p).

    In 2D the particles lie on the mid-plane of the empty direction.

Usage
    In constant/sphProperties:
    \verbatim
        particleSpacing  0.00365;
        walls   { patches (leftWall rightWall lowerWall); layers 4; }
        fluid   { source setFieldsDict; }   // setFieldsDict | alpha | regions
        // fluid { source regions; regions ( boxToCell { box (0 0 -1) (0.146 0.292 1); } ); }
        // fluid { source alpha; field alpha.water; }
    \endverbatim

SourceFiles
    particleGenerator.C
    particleGeneratorFluid.C
    particleGeneratorWalls.C
    particleGeneratorHydrostatic.C
    particleGeneratorEstimate.C

\*---------------------------------------------------------------------------*/

#ifndef particleGenerator_H
#define particleGenerator_H

#include "fvMesh.H"
#include "sphParticles.H"
#include "fluidRegion.H"
#include "PtrList.H"
#include "Pair.H"
#include "emptyDirection.H"

namespace Foam
{

class equationOfState;

class particleGenerator
{
    const fvMesh& mesh_;
    const scalar dx_;
    const label nDim_;

    boundBox meshBounds_;

    //- The empty direction of a 2D mesh and its mid-plane
    const emptyDirection empty_;

    //- Mesh cell holding p (2D: p on the mid-plane), -1 outside
    label findCell(const point& p) const;

    PtrList<fluidRegion> readRegions(const dictionary& fluidDict) const;

public:

    particleGenerator(const fvMesh& mesh, const scalar dx);

    label nDim() const { return nDim_; }
    label emptyDir() const { return empty_.dir(); }

    //- Particle mass, rho0 dx^d
    scalar mass(const scalar rho0) const;

    //- Estimated particle counts (fluid, walls) before generating: an
    //  upper bound of the order of the count, cheap (no lattice is
    //  built), so that a spacing far too fine is refused up front
    Pair<scalar> estimate
    (
        const dictionary& fluidDict,
        const dictionary* wallsDict,
        const label layers
    ) const;

    //- Append fluid particles; returns how many
    label fluid
    (
        const dictionary& fluidDict,
        const scalar rho0,
        sphParticles& particles
    ) const;

    //- Append layers rows of wall particles behind the named patches;
    //  returns how many
    label walls
    (
        const dictionary& wallsDict,
        const label layers,
        const scalar rho0,
        sphParticles& particles
    ) const;

    //- Height of the fluid along -g (lattice extent plus dx)
    static scalar fluidHeight
    (
        const sphParticles& particles,
        const vector& g,
        const scalar dx
    );

    //- Hydrostatic density for fluid and wall particles
    static void hydrostatic
    (
        sphParticles& particles,
        const vector& g,
        const scalar dx,
        const label nWallLayers,
        const equationOfState& eos,
        const bool consistentMasses
    );
};

} // End namespace Foam

#endif
