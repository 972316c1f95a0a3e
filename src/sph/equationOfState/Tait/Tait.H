/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphEquationsOfState::Tait

Description
    Tait (Batchelor 1967) equation of state, the paper's eq. 3:

        p = B [(rho/rho0)^gamma - 1],   B = rho0 c0^2/gamma

    c(rho) = c0 (rho/rho0)^((gamma - 1)/2).

Usage
    \verbatim
        equationOfState Tait;
        TaitCoeffs { rho0 1000; gamma 7; }
    \endverbatim

SourceFiles
    Tait.C

\*---------------------------------------------------------------------------*/

#ifndef equationsOfState_Tait_H
#define equationsOfState_Tait_H

#include "equationOfState.H"

namespace Foam
{
namespace sphEquationsOfState
{

class Tait
:
    public equationOfState
{
    scalar gamma_;
    scalar B_;

public:

    TypeName("Tait");

    Tait(const dictionary& dict, const sphParameters& params);

    virtual scalar p(const scalar rho) const;
    virtual scalar rho(const scalar p) const;
    virtual scalar c(const scalar rho) const;
    virtual scalar exponent() const { return gamma_; }
    virtual void pressure(const UList<scalar>& rho, UList<scalar>& p) const;

    //- B/rho0 ((r^(gamma-1) - 1)/(gamma - 1) + 1/r - 1), r = rho/rho0
    virtual scalar elasticEnergy(const scalar rho) const;
};

} // End namespace sphEquationsOfState
} // End namespace Foam

#endif
