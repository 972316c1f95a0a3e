/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphFormulations::correctedMonaghanFlux

Description
    The weakly compressible formulation (monaghanFlux) with the kernel
    gradient correction of Bonet & Lok (1999) in the pressure term: the
    kernel gradient of particle a's pairs is L_a grad W_ab, where

        M_a = - sum_b V_b F x_ab (x) x_ab,   V_b = m_b/rho_b,   L_a = M_a^-1

    over its fluid and wall neighbours, so that the discrete gradient of a
    linear field is exact. Without it the pressure term of a square
    lattice is K = M = 1.0105 times too strong at h/dx 1.3 (cubic spline;
    1.0067 at 1.5, 0.999 for Wendland C2 at 2): water at rest balances
    gravity at p = rho0 g depth/K, 1 % below hydrostatics
    (doc/validation.md, still tank).

        drho_a/dt += m_b u_ab . x_ab F                    (uncorrected)
        du_a/dt   -= m_b (p_a/rho_a^2 + p_b/rho_b^2) F L_a x_ab

    Departures from the paper, and why:
    - L_a of particle a only (Bonet & Lok correct each particle's own
      gradient), not the pair mean (L_a + L_b)/2: a ghost particle's
      support is incomplete on its processor, so L_b would need another
      ghost exchange. The pair force is then antisymmetric only where
      L_a = L_b, i.e. momentum is conserved to O(grad L).
    - Near a free surface the support is truncated and M_a loses rank
      (L_a -> 2 I at the surface row, which doubles the surface particle's
      pressure force). The correction is blended out by the smallest
      eigenvalue lambda of M_a: L = I + s (M^-1 - I) with
      s = (lambda - blendFrom)/(blendTo - blendFrom) clipped to [0, 1],
      so the bulk and the wall rows are corrected and the surface rows are
      Monaghan's.
    - In 2D the pair vectors have no third component: that diagonal entry
      of M is set to 1.

Usage
    \verbatim
        formulation     correctedWeaklyCompressible;
        correctedWeaklyCompressibleCoeffs
        {
            blendFrom   0.8;    // lambda(M) at and below: no correction
            blendTo     0.95;   // lambda(M) at and above: the full M^-1
        }
    \endverbatim
    0 <= blendFrom < blendTo <= 2.

SourceFiles
    correctedMonaghanFlux.H

\*---------------------------------------------------------------------------*/

#ifndef sphFormulations_correctedMonaghanFlux_H
#define sphFormulations_correctedMonaghanFlux_H

#include "sphParticles.H"
#include "sphParameters.H"
#include "sphPair.H"
#include "sphCheck.H"
#include "neighbourList.H"
#include "tensor.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace sphFormulations
{

struct correctedMonaghanFlux
{
    static constexpr bool withDensityDiffusion = true;

    //- The sweep calls correct() before each evaluation
    static constexpr bool needsCorrection = true;

    //- lambda(M) below which nothing is corrected
    scalar blendFrom;

    //- lambda(M) above which M^-1 is applied in full
    scalar blendTo;

    //- L_a of the owned particles, set by correct() (per evaluation)
    mutable List<symmTensor> L;

    correctedMonaghanFlux(const dictionary& dict, const sphParameters&)
    {
        const dictionary& d =
            dict.optionalSubDict("correctedWeaklyCompressibleCoeffs");
        blendFrom = sphCheck::inRange<scalar>(d, "blendFrom", 0, 2, 0.8);
        blendTo = sphCheck::inRange<scalar>(d, "blendTo", 0, 2, 0.95);
        if (!(blendTo > blendFrom))
        {
            FatalIOErrorInFunction(d)
                << "Invalid blendTo " << blendTo << " in " << d.name()
                << nl << "    allowed range: blendFrom (" << blendFrom
                << ") < blendTo <= 2" << exit(FatalIOError);
        }
    }

    //- The smallest eigenvalue of a symmetric M, by the trigonometric
    //  solution of its characteristic cubic (Smith 1961): OpenFOAM's
    //  eigenValues(tensor) reports the near-equal roots of a nearly
    //  isotropic M (every bulk particle) as complex
    static scalar smallestEigenValue(const symmTensor& M)
    {
        const scalar p1 = sqr(M.xy()) + sqr(M.xz()) + sqr(M.yz());
        if (p1 == 0)
        {
            return min(M.xx(), min(M.yy(), M.zz()));
        }
        const scalar q = tr(M)/3;
        const scalar p = Foam::sqrt
        (
            (sqr(M.xx() - q) + sqr(M.yy() - q) + sqr(M.zz() - q) + 2*p1)/6
        );
        const scalar r =
            max(min(det(symmTensor(M - q*I))/(2*p*p*p), scalar(1)), scalar(-1));
        return q + 2*p*Foam::cos(Foam::acos(r)/3 + constant::mathematical::twoPi/3);
    }

    //- L_a = M_a^-1, blended out near free surfaces
    template<class KernelEvaluator>
    void correct
    (
        const sphParticles& P,
        const neighbourList& nbrs,
        const KernelEvaluator& kernel
    ) const
    {
        const label n = P.nOwned();
        L.setSize(P.size());
        const UList<point>& x = P.x;
        const UList<scalar>& m = P.m;
        const UList<scalar>& rho = P.rho;
        const UList<label>& kind = P.kind;

        #pragma omp parallel for schedule(dynamic, 256)
        for (label a = 0; a < n; ++a)
        {
            if (kind[a] != sphParticles::FLUID)
            {
                L[a] = I;
                continue;
            }
            symmTensor M(Zero);
            auto add = [&](const label b, const vector& rab, const scalar r2)
            {
                const scalar F = kernel.gradFactor(Foam::sqrt(r2));
                M -= (m[b]/rho[b]*F)*sqr(rab);
            };
            nbrs.forEachFluidNeighbour(a, x, add);
            nbrs.forEachWallNeighbour(a, x, add);

            // 2D: no pair has a third component
            if (M.xx() == 0) M.xx() = 1;
            if (M.yy() == 0) M.yy() = 1;
            if (M.zz() == 0) M.zz() = 1;

            const scalar lambda = smallestEigenValue(M);
            const scalar s =
                min
                (
                    max((lambda - blendFrom)/(blendTo - blendFrom), scalar(0)),
                    scalar(1)
                );
            L[a] = s > 0 ? symmTensor(I + s*(inv(M) - I)) : symmTensor(I);
        }
    }

    //- What particle a brings to each of its pairs
    template<class Real>
    struct particleTerm
    {
        Real pOverRho2;
        SymmTensor<Real> L;
    };

    //- One evaluation's inputs, in the pair arithmetic Real
    template<class Real>
    class evaluation
    {
        const UList<scalar>& pOverRho2_;
        const UList<symmTensor>& L_;

    public:

        evaluation
        (
            const correctedMonaghanFlux& flux,
            const sphParticles&,
            const UList<scalar>& pOverRho2,
            const vector&
        )
        :
            pOverRho2_(pOverRho2),
            L_(flux.L)
        {}

        //- p_a/rho_a^2 and L_a
        particleTerm<Real> ofParticle(const label a) const
        {
            const symmTensor& La = L_[a];
            return particleTerm<Real>
            {
                Real(pOverRho2_[a]),
                SymmTensor<Real>
                (
                    La.xx(), La.xy(), La.xz(), La.yy(), La.yz(), La.zz()
                )
            };
        }

        //- Add pair a-b's terms to acc and drho (q set, uab = u_a - u_b)
        void add
        (
            const sphPairOf<Real>& q,
            const particleTerm<Real>& A,
            const label b,
            const Real,
            const Vector<Real>& uab,
            Vector<Real>& acc,
            Real& drho
        ) const
        {
            drho += q.mb*(uab & q.rab)*q.F;
            acc -=
                (q.mb*(A.pOverRho2 + Real(pOverRho2_[b]))*q.F)*(A.L & q.rab);
        }

        //- The same for a wall neighbour b (its own velocity in uab; the
        //  wall model's is not used)
        void addWall
        (
            const sphPairOf<Real>& q,
            const particleTerm<Real>& A,
            const label b,
            const Real r,
            const Vector<Real>& uab,
            const Vector<Real>&,
            Vector<Real>& acc,
            Real& drho
        ) const
        {
            add(q, A, b, r, uab, acc, drho);
        }
    };
};

//- The name formulation selects it by
typedef correctedMonaghanFlux correctedWeaklyCompressible;

} // End namespace sphFormulations
} // End namespace Foam

#endif

// ************************************************************************* //
