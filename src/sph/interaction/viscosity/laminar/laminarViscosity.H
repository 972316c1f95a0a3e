/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphViscosityModels::laminar

Description
    Laminar viscous term of Morris, Fox & Zhu (1997), the paper's eq. 8
    viscous term, on the acceleration of particle a from neighbour b (F is
    (1/r) dW/dr, negative; uab = u_a - u_b):

        a_a += m_b (mu_a + mu_b)/(rho_a rho_b) F uab,  mu = rho nu

Usage
    \verbatim
        viscosity       laminar;
        laminarCoeffs   { nu 1e-6; }        // 0 <= nu <= 1e3 m^2/s
    \endverbatim

    Where the entries comprise (in constant/sphProperties):
    \table
        Property         | Description                           | Required | Default value
        viscosity        | laminar                               | no       | laminar
        laminarCoeffs/nu | Kinematic viscosity (m^2/s), 0 to 1e3 | yes      |
    \endtable

SourceFiles
    laminarViscosityI.H

\*---------------------------------------------------------------------------*/

#ifndef sphViscosity_laminarViscosity_H
#define sphViscosity_laminarViscosity_H

#include "dictionary.H"
#include "sphParameters.H"
#include "sphPair.H"
#include "sphCheck.H"

namespace Foam
{
namespace sphViscosityModels
{

struct laminar
{
    static const char* typeName() { return "laminar"; }
    static constexpr bool enabled = true;

    scalar nu_;

    laminar(const dictionary& dict, const sphParameters&)
    :
        nu_
        (
            sphCheck::inRange<scalar>
            (
                dict.optionalSubDict("laminarCoeffs"), "nu", 0, 1e3
            )
        )
    {}

    scalar nu() const { return nu_; }

    template<class Real>
    inline Vector<Real> accel
    (
        const sphPairOf<Real>& q, const Vector<Real>& uab
    ) const;

    //- Whether the wall pairs take accel with the wall model's velocity
    //  (then the sweep calls accel itself: bytes as before the option)
    bool wallMirror() const { return true; }

    //- The term in a fluid-wall pair: uabMirror with the wall model's
    //  velocity (the no-slip mirror for Adami), uabWall with the wall
    //  particle's own
    template<class Real>
    inline Vector<Real> accelWall
    (
        const sphPairOf<Real>& q,
        const Vector<Real>& uabMirror,
        const Vector<Real>&
    ) const
    {
        return accel(q, uabMirror);
    }
};

} // End namespace sphViscosityModels
} // End namespace Foam

#include "laminarViscosityI.H"

#endif
