/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
Application
    Test-timeIntegration

Description
    Order of accuracy of every integrator of the run-time selection table
    on problems with a known solution, through the same advance() and
    evaluate(tau) callback the cloud uses:

    - harmonic oscillators dU/dt = -omega^2 x (omega = 2 pi), from x0 and
      U0 in each direction: x(t) = x0 cos(omega t) + U0/omega sin(omega t);
    - continuity drho/dt = -lambda rho (lambda = 0.5): rho = rho0
      exp(-lambda t).

    From t = 0 to 1 in 20, 40, 80 and 160 steps: the errors at t = 1 fall
    by 4 per halving (observed order 2 within 0.15 for both schemes) and
    the finest run is within 2e-3 of the solution; a wall particle is not
    moved.

\*---------------------------------------------------------------------------*/

#include "sphTimeIntegration.H"
#include "mathematicalConstants.H"
#include "dictionary.H"
#include "sphTest.H"

using namespace Foam;

namespace
{
    const scalar omega = constant::mathematical::twoPi;
    const scalar lambda = 0.5;
    const scalar rhoStart = 1000;

    sphParticles start()
    {
        sphParticles P;
        P.append(point(1, 0, 0), vector(0, 0.5, 0), rhoStart, 1, sphParticles::FLUID, -1);
        P.append(point(-0.2, 0.3, 0.1), vector(1, -2, 0.5), rhoStart, 1, sphParticles::FLUID, -1);
        P.append(point(0.5, 0.5, 0), Zero, rhoStart, 1, sphParticles::WALL, 0);
        return P;
    }

    void rates(const sphParticles& P, sphRates& R)
    {
        forAll(P.x, i)
        {
            R.dUdt[i] = P.isFluid(i) ? vector(-sqr(omega)*P.x[i]) : vector::zero;
            R.drhodt[i] = -lambda*P.rho[i];
            R.xsph[i] = Zero;
        }
    }

    // Largest error at t = 1 of position, velocity and density (fluid)
    FixedList<scalar, 3> errors(const word& scheme, const label nSteps)
    {
        dictionary dict;
        dict.add("timeIntegration", scheme);
        autoPtr<sphTimeIntegration> integrator
        (
            sphTimeIntegration::New(dict)
        );
        sphParticles P(start());
        const sphParticles P0(start());
        sphRates R;
        R.setSize(P.size());
        rates(P, R);
        const scalar dt = 1.0/nSteps;
        for (label s = 0; s < nSteps; ++s)
        {
            integrator->advance
            (
                P, R, [&](const scalar) { rates(P, R); }, dt
            );
            // As the cloud: an integrator whose end-of-step rates are
            // current is not evaluated again
            if (!integrator->endRatesCurrent())
            {
                rates(P, R);
            }
        }

        FixedList<scalar, 3> e(Zero);
        const scalar t = 1;
        forAll(P.x, i)
        {
            if (!P.isFluid(i))
            {
                SPH_CHECK(P.x[i] == P0.x[i]);
                continue;
            }
            const point x =
                P0.x[i]*Foam::cos(omega*t) + P0.U[i]/omega*Foam::sin(omega*t);
            const vector U =
               -P0.x[i]*omega*Foam::sin(omega*t) + P0.U[i]*Foam::cos(omega*t);
            const scalar rho = rhoStart*Foam::exp(-lambda*t);
            e[0] = max(e[0], mag(P.x[i] - x));
            e[1] = max(e[1], mag(P.U[i] - U)/omega);
            e[2] = max(e[2], mag(P.rho[i] - rho)/rhoStart);
        }
        return e;
    }
}


int main()
{
    for
    (
        const word& scheme
      : sphTimeIntegration::dictionaryConstructorTablePtr_->sortedToc()
    )
    {
        Info<< scheme << endl;
        FixedList<scalar, 3> prev(Zero);
        for (const label n : {20, 40, 80, 160})
        {
            const FixedList<scalar, 3> e(errors(scheme, n));
            Info<< "    " << n << " steps: errors x " << e[0] << ", U "
                << e[1] << ", rho " << e[2];
            if (n > 20)
            {
                const char* what[3] = {"x", "U", "rho"};
                for (label k = 0; k < 3; ++k)
                {
                    const scalar order = Foam::log(prev[k]/e[k])/Foam::log(2.0);
                    Info<< "  order(" << what[k] << ") " << order;
                    SPH_CHECK(order > 1.85 && order < 2.15);
                }
            }
            Info<< endl;
            if (n == 160)
            {
                SPH_CHECK(e[0] < 2e-3 && e[1] < 2e-3 && e[2] < 2e-3);
            }
            prev = e;
        }
    }
    return sphTest::summary("Test-timeIntegration");
}
