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
    fluid height and U0 = sqrt(2 |g| L) unless given.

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

public:

    TypeName("equationOfState");

    declareRunTimeSelectionTable
    (
        autoPtr,
        equationOfState,
        dictionary,
        (const dictionary& dict, sphParameters& params),
        (dict, params)
    );

    //- Reads rho0 and c0 (or estimates c0) and stores them in params
    equationOfState
    (
        const word& type,
        const dictionary& dict,
        sphParameters& params
    );

    static autoPtr<equationOfState> New
    (
        const dictionary& dict,
        sphParameters& params
    );

    virtual ~equationOfState() = default;

    scalar rho0() const { return rho0_; }
    scalar c0() const { return c0_; }

    virtual scalar p(const scalar rho) const = 0;

    //- Inverse: density giving pressure p
    virtual scalar rho(const scalar p) const = 0;

    //- Speed of sound at density rho
    virtual scalar c(const scalar rho) const = 0;

    //- p = p(rho) for a whole array
    virtual void pressure(const UList<scalar>& rho, UList<scalar>& p) const = 0;
};

} // End namespace Foam

#endif
