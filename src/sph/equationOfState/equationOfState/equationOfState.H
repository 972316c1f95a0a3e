/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::equationOfState

Description
    Run-time selectable pressure-density relation of weakly compressible SPH.
    Evaluated once per particle per rate evaluation (not per pair), so a
    virtual call over the whole array costs nothing measurable.

    The reference sound speed c0 is read from <type>Coeffs or, when absent,
    set from Liu & Liu (2003) eq. 4 in its dimensionally consistent form

        c0^2 = max(U0^2/delta, nu U0/(L delta), |g| L/delta)

    with delta the allowed density variation (default 0.01), L the initial
    fluid height and U0 = sqrt(2 |g| L) unless given. The viscosity nu is
    the pair loop's, which is built after the equation of state (its
    artificial viscosity and density diffusion need c0): the estimate takes
    the first and last bounds, and checkViscousBound() stops a case whose
    viscous bound is the largest (none of the tutorials comes near it).

Usage
    \verbatim
        equationOfState Tait;           // Tait | linear
        TaitCoeffs
        {
            rho0                1000;
            gamma               7;
            // c0               24;     // default: Liu's estimate
            densityVariation    0.01;   // delta of that estimate
            // U0               2.4;    // default sqrt(2 g H)
        }
    \endverbatim

    Where the entries comprise (in constant/sphProperties):
    \table
        Property                      | Description                        | Required | Default value
        equationOfState               | Tait or linear                     | no       | Tait
        <type>Coeffs/rho0             | Reference density (kg/m^3), > 0    | no       | 1000
        <type>Coeffs/c0               | Reference sound speed (m/s), > 0   | no       | Liu's estimate
        <type>Coeffs/densityVariation | delta of the estimate, 1e-4 to 0.1 | no       | 0.01
        <type>Coeffs/U0               | Speed of the estimate (m/s), > 0   | no       | sqrt(2 g H)
        TaitCoeffs/gamma              | Tait exponent, 1 to 10             | no       | 7
    \endtable

SourceFiles
    equationOfState.C

\*---------------------------------------------------------------------------*/

#ifndef equationOfState_H
#define equationOfState_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "scalarField.H"
#include "sphParameters.H"

namespace Foam
{

class equationOfState
{
protected:

    const dictionary coeffs_;
    scalar rho0_;
    scalar c0_;

    //- Characteristic speed and density variation of Liu's estimate (0
    //  when c0 is given)
    scalar U0_;
    scalar delta_;

public:

    TypeName("equationOfState");

    declareRunTimeSelectionTable
    (
        autoPtr,
        equationOfState,
        dictionary,
        (const dictionary& dict, const sphParameters& params),
        (dict, params)
    );

    //- Reads rho0 and c0, or estimates c0 from g and the fluid height
    equationOfState
    (
        const word& type,
        const dictionary& dict,
        const sphParameters& params
    );

    static autoPtr<equationOfState> New
    (
        const dictionary& dict,
        const sphParameters& params
    );

    virtual ~equationOfState() = default;

    scalar rho0() const { return rho0_; }
    scalar c0() const { return c0_; }

    //- Fatal when c0 was estimated and lies below Liu's viscous bound
    //  sqrt(nu U0/(L delta)) for the viscosity nu of the pair loop
    void checkViscousBound(const scalar nu, const scalar L) const;

    virtual scalar p(const scalar rho) const = 0;

    //- Inverse: density giving pressure p
    virtual scalar rho(const scalar p) const = 0;

    //- Speed of sound at density rho
    virtual scalar c(const scalar rho) const = 0;

    //- p = p(rho) for a whole array
    virtual void pressure(const UList<scalar>& rho, UList<scalar>& p) const = 0;

    //- Elastic energy per unit mass stored at density rho, the work of
    //  compression from rho0: e = integral of p/rho^2 drho. With the
    //  kinetic and potential energy it is what the inviscid scheme
    //  conserves (cloudStatistics' energy column)
    virtual scalar elasticEnergy(const scalar rho) const = 0;

    //- gamma of p = B((rho/rho0)^gamma - 1), B = rho0 c0^2/gamma, so that
    //  c^2 = c0^2 (rho/rho0)^(gamma - 1): delta-SPH's hydrostatic density
    //  gradient rho g/c^2 needs it (the linear form is gamma = 1)
    virtual scalar exponent() const = 0;
};

} // End namespace Foam

#endif
