/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphFormulations::acousticRiemannFlux

Description
    The pair flux of the Riemann formulation, a policy of pairSweep: the
    linearised acoustic Riemann solver with the low-dissipation limiter of
    Zhang, Hu & Adams (2017), J. Comput. Phys. 335, 605. Each pair a, b is
    a one-dimensional Riemann problem along e = (x_b - x_a)/r, left state
    a, right state b (U_L = u_a.e, U_R = u_b.e):

        P* = (p_a + p_b)/2 + beta rho0 c0 (U_L - U_R)/2
        U* = (U_L + U_R)/2 + (p_a - p_b)/(2 rho0 c0)
        beta = min(3 max(U_L - U_R, 0)/c0, 1)          (the limiter)

    so that the pressure is dissipated only where particles approach each
    other (an impact), in proportion to the approach speed, and not at all
    in expansion or shear. Then, with V_b = m_b/rho_b:

        du_a/dt   = -2 sum_b m_b P* / (rho_a rho_b) grad_a W_ab
        drho_a/dt =  2 rho_a sum_b V_b (u_a - u*_ab) . grad_a W_ab
                  =  rho_a sum_b V_b [u_ab.r_ab + r (p_a - p_b)'/(rho0 c0)] F_ab

    where u*_ab is the pair mean with its e-component replaced by U*. The
    departure from the paper: (p_a - p_b)' = p_a - p_b - rho0 g . r_ab is
    the pressure difference less its hydrostatic part, so that the density
    dissipation does not drive a still column towards uniform density (the
    paper re-initialises density by summation every step instead; the same
    correction as Fourtakas et al. 2019 make to delta-SPH). rho0 c0 stands
    for the pair's mean acoustic impedance, as in SPHinXsys.

    A wall particle's states are its pressure from the wall model and its
    own, prescribed velocity, not the no-slip mirror (pairSweep.H says why).
    The limiter replaces artificial viscosity and the density dissipation
    replaces delta-SPH: no density diffusion is compiled with it.

    Options for fluid-wall pairs (departures from the paper, to find which
    part of the dissipation slows a surge along a wall; all default yes,
    the paper's scheme):
    - wallPressureDissipation no: beta = 0, the pair pressure is the mean
      (p_a + p_b)/2. Against the wall's prescribed velocity a particle
      sliding along the wall approaches the wall particles ahead of it,
      and the limiter's pressure rise then acts as a friction;
    - wallDensityDissipation no: the r (p_a - p_b)'/(rho0 c0) term is left
      out of the wall pairs' continuity;
    - wallTension no: p_a is taken as max(p_a, 0) in wall pairs, so that a
      fluid particle in tension is not pulled into the wall;
    - wallDissipationVelocity model: the limiter's approach speed U_L - U_R
      (not the continuity term) from the wall model's velocity (Adami's
      mirror; with AdamiCoeffs slip freeSlip the fluid's tangential
      velocity and mirrored normal one, so that only the approach along the
      wall normal is dissipated, as SPHinXsys takes it) instead of the
      wall particle's own (own, the default).

Usage
    \verbatim
        formulation Riemann;
        viscosity   laminar;            // none | laminar
        RiemannCoeffs                   // optional, all yes | no
        {
            wallPressureDissipation yes;
            wallDensityDissipation  yes;
            wallTension             yes;
            wallDissipationVelocity own;    // own | model
        }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef sphFormulations_acousticRiemannFlux_H
#define sphFormulations_acousticRiemannFlux_H

#include "sphParticles.H"
#include "sphParameters.H"
#include "sphPair.H"
#include "sphCheck.H"

namespace Foam
{
namespace sphFormulations
{

struct acousticRiemannFlux
{
    static constexpr bool withDensityDiffusion = false;

    //- No kernel gradient correction to set before a sweep
    static constexpr bool needsCorrection = false;

    //- Limiter slope (3: Zhang, Hu & Adams 2017)
    static constexpr scalar limiter = 3;

    //- rho0 c0, the acoustic impedance of the pair
    const scalar impedance;
    const scalar c0;
    const scalar rho0;

    //- The fluid-wall pair options (Description)
    const bool wallPressureDissipation;
    const bool wallDensityDissipation;
    const bool wallTension;
    const bool wallDissipationModel;

    acousticRiemannFlux(const dictionary& dict, const sphParameters& params)
    :
        acousticRiemannFlux(dict.optionalSubDict("RiemannCoeffs"), params, 0)
    {}

private:

    //- From RiemannCoeffs (or the top level without it), read once
    acousticRiemannFlux
    (
        const dictionary& coeffs,
        const sphParameters& params,
        int
    )
    :
        impedance(params.rho0*params.c0),
        c0(params.c0),
        rho0(params.rho0),
        wallPressureDissipation
        (
            coeffs.getOrDefault<bool>("wallPressureDissipation", true)
        ),
        wallDensityDissipation
        (
            coeffs.getOrDefault<bool>("wallDensityDissipation", true)
        ),
        wallTension(coeffs.getOrDefault<bool>("wallTension", true)),
        wallDissipationModel
        (
            sphCheck::oneOf
            (
                coeffs, "wallDissipationVelocity", {"own", "model"}, "own"
            ) == "model"
        )
    {}

public:

    //- One evaluation's inputs, in the pair arithmetic Real
    template<class Real>
    class evaluation
    {
        const UList<scalar>& p_;
        const Real invZ_;
        const Real impedance_;
        const Real betaSlope_;
        //- rho0 g of this evaluation, for the hydrostatic part
        const Vector<Real> rho0g_;
        const bool wallPressureDissipation_;
        const bool wallDensityDissipation_;
        const bool wallTension_;
        const bool wallDissipationModel_;

        //- The pair's terms, with or without each dissipation; uJump the
        //  limiter's approach speed
        void addPair
        (
            const sphPairOf<Real>& q,
            const Real pA,
            const label b,
            const Real r,
            const Vector<Real>& uab,
            Vector<Real>& acc,
            Real& drho,
            const bool pressureDissipation,
            const bool densityDissipation,
            const Real uJump
        ) const
        {
            const Real pB = p_[b];
            const Real ur = uab & q.rab;
            const Real beta =
                pressureDissipation
              ? min(betaSlope_*max(uJump, Real(0)), Real(1))
              : Real(0);
            const Real pStar = Real(0.5)*(pA + pB + beta*impedance_*uJump);

            acc -= (2*q.mb*pStar*q.invRhoA*q.invRhoB*q.F)*q.rab;
            if (densityDissipation)
            {
                drho +=
                    q.rhoA*(q.mb*q.invRhoB)
                   *(ur + r*(pA - pB - (rho0g_ & q.rab))*invZ_)*q.F;
            }
            else
            {
                drho += q.rhoA*(q.mb*q.invRhoB)*ur*q.F;
            }
        }

    public:

        evaluation
        (
            const acousticRiemannFlux& f,
            const sphParticles& P,
            const UList<scalar>&,
            const vector& g
        )
        :
            p_(P.p),
            invZ_(1/f.impedance),
            impedance_(f.impedance),
            betaSlope_(f.limiter/f.c0),
            rho0g_(f.rho0*g.x(), f.rho0*g.y(), f.rho0*g.z()),
            wallPressureDissipation_(f.wallPressureDissipation),
            wallDensityDissipation_(f.wallDensityDissipation),
            wallTension_(f.wallTension),
            wallDissipationModel_(f.wallDissipationModel)
        {}

        //- What particle a brings to each of its pairs: p_a
        Real ofParticle(const label a) const
        {
            return p_[a];
        }

        //- Add pair a-b's terms to acc and drho from the Riemann state
        //  between a and b (q set, r = |x_ab|, uab = u_a - u_b)
        void add
        (
            const sphPairOf<Real>& q,
            const Real pA,
            const label b,
            const Real r,
            const Vector<Real>& uab,
            Vector<Real>& acc,
            Real& drho
        ) const
        {
            addPair(q, pA, b, r, uab, acc, drho, true, true, -(uab & q.rab)/r);
        }

        //- The same for a wall neighbour b (its own velocity in uab, the
        //  wall model's in uabModel), with the wall pair options
        void addWall
        (
            const sphPairOf<Real>& q,
            const Real pA,
            const label b,
            const Real r,
            const Vector<Real>& uab,
            const Vector<Real>& uabModel,
            Vector<Real>& acc,
            Real& drho
        ) const
        {
            addPair
            (
                q, wallTension_ ? pA : max(pA, Real(0)), b, r, uab, acc, drho,
                wallPressureDissipation_, wallDensityDissipation_,
                -((wallDissipationModel_ ? uabModel : uab) & q.rab)/r
            );
        }
    };
};

//- The name formulation selects it by
typedef acousticRiemannFlux Riemann;

} // End namespace sphFormulations
} // End namespace Foam

#endif
