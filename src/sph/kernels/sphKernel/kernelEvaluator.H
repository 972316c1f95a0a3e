/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::kernelEvaluator

Description
    A kernel shape (cubicSpline, wendlandC2, quinticSpline) bound to a
    smoothing length h and a dimension: the inline value type the pair loops
    are instantiated with. All constant factors are folded in at construction.

        W(r)           = sigma_d/h^d  w(r/h)
        (1/r) dW/dr    = sigma_d/h^(d+1) w'(r/h)/r
        grad_a W_ab    = (x_a - x_b) (1/r) dW/dr

\*---------------------------------------------------------------------------*/

#ifndef kernelEvaluator_H
#define kernelEvaluator_H

#include "vector.H"
#include <type_traits>

namespace Foam
{

template<class Shape>
class kernelEvaluator
{
    scalar h_;
    scalar invH_;
    scalar factorW_;
    scalar factorGrad_;
    scalar radius_;

public:

    typedef Shape shapeType;

    kernelEvaluator(const scalar h, const label nDim)
    :
        h_(h),
        invH_(1/h),
        factorW_(Shape::sigma(nDim)/pow(h, nDim)),
        factorGrad_(Shape::sigma(nDim)/pow(h, nDim + 1)),
        radius_(Shape::support*h)
    {}

    scalar h() const { return h_; }

    //- Support radius
    scalar radius() const { return radius_; }

    //- W, dW/dr and (1/r) dW/dr in the arithmetic type Real, given
    //  explicitly (W<float>(r)): Real is not deduced, so W(0) is the double
    //  overload below
    template<class Real>
    inline Real W(const typename std::common_type<Real>::type r) const
    {
        return Real(factorW_)*Shape::w(r*Real(invH_));
    }

    template<class Real>
    inline Real dWdr(const typename std::common_type<Real>::type r) const
    {
        return Real(factorGrad_)*Shape::dw(r*Real(invH_));
    }

    template<class Real>
    inline Real gradFactor(const typename std::common_type<Real>::type r) const
    {
        return r > 0 ? dWdr<Real>(r)/r : Real(0);
    }

    inline scalar W(const scalar r) const { return W<scalar>(r); }

    inline scalar dWdr(const scalar r) const { return dWdr<scalar>(r); }

    //- (1/r) dW/dr, finite at r -> 0 for every shape used here
    inline scalar gradFactor(const scalar r) const
    {
        return r > VSMALL ? dWdr<scalar>(r)/r : 0;
    }

    //- grad_a W(x_a - x_b)
    inline vector gradW(const vector& rab) const
    {
        return gradFactor(mag(rab))*rab;
    }
};

} // End namespace Foam

#endif
