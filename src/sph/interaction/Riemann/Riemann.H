/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::Riemann

Description
    Riemann-solver SPH with the low-dissipation limiter of Zhang, Hu &
    Adams (2017), J. Comput. Phys. 335, 605. Each pair a, b is a
    one-dimensional Riemann problem along e = (x_b - x_a)/r, left state a,
    right state b (U_L = u_a.e, U_R = u_b.e), solved by the linearised
    acoustic solver:

        P* = (p_a + p_b)/2 + beta rho0 c0 (U_L - U_R)/2
        U* = (U_L + U_R)/2 + (p_a - p_b)/(2 rho0 c0)
        beta = min(3 max(U_L - U_R, 0)/c0, 1)          (the limiter)

    so that the pressure is dissipated only where particles approach each
    other (an impact), in proportion to the approach speed, and not at all
    in expansion or shear. Then, with V_b = m_b/rho_b:

        du_a/dt   = -2 sum_b m_b P* / (rho_a rho_b) grad_a W_ab
        drho_a/dt =  2 rho_a sum_b V_b (u_a - u*_ab) . grad_a W_ab
                  =  rho_a sum_b V_b [u_ab . r_ab + r (p_a - p_b)'/(rho0 c0)] F_ab

    where u*_ab is the pair mean with its e-component replaced by U*. The
    departure from the paper: (p_a - p_b)' = p_a - p_b - rho0 g . r_ab is
    the pressure difference less its hydrostatic part, so that the density
    dissipation does not drive a still column towards uniform density (the
    paper re-initialises density by summation every step instead; the same
    correction as Fourtakas et al. 2019 make to delta-SPH). rho0 c0 stands
    for the pair's mean acoustic impedance, as in SPHinXsys.

    Wall particles take part with the pressure and density of the wall
    model and, as their state, the velocity it presents (for Adami the
    no-slip or free-slip mirror of the fluid's, as SPHinXsys does). With
    dynamic walls, a wall particle's density evolves by the plain continuity
    sum over its fluid neighbours. Viscosity, XSPH, the wall force and
    density diffusion are the same policies as in weaklyCompressible; the
    limiter replaces artificial viscosity.

SourceFiles
    RiemannI.H

\*---------------------------------------------------------------------------*/

#ifndef Riemann_H
#define Riemann_H

#include "sphInteraction.H"
#include "kernelEvaluator.H"

namespace Foam
{

template
<
    class Kernel, class Viscosity, class Xsph, class WallForce,
    class DensityDiffusion
>
class Riemann
:
    public sphInteraction
{
    const kernelEvaluator<Kernel> kernel_;
    const Viscosity viscosity_;
    const Xsph xsph_;
    const WallForce wallForce_;
    const DensityDiffusion densityDiffusion_;

    //- rho0 c0, the acoustic impedance of the pair
    const scalar impedance_;
    const scalar c0_;
    const scalar rho0_;

    //- Limiter slope (3: Zhang, Hu & Adams 2017)
    static constexpr scalar limiter_ = 3;

    //- rates() in the pair arithmetic Real
    template<class Real>
    void ratesOf
    (
        const sphParticles& particles,
        const neighbourList& nbrs,
        const vector& g,
        const UList<vector>& Uwall,
        const bool wallDensity,
        sphRates& r
    ) const;

public:

    TypeName("Riemann");

    Riemann(const dictionary& dict, const sphParameters& params)
    :
        sphInteraction(dict),
        kernel_(params.h, params.nDim),
        viscosity_(dict, params),
        xsph_(dict, params),
        wallForce_(dict, params),
        densityDiffusion_(dict, params),
        impedance_(params.rho0*params.c0),
        c0_(params.c0),
        rho0_(params.rho0)
    {}

    virtual scalar radius() const { return kernel_.radius(); }

    virtual scalar nu() const { return viscosity_.nu(); }

    virtual void rates
    (
        const sphParticles& particles,
        const neighbourList& nbrs,
        const vector& g,
        const UList<vector>& Uwall,
        const bool wallDensity,
        sphRates& r
    ) const;
};

} // End namespace Foam

#include "RiemannI.H"

#endif
