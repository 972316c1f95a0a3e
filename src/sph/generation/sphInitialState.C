/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphInitialState.H"
#include "sphCloud.H"
#include "particleGenerator.H"
#include "sphCheck.H"
#include "Time.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::sphInitialState::generate(const fvMesh& mesh)
{
    const dictionary& dict = cloud_.dict_;
    sphParticles& P = cloud_.particles_;
    const sphParameters& params = cloud_.params_;

    Info<< "sphCloud " << cloud_.name() << ": generating particles at spacing "
        << params.dx << endl;

    particleGenerator gen(mesh, params.dx);

    if (!dict.found("fluid"))
    {
        FatalIOErrorInFunction(dict)
            << "Missing sub-dictionary 'fluid' in " << dict.name() << nl
            << "    e.g. fluid { source setFieldsDict; }  (sources:"
            << " setFieldsDict regions alpha)" << exit(FatalIOError);
    }
    const Pair<scalar> n
    (
        gen.estimate
        (
            dict.subDict("fluid"), dict.findDict("walls"), params.wallLayers
        )
    );
    cloud_.checkMemory(n.first(), n.second());

    // Unit density, so mass = volume, until the equation of state gives rho0
    gen.fluid(dict.subDict("fluid"), 1, P);
    if (dict.found("walls"))
    {
        gen.walls(dict.subDict("walls"), params.wallLayers, 1, P);
    }
    forAll(P.origId, i)
    {
        P.origId[i] = i;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphInitialState::sphInitialState(sphCloud& cloud)
:
    cloud_(cloud),
    restart_(false)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::sphInitialState::readOrGenerate()
{
    restart_ =
        Pstream::parRun() ? readOrGenerateParallel() : cloud_.readParticles();
    if (!restart_ && !Pstream::parRun())
    {
        generate(cloud_.mesh_);
    }

    if (cloud_.nParticlesGlobal(sphParticles::FLUID) == 0)
    {
        FatalIOErrorInFunction(cloud_.dict_)
            << "No fluid particles in cloud " << cloud_.name() << " at time "
            << cloud_.time().timeName() << ": check 'fluid' in "
            << cloud_.dict_.name() << exit(FatalIOError);
    }
    return restart_;
}


void Foam::sphInitialState::setFluidHeight()
{
    sphParameters& params = cloud_.params_;
    if (!(restart_ && params.fluidHeight > 0))
    {
        params.fluidHeight = particleGenerator::fluidHeight
        (
            cloud_.particles_, cloud_.g_, params.dx
        );
    }
}


void Foam::sphInitialState::scaleToDensity()
{
    if (!restart_)
    {
        sphParticles& P = cloud_.particles_;
        const scalar rho0 = cloud_.params_.rho0;
        for (scalar& m : P.m) m *= rho0;
        P.rho = rho0;
    }
}


void Foam::sphInitialState::hydrostatic
(
    const vector& g,
    const equationOfState& eos
)
{
    if (!restart_)
    {
        // initialMasses consistent: m = rho V on the hydrostatic density
        // (doc/validation.md, still tank); uniform (the default): m = rho0 V,
        // which freezes the start's compression in as an excess pressure
        // but keeps the default set stable at low c0 (stabilityMapQuick)
        const bool consistent =
            sphCheck::oneOf
            (
                cloud_.dict_, "initialMasses", {"uniform", "consistent"},
                "uniform"
            ) == "consistent";
        const sphParameters& params = cloud_.params_;
        particleGenerator::hydrostatic
        (
            cloud_.particles_, g, params.dx, params.wallLayers, eos,
            consistent
        );
    }
}


// ************************************************************************* //
