/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphCloudSurvey

Description
    One sweep over the particles that every health check shares: the
    divergence stop of sphCloud (sphDivergenceCheck) and the
    cloudStatistics function object.

    - non-finite: any particle whose position, velocity or density is not
      finite (the first one is kept for the diagnosis);
    - fluid mass, the largest |rho/rho0 - 1| of the fluid and the particle
      with it, and how many fluid particles exceed a density limit;
    - the fastest fluid particle;
    - fluid outside the domain (a leak through a wall): outside the mesh's
      bounding box, except above its top when the top is open, or behind
      a wall patch's plane within the patch's bounding box, by more than a
      margin (a quarter of the particle spacing: halfway to the first layer
      of wall particles, which sits dx/2 behind the plane; a particle that
      an impact pushes just past the plane is still in front of the wall's
      particles, which push it back, while one at the first layer is
      through the wall);
    - the fluid's kinetic energy sum m |U|^2/2 and potential energy
      sum -m g.x (the elastic energy needs the equation of state: it is
      summed where it is needed, cloudStatistics' rows).

    Each thread surveys one contiguous block and the blocks are combined in
    order: the result does not depend on the threads' timing, and the
    particles named are the lowest-indexed ones.

SourceFiles
    sphCloudSurvey.C

\*---------------------------------------------------------------------------*/

#ifndef sphCloudSurvey_H
#define sphCloudSurvey_H

#include "sphParticles.H"
#include "boundBox.H"
#include "polyBoundaryMesh.H"

namespace Foam
{

struct sphCloudSurvey
{
    //- Where fluid may be: the mesh's bounding box, open above its top
    //  ("up" against the largest component of gravity) when openTop, and
    //  in front of every wall patch (a slope inside the box)
    struct domain
    {
        //- A planar wall patch: a point of it, its outward normal and the
        //  bounding box of its faces (behind the plane within the box is
        //  inside the wall)
        struct wallPlane
        {
            point origin;
            vector normal;
            boundBox bounds;
        };

        boundBox bounds;
        scalar margin = 0;
        direction up = 1;
        bool upIsPositive = true;
        bool openTop = true;
        List<wallPlane> walls;

        domain() = default;

        //- The mesh's bounds and the wall patches of these names (unknown
        //  names are skipped: the generator has refused them); a particle
        //  is outside once it is further than margin behind a wall
        domain
        (
            const polyBoundaryMesh& patches,
            const wordList& wallNames,
            const vector& g,
            const bool openTop,
            const scalar margin
        );

        //- Where a fluid particle can be
        enum place
        {
            inside,         //- in the tank, or spray above an open top
            leaked,         //- through a wall: outside the box, or behind
                            //  a wall's plane within its faces' box
            overTheTop      //- over a wall's top edge: with an open top,
                            //  beside the box and no lower than its top
                            //  less the margin (to be removed)
        };

        //- Where a fluid particle at x is
        place where(const point& x) const;
    };

    scalar fluidMass = 0;
    scalar maxDensityDeviation = 0;
    label worst = -1;
    label nOverLimit = 0;
    label nNonFinite = 0;
    label firstNonFinite = -1;
    label nOutside = 0;
    label firstOutside = -1;
    label nOverTheTop = 0;
    scalar maxSpeed = 0;
    label fastest = -1;
    scalar kineticEnergy = 0;
    scalar potentialEnergy = 0;

    sphCloudSurvey() = default;

    sphCloudSurvey
    (
        const sphParticles& P,
        const scalar rho0,
        const scalar densityLimit,
        const domain& D,
        const vector& g
    );

    //- Whether particle i's position, velocity and density are finite
    static bool finite(const sphParticles& P, const label i);

    //- Sums and maxima of all processors (the particle indices stay
    //  local); collective
    void reduceAll();
};

} // End namespace Foam

#endif
