/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::frameAcceleration

Description
    A tank shaken as a whole (sloshing), solved in the tank's frame: every
    particle feels the inertial force of the frame's acceleration a(t) d
    on top of gravity,

        g_eff(t) = g - a(t) d

    with d a unit direction and a(t) any motionProfile (Function1 syntax).
    The mesh, the walls and the particles stay in the tank's frame, so the
    walls need no motion and the fluid never leaves the mesh; velocities
    and pressures are relative to the tank. The cloud uses g_eff in the
    momentum equation, in the walls' pressure (Adami's hydrostatic term)
    and in delta-SPH's hydrostatic correction, at each stage time.

    Shaking the tank by x(t) = X sin(omega t) is a(t) = -X omega^2
    sin(omega t): amplitude -X omega^2, frequency omega/(2 pi).

Usage
    In constant/sphProperties:
    \verbatim
        frameAcceleration
        {
            direction       (1 0 0);
            acceleration    sine;       // m/s^2, any supported Function1
            accelerationCoeffs { amplitude -0.21; frequency 0.95; }
        }
    \endverbatim

SourceFiles
    frameAcceleration.C

\*---------------------------------------------------------------------------*/

#ifndef frameAcceleration_H
#define frameAcceleration_H

#include "motionProfile.H"
#include "vector.H"

namespace Foam
{

class frameAcceleration
{
    vector direction_;
    autoPtr<motionProfile> acceleration_;

public:

    frameAcceleration(const dictionary& dict);

    //- From the frameAcceleration entry of dict; null without one
    static autoPtr<frameAcceleration> New(const dictionary& dict);

    //- Acceleration of the frame at time t
    vector acceleration(const scalar t) const
    {
        return acceleration_->value(t)*direction_;
    }

    //- Gravity felt in the frame at time t
    vector gravity(const vector& g, const scalar t) const
    {
        return g - acceleration(t);
    }
};

} // End namespace Foam

#endif
