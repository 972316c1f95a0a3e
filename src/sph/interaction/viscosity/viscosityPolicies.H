/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Namespace
    Foam::sphViscosity

Description
    Viscous pair terms, compile-time policies of weaklyCompressible.
    Each gives the acceleration of particle a from neighbour b; F is
    (1/r) dW/dr (negative), rab = x_a - x_b, uab = u_a - u_b.

    none
        Enabled = false: the compiler removes the term.

    laminar (Morris, Fox & Zhu 1997; the paper's eq. 8 viscous term)
        a_a += m_b (mu_a + mu_b)/(rho_a rho_b) F uab,  mu = rho nu

    artificial (Monaghan 1992)
        a_a -= m_b Pi_ab F rab,
        Pi_ab = -alpha c0 h (uab.rab)/((r^2 + 0.01 h^2) rhoBar_ab)  if uab.rab < 0

    laminarArtificial: the sum of both.

Usage
    \verbatim
        viscosity        laminar;   // none | laminar | artificial | laminarArtificial
        laminarCoeffs    { nu 1e-6; }
        artificialCoeffs { alpha 0.01; }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef sphViscosityPolicies_H
#define sphViscosityPolicies_H

#include "dictionary.H"
#include "sphParameters.H"
#include "sphCheck.H"

namespace Foam
{
namespace sphViscosity
{

struct none
{
    static const char* typeName() { return "none"; }
    static constexpr bool enabled = false;

    none(const dictionary&, sphParameters&) {}

    scalar nu() const { return 0; }

    inline vector accel
    (
        const scalar, const scalar, const scalar,
        const vector&, const vector&, const scalar, const scalar
    ) const
    {
        return Zero;
    }
};


struct laminar
{
    static const char* typeName() { return "laminar"; }
    static constexpr bool enabled = true;

    scalar nu_;

    laminar(const dictionary& dict, sphParameters& params)
    :
        nu_
        (
            sphCheck::inRange<scalar>
            (
                dict.optionalSubDict("laminarCoeffs"), "nu", 0, 1e3
            )
        )
    {
        params.nu = nu_;
    }

    scalar nu() const { return nu_; }

    inline vector accel
    (
        const scalar mb, const scalar rhoA, const scalar rhoB,
        const vector&, const vector& uab, const scalar, const scalar F
    ) const
    {
        // (mu_a + mu_b)/(rho_a rho_b) = nu (1/rho_a + 1/rho_b)
        return (mb*nu_*(1/rhoA + 1/rhoB)*F)*uab;
    }
};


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

    inline vector accel
    (
        const scalar mb, const scalar rhoA, const scalar rhoB,
        const vector& rab, const vector& uab, const scalar r2, const scalar F
    ) const
    {
        const scalar ur = uab & rab;
        if (ur >= 0) return Zero;
        const scalar PiAB = -alphaCh_*ur/((r2 + eta2_)*0.5*(rhoA + rhoB));
        return (-mb*PiAB*F)*rab;
    }
};


struct laminarArtificial
{
    static const char* typeName() { return "laminarArtificial"; }
    static constexpr bool enabled = true;

    laminar lam_;
    artificial art_;

    laminarArtificial(const dictionary& dict, sphParameters& params)
    :
        lam_(dict, params),
        art_(dict, params)
    {}

    scalar nu() const { return lam_.nu(); }

    inline vector accel
    (
        const scalar mb, const scalar rhoA, const scalar rhoB,
        const vector& rab, const vector& uab, const scalar r2, const scalar F
    ) const
    {
        return
            lam_.accel(mb, rhoA, rhoB, rab, uab, r2, F)
          + art_.accel(mb, rhoA, rhoB, rab, uab, r2, F);
    }
};

} // End namespace sphViscosity
} // End namespace Foam

#endif
