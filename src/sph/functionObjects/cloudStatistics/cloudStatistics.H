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
    nOutside, kinetic, potential, elastic, energy, removedMass; the first
    row is the start time's.

        massError    (fluid mass + removedMass)/(the first row's) - 1
        removedMass  mass of the fluid that went over the top of a wall and
                     was removed since this run started (kg, per metre of
                     depth in 2D): a tank's overtopping

        kinetic      sum m |U|^2/2 of the fluid (J, per metre of depth in 2D)
        potential    sum -m g.x of the fluid, g of constant/g
        elastic      sum m e(rho), e the work of compression from rho0
                     (equationOfState::elasticEnergy)
        energy       their sum: without viscosity, diffusion and walls'
                     work it is what the scheme conserves; it can only fall
                     in a fixed tank. A shaken tank's (frameAcceleration)
                     rises with the work of the frame's force.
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
#include "sphCloudSurvey.H"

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

    //- Where fluid may be, built from the cloud's at the first sweep
    mutable autoPtr<sphCloudSurvey::domain> domain_;

    //- Time index of the last sweep and the fluid mass it found
    label sweepIndex_;
    scalar mass_;

    //- The cloud's mass removed over the top of a wall, at the last sweep
    scalar removed_;
    scalar mass0_;
    //- Kinetic and potential energy of the fluid at the last sweep
    scalar kinetic_;
    scalar potential_;
    scalar maxDensityWrite_;
    scalar maxDensityRun_;
    label nOverLimitWrite_;
    scalar maxMassErrorRun_;
    label maxOutsideRun_;
    label maxNonFiniteRun_;
    label nOutsideWrite_;
    label nNonFiniteWrite_;
    scalar maxSpeedWrite_;

    //- The cloud's survey with this object's density limit and domain
    sphCloudSurvey sweep(const sphCloud& cloud) const;

    //- Elastic energy of the fluid, sum m e(rho) (equationOfState)
    scalar elasticEnergy(const sphCloud& cloud) const;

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
