/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "frameAcceleration.H"

Foam::frameAcceleration::frameAcceleration(const dictionary& dict)
:
    direction_(dict.get<vector>("direction")),
    acceleration_(motionProfile::New("acceleration", dict))
{
    if (mag(direction_) < SMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Invalid direction " << direction_ << " in " << dict.name()
            << ": a zero vector" << nl
            << "    allowed range: |direction| > 0, e.g. direction (1 0 0);"
            << exit(FatalIOError);
    }
    direction_ /= mag(direction_);
    Info<< "frameAcceleration: " << acceleration_->type() << " along "
        << direction_ << ", a(0) = " << acceleration_->value(0) << endl;
}


Foam::autoPtr<Foam::frameAcceleration> Foam::frameAcceleration::New
(
    const dictionary& dict
)
{
    const dictionary* d = dict.findDict("frameAcceleration");
    return d ? autoPtr<frameAcceleration>::New(*d) : nullptr;
}
