/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphCloud.H"
#include "sphCheck.H"
#include "sphCloudSurvey.H"
#include "particleGenerator.H"
#include "vtpSeriesWriter.H"
#include "sphDecomposition.H"
#include "uniformDimensionedFields.H"
#include "Time.H"
#include "IFstream.H"
#include <chrono>
#include <cmath>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace Foam
{
    defineTypeNameAndDebug(sphCloud, 0);
}


namespace
{
    // OMP_NUM_THREADS, for the log
    int threadsPerProcess()
    {
        #ifdef _OPENMP
        return omp_get_max_threads();
        #else
        return 1;
        #endif
    }

    // Run f, adding its wall time to total (s)
    template<class F>
    void timed(Foam::scalar& total, F&& f)
    {
        const auto t0 = std::chrono::steady_clock::now();
        f();
        total += std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - t0
        ).count();
    }
}


Foam::word Foam::sphCloud::cloudName(const fileName& caseDir)
{
    // Before the cloud (its objectRegistry needs the name) and before Time
    // (sphFoam -fallbackToLastComplete): a plain read of the file
    const fileName path(caseDir/"constant"/"sphProperties");
    IFstream is(path);
    if (!is.good())
    {
        FatalErrorInFunction
            << "Cannot open " << path << exit(FatalError);
    }
    return dictionary(is).getOrDefault<word>("cloudName", "sphCloud");
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::sphCloud::readResolution()
{
    params_.dx = sphCheck::positive<scalar>(dict_, "particleSpacing");
    const scalar hdx =
        sphCheck::inRange<scalar>(dict_, "smoothingRatio", 1, 3, 1.3);
    params_.h = hdx*params_.dx;
    params_.nDim = mesh_.nSolutionD();

    const boundBox bb(mesh_.points(), true);
    if (params_.dx > 0.5*cmptMax(bb.span()))
    {
        FatalIOErrorInFunction(dict_)
            << "Invalid particleSpacing " << params_.dx << " in "
            << dict_.name() << ": larger than half the mesh size "
            << bb.span() << nl << "    allowed range: 0 < particleSpacing"
            << " < " << 0.5*cmptMax(bb.span()) << exit(FatalIOError);
    }

    // The kernel is read here, once; the pair loop takes its name
    const word kernelName(dict_.getOrDefault<word>("kernel", "cubicSpline"));
    kernel_ = sphKernel::New(kernelName, params_.h, params_.nDim, dict_);
    if (!(kernel_->W(0) > 0))
    {
        FatalIOErrorInFunction(dict_)
            << "kernel " << kernelName << " is not defined in "
            << params_.nDim << "D" << exit(FatalIOError);
    }

    // By default as many layers as the support is deep: a fluid particle
    // on the wall face then has a full kernel of wall particles, and no
    // layer lies beyond every fluid particle's reach
    const label supportLayers =
        min(label(std::ceil(kernel_->radius()/params_.dx - 1e-6)), label(10));
    wallLayers_ =
        dict_.found("walls")
      ? sphCheck::inRange<label>
        (
            dict_.subDict("walls"), "layers", 1, 10, supportLayers
        )
      : 0;
    reorderInterval_ =
        sphCheck::inRange<label>(dict_, "reorderInterval", 1, 100000, 20);
    neighbourSkin_ =
        sphCheck::inRange<scalar>(dict_, "neighbourSkin", 0, 2, 0.3);
    maxDensityVariation_ =
        sphCheck::inRange<scalar>(dict_, "maxDensityVariation", 1e-3, 10, 0.2);
    maxMach_ = sphCheck::inRange<scalar>(dict_, "maxMach", 0.1, 10, 1);

    const dictionary& ts = dict_.optionalSubDict("timeStep");
    acousticCoeff_ = sphCheck::inRange<scalar>(ts, "acousticCoeff", 1e-3, 1, 0.25);
    forceCoeff_ = sphCheck::inRange<scalar>(ts, "forceCoeff", 1e-3, 1, 0.25);
    viscousCoeff_ = sphCheck::inRange<scalar>(ts, "viscousCoeff", 1e-3, 1, 0.125);
    advectionCoeff_ =
        sphCheck::inRange<scalar>(ts, "advectionCoeff", 0, 1, 0);
    maxAcousticSubSteps_ =
        sphCheck::inRange<label>(ts, "maxAcousticSubSteps", 1, 100000, 1000);
}


void Foam::sphCloud::generate(const fvMesh& mesh)
{
    Info<< "sphCloud " << name() << ": generating particles at spacing "
        << params_.dx << endl;

    particleGenerator gen(mesh, params_.dx);

    if (!dict_.found("fluid"))
    {
        FatalIOErrorInFunction(dict_)
            << "Missing sub-dictionary 'fluid' in " << dict_.name() << nl
            << "    e.g. fluid { source setFieldsDict; }  (sources:"
            << " setFieldsDict regions alpha)" << exit(FatalIOError);
    }
    const Pair<scalar> n
    (
        gen.estimate(dict_.subDict("fluid"), dict_.findDict("walls"), wallLayers_)
    );
    checkMemory(n.first(), n.second());

    // Unit density, so mass = volume, until the equation of state gives rho0
    gen.fluid(dict_.subDict("fluid"), 1, particles_);
    if (dict_.found("walls"))
    {
        gen.walls(dict_.subDict("walls"), wallLayers_, 1, particles_);
    }
    forAll(particles_.origId, i)
    {
        particles_.origId[i] = i;
    }
}


void Foam::sphCloud::evaluate(const scalar t)
{
    if (frame_)
    {
        g_ = frame_->gravity(params_.g, t);
    }
    if (!neighbours_->valid(particles_, 0))
    {
        if (!midStep_)
        {
            rebuild();
        }
        else if (decomp_)
        {
            // The ghosts were chosen for the lists' reach: moving further
            // inside a step than the start-of-step check allowed for
            FatalErrorInFunction
                << "Particles moved more than half the neighbour skin ("
                << neighbourSkin_ << " h) within one step at time "
                << time().timeName() << ": the ghosts may be incomplete."
                << " Increase neighbourSkin in " << dict_.name()
                << exit(FatalError);
        }
        else
        {
            timed(computeTime_, [&]{ neighbours_->build(particles_); });
        }
    }
    timed
    (
        computeTime_,
        [&]
        {
            eos_->pressure(particles_.rho, particles_.p);
            boundary_->correct
            (
                particles_, *neighbours_, *eos_, g_, motion_.get(), t
            );
            interaction_->rates
            (
                particles_, *neighbours_, g_,
                boundary_->velocity(particles_),
                boundary_->evolvesWallDensity(), rates_
            );
            // The pair loops rate the owned particles only
            rates_.zeroFrom(particles_.nOwned());
        }
    );
    fluidEvaluations_ += ownedKinds_.first();
    wallEvaluations_ += ownedKinds_.second();
    ratesCurrent_ = true;
    ++nEvaluations_;
}


bool Foam::sphCloud::sortScheduledAfter(const label step) const
{
    // Dual criteria: after every advection step; else every reorderInterval
    return advectionCoeff_ > 0 || step % reorderInterval_ == 0;
}


void Foam::sphCloud::reorder()
{
    reorderDue_ = true;
    neighbours_->invalidate();
}


void Foam::sphCloud::rebuild()
{
    if (decomp_)
    {
        sphDecomposition::removeGhosts(particles_, rates_);
        decomp_->migrate(particles_, rates_, ratesCurrent_);
    }
    if (reorderDue_)
    {
        search_->build(particles_.x);
        // 3D: Morton order of the cells (2D keeps the row order; a row of
        // cells fits in cache there)
        const labelList order
        (
            params_.nDim == 3
          ? search_->mortonOrder(particles_.x)
          : search_->cellOrder()
        );
        particles_.reorder(order);
        if (ratesCurrent_)
        {
            // An integrator that reuses the end-of-step rates keeps them
            rates_.reorder(order);
        }
        reorderDue_ = false;
    }
    if (decomp_)
    {
        decomp_->buildHalo(particles_, rates_);
        const bitSet unlisted(decomp_->unlistedGhosts(particles_));
        timed(computeTime_, [&]{ neighbours_->build(particles_, unlisted); });
    }
    else
    {
        timed(computeTime_, [&]{ neighbours_->build(particles_); });
    }
    // What this processor owns until the next migration
    const label nFluid = particles_.count(sphParticles::FLUID);
    ownedKinds_ = labelPair(nFluid, particles_.nOwned() - nFluid);
}


void Foam::sphCloud::refreshGhosts()
{
    if (decomp_)
    {
        decomp_->refresh(particles_);
    }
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
    ratesCurrent_(false),
    reorderDue_(true),
    midStep_(false),
    uMaxAll_(0),
    aMaxAll_(0),
    g_(Zero),
    wallLayers_(0),
    reorderInterval_(20),
    nSteps_(0),
    nEvaluations_(0),
    computeTime_(0),
    fluidEvaluations_(0),
    wallEvaluations_(0),
    ownedKinds_(0, 0),
    nAdvectionSteps_(0),
    stepIndex_(0),
    lastDt_(0),
    stepLimit_(0),
    maxMachRun_(0),
    lastWriteTime_(mesh.time().timeName())
{
    readResolution();

    IOobject gIO
    (
        "g", mesh.time().constant(), mesh,
        IOobject::MUST_READ, IOobject::NO_WRITE, false
    );
    if (gIO.typeHeaderOk<uniformDimensionedVectorField>(true))
    {
        g_ = uniformDimensionedVectorField(gIO).value();
    }
    params_.g = g_;

    const bool restart =
        Pstream::parRun() ? readOrGenerateParallel() : readParticles();
    if (!restart && !Pstream::parRun())
    {
        generate(mesh_);
    }
    // Generated particles are sorted by cell before the first write; read
    // ones keep the order they were written in unless the step they were
    // written at scheduled a sort (the straight run sorts them before its
    // next step), so that a restarted run writes its files byte for byte
    // as the straight run does
    reorderDue_ = !restart || sortScheduledAfter(stepIndex_);

    if (nParticlesGlobal(sphParticles::FLUID) == 0)
    {
        FatalIOErrorInFunction(dict_)
            << "No fluid particles in cloud " << name() << " at time "
            << time().timeName() << ": check 'fluid' in " << dict_.name()
            << exit(FatalIOError);
    }

    if (!(restart && params_.fluidHeight > 0))
    {
        params_.fluidHeight =
            particleGenerator::fluidHeight(particles_, g_, params_.dx);
    }
    // The equation of state reads g and the fluid height and gives rho0
    // and c0: the parameters are complete before any pair-loop model
    eos_ = equationOfState::New(dict_, params_);
    params_.rho0 = eos_->rho0();
    params_.c0 = eos_->c0();
    if (!restart)
    {
        // Generated at unit density: mass = rho0 x volume, and rho0 where
        // the hydrostatic start leaves the density (walls above the water)
        for (scalar& m : particles_.m) m *= params_.rho0;
        particles_.rho = params_.rho0;
    }

    motion_ = wallMotion::New(mesh, dict_);
    frame_ = frameAcceleration::New(dict_);
    if (frame_)
    {
        g_ = frame_->gravity(params_.g, time().value());
    }
    domain_ = sphCloudSurvey::domain
    (
        mesh.boundaryMesh(),
        dict_.found("walls")
      ? dict_.subDict("walls").get<wordList>("patches") : wordList(),
        params_.g, dict_.getOrDefault<bool>("openTop", true)
    );
    if (motion_)
    {
        motion_->initialise(particles_, time().value(), !restart);
    }

    if (!restart)
    {
        particleGenerator::hydrostatic
        (
            particles_, g_, params_.dx, wallLayers_, *eos_
        );
    }
    eos_->pressure(particles_.rho, particles_.p);

    const bool haveWalls =
        nParticlesGlobal(sphParticles::FLUID) < nParticlesGlobal();
    boundary_ = wallBoundary::New(dict_, mesh_, params_, *kernel_);
    densityReinit_ = densityReinitialisation::New(dict_, *kernel_, params_.rho0);
    interaction_ = sphInteraction::New(dict_, params_, kernel_->type(), haveWalls);
    eos_->checkViscousBound(interaction_->nu(), params_.fluidHeight);
    integrator_ = sphTimeIntegration::New(dict_);

    // Grid over the mesh and the wall layers behind it, of all processors:
    // one lattice, so that serial and parallel runs sweep alike
    boundBox bb(mesh.points(), true);
    bb.add(boundBox(particles_.x, true));
    bb.inflate(1e-6);
    search_.reset
    (
        new linkedCellList(bb, interaction_->radius(), mesh.solutionD())
    );
    neighbours_.reset
    (
        new neighbourList
        (
            bb, interaction_->radius(), neighbourSkin_*params_.h,
            mesh.solutionD()
        )
    );
    rates_.setSize(particles_.size());
    if (Pstream::parRun())
    {
        // Bins of the neighbour lists' cells: the same lattice
        decomp_.reset
        (
            new sphDecomposition
            (
                mesh, dict_, bb,
                interaction_->radius() + neighbourSkin_*params_.h,
                mesh.solutionD()
            )
        );
        decomp_->decompose(particles_);
    }

    vtp_.reset(new vtpSeriesWriter(mesh.time(), name()));

    Info<< "sphCloud " << name() << ": " << nParticlesGlobal()
        << " particles (" << nParticlesGlobal(sphParticles::FLUID)
        << " fluid, " << nParticlesGlobal(sphParticles::WALL) << " wall, "
        << nParticlesGlobal(sphParticles::MOVING_WALL) << " moving wall), "
        << params_.nDim << "D, dx " << params_.dx << ", h " << params_.h
        << ", kernel " << kernel_->type() << ", c0 " << params_.c0
        << ", " << bytesPerParticle() << " bytes/particle" << nl
        << "sphCloud " << name() << ": " << Pstream::nProcs()
        << (Pstream::parRun() ? " processes" : " process") << " x "
        << threadsPerProcess() << " OpenMP threads" << nl << endl;

    // Owned particles sorted, ghosts shipped (parallel), lists built
    rebuild();

    // Nothing enters the time loop that would stop it at once: a
    // non-finite field or fluid inside a wall read at a restart
    checkState();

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

    // One sweep for both limits, over the owned particles; the inputs of
    // dt are reduced, not dt, so that every processor computes the serial
    // run's dt
    const label n = particles_.nOwned();
    const UList<label>& kind = particles_.kind;
    scalar rhoMax = 0, f2Max = 0, u2Max = 0, u2All = 0;
    #pragma omp parallel for schedule(static) \
        reduction(max: rhoMax, f2Max, u2Max, u2All)
    for (label i = 0; i < n; ++i)
    {
        const scalar u2 = magSqr(particles_.U[i]);
        u2All = max(u2All, u2);
        if (kind[i] == sphParticles::FLUID)
        {
            rhoMax = max(rhoMax, particles_.rho[i]);
            f2Max = max(f2Max, magSqr(rates_.dUdt[i]));
            u2Max = max(u2Max, u2);
        }
    }
    vector maxima(rhoMax, f2Max, u2Max);
    reduce(maxima, maxOp<vector>());
    rhoMax = maxima.x();
    f2Max = maxima.y();
    u2Max = maxima.z();
    uMaxAll_ = Foam::sqrt(returnReduce(u2All, maxOp<scalar>()));
    aMaxAll_ = Foam::sqrt(f2Max);

    maxMachRun_ = max(maxMachRun_, Foam::sqrt(u2Max)/params_.c0);

    const scalar h = params_.h;
    scalar dt = acousticCoeff_*h/eos_->c(rhoMax);
    if (f2Max > 0)
    {
        dt = min(dt, forceCoeff_*Foam::sqrt(h/Foam::sqrt(f2Max)));
    }
    if (interaction_->nu() > 0)
    {
        dt = min(dt, viscousCoeff_*h*h/interaction_->nu());
    }

    // The fastest particle, or the speed its acceleration gives it over
    // h (a column at rest has none): it crosses advectionCoeff h
    const scalar uMax =
        max(Foam::sqrt(u2Max), Foam::sqrt(h*Foam::sqrt(f2Max)));
    stepLimit_ = dt;
    const scalar dtMax = maxAcousticSubSteps_*dt;
    const scalar dtAdvection =
        uMax > 0 ? min(max(advectionCoeff_*h/uMax, dt), dtMax) : dtMax;

    return Pair<scalar>(dt, dtAdvection);
}


Foam::scalar Foam::sphCloud::maxDeltaT()
{
    const Pair<scalar> limits(stepLimits(time().value()));
    return advectionCoeff_ > 0 ? limits.second() : limits.first();
}


void Foam::sphCloud::acousticStep(const scalar t0, const scalar dt)
{
    // Lists (and ghosts) that last the step, or rebuilt now: every
    // processor decides alike, so that a serial run rebuilds at the same
    // steps. Moving walls at each stage time of the integrator and at the
    // end; the wall model constrains the wall state after each stage; the
    // ghosts copy their owners after each change
    if (!neighbours_->valid(particles_, 2*dt*uMaxAll_ + sqr(dt)*aMaxAll_))
    {
        rebuild();
    }
    if (!ratesCurrent_)
    {
        evaluate(t0);
    }
    midStep_ = true;
    integrator_->advance
    (
        particles_, rates_,
        [this, t0](const scalar tau)
        {
            boundary_->constrain(particles_);
            if (motion_) motion_->move(particles_, t0 + tau);
            refreshGhosts();
            evaluate(t0 + tau);
        },
        dt
    );
    midStep_ = false;
    boundary_->constrain(particles_);
    if (motion_)
    {
        motion_->move(particles_, t0 + dt);
    }
    refreshGhosts();
    ratesCurrent_ = integrator_->endRatesCurrent();
    lastDt_ = dt;
    ++nSteps_;
    ++stepIndex_;

    if (densityReinit_->due(stepIndex_))
    {
        search_->buildSorted(particles_.x, particles_.origId);
        densityReinit_->correct(particles_, *search_);
        refreshGhosts();
        ratesCurrent_ = false;
    }
    checkState();
}


void Foam::sphCloud::evolve()
{
    const scalar t1 = time().value();
    const scalar t0 = t1 - time().deltaTValue();
    const label stepBefore = stepIndex_;

    if (advectionCoeff_ > 0)
    {
        // Dual criteria: acoustic sub-steps to the end of the advection
        // step, each at the acoustic limit of its start, shortened evenly
        // so that the last one is not a sliver
        scalar t = t0;
        while (t1 - t > 1e-9*(t1 - t0))
        {
            const scalar left = t1 - t;
            const scalar n = std::ceil(left/stepLimits(t).first() - 1e-9);
            const scalar dt = n > 1 ? left/n : left;
            acousticStep(t, dt);
            t += dt;
        }
        ++nAdvectionSteps_;
    }
    else
    {
        acousticStep(t0, t1 - t0);
    }
    if (sortScheduledAfter(stepIndex_))
    {
        reorder();
    }

    // Load balance: checked when the step count passes a multiple of the
    // interval; a new deal takes effect at the next rebuild that is due
    // anyway (the same steps as a serial run's: the same sums)
    if (decomp_)
    {
        const label every = decomp_->balanceInterval();
        if (stepIndex_/every != stepBefore/every)
        {
            decomp_->balance(particles_, (stepIndex_/every)*every);
        }
    }

    // A run restarted from this time starts with new neighbour lists and
    // rates evaluated at the written state: so does this run, and the two
    // stay bitwise equal (the summation order follows the lists)
    if (time().writeTime())
    {
        neighbours_->invalidate();
        ratesCurrent_ = false;
    }
}


void Foam::sphCloud::report(Ostream& os) const
{
    sphCloudSurvey s
    (
        particles_, params_.rho0, maxDensityVariation_, domain_, params_.g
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


bool Foam::sphCloud::samplesAt(const point& p) const
{
    return !decomp_ || decomp_->owns(p);
}


void Foam::sphCloud::requireMeshHalo()
{
    if (decomp_ && decomp_->requireMeshHalo(mesh_))
    {
        // Called at a write, after which the lists are rebuilt anyway: at
        // the same positions, so the same lists and sums as without it
        rebuild();
    }
}
