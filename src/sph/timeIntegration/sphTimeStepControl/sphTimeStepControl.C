/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphTimeStepControl.H"
#include "sphCheck.H"
#include "PstreamReduceOps.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphTimeStepControl::sphTimeStepControl(const dictionary& dict)
:
    uMaxAll_(0),
    aMaxAll_(0),
    lastDt_(0),
    stepLimit_(0),
    maxMachRun_(0)
{
    const dictionary& ts = dict.optionalSubDict("timeStep");
    acousticCoeff_ = sphCheck::inRange<scalar>(ts, "acousticCoeff", 1e-3, 1, 0.25);
    forceCoeff_ = sphCheck::inRange<scalar>(ts, "forceCoeff", 1e-3, 1, 0.25);
    viscousCoeff_ = sphCheck::inRange<scalar>(ts, "viscousCoeff", 1e-3, 1, 0.125);
    advectionCoeff_ =
        sphCheck::inRange<scalar>(ts, "advectionCoeff", 0, 1, 0);
    maxAcousticSubSteps_ =
        sphCheck::inRange<label>(ts, "maxAcousticSubSteps", 1, 100000, 1000);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::Pair<Foam::scalar> Foam::sphTimeStepControl::limits
(
    const sphParticles& P,
    const sphRates& R,
    const equationOfState& eos,
    const scalar nu,
    const sphParameters& params
)
{
    // One sweep for both limits, over the owned particles; the inputs of
    // dt are reduced, not dt, so that every processor computes the serial
    // run's dt
    const label n = P.nOwned();
    const UList<label>& kind = P.kind;
    scalar rhoMax = 0, f2Max = 0, u2Max = 0, u2All = 0;
    #pragma omp parallel for schedule(static) \
        reduction(max: rhoMax, f2Max, u2Max, u2All)
    for (label i = 0; i < n; ++i)
    {
        const scalar u2 = magSqr(P.U[i]);
        u2All = max(u2All, u2);
        if (kind[i] == sphParticles::FLUID)
        {
            rhoMax = max(rhoMax, P.rho[i]);
            f2Max = max(f2Max, magSqr(R.dUdt[i]));
            u2Max = max(u2Max, u2);
        }
    }
    // One reduction of the four maxima (a maximum is exact in any order)
    typedef FixedList<scalar, 4> maxima;
    maxima m({rhoMax, f2Max, u2Max, u2All});
    reduce
    (
        m,
        [](maxima a, const maxima& b)
        {
            forAll(a, k) { a[k] = max(a[k], b[k]); }
            return a;
        }
    );
    rhoMax = m[0];
    f2Max = m[1];
    u2Max = m[2];
    uMaxAll_ = Foam::sqrt(m[3]);
    aMaxAll_ = Foam::sqrt(f2Max);

    maxMachRun_ = max(maxMachRun_, Foam::sqrt(u2Max)/params.c0);

    const scalar h = params.h;
    scalar dt = acousticCoeff_*h/eos.c(rhoMax);
    if (f2Max > 0)
    {
        dt = min(dt, forceCoeff_*Foam::sqrt(h/Foam::sqrt(f2Max)));
    }
    if (nu > 0)
    {
        dt = min(dt, viscousCoeff_*h*h/nu);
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


// ************************************************************************* //
