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

// (kernel, viscosity, XSPH, wallForce, densityDiffusion)
makeSphInteraction(cubicSpline, none, none, none, deltaSPH)
makeSphInteraction(cubicSpline, none, none, LennardJones, deltaSPH)
makeSphInteraction(cubicSpline, none, XSPH, none, deltaSPH)
makeSphInteraction(cubicSpline, none, XSPH, LennardJones, deltaSPH)
makeSphInteraction(cubicSpline, laminar, none, none, deltaSPH)
makeSphInteraction(cubicSpline, laminar, none, LennardJones, deltaSPH)
makeSphInteraction(cubicSpline, laminar, XSPH, none, deltaSPH)
makeSphInteraction(cubicSpline, laminar, XSPH, LennardJones, deltaSPH)
makeSphInteraction(cubicSpline, artificial, none, none, deltaSPH)
makeSphInteraction(cubicSpline, artificial, none, LennardJones, deltaSPH)
makeSphInteraction(cubicSpline, artificial, XSPH, none, deltaSPH)
makeSphInteraction(cubicSpline, artificial, XSPH, LennardJones, deltaSPH)
makeSphInteraction(cubicSpline, laminarArtificial, none, none, deltaSPH)
makeSphInteraction(cubicSpline, laminarArtificial, none, LennardJones, deltaSPH)
makeSphInteraction(cubicSpline, laminarArtificial, XSPH, none, deltaSPH)
makeSphInteraction(cubicSpline, laminarArtificial, XSPH, LennardJones, deltaSPH)
