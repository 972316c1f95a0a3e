/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphCloudSurvey

Description
    One sweep over the particles that every health check shares: the
    divergence stop of sphCloud (checkState) and the cloudStatistics
    function object.

    - non-finite: any particle whose position, velocity or density is not
      finite (the first one is kept for the diagnosis);
    - fluid mass, the largest |rho/rho0 - 1| of the fluid and the particle
      with it, and how many fluid particles exceed a density limit.

SourceFiles
    sphCloudSurvey.C

\*---------------------------------------------------------------------------*/

#ifndef sphCloudSurvey_H
#define sphCloudSurvey_H

#include "sphParticles.H"

namespace Foam
{

struct sphCloudSurvey
{
    scalar fluidMass = 0;
    scalar maxDensityDeviation = 0;
    label worst = -1;
    label nOverLimit = 0;
    label nNonFinite = 0;
    label firstNonFinite = -1;

    sphCloudSurvey() = default;

    sphCloudSurvey
    (
        const sphParticles& P,
        const scalar rho0,
        const scalar densityLimit
    );

    //- Whether particle i's position, velocity and density are finite
    static bool finite(const sphParticles& P, const label i);
};

} // End namespace Foam

#endif
