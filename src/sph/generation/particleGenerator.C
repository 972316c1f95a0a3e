/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    The background mesh the generator fills: dimension, the empty direction
    and its mid-plane, the cell search, the particle mass. Fluid sources,
    wall layers and the hydrostatic start are particleGeneratorFluid.C,
    particleGeneratorWalls.C and particleGeneratorHydrostatic.C.

\*---------------------------------------------------------------------------*/

#include "particleGenerator.H"

Foam::particleGenerator::particleGenerator(const fvMesh& mesh, const scalar dx)
:
    mesh_(mesh),
    dx_(dx),
    nDim_(mesh.nSolutionD()),
    meshBounds_(mesh.points(), false),
    empty_(mesh.solutionD(), meshBounds_)
{
    if (nDim_ < 2)
    {
        FatalErrorInFunction
            << "The background mesh has " << nDim_ << " solution direction(s);"
            << " sphFoam needs 2 (one empty direction) or 3"
            << exit(FatalError);
    }
    // Build the octree once, up front
    (void)mesh_.cellTree();
}


Foam::label Foam::particleGenerator::findCell(const point& p) const
{
    return mesh_.findCell(empty_.onPlane(p));
}


Foam::scalar Foam::particleGenerator::mass(const scalar rho0) const
{
    return rho0*Foam::pow(dx_, nDim_);
}
