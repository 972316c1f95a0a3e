/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
Application
    Test-kernelFit

Description
    The one Shepard/MLS implementation (sampling/kernelFit) on a jittered
    lattice in 2D and 3D (cubic spline, h = 1.3 dx):
    - Shepard reproduces a constant to 1e-12;
    - linear reproduces a linear field to 1e-10 at the centre and
      extrapolated half a support away (the wall-pressure use), also with
      the support cut by a plane (a free surface or a wall);
    - too few particles (all on one line): the fit is refused and Shepard's
      coefficients come back.

\*---------------------------------------------------------------------------*/

#include "kernelFit.H"
#include "point.H"
#include "sphKernel.H"
#include "dictionary.H"
#include "Random.H"
#include "sphTest.H"

using namespace Foam;

namespace
{
    struct sums
    {
        scalar S = 0, sf = 0;
        vector m = Zero, srf = Zero;
        symmTensor Q = Zero;
    };

    scalar value(const sums& s, const scalar c0, const vector& c)
    {
        return c0*s.sf + (c & s.srf);
    }
}


int main()
{
    const scalar dx = 0.01, h = 1.3*dx;
    Random rnd(7);
    for (const label nDim : {2, 3})
    {
        autoPtr<sphKernel> W(sphKernel::New("cubicSpline", h, nDim, dictionary::null));
        const Vector<label> solutionD(1, 1, nDim == 3 ? 1 : -1);
        const point x(0.001, -0.002, 0);
        const vector grad(3, -2, nDim == 3 ? 1.5 : 0);
        auto f = [&](const point& p) { return 5 + (grad & p); };

        for (const bool cut : {false, true})
        {
            sums s;
            const label n = label(W->radius()/dx) + 2;
            for (label i = -n; i <= n; ++i)
            for (label j = -n; j <= n; ++j)
            for (label k = (nDim == 3 ? -n : 0); k <= (nDim == 3 ? n : 0); ++k)
            {
                point xb(i*dx, j*dx, k*dx);
                xb += 0.2*dx*(rnd.sample01<vector>() - 0.5*vector::one);
                if (nDim == 2) xb.z() = 0;
                if (cut && xb.y() > x.y() + 0.3*dx) continue;  // a surface
                const scalar r = mag(x - xb);
                if (r >= W->radius()) continue;
                const scalar w = Foam::pow(dx, nDim)*W->W(r);
                const vector rb = (xb - x)/h;
                s.S += w;
                s.sf += w*f(xb);
                s.m += w*rb;
                s.srf += (w*f(xb))*rb;
                s.Q += w*sqr(rb);
            }

            scalar c0;
            vector c;
            sphKernelFit::shepard(s.S, c0, c);
            SPH_CHECK_CLOSE(c0*s.S, 1, 1e-12);

            SPH_CHECK(sphKernelFit::linear(s.S, s.m, s.Q, Zero, solutionD, 1e-3, c0, c));
            SPH_CHECK_CLOSE(value(s, c0, c), f(x), 1e-10);

            const vector y(0, -1, 0);     // one h below: extrapolated
            SPH_CHECK(sphKernelFit::linear(s.S, s.m, s.Q, y, solutionD, 1e-3, c0, c));
            SPH_CHECK_CLOSE(value(s, c0, c), f(x + h*y), 1e-10);
        }

        // All particles on one line: refused, Shepard back
        sums line;
        for (label i = -2; i <= 2; ++i)
        {
            const point xb(x.x() + i*dx, x.y(), 0);
            const scalar w = W->W(mag(x - xb));
            const vector rb = (xb - x)/h;
            line.S += w;
            line.m += w*rb;
            line.Q += w*sqr(rb);
        }
        scalar c0;
        vector c;
        SPH_CHECK(!sphKernelFit::linear(line.S, line.m, line.Q, Zero, solutionD, 1e-3, c0, c));
        SPH_CHECK_CLOSE(c0, 1/line.S, 1e-12/line.S);
        SPH_CHECK(mag(c) == 0);
    }
    return sphTest::summary("Test-kernelFit");
}
