/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphTimeIntegrations::leapfrog

Description
    Kick-drift-kick leapfrog (velocity Verlet) with one force evaluation per
    time step: the rates at the end of a step are those at the start of the
    next. symplectic and predictorCorrector evaluate twice per step at the
    same acoustic limit, so this costs half as much per second simulated.

        kick:   u' = u + dt/2 a
        drift:  x'' = x + dt (u' + xsph),  rho* = rho + dt drho
        rates at (x'', u' + dt/2 a, rho*)
        kick:   u'' = u' + dt/2 a'',  rho'' = rho + dt/2 (drho + drho'')

    The rates depend on velocity (viscosity, continuity) and density, so
    they are evaluated at the predicted velocity u + dt a and density rho*
    (as in the velocity-Verlet schemes of SPH codes): second order in dt,
    not time reversible. Convergence to symplectic as dt shrinks is tested
    (tests/clients/integratorConvergence.py).

Usage
    \verbatim
        timeIntegration leapfrog;
    \endverbatim

SourceFiles
    leapfrog.C

\*---------------------------------------------------------------------------*/

#ifndef sphTimeIntegrations_leapfrog_H
#define sphTimeIntegrations_leapfrog_H

#include "sphTimeIntegration.H"

namespace Foam
{
namespace sphTimeIntegrations
{

class leapfrog
:
    public sphTimeIntegration
{
    //- drho/dt at the start of the step
    scalarField drho0_;

public:

    TypeName("leapfrog");

    leapfrog(const dictionary& dict)
    :
        sphTimeIntegration(dict)
    {}

    virtual bool endRatesCurrent() const { return true; }

    virtual void advance
    (
        sphParticles& P,
        sphRates& R,
        const std::function<void(const scalar)>& evaluate,
        const scalar dt
    );
};

} // End namespace sphTimeIntegrations
} // End namespace Foam

#endif
