/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::functionObjects::waveGauges

Description
    Free-surface elevation of an sphCloud at gauge positions.

    Up the vertical line (along -g) from each gauge point the wall-corrected
    water fraction (sphSampling::wetFraction, as alpha.sph) is sampled
    every `resolution` dx; the surface is the first height where it falls
    through 1/2, interpolated linearly between the samples around it
    (sphSampling::level; DualSPHysics' GaugeSwl finds the first crossing
    the same way). For a lattice of spacing dx that lies dx/2 above the top
    particles: where the fluid's own volume ends. Spray above the first
    crossing does not count; a gauge on a wall reads the same as one in the
    open. A gauge dry at its base is read from its first wet sample up (a
    layer held off the bed by the dynamic walls' stand-off); one dry all
    the way reads the base's height.

    Written to postProcessing/<name>/<startTime>/waveGauges.csv: columns
    t, then the elevation above `datum` of each gauge (eta_0, eta_1, ...),
    the gauge positions in the header comments.

Usage
    In system/controlDict:
    \verbatim
        gauges
        {
            type            waveGauges;
            libs            (sph);
            cloud           sphCloud;
            points          ((0.1 0 0) (0.25 0 0));   // bottom of each line
            height          1.0;        // line length along -g
            datum           0.4;        // elevation reference (still water)
            resolution      0.25;       // sample spacing in dx, default 0.25
            writeControl    runTime;
            writeInterval   0.01;
        }
    \endverbatim

    Where the entries comprise:
    \table
        Property   | Description                        | Required | Default value
        type       | Type name: waveGauges              | yes      |
        libs       | Library: (sph)                     | yes      |
        cloud      | Name of the sphCloud               | no       | sphCloud
        points     | Bottom of each gauge line          | yes      |
        height     | Length of the lines along -g       | yes      |
        datum      | Elevation reference (still water)  | no       | 0
        resolution | Sample spacing along a line, in dx | no       | 0.25
    \endtable

SourceFiles
    waveGauges.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_waveGauges_H
#define functionObjects_waveGauges_H

#include "sphCloudFunctionObject.H"
#include "pointField.H"

namespace Foam
{
namespace functionObjects
{

class waveGauges
:
    public sphCloudFunctionObject
{
    pointField points_;
    scalar height_;
    scalar datum_;
    scalar resolution_;

public:

    TypeName("waveGauges");

    waveGauges(const word& name, const Time& runTime, const dictionary& dict);

    virtual bool read(const dictionary& dict);
    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
