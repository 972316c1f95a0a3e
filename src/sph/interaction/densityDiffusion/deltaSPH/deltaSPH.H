/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphDensityDiffusionModels::deltaSPH

Description
    Density diffusion in the continuity equation (delta-SPH), compile-time
    policies of pairSweep (weaklyCompressible only: Riemann's flux has its
    own density dissipation). Continuity alone lets the density of
    weakly compressible SPH drift into high-frequency noise that grows into
    spurious pressures, worst after impacts. Molteni & Colagrossi (2009)
    add a diffusive term, here with a hydrostatic correction in the spirit
    of Fourtakas et al. (2019) so that the still-water density gradient is
    not diffused away:

        drho_a/dt += delta h c0 sum_b psi_ab . grad_a W_ab m_b/rho_b
        psi_ab     = 2 (rho_b - rho_a - rhoH_ba) (x_b - x_a)/|x_ab|^2
        rhoH_ba    = (kappa_a + kappa_b)/2 g.(x_b - x_a)
        kappa      = rho/c(rho)^2 = (rho0/c0^2) (rho/rho0)^(2 - gamma)

    over fluid neighbours only by default: wall particles keep their
    continuity density. delta = 0.1 is the usual choice; none costs nothing.

    Why this rhoH. In still water dp = rho g.dx and dp = c(rho)^2 drho, so
    drho = kappa g.dx: rhoH_ba is the trapezoidal rule for that integral
    between a and b, which for Tait (and for the linear form, gamma = 1)
    is exact to O((g |x_ab|/c^2)^3), some 1e-10 rho at tutorial scales.
    The earlier rhoH_ba = rho0 g.(x_b - x_a)/c0^2 is the linear equation of
    state at rho0: for Tait it misses the gradient by the factor
    (rho/rho0)^(2-gamma), 5 % at 1 % compression, which diffuses the still
    column's density and drives a pressure drift. Fourtakas et al. write
    rhoH with the inverse Tait equation and the depth below the free
    surface, rho0 [(1 + rho0 g z_ab/B)^(1/gamma) - 1]: exact from the
    surface down, but a pow per pair and not antisymmetric in a, b. The
    pair mean of kappa is antisymmetric (the term conserves mass as the
    original does), is exact everywhere in the column and costs a few
    multiplications per pair (gamma 7 and 1 without pow); it follows the
    run-time equation of state through its exponent gamma.

    wallPairs yes adds the term over wall neighbours too, with the wall
    particle's density from the wall model (Adami: the equation of state's
    inverse of the extrapolated wall pressure, whose hydrostatic part the
    rhoH term cancels), as DualSPHysics' DBC and mDBC diffuse towards
    their boundary particles' density: the fluid next to a wall is then
    smoothed like the bulk, as the Riemann flux's density dissipation
    does in its wall pairs. The wall particle's own density is not changed.

Usage
    \verbatim
        densityDiffusion  deltaSPH;
        deltaSPHCoeffs    { delta 0.1; wallPairs no; }  // 0 <= delta <= 1
    \endverbatim

    Where the entries comprise (in constant/sphProperties):
    \table
        Property             | Description                                    | Required | Default value
        densityDiffusion     | deltaSPH or none                               | no       | none
        deltaSPHCoeffs/delta | Coefficient delta, 0 to 1 (0: not compiled in) | no       | 0.1
        deltaSPHCoeffs/wallPairs | Also over wall neighbours: yes or no    | no       | no
    \endtable

SourceFiles
    deltaSPHI.H

\*---------------------------------------------------------------------------*/

#ifndef sphDensityDiffusion_deltaSPH_H
#define sphDensityDiffusion_deltaSPH_H

#include "dictionary.H"
#include "sphParameters.H"
#include "sphPair.H"
#include "sphCheck.H"

namespace Foam
{
namespace sphDensityDiffusionModels
{

struct deltaSPH
{
    static const char* typeName() { return "deltaSPH"; }
    static constexpr bool enabled = true;

    //- delta h c0
    scalar coeff_;

    //- kappa at rho0: rho0/c0^2
    scalar kappa0_;

    //- rho0, 1/rho0 and the exponent gamma of the equation of state
    scalar rho0_;
    scalar invRho0_;
    scalar gamma_;

    //- 2 - gamma for the power of kappa(rho), an integer case or -99
    label power_;

    //- Gravity of this evaluation
    vector g_;

    //- Whether the term acts on fluid-wall pairs too
    bool wallPairs_;

    //- delta of deltaSPHCoeffs (default 0.1): the one place the keyword
    //  is read and checked (sphInteraction::New selects the loop without
    //  the term when it is 0)
    static scalar readDelta(const dictionary& dict)
    {
        return sphCheck::inRange<scalar>
        (
            dict.optionalSubDict("deltaSPHCoeffs"), "delta", 0, 1, 0.1
        );
    }

    deltaSPH(const dictionary& dict, const sphParameters& params)
    :
        coeff_(readDelta(dict)*params.h*params.c0),
        kappa0_(params.rho0/sqr(params.c0)),
        rho0_(params.rho0),
        invRho0_(1/params.rho0),
        gamma_(params.eosExponent),
        power_
        (
            gamma_ == 7 ? -5 : gamma_ == 1 ? 1 : gamma_ == 2 ? 0 : -99
        ),
        g_(params.g),
        wallPairs_
        (
            dict.optionalSubDict("deltaSPHCoeffs")
           .getOrDefault<bool>("wallPairs", false)
        )
    {}

    //- The same term for the gravity g of this evaluation (a shaken
    //  tank's frame: g - a(t))
    deltaSPH(const deltaSPH& d, const vector& g)
    :
        deltaSPH(d)
    {
        g_ = g;
    }

    //- kappa = rho/c(rho)^2 of a particle of density rho (1/rho: invRho)
    template<class Real>
    inline Real kappa(const Real rho, const Real invRho) const;

    //- Whether the term acts on fluid-wall pairs too
    bool wallPairs() const { return wallPairs_; }

    //- Contribution to drho_a/dt; rab = x_a - x_b, F: grad_a W = F rab
    template<class Real>
    inline Real term
    (
        const sphPairOf<Real>& q
    ) const;
};

} // End namespace sphDensityDiffusionModels
} // End namespace Foam

#include "deltaSPHI.H"

#endif
