/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

template
<
    class Flux, class Kernel, class Viscosity, class Xsph, class WallForce,
    class DensityDiffusion
>
void Foam::pairSweep
<
    Flux, Kernel, Viscosity, Xsph, WallForce, DensityDiffusion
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
    class Flux, class Kernel, class Viscosity, class Xsph, class WallForce,
    class DensityDiffusion
>
template<class Real>
void Foam::pairSweep
<
    Flux, Kernel, Viscosity, Xsph, WallForce, DensityDiffusion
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
    const UList<label>& kind = P.kind;

    const scalar eps = xsph_.epsilon();
    // delta-SPH's hydrostatic correction follows this evaluation's gravity
    const DensityDiffusion densityDiffusion(densityDiffusion_, g);
    prepare(P);
    if constexpr (Flux::needsCorrection)
    {
        flux_.correct(P, nbrs, kernel_);
    }
    const UList<scalar>& invRho = invRho_;
    // The flux's per-evaluation constants and inputs, in Real
    const typename Flux::template evaluation<Real> flux
    (
        flux_, P, pOverRho2_, g
    );

    #pragma omp parallel for schedule(dynamic, 256)
    for (label a = 0; a < n; ++a)
    {
        if (kind[a] != sphParticles::FLUID)
        {
            wallParticleRates(a, P, nbrs, kernel_, wallDensity, R);
            continue;
        }

        const vector& ua = U[a];
        const auto pA = flux.ofParticle(a);
        Real drho = 0;
        vec acc(Zero);
        vec dx(Zero);

        sphPairOf<Real> q;
        q.rhoA = rho[a];
        q.invRhoA = invRho[a];

        // Fluid neighbours: every term
        nbrs.forEachFluidNeighbour
        (
            a, x,
            [&](const label b, const vector& rab, const scalar r2)
            {
                setNeighbour(q, P, b, rab, r2);
                const Real r = std::sqrt(q.r2);
                q.F = kernel_.template gradFactor<Real>(r);
                const vec uab = toReal<Real>(ua - U[b]);
                flux.add(q, pA, b, r, uab, acc, drho);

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
                        q.mb, q.rhoA, q.rhoB, uab,
                        kernel_.template W<Real>(r)
                    );
                }
            }
        );

        // Wall neighbours: the flux takes the wall particle's own velocity
        // U[b], the viscous term the wall model's Uwall[b] (and, for
        // artificial viscosity's wallVelocity option, U[b]: pairSweep.H);
        // the wall force acts; density diffusion only where its wallPairs
        // option asks; no XSPH
        nbrs.forEachWallNeighbour
        (
            a, x,
            [&](const label b, const vector& rab, const scalar r2)
            {
                setNeighbour(q, P, b, rab, r2);
                const Real r = std::sqrt(q.r2);
                q.F = kernel_.template gradFactor<Real>(r);
                const vec uabWall = toReal<Real>(ua - U[b]);
                const vec uabModel = toReal<Real>(ua - Uwall[b]);
                flux.addWall(q, pA, b, r, uabWall, uabModel, acc, drho);

                if constexpr (Viscosity::enabled)
                {
                    // The default through accel itself, so that the
                    // compiler fuses its terms as it did before the option
                    if (viscosity_.wallMirror())
                    {
                        acc += viscosity_.accel(q, uabModel);
                    }
                    else
                    {
                        acc += viscosity_.accelWall(q, uabModel, uabWall);
                    }
                }
                if constexpr (DensityDiffusion::enabled)
                {
                    if (densityDiffusion.wallPairs())
                    {
                        drho += densityDiffusion.term(q);
                    }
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
