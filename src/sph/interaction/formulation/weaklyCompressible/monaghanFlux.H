/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphFormulations::monaghanFlux

Description
    The pair flux of the weakly compressible formulation (Monaghan 1994),
    a policy of pairSweep: Monaghan's symmetric pressure gradient and the
    continuity equation, for particle a and neighbour b (F = (1/r) dW/dr,
    u_ab = u_a - u_b, x_ab = x_a - x_b):

        drho_a/dt += m_b u_ab . x_ab F                               (eq. 9)
        du_a/dt   -= m_b (p_a/rho_a^2 + p_b/rho_b^2) x_ab F          (eq. 8)

    p/rho^2 is the per-particle array sphInteraction fills once per
    evaluation. The scheme has no dissipation of its own: artificial
    viscosity and delta-SPH density diffusion are its companions.

    Option wallTension no (not in Monaghan 1994): in fluid-wall pairs
    p_a/rho_a^2 is taken as max(p_a, 0)/rho_a^2, so that a wall pair's
    pressure term cannot pull a fluid particle in tension into the wall
    (Adami's wall pressure is clipped at 0 already, the fluid's is not).
    The pair is then not symmetric, but walls take no force from it.

Usage
    \verbatim
        formulation weaklyCompressible;     // the default
        weaklyCompressibleCoeffs { wallTension yes; }   // yes (default) | no
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef sphFormulations_monaghanFlux_H
#define sphFormulations_monaghanFlux_H

#include "sphParticles.H"
#include "sphParameters.H"
#include "sphPair.H"

namespace Foam
{
namespace sphFormulations
{

struct monaghanFlux
{
    static constexpr bool withDensityDiffusion = true;

    //- No kernel gradient correction to set before a sweep
    static constexpr bool needsCorrection = false;

    //- Whether a fluid particle in tension keeps it in wall pairs
    const bool wallTension;

    monaghanFlux(const dictionary& dict, const sphParameters&)
    :
        wallTension
        (
            dict.optionalSubDict("weaklyCompressibleCoeffs")
           .getOrDefault<bool>("wallTension", true)
        )
    {}

    //- One evaluation's inputs, in the pair arithmetic Real
    template<class Real>
    class evaluation
    {
        const UList<scalar>& pOverRho2_;
        const bool wallTension_;

    public:

        evaluation
        (
            const monaghanFlux& f,
            const sphParticles&,
            const UList<scalar>& pOverRho2,
            const vector&
        )
        :
            pOverRho2_(pOverRho2),
            wallTension_(f.wallTension)
        {}

        //- What particle a brings to each of its pairs: p_a/rho_a^2
        Real ofParticle(const label a) const
        {
            return pOverRho2_[a];
        }

        //- Add pair a-b's terms to acc and drho (q set, uab = u_a - u_b)
        void add
        (
            const sphPairOf<Real>& q,
            const Real pA,
            const label b,
            const Real,
            const Vector<Real>& uab,
            Vector<Real>& acc,
            Real& drho
        ) const
        {
            drho += q.mb*(uab & q.rab)*q.F;
            acc -= (q.mb*(pA + Real(pOverRho2_[b]))*q.F)*q.rab;
        }

        //- The same for a wall neighbour b (its own velocity in uab; the
        //  wall model's, uabModel, is not used)
        void addWall
        (
            const sphPairOf<Real>& q,
            const Real pA,
            const label b,
            const Real r,
            const Vector<Real>& uab,
            const Vector<Real>&,
            Vector<Real>& acc,
            Real& drho
        ) const
        {
            add(q, wallTension_ ? pA : max(pA, Real(0)), b, r, uab, acc, drho);
        }
    };
};

//- The name formulation selects it by
typedef monaghanFlux weaklyCompressible;

} // End namespace sphFormulations
} // End namespace Foam

#endif
