/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::functionObjects::sphToMesh

Description
    Interpolates an sphCloud onto the cells of the background mesh at each
    write and writes the volume fields

        alpha.sph   volume fraction of the SPH fluid (see sphMeshInterpolation)
        U.sph       velocity
        p.sph       pressure (the equation of state's, relative to the free
                    surface, Pa)

    into the time directory, so probes, sample, isoSurface, foamToVTK and
    ParaView treat them like any finite-volume result. The start time is
    done on construction (the solver's loop runs function objects from the
    first step on). The fields stay registered, so function objects listed
    after this one (damBreakGauges with field alpha.sph) see the current
    values.

    With a reference case (an interFoam run of the same mesh), at every
    write whose time directory also exists there, the L1 difference of the
    volume fractions normalised by the mesh volume,

        L1 = sum_c |alpha.sph - alpha_ref| V_c / sum_c V_c

    (0 = identical; two disjoint bodies of water filling fractions f1 and
    f2 of the mesh give f1 + f2) is printed and appended to
    postProcessing/<name>/<time>/L1.csv (t, L1).

Usage
    In system/controlDict:
    \verbatim
        functions
        {
            sphToMesh
            {
                type            sphToMesh;
                libs            (sph);
                cloud           sphCloud;
                method          MLS;            // Shepard | MLS
                MLSCoeffs       { minRcond 1e-3; }
                wallCorrection  yes;
                reference       "../interFoam"; // optional, from the case
                referenceField  alpha.water;    // default alpha.water
                writeControl    writeTime;
            }
        }
    \endverbatim

    Where the entries comprise:
    \table
        Property           | Description                                         | Required | Default value
        type               | Type name: sphToMesh                                | yes      |
        libs               | Library: (sph)                                      | yes      |
        cloud              | Name of the sphCloud                                | no       | sphCloud
        method             | Interpolation: Shepard or MLS                       | no       | Shepard
        MLSCoeffs/minRcond | Conditioning below which MLS falls back, 1e-12 to 1 | no       | 1e-3
        wallCorrection     | Correct alpha for the support behind walls          | no       | yes
        reference          | Case whose referenceField gives the L1 difference   | no       | none
        referenceField     | Field of the reference case                         | no       | alpha.water
    \endtable

SourceFiles
    sphToMesh.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphToMesh_H
#define functionObjects_sphToMesh_H

#include "sphCloudFunctionObject.H"
#include "volFields.H"
#include "sphMeshInterpolation.H"

namespace Foam
{
namespace functionObjects
{

class sphToMesh
:
    public sphCloudFunctionObject
{
    autoPtr<sphMeshInterpolation> interp_;
    fileName reference_;
    word referenceField_;

    //- The registered field, created on first use
    template<class Type>
    GeometricField<Type, fvPatchField, volMesh>& field
    (
        const word& name,
        const dimensionSet& dims
    );

    //- L1 difference to the reference case at this time, if it has it
    void compare(const volScalarField& alpha);

public:

    TypeName("sphToMesh");

    sphToMesh(const word& name, const Time& runTime, const dictionary& dict);

    virtual bool read(const dictionary& dict);
    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
