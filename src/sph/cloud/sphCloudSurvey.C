/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphCloudSurvey.H"
#include <cmath>

#ifdef _OPENMP
#include <omp.h>
#endif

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
    const scalar densityLimit
)
{
    // Each thread surveys one contiguous block; the blocks are combined in
    // order, so the result does not depend on the threads' timing (and the
    // first non-finite and worst particles are the lowest-indexed ones)
    const label n = P.size();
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

            s.fluidMass += P.m[i];
            const scalar dev = mag(P.rho[i]/rho0 - 1);
            if (dev > s.maxDensityDeviation)
            {
                s.maxDensityDeviation = dev;
                s.worst = i;
            }
            if (dev > densityLimit) ++s.nOverLimit;
        }
    }

    for (const sphCloudSurvey& s : part)
    {
        if (nNonFinite == 0 && s.nNonFinite > 0)
        {
            firstNonFinite = s.firstNonFinite;
        }
        nNonFinite += s.nNonFinite;
        fluidMass += s.fluidMass;
        if (s.maxDensityDeviation > maxDensityDeviation)
        {
            maxDensityDeviation = s.maxDensityDeviation;
            worst = s.worst;
        }
        nOverLimit += s.nOverLimit;
    }
}
