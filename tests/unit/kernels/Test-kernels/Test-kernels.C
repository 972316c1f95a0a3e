/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
Application
    Test-kernels

Description
    Kernel properties in 2D and 3D for every selectable kernel:
    - radial integral of W = 1 to 1e-6 (composite Simpson, 20000 intervals)
    - lattice sum sum_b V W_ab = 1 to 1e-3 on a fine lattice (dx = h/4)
    - zero sum of the gradient on a uniform lattice, and linear consistency
      sum_b V (x_b - x_a) (x) grad_a W_ab = I, to 1e-2
    - compact support: W = dW/dr = 0 at and beyond the radius
    - gradW matches a central finite difference of W

\*---------------------------------------------------------------------------*/

#include "sphKernel.H"
#include "tensor.H"
#include "point.H"
#include "dictionary.H"
#include "mathematicalConstants.H"
#include "sphTest.H"

using namespace Foam;

scalar radialIntegral(const sphKernel& k, const label nDim)
{
    const label n = 20000;
    const scalar R = k.radius(), dr = R/n;
    const scalar pi = constant::mathematical::pi;
    auto f = [&](scalar r)
    {
        return k.W(r)*(nDim == 2 ? 2*pi*r : 4*pi*r*r);
    };
    scalar s = f(0) + f(R);
    for (label i = 1; i < n; ++i) s += (i % 2 ? 4 : 2)*f(i*dr);
    return s*dr/3;
}


void latticeChecks
(
    const sphKernel& k, const label nDim, const scalar dx,
    const scalar tolW, const scalar tolGrad
)
{
    const label m = label(k.radius()/dx) + 2;
    const scalar V = Foam::pow(dx, nDim);
    scalar sumW = 0;
    vector sumGrad = Zero;
    tensor moment = Zero;
    const point xa(Zero);   // a particle of the lattice
    for (label i = -m; i <= m; ++i)
    for (label j = -m; j <= m; ++j)
    for (label l = (nDim == 3 ? -m : 0); l <= (nDim == 3 ? m : 0); ++l)
    {
        const point xb(i*dx, j*dx, l*dx);
        const vector rab = xa - xb;
        sumW += V*k.W(mag(rab));
        const vector g = k.gradW(rab);
        sumGrad += V*g;
        moment += V*((xb - xa)*g);
    }
    SPH_CHECK_CLOSE(sumW, 1, tolW);
    SPH_CHECK_CLOSE(mag(sumGrad)*k.h(), 0, tolGrad);
    tensor I(tensor::I);
    if (nDim == 2) I.zz() = 0;
    SPH_CHECK_CLOSE(mag(moment - I), 0, tolGrad);
}


int main()
{
    const scalar h = 0.013;
    for (const word name : {"cubicSpline", "wendlandC2", "quinticSpline"})
    {
        for (const label nDim : {2, 3})
        {
            Info<< name << ' ' << nDim << "D" << endl;
            autoPtr<sphKernel> k = sphKernel::New(name, h, nDim, dictionary::null);

            SPH_CHECK_CLOSE(radialIntegral(*k, nDim), 1, 1e-6);
            // Lattice sums on a fine lattice and at the solver's hdx = 1.3
            latticeChecks(*k, nDim, h/4, 1e-3, 1e-2);
            // At hdx = 1.3 the lattice errors are a few percent (Wendland
            // C2 3.7 %), a known property of coarse kernels
            latticeChecks(*k, nDim, h/1.3, 2e-2, 5e-2);

            // Compact support
            const scalar R = k->radius();
            SPH_CHECK(k->W(R*(1 + 1e-12)) == 0 && k->dWdr(R*(1 + 1e-12)) == 0);
            SPH_CHECK(k->W(1.5*R) == 0 && k->dWdr(1.01*R) == 0);
            SPH_CHECK(k->W(0.99*R) > 0);
            SPH_CHECK(k->W(0) > k->W(0.5*h));

            // gradW against finite differences of W
            for (const scalar r : {0.3*h, 0.9*h, 1.4*h, 1.9*h})
            {
                const scalar e = 1e-7*h;
                const scalar fd = (k->W(r + e) - k->W(r - e))/(2*e);
                SPH_CHECK_CLOSE(k->dWdr(r), fd, 1e-6*mag(k->W(0))/h);
                const vector rab(r/Foam::sqrt(2.0), r/Foam::sqrt(2.0), 0);
                SPH_CHECK_CLOSE(mag(k->gradW(rab) - fd*rab/r), 0, 1e-6*mag(k->W(0))/h);
            }
        }
    }
    return sphTest::summary("Test-kernels");
}
