/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Namespace
    Foam::sphKernelFit

Description
    The corrected kernel sums that every interpolation of particle fields
    shares (the mesh interpolation of sphToMesh and the probes' sphSampling):

        f(x + h y) = sum_b w_b (c0 + c . r_b) f_b,
        w_b = V_b W(|x - x_b|),  r_b = (x_b - x)/h

    from the moment sums S = sum w, m = sum w r, Q = sum w r r of the
    support about x.

    shepard: c0 = 1/S, c = 0 (reproduces constants; y is ignored).
    linear:  first-order moving least squares: the weighted linear fit of
             f about x evaluated at x + h y, (c0, c) = [1 y] M^-1 with the
             moment matrix M = [S m; m Q] over the solved directions. It
             reproduces linear fields; it is refused (false, Shepard's
             coefficients returned) when the smallest eigenvalue of M is
             below minRcond times the largest (too few particles span the
             support).

SourceFiles
    kernelFit.C

\*---------------------------------------------------------------------------*/

#ifndef kernelFit_H
#define kernelFit_H

#include "symmTensor.H"
#include "vector.H"

namespace Foam
{
namespace sphKernelFit
{

//- Shepard's coefficients; zero when the support holds no particle
void shepard(const scalar S, scalar& c0, vector& c);

//- Linear MLS coefficients for the value at x + h y; false (and Shepard's
//  coefficients) where the moment matrix is too ill-conditioned or the
//  support empty. Directions with solutionD < 0 are left out.
bool linear
(
    const scalar S,
    const vector& m,
    const symmTensor& Q,
    const vector& y,
    const Vector<label>& solutionD,
    const scalar minRcond,
    scalar& c0,
    vector& c
);

} // End namespace sphKernelFit
} // End namespace Foam

#endif
