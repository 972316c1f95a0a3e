/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphSampling.H"
#include "sphCheck.H"
#include "kernelFit.H"
#include "sphParallel.H"

const Foam::Enum<Foam::sphSampling::interpolationType>
Foam::sphSampling::interpolationNames
({
    { interpolationType::MOMENTUM, "momentum" },
    { interpolationType::SHEPARD, "shepard" },
    { interpolationType::LINEAR, "linear" },
    { interpolationType::WALL, "wallParticles" },
});


Foam::sphSampling::sphSampling(const sphCloud& cloud)
:
    cloud_(cloud),
    search_(cloud.sampleSearch()),
    empty_
    (
        refCast<const fvMesh>(cloud.db()).solutionD(),
        refCast<const fvMesh>(cloud.db()).bounds()
    ),
    solutionD_(refCast<const fvMesh>(cloud.db()).solutionD())
{}


Foam::sphSampling::interpolationType Foam::sphSampling::readInterpolation
(
    const dictionary& dict
)
{
    return interpolationNames
    [
        sphCheck::oneOf
        (
            dict, "interpolation", interpolationNames.sortedToc(), "momentum"
        )
    ];
}


Foam::scalar Foam::sphSampling::supportOffset(const scalar offsetInH) const
{
    const sphKernel& W = cloud_.kernel();
    return offsetInH < 0 ? W.radius() : offsetInH*W.h();
}


void Foam::sphSampling::patchMotion
(
    const label patchi,
    const scalar t,
    vector& shift,
    vector& aw
) const
{
    const wallMotion* motion = cloud_.motion();
    const label m = motion ? motion->motionIndex(patchi) : -1;
    shift = m >= 0 ? motion->displacement(m) : Zero;
    aw = m >= 0 ? motion->acceleration(m, t) : vector(Zero);
}


// * * * * * * * * * * * * * * * * The batch * * * * * * * * * * * * * * * //

Foam::label Foam::sphSampling::append(const bool held, const scalar v)
{
    values_.append(held ? v : 0);
    held_.append(held);
    return values_.size() - 1;
}


Foam::label Foam::sphSampling::perProcessor(const scalar v)
{
    const label first = values_.size();
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        append(proci == Pstream::myProcNo(), v);
    }
    return first;
}


void Foam::sphSampling::share()
{
    // The owner of a point's bin evaluated it (its ghosts hold every
    // particle within reach), no other: every processor gets the serial
    // value. Collective.
    sphParallel::fromLowest(held_, values_);
    held_ = true;
}


// * * * * * * * * * * * * * Local evaluations * * * * * * * * * * * * * * //

bool Foam::sphSampling::wetFraction(const point& x, scalar& v) const
{
    if (!cloud_.samplesAt(x)) return false;
    const sphParticles& P = cloud_.particles();
    const sphKernel& W = cloud_.kernel();
    scalar Sf = 0, Sw = 0;
    search_.forEachNear
    (
        x, P.x,
        [&](const label b, const vector&, const scalar r2)
        {
            const scalar VW = P.m[b]/P.rho[b]*W.W(Foam::sqrt(r2));
            (P.kind[b] == sphParticles::FLUID ? Sf : Sw) += VW;
        }
    );
    v = wallCorrected(Sf, Sw);
    return true;
}


bool Foam::sphSampling::pressure
(
    const point& at,
    const point& x,
    const interpolationType type,
    scalar& v
) const
{
    if (!cloud_.samplesAt(x)) return false;
    const sphParticles& P = cloud_.particles();
    const sphKernel& W = cloud_.kernel();
    const equationOfState& eos = cloud_.eos();

    // Moment sums about x (r = (x_b - x)/h) and the pressure sums
    const scalar h = W.h();
    scalar S = 0, swp = 0;
    vector m = Zero, swrp = Zero;
    symmTensor Q = Zero;
    search_.forEachNear
    (
        x, P.x,
        [&](const label b, const vector& rxb, const scalar r2)
        {
            if (P.kind[b] != sphParticles::FLUID) return;
            const scalar w = P.m[b]/P.rho[b]*W.W(Foam::sqrt(r2));
            const scalar pb = eos.p(P.rho[b]);
            const vector r = -rxb/h;
            S += w;
            swp += w*pb;
            m += w*r;
            swrp += (w*pb)*r;
            Q += w*sqr(r);
        }
    );

    scalar c0;
    vector c;
    if (type != LINEAR)
    {
        sphKernelFit::shepard(S, c0, c);
    }
    else
    {
        sphKernelFit::linear
        (
            S, m, Q, (at - x)/h, solutionD_, 1e-3, c0, c
        );
    }
    v = c0*swp + (c & swrp);
    return true;
}


bool Foam::sphSampling::momentumPressure
(
    const point& xw,
    const point& xs,
    const vector& aw,
    scalar& v
) const
{
    if (!cloud_.samplesAt(xs)) return false;

    // Each particle's pressure carried to the wall point by the momentum
    // balance normal to the wall, dp = rho (g - a_w).(x_w - x_b)
    const sphParticles& P = cloud_.particles();
    const sphKernel& W = cloud_.kernel();
    const equationOfState& eos = cloud_.eos();
    const vector ga = cloud_.gravity() - aw;
    scalar sw = 0, swp = 0;
    search_.forEachNear
    (
        xs, P.x,
        [&](const label b, const vector&, const scalar r2)
        {
            if (P.kind[b] != sphParticles::FLUID) return;
            const scalar w = P.m[b]/P.rho[b]*W.W(Foam::sqrt(r2));
            sw += w;
            swp += w*(eos.p(P.rho[b]) + P.rho[b]*(ga & (xw - P.x[b])));
        }
    );
    v = sw > 0 ? swp/sw : 0;
    return true;
}


bool Foam::sphSampling::wallParticlePressure
(
    const point& xw,
    const vector& aw,
    scalar& v
) const
{
    // The wall particles' own pressures (Adami: extrapolated from the
    // fluid), each carried to the wall point through the wall model's
    // hydrostatic balance, Shepard-averaged over a support centred on it
    if (!cloud_.samplesAt(xw)) return false;
    const sphParticles& P = cloud_.particles();
    const sphKernel& W = cloud_.kernel();
    const vector ga = cloud_.gravity() - aw;
    scalar sw = 0, swp = 0;
    bool wet = false;
    search_.forEachNear
    (
        xw, P.x,
        [&](const label b, const vector&, const scalar r2)
        {
            if (P.kind[b] == sphParticles::FLUID)
            {
                wet = true;
                return;
            }
            const scalar w = W.W(Foam::sqrt(r2));
            sw += w;
            swp += w*(P.p[b] + P.rho[b]*(ga & (xw - P.x[b])));
        }
    );
    v = wet && sw > 0 ? swp/sw : 0;
    return true;
}


// * * * * * * * * * * * * * * Batched queries * * * * * * * * * * * * * * //

Foam::label Foam::sphSampling::wetFraction(const line& l)
{
    // The wettest of nBand points spread evenly across the band: a layer
    // held off the line by a gap (the dynamic walls' stand-off) still
    // counts, a layer thinner than about one particle row does not
    const label n = l.nSteps(), nBand = l.nBand();
    const label first = values_.size();
    for (label k = 0; k <= n; ++k)
    {
        const point x
        (
            k == 0 ? l.start : l.start + min(k*l.ds, l.length)*l.dir
        );
        for (label j = 0; j < nBand; ++j)
        {
            const point xj
            (
                l.width > 0 ? x + ((j + 0.5)*l.width/nBand)*l.across : x
            );
            scalar v = 0;
            const bool held = wetFraction(onPlane(xj), v);
            append(held, v);
        }
    }
    return first;
}


Foam::label Foam::sphSampling::wallPressure
(
    const UList<point>& xw,
    const vector& n,
    const scalar offset,
    const interpolationType type,
    const vector& aw
)
{
    const label first = values_.size();
    for (const point& x : xw)
    {
        scalar v = 0;
        bool held = false;
        if (type == WALL)
        {
            held = wallParticlePressure(onPlane(x), aw, v);
        }
        else
        {
            const point xs = onPlane(x - offset*n);
            held =
                type == MOMENTUM
              ? momentumPressure(onPlane(x), xs, aw, v)
              : pressure(onPlane(x), xs, type, v);
        }
        append(held, v);
    }
    return first;
}


Foam::scalar Foam::sphSampling::level(const line& l, const label first) const
{
    const label n = l.nSteps(), nBand = l.nBand();
    auto wet = [&](const label k)
    {
        const label i = first + k*nBand;
        if (l.width <= 0) return values_[i];
        scalar most = 0;
        for (label j = 0; j < nBand; ++j)
        {
            most = max(most, values_[i + j]);
        }
        return most;
    };

    // From the first wet sample (a layer held off the bed by the wall
    // model's stand-off starts above the line's start) to the first fall
    // through 1/2 after it
    scalar below = wet(0);
    label k = 1;
    while (below < 0.5 && k <= n)
    {
        below = wet(k);
        ++k;
    }
    if (below < 0.5)
    {
        return 0;
    }
    for (; k <= n; ++k)
    {
        const scalar s = min(k*l.ds, l.length);
        const scalar phi = wet(k);
        if (phi < 0.5)
        {
            const scalar s0 = (k - 1)*l.ds;
            return s0 + (below - 0.5)/max(below - phi, SMALL)*(s - s0);
        }
        below = phi;
    }
    return l.length;
}


// ************************************************************************* //
