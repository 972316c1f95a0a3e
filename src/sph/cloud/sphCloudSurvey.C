/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphCloudSurvey.H"
#include "sphPatchGeometry.H"
#include "polyMesh.H"
#include "SubField.H"
#include <cmath>

#ifdef _OPENMP
#include <omp.h>
#endif

Foam::sphCloudSurvey::domain::domain
(
    const polyBoundaryMesh& patches,
    const wordList& wallNames,
    const vector& g,
    const bool openTop,
    const scalar margin
)
:
    bounds(patches.mesh().bounds()),
    margin(margin),
    up(0),
    upIsPositive(true),
    openTop(openTop && mag(g) > 0)
{
    bounds.inflate(1e-9);   // a particle on a boundary face is inside
    bounds.min() -= vector::uniform(margin);
    bounds.max() += vector::uniform(margin);
    for (direction d = 1; d < vector::nComponents; ++d)
    {
        if (mag(g[d]) > mag(g[up])) up = d;
    }
    upIsPositive = g[up] < 0;

    for (const word& name : wallNames)
    {
        const label patchi = patches.findPatchID(name);
        if (patchi < 0) continue;
        // Of all processors: a processor may hold none of the faces
        const polyPatch& pp = patches[patchi];
        const vector area = returnReduce(sum(pp.faceAreas()), sumOp<vector>());
        if (mag(area) < VSMALL) continue;
        boundBox bb(pp.localPoints(), true);
        bb.inflate(1e-9);
        walls.append
        (
            wallPlane{sphPatchGeometry::firstFaceCentre(pp), area/mag(area), bb}
        );
    }
}


Foam::sphCloudSurvey::domain::place
Foam::sphCloudSurvey::domain::where(const point& x) const
{
    if (bounds.contains(x))
    {
        // Inside the box: behind a wall (a slope) within its faces' box
        for (const wallPlane& w : walls)
        {
            if (w.bounds.contains(x) && ((x - w.origin) & w.normal) > margin)
            {
                return leaked;
            }
        }
        return inside;
    }
    if (!openTop) return leaked;

    bool beside = false;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (d != up && (x[d] < bounds.min()[d] || x[d] > bounds.max()[d]))
        {
            beside = true;
        }
    }
    // Beside the box: over a wall's top edge if no lower than the mesh's
    // top less the margin (the box holds the margin twice), else through
    // the wall; above it, spray
    const scalar top = upIsPositive ? bounds.max()[up] : -bounds.min()[up];
    const scalar height = upIsPositive ? x[up] : -x[up];
    if (beside)
    {
        return height > top - 2*margin ? overTheTop : leaked;
    }
    return height > top ? inside : leaked;
}


bool Foam::sphCloudSurvey::finite(const sphParticles& P, const label i)
{
    const point& x = P.x[i];
    return
        std::isfinite(x.x()) && std::isfinite(x.y()) && std::isfinite(x.z())
     && std::isfinite(magSqr(P.U[i])) && std::isfinite(P.rho[i]);
}


Foam::sphCloudSurvey::sphCloudSurvey
(
    const sphParticles& P,
    const scalar rho0,
    const scalar densityLimit,
    const domain& D,
    const vector& g
)
{
    const label n = P.nOwned();
    #ifdef _OPENMP
    const label nBlocks = omp_get_max_threads();
    #else
    const label nBlocks = 1;
    #endif
    List<sphCloudSurvey> part(nBlocks, sphCloudSurvey());

    #pragma omp parallel for num_threads(nBlocks) schedule(static, 1)
    for (label b = 0; b < nBlocks; ++b)
    {
        sphCloudSurvey& s = part[b];
        for (label i = (n*b)/nBlocks; i < (n*(b + 1))/nBlocks; ++i)
        {
            if (!finite(P, i))
            {
                if (s.nNonFinite++ == 0) s.firstNonFinite = i;
                continue;
            }
            if (P.kind[i] != sphParticles::FLUID) continue;

            const scalar m = P.m[i];
            s.fluidMass += m;
            const scalar dev = mag(P.rho[i]/rho0 - 1);
            if (dev > s.maxDensityDeviation)
            {
                s.maxDensityDeviation = dev;
                s.worst = i;
            }
            if (dev > densityLimit) ++s.nOverLimit;

            const scalar u2 = magSqr(P.U[i]);
            if (u2 > s.maxSpeed)
            {
                s.maxSpeed = u2;    // squared until combined
                s.fastest = i;
            }
            s.kineticEnergy += 0.5*m*u2;
            s.potentialEnergy -= m*(g & P.x[i]);

            switch (D.where(P.x[i]))
            {
                case domain::leaked:
                    if (s.nOutside++ == 0) s.firstOutside = i;
                    break;
                case domain::overTheTop:
                    ++s.nOverTheTop;
                    break;
                case domain::inside:
                    break;
            }
        }
    }

    for (const sphCloudSurvey& s : part)
    {
        if (nNonFinite == 0 && s.nNonFinite > 0)
        {
            firstNonFinite = s.firstNonFinite;
        }
        nNonFinite += s.nNonFinite;
        if (nOutside == 0 && s.nOutside > 0)
        {
            firstOutside = s.firstOutside;
        }
        nOutside += s.nOutside;
        nOverTheTop += s.nOverTheTop;
        fluidMass += s.fluidMass;
        if (s.maxDensityDeviation > maxDensityDeviation)
        {
            maxDensityDeviation = s.maxDensityDeviation;
            worst = s.worst;
        }
        nOverLimit += s.nOverLimit;
        if (s.maxSpeed > maxSpeed)
        {
            maxSpeed = s.maxSpeed;
            fastest = s.fastest;
        }
        kineticEnergy += s.kineticEnergy;
        potentialEnergy += s.potentialEnergy;
    }
    maxSpeed = Foam::sqrt(maxSpeed);
}


void Foam::sphCloudSurvey::reduceAll()
{
    reduce(fluidMass, sumOp<scalar>());
    reduce(kineticEnergy, sumOp<scalar>());
    reduce(potentialEnergy, sumOp<scalar>());
    reduce(nOverLimit, sumOp<label>());
    reduce(nNonFinite, sumOp<label>());
    reduce(nOutside, sumOp<label>());
    reduce(nOverTheTop, sumOp<label>());
    reduce(maxDensityDeviation, maxOp<scalar>());
    reduce(maxSpeed, maxOp<scalar>());
}
