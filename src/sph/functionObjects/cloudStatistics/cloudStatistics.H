/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::functionObjects::cloudStatistics

Description
    Health of an sphCloud over a run, checked at every time step and
    written at every write time: the figures that say whether a long run
    stayed physical.

        nFluid       fluid particles
        massError    (fluid mass - initial fluid mass)/initial fluid mass
        maxDensity   max over fluid particles and over all steps since the
                     previous write of |rho/rho0 - 1|
        nOverLimit   max over the steps since the previous write of the
                     number of fluid particles with |rho/rho0 - 1| >
                     densityLimit (default 0.03, the paper's bound): tells
                     a few particles at an impact from the bulk
        maxSpeed     max |U| of the fluid over the steps since the
                     previous write (a still tank's spurious speed)
        nNonFinite   fluid particles with a non-finite x, U or rho
        nOutside     fluid particles outside the mesh: outside its bounding
                     box (every step) or in no cell (at write times).
                     Particles above the mesh are not counted when
                     `openTop` is on (splash over an open tank).

    Columns of postProcessing/<name>/<startTime>/cloudStatistics.csv:
    t, nFluid, massError, maxDensity, nOverLimit, maxSpeed, nNonFinite,
    nOutside.
    At the end of the run it prints the extremes over the whole run.

Usage
    \verbatim
        statistics
        {
            type        cloudStatistics;
            libs        (sph);
            writeControl writeTime;     // default: a row every time step
            cloud       sphCloud;
            openTop     true;       // default true
            densityLimit 0.03;      // default 0.03
        }
    \endverbatim

    Where the entries comprise:
    \table
        Property     | Description                                         | Required | Default value
        type         | Type name: cloudStatistics                          | yes      |
        libs         | Library: (sph)                                      | yes      |
        cloud        | Name of the sphCloud                                | no       | sphCloud
        openTop      | Fluid above the mesh top is spray, not a leak       | no       | true
        densityLimit | Count fluid with abs(rho/rho0 - 1) above it, 0 to 1 | no       | 0.03
        writeControl | When a row is written                               | no       | timeStep
    \endtable

SourceFiles
    cloudStatistics.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_cloudStatistics_H
#define functionObjects_cloudStatistics_H

#include "sphCloudFunctionObject.H"

namespace Foam
{

class sphCloud;

namespace functionObjects
{

class cloudStatistics
:
    public sphCloudFunctionObject
{
    bool openTop_;
    scalar densityLimit_;

    //- Time index of the last sweep and the fluid mass it found
    label sweepIndex_;
    scalar mass_;
    scalar mass0_;
    scalar maxDensityWrite_;
    scalar maxDensityRun_;
    label nOverLimitWrite_;
    scalar maxMassErrorRun_;
    label maxOutsideRun_;
    label maxNonFiniteRun_;
    label nOutsideWrite_;
    label nNonFiniteWrite_;
    scalar maxSpeedWrite_;

    //- Fluid mass, max density deviation, non-finite and outside-box
    //  counts, max speed of the finite fluid particles
    void sweep
    (
        const sphCloud& cloud,
        scalar& mass,
        scalar& maxDensity,
        label& nOverLimit,
        label& nNonFinite,
        label& nOutside,
        scalar& maxSpeed
    ) const;

    //- Fluid particles inside the bounding box but in no mesh cell
    label countOutsideCells(const sphCloud& cloud) const;

public:

    TypeName("cloudStatistics");

    cloudStatistics(const word& name, const Time& runTime, const dictionary& dict);

    virtual bool read(const dictionary& dict);
    virtual bool execute();
    virtual bool write();
    virtual bool end();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
