/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphKernels::quinticSpline

Description
    Quintic B-spline kernel (Morris, Fox & Zhu 1997), support radius 3h.

        w(s) = (3-s)^5 - 6 (2-s)^5 + 15 (1-s)^5    0 <= s < 1
             = (3-s)^5 - 6 (2-s)^5                 1 <= s < 2
             = (3-s)^5                             2 <= s < 3

    sigma_1 = 1/120, sigma_2 = 7/(478 pi), sigma_3 = 1/(120 pi)
    (Liu & Liu 2003 print 3/(359 pi), which integrates to 1.0028).

Usage
    \verbatim
        kernel  quinticSpline;
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef sphKernels_quinticSpline_H
#define sphKernels_quinticSpline_H

#include "scalar.H"
#include "label.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace sphKernels
{

struct quinticSpline
{
    static const char* typeName() { return "quinticSpline"; }

    static constexpr scalar support = 3;

    static scalar sigma(const label nDim)
    {
        const scalar pi = constant::mathematical::pi;
        return nDim == 1 ? 1.0/120.0
             : nDim == 2 ? 7.0/(478.0*pi) : 1.0/(120.0*pi);
    }

    // Templates on the arithmetic type (double, or float for single
    // precision pair loops); the integer literals are exact in either
    template<class Real>
    static inline Real p5(const Real t) { const Real t2 = t*t; return t2*t2*t; }
    template<class Real>
    static inline Real p4(const Real t) { const Real t2 = t*t; return t2*t2; }

    template<class Real>
    static inline Real w(const Real s)
    {
        if (s >= 3) return 0;
        Real v = p5<Real>(3 - s);
        if (s < 2) v -= 6*p5<Real>(2 - s);
        if (s < 1) v += 15*p5<Real>(1 - s);
        return v;
    }

    template<class Real>
    static inline Real dw(const Real s)
    {
        if (s >= 3) return 0;
        Real v = -5*p4<Real>(3 - s);
        if (s < 2) v += 30*p4<Real>(2 - s);
        if (s < 1) v -= 75*p4<Real>(1 - s);
        return v;
    }
};

} // End namespace sphKernels
} // End namespace Foam

#endif
