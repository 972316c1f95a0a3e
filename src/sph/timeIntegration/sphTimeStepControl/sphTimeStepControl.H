/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphTimeStepControl

Description
    The time-step control of sphCloud (the cloudSolution counterpart): the
    coefficients of constant/sphProperties timeStep {}, the stability
    limits of a state and the acoustic sub-steps of an advection step.

    The stability limit (eq. 10) is the smallest of the acoustic limit
    Ca h/c(rho_max), the force limit Cf sqrt(h/|f|_max) and the viscous
    limit Cv h^2/nu, over the owned fluid particles. The inputs of the
    limits (largest density, force and speed) are reduced over the
    processors, not the limits, so that every processor computes the
    serial run's step.

    Dual-criteria time stepping (Zhang, Rezavand & Hu 2020, as SPHinXsys),
    on when advectionCoeff > 0: the advection step is advectionCoeff h over
    the fastest particle speed (or sqrt(h |a|) where that is larger),
    within one to maxAcousticSubSteps acoustic limits, and it is filled
    with acoustic sub-steps, each at the limit of its start, shortened
    evenly so that the last one is not a sliver.

    It also keeps, for the divergence stop's diagnosis, the last step, the
    stability limit of its start and the largest Mach number reached.

Usage
    \verbatim
        timeStep { acousticCoeff 0.25; forceCoeff 0.25; viscousCoeff 0.125;
                   advectionCoeff 0.25; maxAcousticSubSteps 1000; }
    \endverbatim

    \table
        Property            | Description                             | Required | Default value
        acousticCoeff       | Ca of the acoustic limit, 1e-3 to 1     | no       | 0.25
        forceCoeff          | Cf of the force limit, 1e-3 to 1        | no       | 0.25
        viscousCoeff        | Cv of the viscous limit, 1e-3 to 1      | no       | 0.125
        advectionCoeff      | > 0: dual-criteria stepping, 0 to 1     | no       | 0
        maxAcousticSubSteps | Sub-steps per advection step, at most   | no       | 1000
    \endtable

SourceFiles
    sphTimeStepControl.C

\*---------------------------------------------------------------------------*/

#ifndef sphTimeStepControl_H
#define sphTimeStepControl_H

#include "dictionary.H"
#include "Pair.H"
#include "sphParticles.H"
#include "sphRates.H"
#include "sphParameters.H"
#include "equationOfState.H"
#include <cmath>

namespace Foam
{

class sphTimeStepControl
{
    // Coefficients (timeStep {})

        scalar acousticCoeff_;
        scalar forceCoeff_;
        scalar viscousCoeff_;
        scalar advectionCoeff_;
        label maxAcousticSubSteps_;

    // The last limits

        //- Largest speed and acceleration of any particle (all
        //  processors): how far the next step can move them
        scalar uMaxAll_;
        scalar aMaxAll_;

    // For the diagnosis

        //- The last step, the stability limit (acoustic, force, viscous)
        //  of its start, the largest Mach number of the steps so far
        scalar lastDt_;
        scalar stepLimit_;
        scalar maxMachRun_;

public:

    //- Read the coefficients of dict's optional timeStep sub-dictionary
    explicit sphTimeStepControl(const dictionary& dict);

    // Limits

        //- The limits of the state (P, R): first the acoustic, force and
        //  viscous limit (eq. 10), second the advection limit (collective)
        Pair<scalar> limits
        (
            const sphParticles& P,
            const sphRates& R,
            const equationOfState& eos,
            const scalar nu,
            const sphParameters& params
        );

        //- Dual-criteria stepping (advectionCoeff > 0)
        bool dualCriteria() const { return advectionCoeff_ > 0; }

        //- runTime's step of the limits: the advection step with dual
        //  criteria, else the stability limit
        scalar deltaT(const Pair<scalar>& limits) const
        {
            return dualCriteria() ? limits.second() : limits.first();
        }

        //- How far a particle can move in a step dt from the last limits'
        //  state (twice the speed, for the lists' validity)
        scalar reach(const scalar dt) const
        {
            return 2*dt*uMaxAll_ + sqr(dt)*aMaxAll_;
        }

    // Stepping

        //- Fill [t0, t1] with acoustic sub-steps: step(t, dt) for each,
        //  dt from the stability limit limitAt(t) of its start
        template<class Limit, class Step>
        void subSteps
        (
            const scalar t0,
            const scalar t1,
            const Limit& limitAt,
            const Step& step
        ) const
        {
            scalar t = t0;
            while (t1 - t > 1e-9*(t1 - t0))
            {
                const scalar left = t1 - t;
                const scalar n = std::ceil(left/limitAt(t) - 1e-9);
                const scalar dt = n > 1 ? left/n : left;
                step(t, dt);
                t += dt;
            }
        }

        //- A step of dt was taken
        void stepped(const scalar dt) { lastDt_ = dt; }

    // Access

        scalar acousticCoeff() const { return acousticCoeff_; }
        scalar forceCoeff() const { return forceCoeff_; }
        scalar lastDt() const { return lastDt_; }
        scalar stepLimit() const { return stepLimit_; }
        scalar maxMachRun() const { return maxMachRun_; }
};

} // End namespace Foam

#endif

// ************************************************************************* //
