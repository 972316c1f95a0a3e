/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "MLS.H"
#include "sphCheck.H"
#include "addToRunTimeSelectionTable.H"
#include "tensor.H"

#include <Eigen/Dense>

namespace Foam
{
namespace sphMeshInterpolations
{
    defineTypeNameAndDebug(MLS, 0);
    addToRunTimeSelectionTable(sphMeshInterpolation, MLS, dictionary);
}
}


Foam::sphMeshInterpolations::MLS::MLS
(
    const word& type,
    const dictionary& dict
)
:
    sphMeshInterpolation(type, dict),
    minRcond_(sphCheck::inRange<scalar>(coeffs_, "minRcond", 1e-12, 1, 1e-3))
{}


void Foam::sphMeshInterpolations::MLS::coefficients
(
    const scalar S,
    const vector& m,
    const symmTensor& Q,
    scalar& c0,
    vector& c,
    bool& fallback
) const
{
    // Solved directions only: the empty one has zero moments
    label dirs[3];
    label nD = 0;
    for (direction d = 0; d < 3; ++d)
    {
        if (solutionD_[d] > 0) dirs[nD++] = d;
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

    // No fluid in the support: nothing to fit, not a fallback
    fallback = false;
    shepard(S, c0, c);
    if (S <= VSMALL) return;

    const Eigen::SelfAdjointEigenSolver<Mat> eig(M, Eigen::EigenvaluesOnly);
    const Vec& lambda = eig.eigenvalues();
    if (lambda(0) > minRcond_*lambda(n - 1))
    {
        Vec e0 = Vec::Zero(n);
        e0(0) = 1;
        const Vec col = M.ldlt().solve(e0);
        c0 = col(0);
        for (label a = 0; a < nD; ++a)
        {
            c[dirs[a]] = col(a + 1);
        }
    }
    else
    {
        fallback = true;
    }
}
