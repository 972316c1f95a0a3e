/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphMeshInterpolations::MLS

Description
    First-order moving least squares (Dilts 1999; Colagrossi & Landrini
    2003): per point the weighted least-squares fit f_b = a0 + a . r_b,
    r_b = (x_b - x)/h, with weights V_b W, whose value a0 is the
    interpolant. Its coefficients are the first column of the inverse of
    the moment matrix

        M = sum_b V_b W [1 r_b]^T [1 r_b]   (3x3 in 2D, 4x4 in 3D)

    solved with Eigen. Reproduces linear fields exactly wherever M is
    regular, also next to walls and free surfaces where Shepard is first
    order. Where M is ill conditioned (few or collinear neighbours: spray,
    the edge of the support) its reciprocal condition number, the ratio of
    the smallest to the largest eigenvalue, falls below minRcond and the
    point falls back to Shepard.

Usage
    \verbatim
        method      MLS;
        MLSCoeffs   { minRcond 1e-3; }     // 1e-12 to 1, default 1e-3
    \endverbatim

SourceFiles
    MLS.C

\*---------------------------------------------------------------------------*/

#ifndef sphMeshInterpolations_MLS_H
#define sphMeshInterpolations_MLS_H

#include "sphMeshInterpolation.H"

namespace Foam
{
namespace sphMeshInterpolations
{

class MLS
:
    public sphMeshInterpolation
{
    scalar minRcond_;

protected:

    virtual void coefficients
    (
        const scalar S,
        const vector& m,
        const symmTensor& Q,
        scalar& c0,
        vector& c,
        bool& fallback
    ) const;

public:

    TypeName("MLS");

    MLS(const word& type, const dictionary& dict);
};

} // End namespace sphMeshInterpolations
} // End namespace Foam

#endif
