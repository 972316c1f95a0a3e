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

// (formulation, kernel, viscosity, XSPH, wallForce, densityDiffusion)
makeSphInteraction(weaklyCompressible, cubicSpline, none, none, none, none)
makeSphInteraction(weaklyCompressible, cubicSpline, none, none, LennardJones, none)
makeSphInteraction(weaklyCompressible, cubicSpline, none, XSPH, none, none)
makeSphInteraction(weaklyCompressible, cubicSpline, none, XSPH, LennardJones, none)
makeSphInteraction(weaklyCompressible, cubicSpline, laminar, none, none, none)
makeSphInteraction(weaklyCompressible, cubicSpline, laminar, none, LennardJones, none)
makeSphInteraction(weaklyCompressible, cubicSpline, laminar, XSPH, none, none)
makeSphInteraction(weaklyCompressible, cubicSpline, laminar, XSPH, LennardJones, none)
makeSphInteraction(weaklyCompressible, cubicSpline, artificial, none, none, none)
makeSphInteraction(weaklyCompressible, cubicSpline, artificial, none, LennardJones, none)
makeSphInteraction(weaklyCompressible, cubicSpline, artificial, XSPH, none, none)
makeSphInteraction(weaklyCompressible, cubicSpline, artificial, XSPH, LennardJones, none)
makeSphInteraction(weaklyCompressible, cubicSpline, laminarArtificial, none, none, none)
makeSphInteraction(weaklyCompressible, cubicSpline, laminarArtificial, none, LennardJones, none)
makeSphInteraction(weaklyCompressible, cubicSpline, laminarArtificial, XSPH, none, none)
makeSphInteraction(weaklyCompressible, cubicSpline, laminarArtificial, XSPH, LennardJones, none)
