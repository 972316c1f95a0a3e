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
    if (singlePrecision_)
    {
        ratesOf<float>(P, nbrs, g, Uwall, wallDensity, R);
    }
    else
    {
        ratesOf<double>(P, nbrs, g, Uwall, wallDensity, R);
    }
}


template
<
    class Kernel, class Viscosity, class Xsph, class WallForce,
    class DensityDiffusion
>
template<class Real>
void Foam::Riemann
<
    Kernel, Viscosity, Xsph, WallForce, DensityDiffusion
>::ratesOf
(
    const sphParticles& P,
    const neighbourList& nbrs,
    const vector& g,
    const UList<vector>& Uwall,
    const bool wallDensity,
    sphRates& R
) const
{
    typedef Vector<Real> vec;

    // Owned particles only: a ghost's rates are its owner's
    const label n = P.nOwned();
    const UList<point>& x = P.x;
    const UList<vector>& U = P.U;
    const UList<scalar>& rho = P.rho;
    const UList<scalar>& p = P.p;
    const UList<label>& kind = P.kind;

    const scalar eps = xsph_.epsilon();
    // delta-SPH's hydrostatic correction follows this evaluation's gravity
    const DensityDiffusion densityDiffusion(densityDiffusion_, g);
    const Real invZ = 1/impedance_;
    const Real impedance = impedance_;
    const Real betaSlope = limiter_/c0_;
    const vec rho0g = toReal<Real>(rho0_*g);
    prepare(P);
    const UList<scalar>& invRho = invRho_;

    #pragma omp parallel for schedule(dynamic, 256)
    for (label a = 0; a < n; ++a)
    {
        if (kind[a] != sphParticles::FLUID)
        {
            wallParticleRates(a, P, nbrs, kernel_, wallDensity, R);
            continue;
        }

        const vector& ua = U[a];
        Real drho = 0;
        const Real rhoA = rho[a];
        const Real pA = p[a];
        vec acc(Zero);
        vec dx(Zero);

        sphPairOf<Real> q;
        q.rhoA = rhoA;
        q.invRhoA = invRho[a];

        // The pressure and density fluxes of one pair, from the Riemann
        // state between a and b (uab uses the real wall velocity for a
        // wall particle, not the viscous ghost); q is set
        auto riemannFluxes = [&](const label b, const Real r, const vec& uab)
        {
            const Real pB = p[b];
            const Real ur = uab & q.rab;
            const Real uJump = -ur/r;
            const Real beta = min(betaSlope*max(uJump, Real(0)), Real(1));
            const Real pStar = Real(0.5)*(pA + pB + beta*impedance*uJump);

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
                setNeighbour(q, P, b, rab, r2);
                const Real r = std::sqrt(q.r2);
                q.F = kernel_.template gradFactor<Real>(r);
                const vec uab = toReal<Real>(ua - U[b]);
                riemannFluxes(b, r, uab);

                if constexpr (Viscosity::enabled)
                {
                    acc += viscosity_.accel(q, uab);
                }
                if constexpr (DensityDiffusion::enabled)
                {
                    drho += densityDiffusion.term(q);
                }
                if constexpr (Xsph::enabled)
                {
                    dx += xsph_.term
                    (
                        q.mb, rhoA, q.rhoB, uab, kernel_.template W<Real>(r)
                    );
                }
            }
        );

        nbrs.forEachWallNeighbour
        (
            a, x,
            [&](const label b, const vector& rab, const scalar r2)
            {
                setNeighbour(q, P, b, rab, r2);
                const Real r = std::sqrt(q.r2);
                q.F = kernel_.template gradFactor<Real>(r);
                riemannFluxes(b, r, toReal<Real>(ua - U[b]));

                if constexpr (Viscosity::enabled)
                {
                    acc += viscosity_.accel(q, toReal<Real>(ua - Uwall[b]));
                }
                if constexpr (WallForce::enabled)
                {
                    acc += wallForce_.accel(q.rab, q.r2);
                }
            }
        );

        storeRates<Xsph::enabled>(a, drho, acc, dx, g, eps, R);
    }
}
