/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphSampling.H"
#include "sphCheck.H"
#include "kernelFit.H"

const Foam::Enum<Foam::sphSampling::interpolationType>
Foam::sphSampling::interpolationNames
({
    { interpolationType::MOMENTUM, "momentum" },
    { interpolationType::SHEPARD, "shepard" },
    { interpolationType::LINEAR, "linear" },
    { interpolationType::WALL, "wallParticles" },
});


namespace
{
    Foam::boundBox searchBounds(const Foam::sphCloud& c)
    {
        using namespace Foam;
        const fvMesh& mesh = refCast<const fvMesh>(c.db());
        // Of all processors: the serial run's lattice, the same sums
        boundBox bb(mesh.points(), true);
        bb.add(boundBox(c.particles().x, true));
        bb.inflate(1e-6);
        return bb;
    }
}


Foam::sphSampling::sphSampling(const sphCloud& cloud)
:
    cloud_(cloud),
    search_
    (
        searchBounds(cloud),
        cloud.kernel().radius(),
        refCast<const fvMesh>(cloud.db()).solutionD()
    ),
    empty_
    (
        refCast<const fvMesh>(cloud.db()).solutionD(),
        refCast<const fvMesh>(cloud.db()).bounds()
    ),
    solutionD_(refCast<const fvMesh>(cloud.db()).solutionD())
{
    search_.buildSorted(cloud.particles().x, cloud.particles().origId);
}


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


Foam::scalar Foam::sphSampling::fromOwner(const scalar v) const
{
    // The owner of the point's bin evaluates it (its ghosts hold every
    // particle within reach), the others add 0: exact, and every
    // processor gets the serial value. Collective.
    return Pstream::parRun() ? returnReduce(v, sumOp<scalar>()) : v;
}


Foam::scalar Foam::sphSampling::fluidFraction(const point& x0) const
{
    const point x(onPlane(x0));
    if (!cloud_.samplesAt(x)) return fromOwner(0);
    const sphParticles& P = cloud_.particles();
    const sphKernel& W = cloud_.kernel();
    scalar phi = 0;
    search_.forEachNear
    (
        x, P.x,
        [&](const label b, const vector&, const scalar r2)
        {
            if (P.kind[b] == sphParticles::FLUID)
            {
                phi += P.m[b]/P.rho[b]*W.W(Foam::sqrt(r2));
            }
        }
    );
    return fromOwner(phi);
}


Foam::scalar Foam::sphSampling::wetFraction(const point& x0) const
{
    const point x(onPlane(x0));
    if (!cloud_.samplesAt(x)) return fromOwner(0);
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
    return fromOwner(wallCorrected(Sf, Sw));
}


Foam::scalar Foam::sphSampling::level
(
    const point& start,
    const vector& dir,
    const scalar length,
    const scalar ds,
    const vector& across,
    const scalar width
) const
{
    // The wettest of nBand points spread evenly across the band: a layer
    // held off the line by a gap (the dynamic walls' stand-off) still
    // counts, a layer thinner than about one particle row does not
    const label nBand = width > 0 ? max(label(width/ds + 0.5), 1) : 1;
    auto wet = [&](const point& x)
    {
        if (width <= 0) return wetFraction(x);
        scalar most = 0;
        for (label j = 0; j < nBand; ++j)
        {
            most = max(most, wetFraction(x + ((j + 0.5)*width/nBand)*across));
        }
        return most;
    };

    // From the first wet sample (a layer held off the bed by the wall
    // model's stand-off starts above the line's start) to the first fall
    // through 1/2 after it
    const label n = max(label(length/ds), 1);
    scalar below = wet(start);
    label k = 1;
    while (below < 0.5 && k <= n)
    {
        below = wet(start + min(k*ds, length)*dir);
        ++k;
    }
    if (below < 0.5)
    {
        return 0;
    }
    for (; k <= n; ++k)
    {
        const scalar s = min(k*ds, length);
        const scalar phi = wet(start + s*dir);
        if (phi < 0.5)
        {
            const scalar s0 = (k - 1)*ds;
            return s0 + (below - 0.5)/max(below - phi, SMALL)*(s - s0);
        }
        below = phi;
    }
    return length;
}


Foam::scalar Foam::sphSampling::pressure
(
    const point& x,
    const interpolationType type
) const
{
    return pressure(x, x, type);
}


Foam::scalar Foam::sphSampling::pressure
(
    const point& at0,
    const point& x0,
    const interpolationType type
) const
{
    const point at(onPlane(at0)), x(onPlane(x0));
    if (!cloud_.samplesAt(x)) return fromOwner(0);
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
    return fromOwner(c0*swp + (c & swrp));
}


Foam::scalar Foam::sphSampling::wallPressure
(
    const point& xw,
    const vector& n,
    const scalar offset,
    const interpolationType type,
    const vector& aw
) const
{
    if (type == WALL)
    {
        return wallParticlePressure(xw, aw);
    }
    const point xs = onPlane(xw - offset*n);
    if (type != MOMENTUM)
    {
        return pressure(xw, xs, type);
    }
    if (!cloud_.samplesAt(xs)) return fromOwner(0);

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
            swp += w*(eos.p(P.rho[b]) + P.rho[b]*(ga & (onPlane(xw) - P.x[b])));
        }
    );
    return fromOwner(sw > 0 ? swp/sw : 0);
}


Foam::scalar Foam::sphSampling::wallParticlePressure
(
    const point& xw0,
    const vector& aw
) const
{
    // The wall particles' own pressures (Adami: extrapolated from the
    // fluid), each carried to the wall point through the wall model's
    // hydrostatic balance, Shepard-averaged over a support centred on it
    const point xw(onPlane(xw0));
    if (!cloud_.samplesAt(xw)) return fromOwner(0);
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
    return fromOwner(wet && sw > 0 ? swp/sw : 0);
}
