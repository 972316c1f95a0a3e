/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
Application
    Test-deltaSPH

Description
    delta-SPH's hydrostatic correction on a still column (fluid only, 2D,
    8 x 40 particles, dx = 0.01 m, depth 0.4 m, c0 = 20 m/s: 1 % density
    rise at the bottom, as in the tutorials). The density is the exact
    hydrostatic one of the equation of state, dp = rho g dz:
        Tait (gamma 7)  rho^(gamma-1) = rho0^(gamma-1) (1 + (gamma-1) g d/c0^2)
        linear          rho = rho0 exp(g d/c0^2)
    at depth d, the velocity 0, so continuity gives 0 and every density
    rate is delta-SPH's. With the hydrostatic term the rates must vanish:
    max |drho/dt| below 1e-6 of the rates without it (g = 0 in the
    evaluation: the whole hydrostatic gradient diffused). The linear-EOS
    term of before, rho0 g.(x_b - x_a)/c0^2, leaves (rho/rho0)^(2-gamma) - 1
    of the gradient, some 5e-2 (Tait) and 1e-2 (linear) of those rates at
    the bottom: it is printed for comparison, by hand, per pair.

\*---------------------------------------------------------------------------*/

#include "sphInteraction.H"
#include "neighbourList.H"
#include "sphTest.H"

using namespace Foam;

namespace
{

const scalar dx = 0.01;
const scalar rho0 = 1000;
const scalar c0 = 20;
const vector g(0, -9.81, 0);
const label nx = 8;
const label ny = 40;
const scalar depth = ny*dx;


scalar hydrostaticRho(const scalar d, const scalar gamma)
{
    const scalar y = mag(g)*d/sqr(c0);
    return gamma == 1
        ? rho0*Foam::exp(y)
        : rho0*Foam::pow(1 + (gamma - 1)*y, 1/(gamma - 1));
}


sphParticles column(const scalar gamma)
{
    sphParticles P;
    const scalar m = rho0*dx*dx;
    for (label j = 0; j < ny; ++j)
    {
        for (label i = 0; i < nx; ++i)
        {
            const scalar y = (j + 0.5)*dx;
            P.append
            (
                point((i + 0.5)*dx, y, 0), vector::zero,
                hydrostaticRho(depth - y, gamma), m, sphParticles::FLUID, -1
            );
        }
    }
    const scalar B = rho0*sqr(c0)/gamma;
    forAll(P.origId, i)
    {
        P.origId[i] = i;
        P.p[i] = B*(Foam::pow(P.rho[i]/rho0, gamma) - 1);
    }
    return P;
}


scalarField drho(const sphParticles& P, const scalar gamma, const vector& gEval)
{
    dictionary d;
    d.add("formulation", "weaklyCompressible");
    d.add("viscosity", "none");
    dictionary xs; xs.add("epsilon", 0); d.add("XSPH", xs);
    d.add("wallForce", "none");
    d.add("densityDiffusion", "deltaSPH");
    dictionary dd; dd.add("delta", 0.1); d.add("deltaSPHCoeffs", dd);

    sphParameters p;
    p.dx = dx;
    p.h = 1.3*dx;
    p.nDim = 2;
    p.rho0 = rho0;
    p.c0 = c0;
    p.g = g;
    p.fluidHeight = depth;
    p.eosExponent = gamma;
    autoPtr<sphInteraction> I
    (
        sphInteraction::New(d, p, "cubicSpline", false)
    );

    boundBox bb(P.x, false);
    bb.inflate(0.1);
    neighbourList nbrs(bb, I->radius(), 0.1*I->radius(), Vector<label>(1, 1, 0));
    nbrs.build(P);
    sphRates R;
    R.setSize(P.size());
    I->rates(P, nbrs, gEval, P.U, true, R);
    return scalarField(R.drhodt);
}


// Largest pair residual of the former rhoH = rho0 g.(x_b - x_a)/c0^2 and of
// this one, (kappa_a + kappa_b)/2 g.(x_b - x_a), relative to the density
// difference of the pair, over vertical neighbours a dx apart
void pairResiduals(const scalar gamma, scalar& former, scalar& now)
{
    former = 0;
    now = 0;
    const scalar kappa0 = rho0/sqr(c0);
    for (label j = 0; j + 1 < ny; ++j)
    {
        const scalar ya = (j + 0.5)*dx, yb = ya + dx;
        const scalar ra = hydrostaticRho(depth - ya, gamma);
        const scalar rb = hydrostaticRho(depth - yb, gamma);
        const scalar gDx = g.y()*dx;
        const scalar ka = kappa0*Foam::pow(ra/rho0, 2 - gamma);
        const scalar kb = kappa0*Foam::pow(rb/rho0, 2 - gamma);
        former = max(former, mag(rb - ra - kappa0*gDx)/mag(rb - ra));
        now = max(now, mag(rb - ra - 0.5*(ka + kb)*gDx)/mag(rb - ra));
    }
}

} // End anonymous namespace


int main()
{
    for (const scalar gamma : {7.0, 1.0})
    {
        const sphParticles P(column(gamma));
        const scalarField withH(drho(P, gamma, g));
        const scalarField without(drho(P, gamma, vector::zero));
        const scalar ratio = max(mag(withH))/max(mag(without));
        scalar former = 0, now = 0;
        pairResiduals(gamma, former, now);
        Info<< "gamma " << gamma << ": max |drho/dt| " << max(mag(withH))
            << " with the hydrostatic term, " << max(mag(without))
            << " without (ratio " << ratio << "); pair residual "
            << now << " (the former linear term " << former << ')' << endl;
        SPH_CHECK(max(mag(without)) > 1e-3);
        SPH_CHECK(ratio < 1e-6);
        // The trapezoidal rule's error: (2 - gamma)^2 (g dx/c0^2)^2/12 of
        // the pair's difference, 1.3e-7 for Tait here
        SPH_CHECK(now < 1e-6);
        SPH_CHECK(former > 1e-3);
    }
    return sphTest::summary("Test-deltaSPH");
}
