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
void Foam::weaklyCompressible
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
        const scalar pA = p[a]/(rhoA*rhoA);
        vector acc = Zero;
        vector dx = Zero;

        // Fluid neighbours: every term
        nbrs.forEachFluidNeighbour
        (
            a, x,
            [&](const label b, const vector& rab, const scalar r2)
            {
                const scalar r = Foam::sqrt(r2);
                const scalar F = kernel_.gradFactor(r);
                const vector uab = ua - U[b];
                const scalar mb = m[b];
                const scalar rhoB = rho[b];

                drho += mb*(uab & rab)*F;
                acc -= (mb*(pA + p[b]/(rhoB*rhoB))*F)*rab;

                if constexpr (Viscosity::enabled)
                {
                    acc += viscosity_.accel(mb, rhoA, rhoB, rab, uab, r2, F);
                }
                if constexpr (DensityDiffusion::enabled)
                {
                    drho += densityDiffusion_.term(mb, rhoA, rhoB, rab, F);
                }
                if constexpr (Xsph::enabled)
                {
                    dx += xsph_.term(mb, rhoA, rhoB, uab, kernel_.W(r));
                }
            }
        );

        // Wall neighbours: the viscous term sees the wall model's velocity,
        // and the wall force acts; no density diffusion or XSPH
        nbrs.forEachWallNeighbour
        (
            a, x,
            [&](const label b, const vector& rab, const scalar r2)
            {
                const scalar F = kernel_.gradFactor(Foam::sqrt(r2));
                const vector uab = ua - U[b];
                const scalar mb = m[b];
                const scalar rhoB = rho[b];

                drho += mb*(uab & rab)*F;
                acc -= (mb*(pA + p[b]/(rhoB*rhoB))*F)*rab;

                if constexpr (Viscosity::enabled)
                {
                    acc += viscosity_.accel
                    (
                        mb, rhoA, rhoB, rab, ua - Uwall[b], r2, F
                    );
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
