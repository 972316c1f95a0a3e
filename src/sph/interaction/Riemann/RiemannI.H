/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

template
<
    class Kernel, class Viscosity, class Xsph, class WallForce,
    class DensityDiffusion
>
void Foam::Riemann
<
    Kernel, Viscosity, Xsph, WallForce, DensityDiffusion
>::rates
(
    const sphParticles& P,
    const neighbourList& nbrs,
    const vector& g,
    const UList<vector>& Uwall,
    const bool wallDensity,
    sphRates& R
) const
{
    const label n = P.size();
    const UList<point>& x = P.x;
    const UList<vector>& U = P.U;
    const UList<scalar>& rho = P.rho;
    const UList<scalar>& p = P.p;
    const UList<scalar>& m = P.m;
    const UList<label>& kind = P.kind;

    const scalar eps = xsph_.epsilon();
    const scalar invZ = 1/impedance_;
    const scalar betaSlope = limiter_/c0_;
    const vector rho0g = rho0_*g;
    prepare(P);
    const UList<scalar>& invRho = invRho_;

    #pragma omp parallel for schedule(dynamic, 256)
    for (label a = 0; a < n; ++a)
    {
        if (kind[a] != sphParticles::FLUID)
        {
            R.drhodt[a] =
                wallDensity ? wallDensityRate(a, P, nbrs, kernel_) : 0;
            R.dUdt[a] = Zero;
            continue;
        }

        const vector& ua = U[a];
        scalar drho = 0;
        const scalar rhoA = rho[a];
        const scalar pA = p[a];
        vector acc = Zero;
        vector dx = Zero;

        sphPair q;
        q.rhoA = rhoA;
        q.invRhoA = invRho[a];

        // The pressure and density fluxes of one pair, from the Riemann
        // state between a and b (uab uses the real wall velocity for a
        // wall particle, not the viscous ghost); q is set
        auto riemannFluxes = [&]
        (
            const label b, const scalar r, const vector& uab
        )
        {
            const scalar pB = p[b];
            const scalar ur = uab & q.rab;
            const scalar uJump = -ur/r;
            const scalar beta = min(betaSlope*max(uJump, scalar(0)), scalar(1));
            const scalar pStar = 0.5*(pA + pB + beta*impedance_*uJump);

            acc -= (2*q.mb*pStar*q.invRhoA*q.invRhoB*q.F)*q.rab;
            drho +=
                rhoA*(q.mb*q.invRhoB)
               *(ur + r*(pA - pB - (rho0g & q.rab))*invZ)*q.F;
        };

        nbrs.forEachFluidNeighbour
        (
            a, x,
            [&](const label b, const vector& rab, const scalar r2)
            {
                const scalar r = Foam::sqrt(r2);
                q.mb = m[b];
                q.rhoB = rho[b];
                q.invRhoB = invRho[b];
                q.rab = rab;
                q.r2 = r2;
                q.F = kernel_.gradFactor(r);
                const vector uab = ua - U[b];
                riemannFluxes(b, r, uab);

                if constexpr (Viscosity::enabled)
                {
                    acc += viscosity_.accel(q, uab);
                }
                if constexpr (DensityDiffusion::enabled)
                {
                    drho += densityDiffusion_.term(q);
                }
                if constexpr (Xsph::enabled)
                {
                    dx += xsph_.term(q.mb, rhoA, q.rhoB, uab, kernel_.W(r));
                }
            }
        );

        nbrs.forEachWallNeighbour
        (
            a, x,
            [&](const label b, const vector& rab, const scalar r2)
            {
                const scalar r = Foam::sqrt(r2);
                q.mb = m[b];
                q.rhoB = rho[b];
                q.invRhoB = invRho[b];
                q.rab = rab;
                q.r2 = r2;
                q.F = kernel_.gradFactor(r);
                riemannFluxes(b, r, ua - U[b]);

                if constexpr (Viscosity::enabled)
                {
                    acc += viscosity_.accel(q, ua - Uwall[b]);
                }
                if constexpr (WallForce::enabled)
                {
                    acc += wallForce_.accel(rab, r2);
                }
            }
        );

        R.drhodt[a] = drho;
        R.dUdt[a] = acc + g;
        if constexpr (Xsph::enabled)
        {
            R.xsph[a] = eps*dx;
        }
    }
}
