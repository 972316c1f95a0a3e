/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphParticlesIO

Description
    Reading and writing particles as an OpenFOAM lagrangian cloud, every
    field of sphParticles' list:

        <time>/lagrangian/<name>/positions    (x y z) celli, v1706 format
        <time>/lagrangian/<name>/U, rho, p, mass, kind, patch, origId,
                                 origProcId
        <time>/uniform/lagrangian/<name>/cloudProperties  (geometry positions,
                        initial fluidHeight, stepIndex, particleCount, fields)

    Positions are written from the particle coordinates directly, so a
    binary write and read back are bit-identical (ascii keeps
    writePrecision digits). Particles outside the mesh (the wall layers)
    carry the nearest cell.

    Crash safety: sphCloudFiles::write removes cloudProperties first and
    writes it last, each file atomically, so it marks a complete cloud.
    Readers (Cloud<passiveParticle>, foamToVTK, ParaView) read these files
    as before.

SourceFiles
    sphParticlesIO.C

\*---------------------------------------------------------------------------*/

#ifndef sphParticlesIO_H
#define sphParticlesIO_H

#include "sphParticles.H"
#include "cloud.H"
#include "fvMesh.H"

namespace Foam
{

class sphParticlesIO
{
public:

    //- Read the particles of cloud c at its time (with the initial fluid
    //  height and step index of its cloudProperties); fatal when a field
    //  is missing or of another size
    static void read
    (
        const cloud& c,
        sphParticles& P,
        scalar& fluidHeight,
        label& stepIndex
    );

    //- Write the owned particles of P as cloud c at its time (crash-safe:
    //  sphCloudFiles), each with its cell in mesh
    static void write
    (
        const cloud& c,
        const fvMesh& mesh,
        const sphParticles& P,
        const scalar fluidHeight,
        const label stepIndex,
        IOstream::streamFormat fmt,
        IOstream::versionNumber ver,
        IOstream::compressionType cmp
    );
};

} // End namespace Foam

#endif
