/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphTimeIntegration

Description
    Run-time selectable second-order time integrator, and the adaptive time
    step of the paper's eq. 10 (Monaghan 1989, Morris et al. 1997):

        dt = min( Ca h/c_max,  Cf min_a sqrt(h/|f_a|),  Cv h^2/nu )

    with Ca = 0.25, Cf = 0.25, Cv = 0.125 by default. (The printed eq. 10
    nests the viscous limit inside the force limit; they are separate
    limits in the sources.)

    Fluid particles are integrated in x, u and rho; wall particles in rho
    only, by whatever rate the wall model gives them (zero for Adami). The
    integrators never move walls nor constrain their state: the rates are
    evaluated through a callback given the stage time, in which the cloud
    lets the wall model constrain the walls (wallBoundary) and places
    moving walls (wallMotion) first.

Usage
    \verbatim
        timeIntegration  symplectic;   // symplectic | predictorCorrector | leapfrog
        timeStep
        {
            acousticCoeff   0.25;
            forceCoeff      0.25;
            viscousCoeff    0.125;
        }
    \endverbatim

    Where the entries comprise (in constant/sphProperties):
    \table
        Property               | Description                      | Required | Default value
        timeIntegration        | symplectic, predictorCorrector or leapfrog | no       | symplectic
        timeStep/acousticCoeff | Ca, 1e-3 to 1                    | no       | 0.25
        timeStep/forceCoeff    | Cf, 1e-3 to 1                    | no       | 0.25
        timeStep/viscousCoeff  | Cv, 1e-3 to 1                    | no       | 0.125
    \endtable

SourceFiles
    sphTimeIntegration.C

\*---------------------------------------------------------------------------*/

#ifndef sphTimeIntegration_H
#define sphTimeIntegration_H

#include "runTimeSelectionTables.H"
#include "sphParticles.H"
#include "sphRates.H"
#include <functional>

namespace Foam
{

class sphTimeIntegration
{
protected:

    //- Start-of-step state (x0_ only for a scheme that sets
    //  keepPositions_: symplectic advances x in place)
    pointField x0_;
    vectorField U0_;
    scalarField rho0_;
    bool keepPositions_ = false;

    void saveState(const sphParticles& P);

    //- Save the start-of-step state, then advance x, u and rho by dt/2
    //  with the rates R (the predictor both schemes share)
    void halfStep(sphParticles& P, const sphRates& R, const scalar dt);

public:

    TypeName("sphTimeIntegration");

    declareRunTimeSelectionTable
    (
        autoPtr,
        sphTimeIntegration,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    sphTimeIntegration(const dictionary& dict);

    //- Bytes per particle of the start-of-step copy (x0_, U0_, rho0_)
    static constexpr label bytesPerParticle()
    {
        return sizeof(point) + sizeof(vector) + sizeof(scalar);
    }

    static autoPtr<sphTimeIntegration> New(const dictionary& dict);

    virtual ~sphTimeIntegration() = default;

    //- Advance by dt. R holds the rates at the start of the step on entry;
    //  evaluate(tau) refreshes R from the current particle state at the
    //  stage time t + tau (moving walls are placed at that time first).
    //- Whether the rates advance() leaves in R are those of the new state
    //  (then the next step reuses them instead of evaluating again)
    virtual bool endRatesCurrent() const { return false; }

    virtual void advance
    (
        sphParticles& P,
        sphRates& R,
        const std::function<void(const scalar)>& evaluate,
        const scalar dt
    ) = 0;
};

} // End namespace Foam

#endif
