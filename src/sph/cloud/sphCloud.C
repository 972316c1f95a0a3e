/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphCloud.H"
#include "sphCheck.H"
#include "sphInitialState.H"
#include "vtpSeriesWriter.H"
#include "Time.H"

namespace Foam
{
    defineTypeNameAndDebug(sphCloud, 0);
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::sphCloud::evaluate(const scalar t)
{
    if (frame_)
    {
        g_ = frame_->gravity(params_.g, t);
    }
    neighbourhood_.ensureValid(particles_, rates_, ratesCurrent_);
    counters_.work
    (
        [&]
        {
            const neighbourList& lists = neighbourhood_.lists();
            eos_->pressure(particles_.rho, particles_.p);
            boundary_->correct
            (
                particles_, lists, *eos_, g_, motion_.get(), t
            );
            interaction_->rates
            (
                particles_, lists, g_,
                boundary_->velocity(particles_),
                boundary_->evolvesWallDensity(), rates_
            );
            // The pair loops rate the owned particles only
            rates_.zeroFrom(particles_.nOwned());
        }
    );
    counters_.evaluated();
    ratesCurrent_ = true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphCloud::sphCloud(const fvMesh& mesh)
:
    cloud(mesh, cloudName(mesh.time().globalPath())),
    mesh_(mesh),
    dict_
    (
        IOobject
        (
            "sphProperties", mesh.time().constant(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE
        )
    ),
    kernel_(readResolution()),
    neighbourhood_(mesh, dict_, counters_),
    check_(dict_),
    timeStep_(dict_),
    ratesCurrent_(false),
    g_(readGravity()),
    stepIndex_(0),
    nOverTheTop_(0),
    massOverTheTop_(0),
    lastWriteTime_(mesh.time().timeName())
{
    // The start-time state, in its load-bearing order: the particles give
    // the fluid height, which gives the equation of state (rho0, c0),
    // which gives the masses; the walls move into place before the
    // hydrostatic start; the parameters are complete before the models
    sphInitialState start(*this);
    const bool restart = start.readOrGenerate();
    neighbourhood_.startFrom(restart, stepIndex_, timeStep_.dualCriteria());
    start.setFluidHeight();
    setEquationOfState();
    start.scaleToDensity();
    setMotion(restart);
    start.hydrostatic(g_, *eos_);
    eos_->pressure(particles_.rho, particles_.p);
    setModels();

    // The grid over the particles, the output, the log
    rates_.setSize(particles_.size());
    neighbourhood_.setGrid
    (
        particles_, interaction_->radius(), params_.h
    );
    vtp_.reset(new vtpSeriesWriter(mesh.time(), name()));
    writeSettings();

    // Owned particles sorted, ghosts shipped (parallel), lists built
    neighbourhood_.rebuild(particles_, rates_, ratesCurrent_);

    // Nothing enters the time loop that would stop it at once: a
    // non-finite field or fluid inside a wall read at a restart
    check_.check(*this);
    if (!restart)
    {
        write();
    }
}


Foam::sphCloud::~sphCloud()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::Pair<Foam::scalar> Foam::sphCloud::stepLimits(const scalar t)
{
    if (!ratesCurrent_)
    {
        evaluate(t);
    }
    return timeStep_.limits
    (
        particles_, rates_, *eos_, interaction_->nu(), params_
    );
}


Foam::scalar Foam::sphCloud::maxDeltaT()
{
    return timeStep_.deltaT(stepLimits(time().value()));
}


void Foam::sphCloud::acousticStep(const scalar t0, const scalar dt)
{
    // Lists (and ghosts) that last the step, or rebuilt now. Moving walls
    // at each stage time of the integrator and at the end; the wall model
    // constrains the wall state after each stage; the ghosts copy their
    // owners after each change. The lists need no margin for the shift
    // after the step: its passes read them at the step's end positions
    // (checked there, rebuilt if the step outran them), and the next
    // step's check counts the shift in each particle's displacement
    neighbourhood_.update
    (
        particles_, rates_, ratesCurrent_, timeStep_.reach(dt)
    );
    if (!ratesCurrent_)
    {
        evaluate(t0);
    }
    neighbourhood_.startStep();
    integrator_->advance
    (
        particles_, rates_,
        [this, t0](const scalar tau)
        {
            boundary_->constrain(particles_);
            if (motion_) motion_->move(particles_, t0 + tau);
            neighbourhood_.refresh(particles_);
            evaluate(t0 + tau);
        },
        dt
    );
    neighbourhood_.endStep();
    boundary_->constrain(particles_);
    if (motion_)
    {
        motion_->move(particles_, t0 + dt);
    }
    neighbourhood_.refresh(particles_);
    ratesCurrent_ = integrator_->endRatesCurrent();
    if (shifting_->due(stepIndex_ + 1))
    {
        // From where the step left the particles (the lists, rebuilt if
        // the step outran their skin); the ghosts copy the shifted owners
        neighbourhood_.ensureValid(particles_, rates_, ratesCurrent_);
        counters_.work
        (
            [&]
            {
                shifting_->shift
                (
                    particles_, neighbourhood_.lists(),
                    shifting_->interval()*dt
                );
            }
        );
        neighbourhood_.refresh(particles_);
        if (shifting_->correctsDensity())
        {
            // From every listed particle's shift, the ghosts' included
            const neighbourList& lists = neighbourhood_.lists();
            counters_.work
            (
                [&]{ shifting_->correctDensity(particles_, lists); }
            );
            neighbourhood_.refresh(particles_);
        }
        ratesCurrent_ = false;
    }
    timeStep_.stepped(dt);
    counters_.stepped();
    ++stepIndex_;

    if (densityReinit_->due(stepIndex_))
    {
        densityReinit_->correct
        (
            particles_, neighbourhood_.sortedSearch(particles_)
        );
        neighbourhood_.refresh(particles_);
        ratesCurrent_ = false;
    }
    if (check_.check(*this))
    {
        removeOverTheTop();
    }
}


void Foam::sphCloud::removeOverTheTop()
{
    // Spray that left the tank over a wall's top edge falls beside the
    // mesh, where nothing holds it: taken out of the run, as water over a
    // weir leaves a flume. A leak through a wall still stops the run.
    const sphCloudSurvey::domain& D = check_.domain();
    const label n = particles_.nOwned();
    DynamicList<label> keep(n);
    label nGone = 0;
    scalar mGone = 0;
    for (label i = 0; i < n; ++i)
    {
        if
        (
            particles_.isFluid(i)
         && D.where(particles_.x[i]) == sphCloudSurvey::domain::overTheTop
        )
        {
            ++nGone;
            mGone += particles_.m[i];
        }
        else
        {
            keep.append(i);
        }
    }
    // The ghosts go too: the rebuild ships them again
    particles_ = particles_.subset(keep);
    rates_.setSize(particles_.size());
    neighbourhood_.invalidate();
    ratesCurrent_ = false;

    reduce(nGone, sumOp<label>());
    reduce(mGone, sumOp<scalar>());
    nOverTheTop_ += nGone;
    massOverTheTop_ += mGone;
    Info<< "sphCloud " << name() << ": " << nGone
        << " fluid particle(s) went over the top of a wall at time "
        << time().timeName() << " and were removed (" << nOverTheTop_
        << ", " << massOverTheTop_ << " kg"
        << (params_.nDim == 2 ? " per m of width" : "")
        << ", since this run started)" << endl;
}


void Foam::sphCloud::evolve()
{
    const scalar t1 = time().value();
    const scalar t0 = t1 - time().deltaTValue();
    const label stepBefore = stepIndex_;

    if (timeStep_.dualCriteria())
    {
        // Acoustic sub-steps to the end of the advection step
        timeStep_.subSteps
        (
            t0, t1,
            [this](const scalar t) { return stepLimits(t).first(); },
            [this](const scalar t, const scalar dt) { acousticStep(t, dt); }
        );
        counters_.advectionStepped();
    }
    else
    {
        acousticStep(t0, t1 - t0);
    }
    if (neighbourhood_.sortScheduledAfter(stepIndex_, timeStep_.dualCriteria()))
    {
        neighbourhood_.scheduleSort();
    }
    neighbourhood_.balance(particles_, stepBefore, stepIndex_);

    // A run restarted from this time starts with new neighbour lists and
    // rates evaluated at the written state: so does this run, and the two
    // stay bitwise equal (the summation order follows the lists)
    if (time().writeTime())
    {
        neighbourhood_.invalidate();
        ratesCurrent_ = false;
    }
}


void Foam::sphCloud::report(Ostream& os) const
{
    sphCloudSurvey s
    (
        particles_, params_.rho0, check_.maxDensityVariation(),
        check_.domain(), params_.g
    );
    s.reduceAll();
    os  << "particles " << nParticlesGlobal()
        << "  max|U| " << s.maxSpeed
        << "  max|rho/rho0-1| " << s.maxDensityDeviation;
}


Foam::label Foam::sphCloud::nParticlesGlobal() const
{
    return returnReduce(particles_.nOwned(), sumOp<label>());
}


Foam::label Foam::sphCloud::nParticlesGlobal
(
    const sphParticles::kindType k
) const
{
    return returnReduce(particles_.count(k), sumOp<label>());
}


const Foam::linkedCellList& Foam::sphCloud::sampleSearch() const
{
    return neighbourhood_.sampleSearch
    (
        particles_, kernel_->radius(), time().timeIndex()
    );
}


void Foam::sphCloud::requireMeshHalo()
{
    neighbourhood_.requireMeshHalo(particles_, rates_, ratesCurrent_);
}


// ************************************************************************* //
