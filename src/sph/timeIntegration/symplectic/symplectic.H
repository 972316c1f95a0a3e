/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphTimeIntegrations::symplectic

Description
    Symplectic position-Verlet scheme (Leimkuhler et al. 1996, as used in
    DualSPHysics), second order, time reversible without viscosity:

        half step:  x' = x + dt/2 (u + xsph),  u' = u + dt/2 a,
                    rho' = rho + dt/2 drho
        rates at the half step
        full step:  u'' = u + dt a',  x'' = x' + dt/2 (u'' + xsph'),
                    rho'' = rho (2 - e)/(2 + e),  e = -(drho'/rho') dt

Usage
    \verbatim
        timeIntegration symplectic;
    \endverbatim

SourceFiles
    symplectic.C

\*---------------------------------------------------------------------------*/

#ifndef sphTimeIntegrations_symplectic_H
#define sphTimeIntegrations_symplectic_H

#include "sphTimeIntegration.H"

namespace Foam
{
namespace sphTimeIntegrations
{

class symplectic
:
    public sphTimeIntegration
{
public:

    TypeName("symplectic");

    symplectic(const dictionary& dict)
    :
        sphTimeIntegration(dict)
    {}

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
