/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    The compiled combinations of the Wendland C2 kernel: the tutorials'
    set and its neighbours (laminar, artificial or both; XSPH on or off;
    wall force on or off; delta-SPH), for comparing kernels on the same
    physics. See cubicSplineInteractions.C.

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
#include "wendlandC2.H"

// (formulation, kernel, viscosity, XSPH, wallForce, densityDiffusion)
makeSphInteraction(weaklyCompressible, wendlandC2, laminar, none, none, deltaSPH)
makeSphInteraction(weaklyCompressible, wendlandC2, laminar, none, LennardJones, deltaSPH)
makeSphInteraction(weaklyCompressible, wendlandC2, laminar, XSPH, none, deltaSPH)
makeSphInteraction(weaklyCompressible, wendlandC2, laminar, XSPH, LennardJones, deltaSPH)
makeSphInteraction(weaklyCompressible, wendlandC2, artificial, none, none, deltaSPH)
makeSphInteraction(weaklyCompressible, wendlandC2, artificial, none, LennardJones, deltaSPH)
makeSphInteraction(weaklyCompressible, wendlandC2, artificial, XSPH, none, deltaSPH)
makeSphInteraction(weaklyCompressible, wendlandC2, artificial, XSPH, LennardJones, deltaSPH)
makeSphInteraction(weaklyCompressible, wendlandC2, laminarArtificial, none, none, deltaSPH)
makeSphInteraction(weaklyCompressible, wendlandC2, laminarArtificial, none, LennardJones, deltaSPH)
makeSphInteraction(weaklyCompressible, wendlandC2, laminarArtificial, XSPH, none, deltaSPH)
makeSphInteraction(weaklyCompressible, wendlandC2, laminarArtificial, XSPH, LennardJones, deltaSPH)
