/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphCloudSurvey.H"
#include <cmath>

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
    forAll(P.x, i)
    {
        if (!finite(P, i))
        {
            if (nNonFinite++ == 0) firstNonFinite = i;
            continue;
        }
        if (P.kind[i] != sphParticles::FLUID) continue;

        fluidMass += P.m[i];
        const scalar dev = mag(P.rho[i]/rho0 - 1);
        if (dev > maxDensityDeviation)
        {
            maxDensityDeviation = dev;
            worst = i;
        }
        if (dev > densityLimit) ++nOverLimit;
    }
}
