/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::functionObjects::wallForces

Description
    Pressure force of the fluid on each listed planar wall patch of an
    sphCloud:

        F = sum_i p(x_i) n A_i

    n the outward normal of the patch (the fluid pushes the wall outward),
    x_i the centres of a lattice of spacing about `spacing` dx on the patch
    (segments of the patch's in-plane extent in 2D, squares in 3D) and A_i
    their lengths (2D: force per unit width, N/m) or areas (3D, N). p is
    the wall pressure of wallPressureProbes (sphSampling::wallPressure,
    about `offset` h inside, `momentum` by default): dry points read 0. Points of a moving patch move with it. In
    3D the lattice spans the patch's bounding rectangle and keeps the
    points just inside the mesh, so a non-rectangular patch is followed to
    within a spacing.

    Written to postProcessing/<name>/<startTime>/wallForces.csv: columns
    t, then <patch>_Fx, <patch>_Fy, <patch>_Fz for each patch.

Usage
    In system/controlDict:
    \verbatim
        wallForces
        {
            type            wallForces;
            libs            (sph);
            cloud           sphCloud;
            patches         (slope piston);
            spacing         1;          // in dx, default 1
            interpolation   momentum;   // momentum | linear | shepard
            offset          2;          // in h, default the kernel radius
            writeControl    runTime;
            writeInterval   0.005;
        }
    \endverbatim

    Where the entries comprise:
    \table
        Property      | Description                                 | Required | Default value
        type          | Type name: wallForces                       | yes      |
        libs          | Library: (sph)                              | yes      |
        cloud         | Name of the sphCloud                        | no       | sphCloud
        patches       | Wall patches to integrate the pressure over | yes      |
        spacing       | Spacing of the integration points, in dx    | no       | 1
        interpolation | momentum, linear or shepard                 | no       | momentum
        offset        | Support centre inside the wall, in h        | no       | kernel radius
    \endtable

SourceFiles
    wallForces.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_wallForces_H
#define functionObjects_wallForces_H

#include "sphCloudFunctionObject.H"
#include "pointField.H"
#include "scalarField.H"

namespace Foam
{
namespace functionObjects
{

class wallForces
:
    public sphCloudFunctionObject
{
    wordList patchNames_;
    scalar spacing_;
    label interpolation_;
    scalar offset_;

    //- Per patch: mesh patch id, sample points, their areas, outward normal
    labelList patchIds_;
    List<pointField> points_;
    List<scalarField> areas_;
    List<vector> normals_;

    //- Sample lattice of each patch at spacing dx
    void makePoints(const scalar dx);

public:

    TypeName("wallForces");

    wallForces(const word& name, const Time& runTime, const dictionary& dict);

    virtual bool read(const dictionary& dict);
    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
