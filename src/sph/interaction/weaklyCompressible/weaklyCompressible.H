/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::weaklyCompressible

Description
    Weakly compressible SPH pair sweep (Monaghan 1994), composed at compile
    time from a kernel shape and policies for viscosity, XSPH, the wall
    force and density diffusion. Per fluid particle a, over neighbours b:

        drho_a/dt = sum_b m_b u_ab . grad_a W_ab                     (eq. 9)
                    + density diffusion (fluid b)
        du_a/dt   = - sum_b m_b (p_a/rho_a^2 + p_b/rho_b^2) grad_a W_ab
                    + viscous term + wall force + g                  (eq. 8)

    Wall particles take part in both sums with the pressure and density the
    wall model gives them (wallBoundary). With dynamic walls they evolve a
    density by the continuity equation (fluid neighbours only: wall-wall
    pairs of one rigid wall have u_ab = 0); with Adami walls they are set by
    the wall pass and skipped here. The continuity term takes the wall's
    prescribed velocity, the viscous term the velocity the wall model
    presents (a no-slip mirror for Adami). A Lennard-Jones force may act on
    top of either.

    The sweep gathers into particle a only, so OpenMP needs no atomics.

SourceFiles
    weaklyCompressibleI.H

\*---------------------------------------------------------------------------*/

#ifndef weaklyCompressible_H
#define weaklyCompressible_H

#include "sphInteraction.H"
#include "kernelEvaluator.H"

namespace Foam
{

template
<
    class Kernel, class Viscosity, class Xsph, class WallForce,
    class DensityDiffusion
>
class weaklyCompressible
:
    public sphInteraction
{
    const kernelEvaluator<Kernel> kernel_;
    const Viscosity viscosity_;
    const Xsph xsph_;
    const WallForce wallForce_;
    const DensityDiffusion densityDiffusion_;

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

    TypeName("weaklyCompressible");

    weaklyCompressible(const dictionary& dict, const sphParameters& params)
    :
        sphInteraction(dict),
        kernel_(params.h, params.nDim),
        viscosity_(dict, params),
        xsph_(dict, params),
        wallForce_(dict, params),
        densityDiffusion_(dict, params)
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

#include "weaklyCompressibleI.H"

#endif
