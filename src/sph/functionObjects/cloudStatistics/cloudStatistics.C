/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "cloudStatistics.H"
#include "ListListOps.H"
#include "sphCloudSurvey.H"
#include "sphCloud.H"
#include "sphCheck.H"
#include "addToRunTimeSelectionTable.H"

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
    removed_(0),
    mass0_(-1),
    kinetic_(0),
    potential_(0),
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


Foam::sphCloudSurvey Foam::functionObjects::cloudStatistics::sweep
(
    const sphCloud& cloud
) const
{
    const sphParameters& par = cloud.parameters();
    if (!domain_)
    {
        // The cloud's leak domain, with this object's own openTop
        domain_.reset(new sphCloudSurvey::domain(cloud.domain()));
        domain_->openTop = openTop_ && mag(par.g) > 0;
    }
    sphCloudSurvey s
    (
        cloud.particles(), par.rho0, densityLimit_, *domain_, par.g
    );
    s.reduceAll();
    return s;
}


Foam::scalar Foam::functionObjects::cloudStatistics::elasticEnergy
(
    const sphCloud& cloud
) const
{
    const sphParticles& P = cloud.particles();
    const equationOfState& eos = cloud.eos();
    const label n = P.nOwned();
    scalar e = 0;
    #pragma omp parallel for schedule(static) reduction(+: e)
    for (label i = 0; i < n; ++i)
    {
        if (P.kind[i] == sphParticles::FLUID)
        {
            e += P.m[i]*eos.elasticEnergy(P.rho[i]);
        }
    }
    return returnReduce(e, sumOp<scalar>());
}


Foam::label Foam::functionObjects::cloudStatistics::countOutsideCells
(
    const sphCloud& cloud
) const
{
    const sphParticles& P = cloud.particles();
    const boundBox& bb = mesh_.bounds();
    // Inside the box but in no cell: in parallel, in no processor's cell.
    // The cell search's first use is collective (tet base points): on
    // every processor, one with no particle too
    (void)mesh_.tetBasePtIs();
    DynamicList<point> candidates;
    for (label i = 0; i < P.nOwned(); ++i)
    {
        if (P.kind[i] != sphParticles::FLUID) continue;
        if (bb.contains(P.x[i]) && mesh_.findCell(P.x[i]) < 0)
        {
            candidates.append(P.x[i]);
        }
    }
    // Every processor tests the other processors' candidates (its own
    // failed above); one reduction of the flags
    List<pointField> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = candidates;
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    const pointField pts(ListListOps::combine<pointField>(all, accessOp<pointField>()));
    label ownStart = 0;
    for (label proci = 0; proci < Pstream::myProcNo(); ++proci)
    {
        ownStart += all[proci].size();
    }
    const label ownEnd = ownStart + candidates.size();
    labelList found(pts.size(), 0);
    forAll(pts, k)
    {
        if (k < ownStart || k >= ownEnd)
        {
            found[k] = mesh_.findCell(pts[k]) >= 0;
        }
    }
    Pstream::listCombineGather(found, maxEqOp<label>());
    Pstream::listCombineScatter(found);
    return pts.size() - sum(found);
}


bool Foam::functionObjects::cloudStatistics::read(const dictionary& dict)
{
    sphCloudFunctionObject::read(dict);
    openTop_ = dict.getOrDefault<bool>("openTop", true);
    domain_.clear();
    densityLimit_ = sphCheck::inRange<scalar>(dict, "densityLimit", 0, 1, 0.03);
    return true;
}


bool Foam::functionObjects::cloudStatistics::execute()
{
    const sphCloud* cloudPtr = findCloud();
    if (!cloudPtr) return false;

    const sphCloudSurvey survey(sweep(*cloudPtr));
    // The water that went over a wall's top and was removed still counts:
    // the mass error is of what the run holds plus what it let go
    removed_ = cloudPtr->massOverTheTop();
    mass_ = survey.fluidMass + removed_;
    kinetic_ = survey.kineticEnergy;
    potential_ = survey.potentialEnergy;
    const scalar maxDensity = survey.maxDensityDeviation;
    const label nOverLimit = survey.nOverLimit;
    const label nNonFinite = survey.nNonFinite;
    const label nOutside = survey.nOutside;
    const scalar maxSpeed = survey.maxSpeed;
    sweepIndex_ = time_.timeIndex();
    const bool first = mass0_ < 0;
    if (first) mass0_ = mass_;

    maxDensityWrite_ = max(maxDensityWrite_, maxDensity);
    nOverLimitWrite_ = max(nOverLimitWrite_, nOverLimit);
    maxDensityRun_ = max(maxDensityRun_, maxDensity);
    maxMassErrorRun_ = max(maxMassErrorRun_, mag(mass_/mass0_ - 1));
    nOutsideWrite_ = max(nOutsideWrite_, nOutside);
    nNonFiniteWrite_ = max(nNonFiniteWrite_, nNonFinite);
    maxSpeedWrite_ = max(maxSpeedWrite_, maxSpeed);

    // A row of the start time: the energy's reference
    return first ? write() : true;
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
            "nNonFinite,nOutside,kinetic,potential,elastic,energy,"
            "removedMass" << nl;
    }
    const scalar elastic = elasticEnergy(cloud);
    file_() << time_.value() << ','
        << cloud.nParticlesGlobal(sphParticles::FLUID) << ','
        << mass_/mass0_ - 1 << ',' << maxDensityWrite_ << ','
        << nOverLimitWrite_ << ',' << maxSpeedWrite_ << ','
        << nNonFiniteWrite_ << ',' << nOutside << ','
        << kinetic_ << ',' << potential_ << ',' << elastic << ','
        << kinetic_ + potential_ + elastic << ',' << removed_ << endl;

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
        << ", max non-finite " << maxNonFiniteRun_
        << ", removed over the top of a wall " << removed_ << " kg" << endl;
    return true;
}
