/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    The compiled combinations of the cubic spline (the paper's kernel), part 1:
    every viscosity, XSPH and wall force, without density diffusion (the
    paper's set and the sensitivity studies of doc/validation.md).

    The list of compiled combinations is the .C files here, one line each: a
    new model is its folder plus the lines of the combinations wanted here.
    A combination not listed is a fatal error naming the nearest listed
    ones (sphInteraction::New). The files split the list so that a parallel
    build shares the work.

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
makeSphInteraction(cubicSpline, none, none, none, none)
makeSphInteraction(cubicSpline, none, none, LennardJones, none)
makeSphInteraction(cubicSpline, none, XSPH, none, none)
makeSphInteraction(cubicSpline, none, XSPH, LennardJones, none)
makeSphInteraction(cubicSpline, laminar, none, none, none)
makeSphInteraction(cubicSpline, laminar, none, LennardJones, none)
makeSphInteraction(cubicSpline, laminar, XSPH, none, none)
makeSphInteraction(cubicSpline, laminar, XSPH, LennardJones, none)
makeSphInteraction(cubicSpline, artificial, none, none, none)
makeSphInteraction(cubicSpline, artificial, none, LennardJones, none)
makeSphInteraction(cubicSpline, artificial, XSPH, none, none)
makeSphInteraction(cubicSpline, artificial, XSPH, LennardJones, none)
makeSphInteraction(cubicSpline, laminarArtificial, none, none, none)
makeSphInteraction(cubicSpline, laminarArtificial, none, LennardJones, none)
makeSphInteraction(cubicSpline, laminarArtificial, XSPH, none, none)
makeSphInteraction(cubicSpline, laminarArtificial, XSPH, LennardJones, none)
