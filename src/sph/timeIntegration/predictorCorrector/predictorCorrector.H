/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphTimeIntegrations::predictorCorrector

Description
    Predictor-corrector (midpoint) scheme of Monaghan (1989), second order:

        predictor:  phi' = phi + dt/2 dphi/dt(phi)
        corrector:  phi'' = phi + dt dphi/dt(phi')

    for phi = x (moving with u + xsph), u and rho.

Usage
    \verbatim
        timeIntegration predictorCorrector;
    \endverbatim

SourceFiles
    predictorCorrector.C

\*---------------------------------------------------------------------------*/

#ifndef sphTimeIntegrations_predictorCorrector_H
#define sphTimeIntegrations_predictorCorrector_H

#include "sphTimeIntegration.H"

namespace Foam
{
namespace sphTimeIntegrations
{

class predictorCorrector
:
    public sphTimeIntegration
{
public:

    TypeName("predictorCorrector");

    predictorCorrector(const dictionary& dict)
    :
        sphTimeIntegration(dict)
    {
        keepPositions_ = true;
    }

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
