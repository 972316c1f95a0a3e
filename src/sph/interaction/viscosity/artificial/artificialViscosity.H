/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphViscosityModels::artificial

Description
    Artificial viscosity of Monaghan (1992) on the acceleration of particle
    a from neighbour b (rab = x_a - x_b, uab = u_a - u_b, F = (1/r) dW/dr):

        a_a -= m_b Pi_ab F rab,
        Pi_ab = -alpha c0 h (uab.rab)/((r^2 + 0.01 h^2) rhoBar_ab)  if uab.rab < 0

    It adds a viscosity of about alpha h c0/8 (2D).

    In fluid-wall pairs u_b is by default the wall model's velocity (for
    Adami's no-slip walls the mirror 2 u_w - u~_a: a relative velocity of
    about 2 u, a wall drag and a normal push on fluid sliding along the
    wall). wallVelocity wall takes the wall particle's own, prescribed
    velocity instead (u_w); none leaves Pi out of wall pairs (the wall then
    dissipates only through the laminar term and the wall model).

Usage
    \verbatim
        viscosity        artificial;
        artificialCoeffs { alpha 0.01; wallVelocity mirror; }
                         // 0 <= alpha <= 1; mirror (default) | wall | none
    \endverbatim

    Where the entries comprise (in constant/sphProperties):
    \table
        Property               | Description               | Required | Default value
        viscosity              | artificial                | yes      |
        artificialCoeffs/alpha | Coefficient alpha, 0 to 1 | no       | 0.01
        artificialCoeffs/wallVelocity | u_b of wall pairs: mirror, wall or none | no | mirror
    \endtable

SourceFiles
    artificialViscosityI.H

\*---------------------------------------------------------------------------*/

#ifndef sphViscosity_artificialViscosity_H
#define sphViscosity_artificialViscosity_H

#include "dictionary.H"
#include "sphParameters.H"
#include "sphPair.H"
#include "sphCheck.H"

namespace Foam
{
namespace sphViscosityModels
{

struct artificial
{
    static const char* typeName() { return "artificial"; }
    static constexpr bool enabled = true;

    scalar alphaCh_;
    scalar eta2_;
    scalar h_;

    //- u_b of fluid-wall pairs: the wall model's, the wall's own, or no Pi
    enum class wallVelocity { mirror, wall, none };
    wallVelocity wallVelocity_;

    static wallVelocity readWallVelocity(const dictionary& dict)
    {
        const word w
        (
            sphCheck::oneOf
            (
                dict.optionalSubDict("artificialCoeffs"), "wallVelocity",
                wordList({"mirror", "wall", "none"}), "mirror"
            )
        );
        return
            w == "wall" ? wallVelocity::wall
          : w == "none" ? wallVelocity::none
          : wallVelocity::mirror;
    }

    artificial(const dictionary& dict, const sphParameters& params)
    :
        alphaCh_
        (
            sphCheck::inRange<scalar>
            (
                dict.optionalSubDict("artificialCoeffs"), "alpha", 0, 1, 0.01
            )*params.c0*params.h
        ),
        eta2_(0.01*sqr(params.h)),
        h_(params.h),
        wallVelocity_(readWallVelocity(dict))
    {}

    scalar nu() const { return 0; }

    template<class Real>
    inline Vector<Real> accel
    (
        const sphPairOf<Real>& q, const Vector<Real>& uab
    ) const;

    //- Whether the wall pairs take accel with the wall model's velocity
    bool wallMirror() const { return wallVelocity_ == wallVelocity::mirror; }

    //- The term in a fluid-wall pair (uabMirror: with the wall model's
    //  velocity, uabWall: with the wall particle's own)
    template<class Real>
    inline Vector<Real> accelWall
    (
        const sphPairOf<Real>& q,
        const Vector<Real>& uabMirror,
        const Vector<Real>& uabWall
    ) const
    {
        switch (wallVelocity_)
        {
            case wallVelocity::wall: return accel(q, uabWall);
            case wallVelocity::none: return Vector<Real>(Zero);
            default: return accel(q, uabMirror);
        }
    }
};

} // End namespace sphViscosityModels
} // End namespace Foam

#include "artificialViscosityI.H"

#endif
