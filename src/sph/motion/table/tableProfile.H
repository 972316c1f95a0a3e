/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphMotionProfiles::table

Description
    OpenFOAM's table, tableFile and csvFile Function1s (linear
    interpolation). The value is the Function1's own; the derivative is the
    slope of the segment holding t, so positions and velocities agree
    exactly. At a knot the later segment is used. Outside the table the
    derivative is 0 (clamp, warn, error), or the table repeats
    (outOfBounds repeat).

    The second derivative is bounded (motionProfile.H): the slope jump at
    knot k spread over the window from the middle of segment k-1 to the
    middle of segment k, i.e. the velocity interpolated linearly between
    the segment middles:

        d2s/dt2 = (sigma_k - sigma_{k-1})/((t_{k+1} - t_{k-1})/2)

    with sigma_k the slope of segment k: the usual three-point second
    difference of the knots, |d2s/dt2| <= slope jump/shortest adjacent
    segment. Past an end of the table (clamp) the slope is 0 over a mirror
    of the end segment, so the impulse of starting and stopping is kept;
    with outOfBounds repeat the segments wrap around.

Usage
    \verbatim
        displacement table ((0 0) (0.5 0.02) (1 0.08) (2 0.1));
        displacement tableFile;
        displacementCoeffs { file "<constant>/piston.dat"; outOfBounds clamp; }
        displacement csvFile;
        displacementCoeffs
        {
            nHeaderLine 1; refColumn 0; componentColumns (1);
            separator ","; mergeSeparators no; file "<constant>/piston.csv";
        }
    \endverbatim

SourceFiles
    tableProfile.C

\*---------------------------------------------------------------------------*/

#ifndef motionProfiles_table_H
#define motionProfiles_table_H

#include "motionProfile.H"
#include "Function1.H"
#include "scalarField.H"

namespace Foam
{
namespace sphMotionProfiles
{

class table
:
    public motionProfile
{
    autoPtr<Function1<scalar>> function_;
    scalarField t_;
    scalarField s_;
    bool repeat_;

    //- Window edges (segment middles, with the end or wrapped segments)
    //  and the constant second derivative between consecutive edges
    scalarField edges_;
    scalarField accel_;

    //- Fill edges_ and accel_ from the knots
    void setAccelerations();

public:

    TypeName("table");

    table(const word& entryName, const dictionary& dict);

    virtual scalar value(const scalar t) const;

    virtual scalar derivative(const scalar t) const;
    virtual scalar secondDerivative(const scalar t) const;
};

} // End namespace sphMotionProfiles
} // End namespace Foam

#endif
