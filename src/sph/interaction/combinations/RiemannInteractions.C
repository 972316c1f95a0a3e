/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    The compiled combinations of the Riemann formulation (Zhang, Hu & Adams
    2017): its limiter replaces artificial viscosity and its density
    dissipation replaces delta-SPH, so they take no viscosity but none or
    laminar, and no density diffusion. The cubic spline with every XSPH and
    wall force; Wendland C2 without XSPH.

\*---------------------------------------------------------------------------*/

#include "makeSphInteraction.H"

#include "noViscosity.H"
#include "laminarViscosity.H"
#include "noXSPH.H"
#include "XSPH.H"
#include "noWallForce.H"
#include "LennardJones.H"
#include "noDensityDiffusion.H"
#include "cubicSpline.H"
#include "wendlandC2.H"

// (formulation, kernel, viscosity, XSPH, wallForce, densityDiffusion)
makeSphInteraction(Riemann, cubicSpline, none, none, none, none)
makeSphInteraction(Riemann, cubicSpline, none, none, LennardJones, none)
makeSphInteraction(Riemann, cubicSpline, none, XSPH, none, none)
makeSphInteraction(Riemann, cubicSpline, none, XSPH, LennardJones, none)
makeSphInteraction(Riemann, cubicSpline, laminar, none, none, none)
makeSphInteraction(Riemann, cubicSpline, laminar, none, LennardJones, none)
makeSphInteraction(Riemann, cubicSpline, laminar, XSPH, none, none)
makeSphInteraction(Riemann, cubicSpline, laminar, XSPH, LennardJones, none)
makeSphInteraction(Riemann, wendlandC2, none, none, none, none)
makeSphInteraction(Riemann, wendlandC2, none, none, LennardJones, none)
makeSphInteraction(Riemann, wendlandC2, laminar, none, none, none)
makeSphInteraction(Riemann, wendlandC2, laminar, none, LennardJones, none)
