/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "cloudStatistics.H"
#include "sphCloudSurvey.H"
#include "sphCloud.H"
#include "sphCheck.H"
#include "addToRunTimeSelectionTable.H"
#include "sphSampling.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(cloudStatistics, 0);
    addToRunTimeSelectionTable(functionObject, cloudStatistics, dictionary);
}
}


Foam::functionObjects::cloudStatistics::cloudStatistics
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    sphCloudFunctionObject(name, runTime, dict),
    sweepIndex_(-1),
    mass_(0),
    mass0_(-1),
    maxDensityWrite_(0),
    maxDensityRun_(0),
    nOverLimitWrite_(0),
    maxMassErrorRun_(0),
    maxOutsideRun_(0),
    maxNonFiniteRun_(0),
    nOutsideWrite_(0),
    nNonFiniteWrite_(0),
    maxSpeedWrite_(0)
{
    read(dict);
}


void Foam::functionObjects::cloudStatistics::sweep
(
    const sphCloud& cloud,
    scalar& mass,
    scalar& maxDensity,
    label& nOverLimit,
    label& nNonFinite,
    label& nOutside,
    scalar& maxSpeed
) const
{
    const sphParticles& P = cloud.particles();
    const scalar rho0 = cloud.parameters().rho0;
    boundBox bb(mesh_.bounds());
    bb.inflate(1e-9);   // a particle on a boundary face is inside

    // "Up" is against the largest component of gravity
    const vector& g = cloud.parameters().g;
    direction up = 0;
    for (direction d = 1; d < vector::nComponents; ++d)
    {
        if (mag(g[d]) > mag(g[up])) up = d;
    }
    const bool skipUp = openTop_ && mag(g) > 0;

    // The checks the cloud's divergence stop makes too
    const sphCloudSurvey survey(P, rho0, densityLimit_);
    mass = survey.fluidMass;
    maxDensity = survey.maxDensityDeviation;
    nOverLimit = survey.nOverLimit;
    nNonFinite = survey.nNonFinite;

    label nOut = 0;
    scalar u2 = 0;
    const label n = P.size();
    #pragma omp parallel for schedule(static) reduction(max: u2) reduction(+: nOut)
    for (label i = 0; i < n; ++i)
    {
        if (P.kind[i] != sphParticles::FLUID || !sphCloudSurvey::finite(P, i))
        {
            continue;
        }
        u2 = max(u2, magSqr(P.U[i]));
        const point& x = P.x[i];

        // Spray above an open top has not gone through a wall
        const bool above =
            g[up] < 0 ? x[up] > bb.max()[up] : x[up] < bb.min()[up];
        if (skipUp && above) continue;
        if (!bb.contains(x)) ++nOut;
    }
    nOutside = nOut;
    maxSpeed = Foam::sqrt(u2);
}


Foam::label Foam::functionObjects::cloudStatistics::countOutsideCells
(
    const sphCloud& cloud
) const
{
    const sphParticles& P = cloud.particles();
    const boundBox& bb = mesh_.bounds();
    label n = 0;
    forAll(P.x, i)
    {
        if (P.kind[i] != sphParticles::FLUID) continue;
        if (bb.contains(P.x[i]) && mesh_.findCell(P.x[i]) < 0) ++n;
    }
    return n;
}


bool Foam::functionObjects::cloudStatistics::read(const dictionary& dict)
{
    sphCloudFunctionObject::read(dict);
    openTop_ = dict.getOrDefault<bool>("openTop", true);
    densityLimit_ = sphCheck::inRange<scalar>(dict, "densityLimit", 0, 1, 0.03);
    return true;
}


bool Foam::functionObjects::cloudStatistics::execute()
{
    const sphCloud* cloudPtr = findCloud();
    if (!cloudPtr) return false;

    scalar maxDensity, maxSpeed;
    label nOverLimit, nNonFinite, nOutside;
    sweep
    (
        *cloudPtr, mass_, maxDensity, nOverLimit, nNonFinite, nOutside,
        maxSpeed
    );
    sweepIndex_ = time_.timeIndex();
    if (mass0_ < 0) mass0_ = mass_;

    maxDensityWrite_ = max(maxDensityWrite_, maxDensity);
    nOverLimitWrite_ = max(nOverLimitWrite_, nOverLimit);
    maxDensityRun_ = max(maxDensityRun_, maxDensity);
    maxMassErrorRun_ = max(maxMassErrorRun_, mag(mass_/mass0_ - 1));
    nOutsideWrite_ = max(nOutsideWrite_, nOutside);
    nNonFiniteWrite_ = max(nNonFiniteWrite_, nNonFinite);
    maxSpeedWrite_ = max(maxSpeedWrite_, maxSpeed);
    return true;
}


bool Foam::functionObjects::cloudStatistics::write()
{
    // The maxima since the previous write include this step's sweep
    if (sweepIndex_ != time_.timeIndex() && !execute()) return false;
    const sphCloud& cloud = *findCloud();

    const label nOutside = nOutsideWrite_ + countOutsideCells(cloud);
    maxOutsideRun_ = max(maxOutsideRun_, nOutside);
    maxNonFiniteRun_ = max(maxNonFiniteRun_, nNonFiniteWrite_);

    if (openCsv("cloudStatistics.csv"))
    {
        file_() << "t,nFluid,massError,maxDensity,nOverLimit,maxSpeed,"
            "nNonFinite,nOutside" << nl;
    }
    file_() << time_.value() << ','
        << cloud.particles().count(sphParticles::FLUID) << ','
        << mass_/mass0_ - 1 << ',' << maxDensityWrite_ << ','
        << nOverLimitWrite_ << ',' << maxSpeedWrite_ << ','
        << nNonFiniteWrite_ << ',' << nOutside << endl;

    maxDensityWrite_ = 0;
    nOverLimitWrite_ = 0;
    nOutsideWrite_ = 0;
    nNonFiniteWrite_ = 0;
    maxSpeedWrite_ = 0;
    return true;
}


bool Foam::functionObjects::cloudStatistics::end()
{
    Info<< type() << ' ' << name() << " over the run: max|rho/rho0-1| "
        << maxDensityRun_ << ", max relative mass error " << maxMassErrorRun_
        << ", max fluid particles outside the mesh " << maxOutsideRun_
        << ", max non-finite " << maxNonFiniteRun_ << endl;
    return true;
}
