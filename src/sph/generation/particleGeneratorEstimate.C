/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    How many particles a case will have, from the mesh, the spacing, the
    wall layers and the fluid regions, without building any lattice: the
    input of the memory guard (sphInitialState::generate).

    - Fluid, per region: the smaller of the lattice points in the region's
      bounds clipped to the mesh (what the generator visits; exact for a box
      inside the mesh) and the region's volume over dx^d (in 2D, volume per
      unit thickness over dx^2).
    - Walls, per patch: layers rows of the patch's extent over dx, the
      extent widened by the layer depth at each edge (the corner closure).

\*---------------------------------------------------------------------------*/

#include "particleGenerator.H"
#include <cmath>

Foam::Pair<Foam::scalar> Foam::particleGenerator::estimate
(
    const dictionary& fluidDict,
    const dictionary* wallsDict,
    const label layers
) const
{
    // Per unit thickness in 2D
    const scalar thickness =
        empty_.dir() >= 0 ? meshBounds_.span()[empty_.dir()] : scalar(1);
    const scalar cellVolume = Foam::pow(dx_, nDim_)*thickness;

    scalar nFluid = 0;
    for (const fluidRegion& region : readRegions(fluidDict))
    {
        const boundBox& rb = region.bounds();
        const boundBox bb
        (
            max(rb.min(), meshBounds_.min()),
            min(rb.max(), meshBounds_.max())
        );
        if (!bb.valid()) continue;          // fluid() says which and why

        scalar lattice = 1;
        for (direction d = 0; d < 3; ++d)
        {
            if (label(d) != empty_.dir())
            {
                lattice *= std::floor(bb.span()[d]/dx_ + 1e-6);
            }
        }
        nFluid += min(lattice, region.volume(mesh_)/cellVolume);
    }

    scalar nWall = 0;
    if (wallsDict)
    {
        const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
        const scalar depth = layers*dx_;
        for (const word& name : wallsDict->get<wordList>("patches"))
        {
            const label patchi = pbm.findPatchID(name);
            if (patchi < 0) continue;       // walls() names the patch
            const scalar area = sum(mag(pbm[patchi].faceAreas()));
            if (nDim_ == 2)
            {
                nWall += layers*(area/thickness + 2*depth)/dx_;
            }
            else
            {
                // A square patch of that area, widened on every side
                nWall += layers*sqr(Foam::sqrt(area) + 2*depth)/sqr(dx_);
            }
        }
    }

    return Pair<scalar>(nFluid, nWall);
}
