/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphMotionProfiles::sine

Description
    OpenFOAM v1912's sine Function1 with its exact derivative:

        s(t)  = A(t) sin(phi) S(t) + L(t),   phi = 2 pi f(t) (t - t0)
        ds/dt = (A' sin(phi) + A cos(phi) phi') S + A sin(phi) S' + L'
        phi'  = 2 pi (f' (t - t0) + f)

    and second derivative, with G = A S:

        d2s/dt2 = G'' sin(phi) + (2 G' phi' + G phi'') cos(phi)
                - G phi'^2 sin(phi) + L''
        G'  = A' S + A S',   G'' = A'' S + 2 A' S' + A S''
        phi'' = 2 pi (f'' (t - t0) + 2 f')

    (a table A, f, S or L enters with its own bounded second derivative,
    motionProfile.H). For constant A, f, S: -A S (2 pi f)^2 sin(phi).

    amplitude A, frequency f, scale S and level L are profiles (numbers or
    any supported type); t0 defaults to 0, scale to 1, level to 0 (v1912
    requires scale and level; they are optional here).

    A smooth piston stroke of length S from rest: amplitude S/2, level S/2,
    t0 = T/4 gives s = S/2 (1 - cos(2 pi t/T)), zero velocity at t = 0.

SourceFiles
    sineProfile.C

\*---------------------------------------------------------------------------*/

#ifndef motionProfiles_sine_H
#define motionProfiles_sine_H

#include "motionProfile.H"

namespace Foam
{
namespace sphMotionProfiles
{

class sine
:
    public motionProfile
{
    scalar t0_;
    autoPtr<motionProfile> amplitude_;
    autoPtr<motionProfile> frequency_;
    autoPtr<motionProfile> scale_;
    autoPtr<motionProfile> level_;

public:

    TypeName("sine");

    sine(const word& entryName, const dictionary& dict);

    virtual scalar value(const scalar t) const;

    virtual scalar derivative(const scalar t) const;
    virtual scalar secondDerivative(const scalar t) const;
};

} // End namespace sphMotionProfiles
} // End namespace Foam

#endif
