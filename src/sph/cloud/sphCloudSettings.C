/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    The settings of sphCloud: its name, the resolution and the kernel,
    gravity, the equation of state, the wall motion and frame, the
    run-time selected models (KinematicCloud::setModels), and the log line
    that sums them up.

\*---------------------------------------------------------------------------*/

#include "sphCloud.H"
#include "sphCheck.H"
#include "uniformDimensionedFields.H"
#include "Time.H"
#include "IFstream.H"
#include <cmath>

// * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * * //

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

Foam::autoPtr<Foam::sphKernel> Foam::sphCloud::readResolution()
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
    autoPtr<sphKernel> kernel
    (
        sphKernel::New(kernelName, params_.h, params_.nDim, dict_)
    );
    if (!(kernel->W(0) > 0))
    {
        FatalIOErrorInFunction(dict_)
            << "kernel " << kernelName << " is not defined in "
            << params_.nDim << "D" << exit(FatalIOError);
    }

    // By default as many layers as the support is deep: a fluid particle
    // on the wall face then has a full kernel of wall particles, and no
    // layer lies beyond every fluid particle's reach
    const label supportLayers =
        min(label(std::ceil(kernel->radius()/params_.dx - 1e-6)), label(10));
    params_.wallLayers =
        dict_.found("walls")
      ? sphCheck::inRange<label>
        (
            dict_.subDict("walls"), "layers", 1, 10, supportLayers
        )
      : 0;
    return kernel;
}


Foam::vector Foam::sphCloud::readGravity()
{
    IOobject gIO
    (
        "g", mesh_.time().constant(), mesh_,
        IOobject::MUST_READ, IOobject::NO_WRITE, false
    );
    if (gIO.typeHeaderOk<uniformDimensionedVectorField>(true))
    {
        params_.g = uniformDimensionedVectorField(gIO).value();
    }
    return params_.g;
}


void Foam::sphCloud::setEquationOfState()
{
    // The equation of state reads g and the fluid height and gives rho0
    // and c0: the parameters are complete before any pair-loop model
    eos_ = equationOfState::New(dict_, params_);
    params_.rho0 = eos_->rho0();
    params_.c0 = eos_->c0();
    params_.eosExponent = eos_->exponent();
}


void Foam::sphCloud::setMotion(const bool restart)
{
    motion_ = wallMotion::New(mesh_, dict_);
    frame_ = frameAcceleration::New(dict_);
    if (frame_)
    {
        g_ = frame_->gravity(params_.g, time().value());
    }
    check_.setDomain(mesh_, dict_, params_.g, params_.dx);
    if (motion_)
    {
        motion_->initialise(particles_, time().value(), !restart);
    }
}


void Foam::sphCloud::setModels()
{
    const bool haveWalls =
        nParticlesGlobal(sphParticles::FLUID) < nParticlesGlobal();
    boundary_ = wallBoundary::New(dict_, mesh_, params_, *kernel_);
    densityReinit_ =
        densityReinitialisation::New(dict_, *kernel_, params_.rho0);
    shifting_ = particleShifting::New(dict_, params_, *kernel_);
    interaction_ =
        sphInteraction::New(dict_, params_, kernel_->type(), haveWalls);
    eos_->checkViscousBound(interaction_->nu(), params_.fluidHeight);
    integrator_ = sphTimeIntegration::New(dict_);
}


void Foam::sphCloud::writeSettings() const
{
    Info<< "sphCloud " << name() << ": " << nParticlesGlobal()
        << " particles (" << nParticlesGlobal(sphParticles::FLUID)
        << " fluid, " << nParticlesGlobal(sphParticles::WALL) << " wall, "
        << nParticlesGlobal(sphParticles::MOVING_WALL) << " moving wall), "
        << params_.nDim << "D, dx " << params_.dx << ", h " << params_.h
        << ", kernel " << kernel_->type() << ", c0 " << params_.c0
        << ", " << bytesPerParticle() << " bytes/particle" << nl;
    sphRunCounters::writeProcesses(name());
}


// ************************************************************************* //
