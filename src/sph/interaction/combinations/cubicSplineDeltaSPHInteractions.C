/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    The compiled combinations of the cubic spline, part 2: every viscosity,
    XSPH and wall force, with delta-SPH density diffusion (the tutorials'
    defaults and their neighbours). See cubicSplineInteractions.C.

\*---------------------------------------------------------------------------*/

#include "makeSphInteraction.H"

#include "noViscosity.H"
#include "laminarViscosity.H"
#include "artificialViscosity.H"
#include "laminarArtificialViscosity.H"
#include "noXSPH.H"
#include "XSPH.H"
#include "noWallForce.H"
#include "LennardJones.H"
#include "noDensityDiffusion.H"
#include "deltaSPH.H"
#include "cubicSpline.H"

// (formulation, kernel, viscosity, XSPH, wallForce, densityDiffusion)
makeSphInteraction(weaklyCompressible, cubicSpline, none, none, none, deltaSPH)
makeSphInteraction(weaklyCompressible, cubicSpline, none, none, LennardJones, deltaSPH)
makeSphInteraction(weaklyCompressible, cubicSpline, none, XSPH, none, deltaSPH)
makeSphInteraction(weaklyCompressible, cubicSpline, none, XSPH, LennardJones, deltaSPH)
makeSphInteraction(weaklyCompressible, cubicSpline, laminar, none, none, deltaSPH)
makeSphInteraction(weaklyCompressible, cubicSpline, laminar, none, LennardJones, deltaSPH)
makeSphInteraction(weaklyCompressible, cubicSpline, laminar, XSPH, none, deltaSPH)
makeSphInteraction(weaklyCompressible, cubicSpline, laminar, XSPH, LennardJones, deltaSPH)
makeSphInteraction(weaklyCompressible, cubicSpline, artificial, none, none, deltaSPH)
makeSphInteraction(weaklyCompressible, cubicSpline, artificial, none, LennardJones, deltaSPH)
makeSphInteraction(weaklyCompressible, cubicSpline, artificial, XSPH, none, deltaSPH)
makeSphInteraction(weaklyCompressible, cubicSpline, artificial, XSPH, LennardJones, deltaSPH)
makeSphInteraction(weaklyCompressible, cubicSpline, laminarArtificial, none, none, deltaSPH)
makeSphInteraction(weaklyCompressible, cubicSpline, laminarArtificial, none, LennardJones, deltaSPH)
makeSphInteraction(weaklyCompressible, cubicSpline, laminarArtificial, XSPH, none, deltaSPH)
makeSphInteraction(weaklyCompressible, cubicSpline, laminarArtificial, XSPH, LennardJones, deltaSPH)

// The default set with the kernel gradient correction in the pressure term
// (Bonet & Lok 1999; doc/validation.md, still tank)
makeSphInteraction(correctedWeaklyCompressible, cubicSpline, laminarArtificial, XSPH, LennardJones, deltaSPH)
