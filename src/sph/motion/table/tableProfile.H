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

public:

    TypeName("table");

    table(const word& entryName, const dictionary& dict);

    virtual scalar value(const scalar t) const;

    virtual scalar derivative(const scalar t) const;
};

} // End namespace sphMotionProfiles
} // End namespace Foam

#endif
