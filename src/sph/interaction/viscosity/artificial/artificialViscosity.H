/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphViscosityModels::artificial

Description
    Artificial viscosity of Monaghan (1992) on the acceleration of particle
    a from neighbour b (rab = x_a - x_b, uab = u_a - u_b, F = (1/r) dW/dr):

        a_a -= m_b Pi_ab F rab,
        Pi_ab = -alpha c0 h (uab.rab)/((r^2 + 0.01 h^2) rhoBar_ab)  if uab.rab < 0

    It adds a viscosity of about alpha h c0/8 (2D).

Usage
    \verbatim
        viscosity        artificial;
        artificialCoeffs { alpha 0.01; }    // 0 <= alpha <= 1
    \endverbatim

    Where the entries comprise (in constant/sphProperties):
    \table
        Property               | Description               | Required | Default value
        viscosity              | artificial                | yes      |
        artificialCoeffs/alpha | Coefficient alpha, 0 to 1 | no       | 0.01
    \endtable

SourceFiles
    artificialViscosityI.H

\*---------------------------------------------------------------------------*/

#ifndef sphViscosity_artificialViscosity_H
#define sphViscosity_artificialViscosity_H

#include "dictionary.H"
#include "sphParameters.H"
#include "sphPair.H"
#include "sphCheck.H"

namespace Foam
{
namespace sphViscosityModels
{

struct artificial
{
    static const char* typeName() { return "artificial"; }
    static constexpr bool enabled = true;

    scalar alphaCh_;
    scalar eta2_;
    scalar h_;

    artificial(const dictionary& dict, const sphParameters& params)
    :
        alphaCh_
        (
            sphCheck::inRange<scalar>
            (
                dict.optionalSubDict("artificialCoeffs"), "alpha", 0, 1, 0.01
            )*params.c0*params.h
        ),
        eta2_(0.01*sqr(params.h)),
        h_(params.h)
    {}

    scalar nu() const { return 0; }

    template<class Real>
    inline Vector<Real> accel
    (
        const sphPairOf<Real>& q, const Vector<Real>& uab
    ) const;
};

} // End namespace sphViscosityModels
} // End namespace Foam

#include "artificialViscosityI.H"

#endif
