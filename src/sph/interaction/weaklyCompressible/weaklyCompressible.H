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

    Wall particles are dynamic boundaries (Crespo et al. 2007): they take
    part in both sums with a density from the continuity equation (fluid
    neighbours only: wall-wall pairs of one rigid wall have u_ab = 0), are
    never moved by the fluid, and so push back through their pressure in
    addition to any Lennard-Jones force.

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

public:

    TypeName("weaklyCompressible");

    weaklyCompressible(const dictionary& dict, const sphParameters& params)
    :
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
        const linkedCellList& search,
        const vector& g,
        sphRates& r
    ) const;
};

} // End namespace Foam

#include "weaklyCompressibleI.H"

#endif
