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
    sphParameters& params
)
:
    coeffs_(dict.optionalSubDict(type + "Coeffs")),
    rho0_(sphCheck::positive<scalar>(coeffs_, "rho0", 1000)),
    c0_(0)
{
    params.rho0 = rho0_;

    if (coeffs_.found("c0"))
    {
        c0_ = sphCheck::positive<scalar>(coeffs_, "c0");
        Info<< "equationOfState: c0 = " << c0_ << " m/s (given)" << endl;
    }
    else
    {
        const scalar delta =
            sphCheck::inRange<scalar>(coeffs_, "densityVariation", 1e-4, 0.1, 0.01);
        const scalar g = mag(params.g);
        const scalar L = params.fluidHeight;
        const scalar U0 =
            coeffs_.found("U0")
          ? sphCheck::positive<scalar>(coeffs_, "U0")
          : Foam::sqrt(2*g*L);

        const scalar inertia = sqr(U0)/delta;
        const scalar viscous = L > 0 ? params.nu*U0/(L*delta) : 0;
        const scalar body = g*L/delta;
        c0_ = Foam::sqrt(max(inertia, max(viscous, body)));

        if (c0_ <= 0)
        {
            FatalIOErrorInFunction(coeffs_)
                << "Cannot estimate c0: no gravity, no U0 and no fluid height."
                << nl << "Give c0 in " << coeffs_.dictName() << exit(FatalIOError);
        }

        Info<< "equationOfState: c0 = " << c0_ << " m/s from Liu's estimate"
            << " c0^2 = max(U0^2/delta, nu U0/(L delta), g L/delta) with"
            << " U0 = " << U0 << (coeffs_.found("U0") ? " (given)" : " = sqrt(2 g H)")
            << ", L = H = " << L << ", delta = " << delta << "; terms "
            << inertia << ", " << viscous << ", " << body << endl;
    }

    params.c0 = c0_;
    if (params.U0 <= 0)
    {
        params.U0 = Foam::sqrt(2*mag(params.g)*params.fluidHeight);
    }
}


Foam::autoPtr<Foam::equationOfState> Foam::equationOfState::New
(
    const dictionary& dict,
    sphParameters& params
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
