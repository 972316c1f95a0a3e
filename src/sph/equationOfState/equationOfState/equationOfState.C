/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "equationOfState.H"
#include "sphCheck.H"

namespace Foam
{
    defineTypeNameAndDebug(equationOfState, 0);
    defineRunTimeSelectionTable(equationOfState, dictionary);
}


Foam::equationOfState::equationOfState
(
    const word& type,
    const dictionary& dict,
    const sphParameters& params
)
:
    coeffs_(dict.optionalSubDict(type + "Coeffs")),
    rho0_(sphCheck::positive<scalar>(coeffs_, "rho0", 1000)),
    c0_(0),
    U0_(0),
    delta_(0)
{
    const scalar g = mag(params.g);
    const scalar L = params.fluidHeight;

    if (coeffs_.found("c0"))
    {
        c0_ = sphCheck::positive<scalar>(coeffs_, "c0");
        Info<< "equationOfState: c0 = " << c0_ << " m/s (given)" << endl;
    }
    else
    {
        delta_ =
            sphCheck::inRange<scalar>(coeffs_, "densityVariation", 1e-4, 0.1, 0.01);
        U0_ =
            coeffs_.found("U0")
          ? sphCheck::positive<scalar>(coeffs_, "U0")
          : Foam::sqrt(2*g*L);
        const scalar U0 = U0_, delta = delta_;

        // The viscous term nu U0/(L delta) is checked once the viscosity
        // model exists (checkViscousBound): it needs c0 itself
        const scalar inertia = sqr(U0)/delta;
        const scalar body = g*L/delta;
        c0_ = Foam::sqrt(max(inertia, body));

        if (c0_ <= 0)
        {
            FatalIOErrorInFunction(coeffs_)
                << "Cannot estimate c0: no gravity, no U0 and no fluid height."
                << nl << "Give c0 in " << coeffs_.dictName() << exit(FatalIOError);
        }

        Info<< "equationOfState: c0 = " << c0_ << " m/s from Liu's estimate"
            << " c0^2 = max(U0^2/delta, g L/delta) with"
            << " U0 = " << U0 << (coeffs_.found("U0") ? " (given)" : " = sqrt(2 g H)")
            << ", L = H = " << L << ", delta = " << delta << "; terms "
            << inertia << ", " << body << endl;
    }
}


void Foam::equationOfState::checkViscousBound
(
    const scalar nu,
    const scalar L
) const
{
    // Liu's third bound, c0^2 >= nu U0/(L delta): negligible for water
    // (1e-6 of the inertial one in the tutorials), decisive for very
    // viscous flows
    if (delta_ > 0 && L > 0)
    {
        const scalar viscous = nu*U0_/(L*delta_);
        if (viscous > sqr(c0_))
        {
            FatalIOErrorInFunction(coeffs_)
                << "c0 = " << c0_ << " m/s from Liu's estimate is below its"
                << " viscous bound sqrt(nu U0/(L delta)) = "
                << Foam::sqrt(viscous) << " m/s (nu " << nu << ", U0 "
                << U0_ << ", L " << L << ", delta " << delta_ << ")" << nl
                << "    allowed: c0 >= " << Foam::sqrt(viscous) << ": give c0"
                << " in " << coeffs_.name() << exit(FatalIOError);
        }
    }
}


Foam::autoPtr<Foam::equationOfState> Foam::equationOfState::New
(
    const dictionary& dict,
    const sphParameters& params
)
{
    const word type(dict.getOrDefault<word>("equationOfState", "Tait"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown equationOfState " << type
            << " for keyword 'equationOfState'" << nl << nl
            << "Valid equationOfState types are:" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return cstrIter()(dict, params);
}
