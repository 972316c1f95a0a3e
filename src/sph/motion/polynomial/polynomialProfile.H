/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphMotionProfiles::polynomial

Description
    OpenFOAM's polynomial Function1, s = sum_i c_i t^e_i (real exponents),
    with ds/dt = sum_i c_i e_i t^(e_i - 1) and
    d2s/dt2 = sum_i c_i e_i (e_i - 1) t^(e_i - 2).

Usage
    \verbatim
        displacement polynomial ((0.1 2) (-0.01 3));   // (coefficient exponent)
    \endverbatim

SourceFiles
    polynomialProfile.C

\*---------------------------------------------------------------------------*/

#ifndef motionProfiles_polynomial_H
#define motionProfiles_polynomial_H

#include "motionProfile.H"
#include "Tuple2.H"
#include "List.H"

namespace Foam
{
namespace sphMotionProfiles
{

class polynomial
:
    public motionProfile
{
    List<Tuple2<scalar, scalar>> coeffs_;

public:

    TypeName("polynomial");

    polynomial(const word& entryName, const dictionary& dict);

    virtual scalar value(const scalar t) const;

    virtual scalar derivative(const scalar t) const;
    virtual scalar secondDerivative(const scalar t) const;
};

} // End namespace sphMotionProfiles
} // End namespace Foam

#endif
