/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::pairSweep

Description
    The one pair sweep of every formulation, composed at compile time from
    a kernel shape and per-pair policies: the formulation's pressure and
    continuity flux (Flux), viscosity, XSPH, the wall force and density
    diffusion, as SPHinXsys makes its Riemann solver a policy of one
    pressure-relaxation step. Per owned fluid particle a, over neighbours b:

        du_a/dt   = flux momentum term + viscous term + wall force + g
        drho_a/dt = flux continuity term + density diffusion (fluid b)

    The fluxes (formulation/) are weaklyCompressible's monaghanFlux
    (Monaghan 1994) and Riemann's acousticRiemannFlux (Zhang, Hu & Adams
    2017); a flux that carries its own density dissipation declares so,
    and is compiled without density diffusion.

    Wall particles take part in every sum with the pressure and density
    the wall model gives them (wallBoundary). With dynamic walls they
    evolve a density by the continuity equation over their fluid
    neighbours (wall-wall pairs of one rigid wall have u_ab = 0); with
    Adami walls the wall pass sets it and the sweep gives them no rate.

    Which wall velocity each term takes:
    - the flux (pressure, continuity, Riemann states): the wall particle's
      own, prescribed velocity U[b] (at rest, or the wall motion's). As in
      Adami, Hu & Adams (2012), whose extrapolated velocity serves the
      viscous no-slip condition only. SPHinXsys puts the no-slip mirror
      2 u_w - u_a in its wall continuity, but takes its dissipation along
      the wall normal; the limiter here projects on the pair direction,
      where a mirror would read water sliding along a wall as an impact
      and brake it (doc/theory.md, section 5.1);
    - the viscous term: the velocity the wall model presents, Uwall[b]
      (wallBoundary::velocity: the no-slip or free-slip mirror for Adami,
      U[b] for dynamic walls).

    The sweep gathers into particle a only, so OpenMP needs no atomics.

SourceFiles
    pairSweepI.H

\*---------------------------------------------------------------------------*/

#ifndef pairSweep_H
#define pairSweep_H

#include "sphInteraction.H"
#include "kernelEvaluator.H"

namespace Foam
{

template
<
    class Flux, class Kernel, class Viscosity, class Xsph, class WallForce,
    class DensityDiffusion
>
class pairSweep
:
    public sphInteraction
{
    static_assert
    (
        Flux::withDensityDiffusion || !DensityDiffusion::enabled,
        "this formulation's flux has its own density dissipation:"
        " no density diffusion on top"
    );

    const kernelEvaluator<Kernel> kernel_;
    const Flux flux_;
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

    //- The registered name is composed by makeSphInteraction
    TypeName("pairSweep");

    pairSweep(const dictionary& dict, const sphParameters& params)
    :
        sphInteraction(dict),
        kernel_(params.h, params.nDim),
        flux_(dict, params),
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

#include "pairSweepI.H"

#endif
