/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::functionObjects::wallPressureProbes

Description
    Fluid pressure of an sphCloud at points on the walls, kernel-interpolated
    from the fluid particles about the point `offset` h inside along the
    normal of the nearest wall face (sphSampling::wallPressure: by default
    `momentum`, each particle's pressure carried to the wall by the normal
    momentum balance; or `linear`, `shepard`; or `wallParticles`: the wall
    particles' own pressures about the point, which with Adami walls are
    the pressure the fluid feels). The offset defaults to the
    kernel radius.
    A probe with no fluid particle within the support (a dry wall) reads
    0. A probe whose nearest face is on a moving patch moves with it.

    A real sensor integrates the pressure over its face: with
    `sensorDiameter` D each probe reads the mean over points dx/2 apart
    across the face (along the wall's in-plane tangent in 2D, over the disc
    in 3D), and the point value at the centre is written as well.

    Written to postProcessing/<name>/<startTime>/wallPressure.csv: columns
    t, p_0, p_1, ... (Pa, gauge pressure of the equation of state), then,
    with a sensorDiameter, p_0_centre, ..., the probe positions in the
    header comments.

Usage
    In system/controlDict:
    \verbatim
        wallPressure
        {
            type            wallPressureProbes;
            libs            (sph);
            cloud           sphCloud;
            probes          ((0.5 0.05 0) (0.52 0.1 0));
            interpolation   momentum;   // momentum | linear | shepard | wallParticles
            offset          2;          // in h, default the kernel radius
            patches         (slope);    // for the normals, default all walls
            sensorDiameter  0.09;       // average over the face, default 0
            writeControl    runTime;
            writeInterval   0.005;
        }
    \endverbatim

    Where the entries comprise:
    \table
        Property      | Description                           | Required | Default value
        type          | Type name: wallPressureProbes         | yes      |
        libs          | Library: (sph)                        | yes      |
        cloud         | Name of the sphCloud                  | no       | sphCloud
        probes        | Points on the walls                   | yes      |
        interpolation | momentum, linear, shepard or wallParticles | no | momentum
        offset        | Support centre inside the wall, in h  | no       | kernel radius
        patches       | Patches whose normals the probes take | no       | all walls
        sensorDiameter| Diameter of each sensor's face (m)    | no       | 0 (a point)
    \endtable

SourceFiles
    wallPressureProbes.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_wallPressureProbes_H
#define functionObjects_wallPressureProbes_H

#include "sphCloudFunctionObject.H"
#include "pointField.H"

namespace Foam
{
namespace functionObjects
{

class wallPressureProbes
:
    public sphCloudFunctionObject
{
    pointField probes_;
    wordList patchNames_;
    label interpolation_;
    scalar offset_;
    scalar sensorDiameter_;

    //- Outward normal and patch of the nearest wall face of each probe
    List<vector> normals_;
    labelList patchOf_;

    //- Offsets of each probe's face points (facePoints), the centre
    //  among them
    List<List<vector>> faces_;

    void findNormals();

    //- Offsets of the points a probe averages over, about `spacing`
    //  apart within the sensor's face (the centre alone without one)
    List<vector> facePoints(const vector& n, const scalar spacing) const;

public:

    TypeName("wallPressureProbes");

    wallPressureProbes
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );

    virtual bool read(const dictionary& dict);
    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
