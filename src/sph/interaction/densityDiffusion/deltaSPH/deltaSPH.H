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
    add a diffusive term, here with the hydrostatic correction of Fourtakas
    et al. (2019) so that the still-water density gradient is not diffused
    away:

        drho_a/dt += delta h c0 sum_b psi_ab . grad_a W_ab m_b/rho_b
        psi_ab     = 2 (rho_b - rho_a - rhoH_ba) (x_b - x_a)/|x_ab|^2
        rhoH_ba    = rho0 g.(x_b - x_a)/c0^2

    (the hydrostatic density difference of the linearised equation of
    state), over fluid neighbours only by default: wall particles keep their
    continuity density. delta = 0.1 is the usual choice; none costs nothing.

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

    //- rho0/c0^2
    scalar rho0OverC02_;

    //- rho0 g/c0^2: hydrostatic density gradient
    vector rhoHGrad_;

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
        rho0OverC02_(params.rho0/sqr(params.c0)),
        rhoHGrad_(rho0OverC02_*params.g),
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
        coeff_(d.coeff_),
        rho0OverC02_(d.rho0OverC02_),
        rhoHGrad_(rho0OverC02_*g),
        wallPairs_(d.wallPairs_)
    {}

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
