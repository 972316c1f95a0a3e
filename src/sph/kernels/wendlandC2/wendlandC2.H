/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphKernels::wendlandC2

Description
    Wendland C2 kernel (Wendland 1995; Dehnen & Aly 2012), support radius 2h,
    for 2D and 3D. Free of the pairing instability of the cubic spline.

        w(s) = (1 - s/2)^4 (2 s + 1)     0 <= s < 2

    sigma_2 = 7/(4 pi), sigma_3 = 21/(16 pi). (The 1D Wendland C2 is a
    different polynomial; it is rejected in 1D.)

Usage
    \verbatim
        kernel  wendlandC2;
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef sphKernels_wendlandC2_H
#define sphKernels_wendlandC2_H

#include "scalar.H"
#include "label.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace sphKernels
{

struct wendlandC2
{
    static const char* typeName() { return "wendlandC2"; }

    static constexpr scalar support = 2;

    static scalar sigma(const label nDim)
    {
        const scalar pi = constant::mathematical::pi;
        return nDim == 2 ? 7.0/(4.0*pi) : nDim == 3 ? 21.0/(16.0*pi) : 0;
    }

    // Templates on the arithmetic type (double, or float for single
    // precision pair loops)
    template<class Real>
    static inline Real w(const Real s)
    {
        if (s >= 2) return 0;
        const Real t = 1 - Real(0.5)*s;
        const Real t2 = t*t;
        return t2*t2*(2*s + 1);
    }

    template<class Real>
    static inline Real dw(const Real s)
    {
        if (s >= 2) return 0;
        const Real t = 1 - Real(0.5)*s;
        return -5*s*t*t*t;
    }
};

} // End namespace sphKernels
} // End namespace Foam

#endif
