/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphDivergenceCheck.H"
#include "sphCloud.H"
#include "sphCheck.H"
#include "Time.H"
#include "vector2D.H"
#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphDivergenceCheck::sphDivergenceCheck(const dictionary& dict)
:
    maxDensityVariation_
    (
        sphCheck::inRange<scalar>(dict, "maxDensityVariation", 1e-3, 10, 0.3)
    ),
    maxMach_(sphCheck::inRange<scalar>(dict, "maxMach", 0.1, 10, 1))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphDivergenceCheck::setDomain
(
    const fvMesh& mesh,
    const dictionary& dict,
    const vector& g,
    const scalar dx
)
{
    domain_ = sphCloudSurvey::domain
    (
        mesh.boundaryMesh(),
        dict.found("walls")
      ? dict.subDict("walls").get<wordList>("patches") : wordList(),
        g, dict.getOrDefault<bool>("openTop", true), dx/4
    );
}


Foam::string Foam::sphDivergenceCheck::likelyCause
(
    const sphCloud& cloud,
    const word& failure,
    const sphCloudSurvey& s
) const
{
    OStringStream os;
    const sphParameters& params = cloud.parameters();
    const sphTimeStepControl& steps = cloud.timeStepControl();
    const label nSteps = cloud.counters().nSteps();
    const scalar c0 = params.c0;
    const scalar mach = max(steps.maxMachRun(), s.maxSpeed/c0);

    if (nSteps == 0)
    {
        os  << "    - the start time's cloud holds it: a field edited or"
            << " damaged, or fluid placed in a wall (check the fluid regions"
            << " and the start time's lagrangian files)" << nl;
        return os.str();
    }
    // Candidates in order of likelihood. A step above its limit, or
    // coefficients above the largest the stability map found stable with
    // every wall model and formulation, come first: an unstable step blows
    // the speeds up too, and the Mach number says nothing then
    bool stepCause = false;
    const scalar lastDt = steps.lastDt();
    const scalar stepLimit = steps.stepLimit();
    if (stepLimit > 0 && lastDt > 1.05*stepLimit)
    {
        os  << "    - the time step " << lastDt << " s is "
            << lastDt/stepLimit << " times the stability limit "
            << stepLimit << " s (acoustic, force and viscous, eq. 10):"
            << " a fixed deltaT (adjustTimeStep no) or a maxDeltaT in"
            << " controlDict overrides it; set adjustTimeStep yes" << nl;
        stepCause = true;
    }
    if (steps.acousticCoeff() > 0.4 || steps.forceCoeff() > 0.4)
    {
        os  << "    - timeStep acousticCoeff " << steps.acousticCoeff()
            << ", forceCoeff " << steps.forceCoeff() << ": above 0.4, the"
            << " largest stable on the dam break with every wall model and"
            << " formulation (doc/stability.md)" << nl;
        stepCause = true;
    }
    bool found = stepCause;
    // An impact at Mach M compresses the water by about M (the water
    // hammer rho0 c0 u): at a density stop the Mach number reached is
    // compared with the stop's limit
    if
    (
        !stepCause
     && (mach > min(0.3, maxDensityVariation_) || failure == "speed limit")
    )
    {
        os  << "    - c0 = " << c0 << " m/s may be too low for this flow: it"
            << " reached Mach " << mach << " (max|U| " << mach*c0
            << " m/s); an impact at Mach M compresses the water by about M,"
            << " and weak compressibility needs M below about 0.1: c0 >= 10"
            << " max|U| (TaitCoeffs c0, or a smaller densityVariation)" << nl;
    }
    if (failure == "leak" && nSteps <= 1)
    {
        os  << "    - it started inside or next to a wall: check the fluid"
            << " regions and the start time's positions" << nl;
        found = true;
    }
    if (failure == "leak")
    {
        const label support =
            label(std::ceil(cloud.kernel().radius()/params.dx - 1e-6));
        if (params.wallLayers < support)
        {
            os  << "    - walls/layers " << params.wallLayers
                << " is thinner than the kernel's support (" << support
                << " layers)" << nl;
            found = true;
        }
    }
    if (!found)
    {
        os  << "    - " << (os.str().empty() ? "" : "or ")
            << "an instability of the scheme at these settings:"
            << " smaller timeStep coefficients, artificial viscosity or"
            << " density diffusion (doc/stability.md maps the stable"
            << " ranges)" << nl;
    }
    return os.str();
}


bool Foam::sphDivergenceCheck::check(const sphCloud& cloud) const
{
    const sphParameters& params = cloud.parameters();
    const sphParticles& P = cloud.particles();
    const label nSteps = cloud.counters().nSteps();
    sphCloudSurvey s
    (
        P, params.rho0, maxDensityVariation_, domain_, params.g
    );
    // Of all processors (the survey is of the owned particles); the third:
    // whether any processor has spray over a wall's top
    vector maxima(s.maxSpeed, s.maxDensityDeviation, s.nOverTheTop);
    reduce(maxima, maxOp<vector>());
    s.maxSpeed = maxima.x();
    s.maxDensityDeviation = maxima.y();
    const bool overTheTop = maxima.z() > 0;

    // The first failure in order of severity, and its particle
    word failure;
    label i = -1;
    OStringStream what;
    if (s.nNonFinite > 0)
    {
        failure = "non-finite value";
        i = s.firstNonFinite;
        what<< s.nNonFinite << " particle(s) with a non-finite";
        const point& x = P.x[i];
        if
        (
            !(std::isfinite(x.x()) && std::isfinite(x.y())
           && std::isfinite(x.z()))
        )
        {
            what<< " position";
        }
        if (!std::isfinite(magSqr(P.U[i]))) what<< " velocity U";
        if (!std::isfinite(P.rho[i])) what<< " density rho";
    }
    else if (s.nOutside > 0)
    {
        failure = "leak";
        i = s.firstOutside;
        what<< s.nOutside << " fluid particle(s) more than "
            << domain_.margin << " (dx/4) outside the mesh (its bounds with"
            << " that margin " << domain_.bounds
            << (domain_.openTop ? ", open above," : "")
            << " or behind one of " << domain_.walls.size()
            << " wall patch(es))"
            << (nSteps == 0 ? ": inside or behind a wall" : ": through a wall");
    }
    else if (s.maxSpeed > maxMach_*params.c0)
    {
        failure = "speed limit";
        i = s.fastest;
        what<< "|U| = " << s.maxSpeed << " m/s, Mach "
            << s.maxSpeed/params.c0 << " (limit maxMach " << maxMach_
            << ")";
    }
    else if (s.maxDensityDeviation > maxDensityVariation_)
    {
        failure = "density limit";
        i = s.worst;
        what<< "|rho/rho0 - 1| = " << s.maxDensityDeviation
            << (P.rho[i] > params.rho0 ? " (compression)" : " (tension)")
            << " (limit maxDensityVariation " << maxDensityVariation_
            << "), " << s.nOverLimit << " fluid particle(s) over it";
    }
    // Collective: the most severe failure of any processor, told by the
    // lowest processor that has it (FatalError on one processor would
    // abort the others mid-exchange)
    const wordList order
    ({"density limit", "speed limit", "leak", "non-finite value"});
    const label severity = i < 0 ? -1 : order.find(failure);
    const label worst = returnReduce(severity, maxOp<label>());
    if (worst < 0) return overTheTop;
    const label teller = returnReduce
    (
        severity == worst ? Pstream::myProcNo() : Pstream::nProcs(),
        minOp<label>()
    );

    const bool atStart = nSteps == 0;
    OStringStream msg;
    if (Pstream::myProcNo() == teller)
    {
        msg
        << (atStart ? "Invalid SPH state" : "SPH run diverged") << " at time "
        << cloud.time().timeName() << " (step " << nSteps << ", dt "
        << cloud.timeStepControl().lastDt()
        << "): " << failure << nl
        << "    " << what.str().c_str() << nl
        << "    particle " << P.origId[i] << " ("
        << sphParticles::kindNames[sphParticles::kindType(P.kind[i])]
        << ") at " << P.x[i] << ": U " << P.U[i] << ", rho " << P.rho[i]
        << ", p " << P.p[i] << nl
        << "    max |rho/rho0 - 1| " << s.maxDensityDeviation
        << ", max|U| " << s.maxSpeed << " m/s, c0 " << params.c0
        << " m/s" << nl
        << "  Likely cause:" << nl << likelyCause(cloud, failure, s).c_str()
        << "    The last written time, " << cloud.lastWriteTime() << ", is kept"
        << (atStart ? "" : ": restart from it after the change") << ".";
    }
    List<string> told(Pstream::nProcs());
    told[Pstream::myProcNo()] = msg.str();
    Pstream::gatherList(told);
    if (Pstream::master())
    {
        FatalErrorInFunction << told[teller].c_str() << exit(FatalError);
    }
    // The master's FatalError ends the run (MPI_Abort): wait for it
    label never = 0;
    Pstream::scatter(never);
    return false;
}


// ************************************************************************* //
