/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "kernelFit.H"
#include "tensor.H"

#include <Eigen/Dense>

void Foam::sphKernelFit::shepard(const scalar S, scalar& c0, vector& c)
{
    c0 = S > VSMALL ? 1/S : 0;
    c = Zero;
}


bool Foam::sphKernelFit::linear
(
    const scalar S,
    const vector& m,
    const symmTensor& Q,
    const vector& y,
    const Vector<label>& solutionD,
    const scalar minRcond,
    scalar& c0,
    vector& c
)
{
    shepard(S, c0, c);
    if (S <= VSMALL) return false;

    // Solved directions only: the empty one has zero moments
    label dirs[3];
    label nD = 0;
    for (direction d = 0; d < 3; ++d)
    {
        if (solutionD[d] > 0) dirs[nD++] = d;
    }

    typedef Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 4, 4> Mat;
    typedef Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 4, 1> Vec;
    const label n = nD + 1;
    const tensor Qf(Q);
    Mat M(n, n);
    M(0, 0) = S;
    for (label a = 0; a < nD; ++a)
    {
        M(0, a + 1) = M(a + 1, 0) = m[dirs[a]];
        for (label b = 0; b < nD; ++b)
        {
            M(a + 1, b + 1) = Qf[3*dirs[a] + dirs[b]];
        }
    }

    const Eigen::SelfAdjointEigenSolver<Mat> eig(M, Eigen::EigenvaluesOnly);
    const Vec& lambda = eig.eigenvalues();
    if (!(lambda(0) > minRcond*lambda(n - 1)))
    {
        return false;
    }

    // M is symmetric: [1 y] M^-1 = (M^-1 [1 y]^T)^T
    Vec e(n);
    e(0) = 1;
    for (label a = 0; a < nD; ++a) e(a + 1) = y[dirs[a]];
    const Vec col = M.ldlt().solve(e);
    c0 = col(0);
    for (label a = 0; a < nD; ++a)
    {
        c[dirs[a]] = col(a + 1);
    }
    return true;
}
