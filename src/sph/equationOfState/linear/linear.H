/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphEquationsOfState::linear

Description
    Linear (isothermal) equation of state, p = c0^2 (rho - rho0) (Morris,
    Fox & Zhu 1997).

Usage
    \verbatim
        equationOfState linear;
        linearCoeffs { rho0 1000; }
    \endverbatim

SourceFiles
    linear.C

\*---------------------------------------------------------------------------*/

#ifndef equationsOfState_linear_H
#define equationsOfState_linear_H

#include "equationOfState.H"

namespace Foam
{
namespace sphEquationsOfState
{

class linear
:
    public equationOfState
{
    scalar c02_;

public:

    TypeName("linear");

    linear(const dictionary& dict, const sphParameters& params);

    virtual scalar p(const scalar rho) const { return c02_*(rho - rho0_); }
    virtual scalar rho(const scalar p) const { return rho0_ + p/c02_; }
    virtual scalar c(const scalar) const { return c0_; }
    virtual scalar exponent() const { return 1; }
    virtual void pressure(const UList<scalar>& rho, UList<scalar>& p) const;

    //- c0^2 (ln r + 1/r - 1), r = rho/rho0
    virtual scalar elasticEnergy(const scalar rho) const
    {
        const scalar r = rho/rho0_;
        return c02_*(Foam::log(r) + 1/r - 1);
    }
};

} // End namespace sphEquationsOfState
} // End namespace Foam

#endif
