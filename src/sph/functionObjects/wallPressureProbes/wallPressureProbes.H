/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::functionObjects::wallPressureProbes

Description
    Fluid pressure of an sphCloud at points on the walls, kernel-interpolated
    from the fluid particles (sphSampling: `linear`, the default, or
    `shepard`). A probe with no fluid particle within the kernel support
    (a dry wall) reads 0.

    Written to postProcessing/<name>/<startTime>/wallPressure.csv: columns
    t, p_0, p_1, ... (Pa, gauge pressure of the equation of state), the probe
    positions in the header comments.

Usage
    In system/controlDict:
    \verbatim
        wallPressure
        {
            type            wallPressureProbes;
            libs            (sph);
            cloud           sphCloud;
            probes          ((0.5 0.05 0) (0.52 0.1 0));
            interpolation   linear;     // linear | shepard
            writeControl    runTime;
            writeInterval   0.005;
        }
    \endverbatim

SourceFiles
    wallPressureProbes.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_wallPressureProbes_H
#define functionObjects_wallPressureProbes_H

#include "fvMeshFunctionObject.H"
#include "OFstream.H"
#include "pointField.H"

namespace Foam
{
namespace functionObjects
{

class wallPressureProbes
:
    public fvMeshFunctionObject
{
    word cloudName_;
    pointField probes_;
    label interpolation_;
    autoPtr<OFstream> file_;

public:

    TypeName("wallPressureProbes");

    wallPressureProbes
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );

    virtual bool read(const dictionary& dict);
    virtual bool execute();
    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
