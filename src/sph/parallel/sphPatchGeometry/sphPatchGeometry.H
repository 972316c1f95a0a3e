/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Namespace
    Foam::sphPatchGeometry

Description
    A wall patch's first face as the undecomposed mesh numbers it, on every
    processor of a parallel run: the wall normal of Adami's model and the
    plane of the leak check are taken from it in serial, and a parallel run
    must use the same bits. The processor holding that face is found from
    decomposePar's faceProcAddressing; a processor may hold no face of the
    patch at all. In serial, simply face 0.

SourceFiles
    sphPatchGeometry.C

\*---------------------------------------------------------------------------*/

#ifndef sphPatchGeometry_H
#define sphPatchGeometry_H

#include "polyPatch.H"

namespace Foam
{
namespace sphPatchGeometry
{

//- Centre of the patch's first face (collective in parallel)
point firstFaceCentre(const polyPatch& pp);

//- Area vector of the patch's first face (collective in parallel)
vector firstFaceArea(const polyPatch& pp);

} // End namespace sphPatchGeometry
} // End namespace Foam

#endif
