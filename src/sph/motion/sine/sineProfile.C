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


Foam::scalar
Foam::sphMotionProfiles::sine::secondDerivative(const scalar t) const
{
    const scalar twoPi = Foam::constant::mathematical::twoPi;
    const scalar f = frequency_->value(t);
    const scalar df = frequency_->derivative(t);
    const scalar phi = twoPi*f*(t - t0_);
    const scalar dphi = twoPi*(df*(t - t0_) + f);
    const scalar d2phi =
        twoPi*(frequency_->secondDerivative(t)*(t - t0_) + 2*df);

    const scalar A = amplitude_->value(t);
    const scalar dA = amplitude_->derivative(t);
    const scalar S = scale_->value(t);
    const scalar dS = scale_->derivative(t);

    const scalar G = A*S;
    const scalar dG = dA*S + A*dS;
    const scalar d2G =
        amplitude_->secondDerivative(t)*S + 2*dA*dS
      + A*scale_->secondDerivative(t);

    const scalar sinPhi = Foam::sin(phi);
    return
        (d2G - G*dphi*dphi)*sinPhi
      + (2*dG*dphi + G*d2phi)*Foam::cos(phi)
      + level_->secondDerivative(t);
}
