/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphKernels::cubicSpline

Description
    Cubic B-spline kernel (Monaghan & Lattanzio 1985), the paper's eq. 6 in
    its correct form: the second branch is (2 - s)^3/4, not (2 - s^3)/4 as
    printed. Support radius 2h.

        w(s) = 1 - 3/2 s^2 + 3/4 s^3     0 <= s < 1
             = 1/4 (2 - s)^3             1 <= s < 2
             = 0                         s >= 2

    W(r) = sigma_d/h^d w(r/h), sigma_1 = 2/3, sigma_2 = 10/(7 pi),
    sigma_3 = 1/pi.

Usage
    In constant/sphProperties:
    \verbatim
        kernel  cubicSpline;
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef sphKernels_cubicSpline_H
#define sphKernels_cubicSpline_H

#include "scalar.H"
#include "label.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace sphKernels
{

struct cubicSpline
{
    static const char* typeName() { return "cubicSpline"; }

    //- Support radius in units of h
    static constexpr scalar support = 2;

    static scalar sigma(const label nDim)
    {
        const scalar pi = constant::mathematical::pi;
        return nDim == 1 ? 2.0/3.0 : nDim == 2 ? 10.0/(7.0*pi) : 1.0/pi;
    }

    // Templates on the arithmetic type (double, or float for single
    // precision pair loops)
    template<class Real>
    static inline Real w(const Real s)
    {
        if (s < 1) return 1 - Real(1.5)*s*s + Real(0.75)*s*s*s;
        if (s < 2) { const Real t = 2 - s; return Real(0.25)*t*t*t; }
        return 0;
    }

    //- dw/ds
    template<class Real>
    static inline Real dw(const Real s)
    {
        if (s < 1) return s*(-3 + Real(2.25)*s);
        if (s < 2) { const Real t = 2 - s; return Real(-0.75)*t*t; }
        return 0;
    }
};

} // End namespace sphKernels
} // End namespace Foam

#endif
