/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    Compiled pair interactions with the quinticSpline kernel and no density
    diffusion (one file per kernel and diffusion model so that a parallel
    build splits the work).

\*---------------------------------------------------------------------------*/

#include "makeSphInteraction.H"
#include "quinticSpline.H"

makeSphInteractions(quinticSpline, none)
