/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sineProfile.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphMotionProfiles
{
    defineTypeNameAndDebug(sine, 0);
    addToRunTimeSelectionTable(motionProfile, sine, dictionary);
}
}


namespace
{
    Foam::autoPtr<Foam::motionProfile> optional
    (
        const Foam::word& name,
        const Foam::dictionary& dict,
        const Foam::scalar deflt
    )
    {
        using namespace Foam;
        if (dict.found(name, keyType::LITERAL))
        {
            return motionProfile::New(name, dict);
        }
        dictionary d;
        d.add(name, deflt);
        return motionProfile::New(name, d);
    }
}


Foam::sphMotionProfiles::sine::sine
(
    const word& entryName,
    const dictionary& dict
)
:
    motionProfile(entryName)
{
    const dictionary& coeffs = coeffsDict(entryName, dict);
    t0_ = coeffs.getOrDefault<scalar>("t0", 0);
    amplitude_ = motionProfile::New("amplitude", coeffs);
    frequency_ = motionProfile::New("frequency", coeffs);
    scale_ = optional("scale", coeffs, 1);
    level_ = optional("level", coeffs, 0);
}


Foam::scalar Foam::sphMotionProfiles::sine::value(const scalar t) const
{
    const scalar phi =
        Foam::constant::mathematical::twoPi*frequency_->value(t)*(t - t0_);
    return
        amplitude_->value(t)*Foam::sin(phi)*scale_->value(t)
      + level_->value(t);
}


Foam::scalar Foam::sphMotionProfiles::sine::derivative(const scalar t) const
{
    const scalar twoPi = Foam::constant::mathematical::twoPi;
    const scalar phi = twoPi*frequency_->value(t)*(t - t0_);
    const scalar dphi =
        twoPi*(frequency_->derivative(t)*(t - t0_) + frequency_->value(t));
    const scalar A = amplitude_->value(t);
    const scalar S = scale_->value(t);
    return
        (amplitude_->derivative(t)*Foam::sin(phi) + A*Foam::cos(phi)*dphi)*S
      + A*Foam::sin(phi)*scale_->derivative(t)
      + level_->derivative(t);
}
