/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphMotionProfiles::constant

Description
    A constant s (Function1 types constant, zero, one): derivative and second
    derivative 0.

SourceFiles
    constantProfile.C

\*---------------------------------------------------------------------------*/

#ifndef motionProfiles_constant_H
#define motionProfiles_constant_H

#include "motionProfile.H"

namespace Foam
{
namespace sphMotionProfiles
{

class constant
:
    public motionProfile
{
    scalar value_;

public:

    TypeName("constant");

    constant(const word& entryName, const dictionary& dict);

    virtual scalar value(const scalar) const { return value_; }

    virtual scalar derivative(const scalar) const { return 0; }
    virtual scalar secondDerivative(const scalar) const { return 0; }
};

} // End namespace sphMotionProfiles
} // End namespace Foam

#endif
