/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    The compiled combinations of the quintic spline: as wendlandC2Interactions.C.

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
#include "quinticSpline.H"

// (formulation, kernel, viscosity, XSPH, wallForce, densityDiffusion)
makeSphInteraction(weaklyCompressible, quinticSpline, laminar, none, none, deltaSPH)
makeSphInteraction(weaklyCompressible, quinticSpline, laminar, none, LennardJones, deltaSPH)
makeSphInteraction(weaklyCompressible, quinticSpline, laminar, XSPH, none, deltaSPH)
makeSphInteraction(weaklyCompressible, quinticSpline, laminar, XSPH, LennardJones, deltaSPH)
makeSphInteraction(weaklyCompressible, quinticSpline, artificial, none, none, deltaSPH)
makeSphInteraction(weaklyCompressible, quinticSpline, artificial, none, LennardJones, deltaSPH)
makeSphInteraction(weaklyCompressible, quinticSpline, artificial, XSPH, none, deltaSPH)
makeSphInteraction(weaklyCompressible, quinticSpline, artificial, XSPH, LennardJones, deltaSPH)
makeSphInteraction(weaklyCompressible, quinticSpline, laminarArtificial, none, none, deltaSPH)
makeSphInteraction(weaklyCompressible, quinticSpline, laminarArtificial, none, LennardJones, deltaSPH)
makeSphInteraction(weaklyCompressible, quinticSpline, laminarArtificial, XSPH, none, deltaSPH)
makeSphInteraction(weaklyCompressible, quinticSpline, laminarArtificial, XSPH, LennardJones, deltaSPH)
