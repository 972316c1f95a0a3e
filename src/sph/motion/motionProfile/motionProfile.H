/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::motionProfile

Description
    A scalar function of time s(t) read with OpenFOAM's Function1 syntax,
    together with its exact derivative ds/dt. OpenFOAM's Function1 has no
    derivative, and a finite difference of positions would lag the motion,
    so each supported Function1 type has a profile that knows its slope:

        constant, zero, one         0
        table, tableFile, csvFile   slope of the linear interpolant (the
                                    segment holding t; 0 outside the table
                                    unless outOfBounds repeat)
        polynomial                  sum c_i e_i t^(e_i - 1)
        sine                        product rule on v1912's
                                    A(t) sin(2 pi f(t) (t - t0)) s(t) + l(t),
                                    A, f, s, l profiles themselves

    Any other type stops with a FatalIOError listing these.

    The second derivative (the wall acceleration of Adami's wall pressure
    and of the probes) is exact where s is smooth: 0 (constant),
    sum c_i e_i (e_i - 1) t^(e_i - 2) (polynomial), the product rule
    (sine). A piecewise-linear table has no bounded second derivative: its
    exact one is a sum of impulses, the slope jump at each knot. The table
    spreads each impulse over the knot's window, from the middle of the
    segment before to the middle of the segment after (the window
    (t_{i+1} - t_{i-1})/2): the velocity change across the window is the
    slope jump, and |d2s/dt2| <= slope jump/window. A finite difference of
    the velocity over a short e would give 0 between knots and
    slope jump/(2 e) within e of one.

Usage
    Any Function1 entry of a supported type, e.g.
    \verbatim
        displacement    table ((0 0) (1 0.1) (2 0));
        displacement    polynomial ((0.1 2) (-0.01 3));
        displacement    sine;
        displacementCoeffs { amplitude 0.05; frequency 1.2; level 0.05; t0 0.2; }
    \endverbatim

SourceFiles
    motionProfile.C

\*---------------------------------------------------------------------------*/

#ifndef motionProfile_H
#define motionProfile_H

#include "runTimeSelectionTables.H"
#include "dictionary.H"
#include "autoPtr.H"

namespace Foam
{

class motionProfile
{
protected:

    const word name_;

public:

    TypeName("motionProfile");

    declareRunTimeSelectionTable
    (
        autoPtr,
        motionProfile,
        dictionary,
        (const word& entryName, const dictionary& dict),
        (entryName, dict)
    );

    explicit motionProfile(const word& entryName)
    :
        name_(entryName)
    {}

    //- Select by the Function1 type of entry entryName of dict
    static autoPtr<motionProfile> New
    (
        const word& entryName,
        const dictionary& dict
    );

    //- The dictionary Function1 reads the coefficients of entryName from
    static const dictionary& coeffsDict
    (
        const word& entryName,
        const dictionary& dict
    );

    virtual ~motionProfile() = default;

    const word& name() const { return name_; }

    //- s(t)
    virtual scalar value(const scalar t) const = 0;

    //- ds/dt(t), exact
    virtual scalar derivative(const scalar t) const = 0;

    //- d2s/dt2(t): exact for smooth profiles, bounded for tables
    virtual scalar secondDerivative(const scalar t) const = 0;
};

} // End namespace Foam

#endif
