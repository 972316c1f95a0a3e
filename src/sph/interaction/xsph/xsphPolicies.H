/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Namespace
    Foam::sphXsph

Description
    XSPH velocity correction (Monaghan 1989), compile-time policies of
    weaklyCompressible. The particles move with a smoothed velocity

        dx_a/dt = u_a + epsilon sum_b (m_b/rhoBar_ab) (u_b - u_a) W_ab

    summed over fluid neighbours. The paper's eq. 11 prints this with the
    gradient of W and as a momentum equation; both are typos of Monaghan's
    form, which is what is implemented. epsilon in [0, 0.5] (paper: 0.03);
    epsilon 0 selects none, which costs nothing.

Usage
    \verbatim
        XSPH { epsilon 0.03; }
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef sphXsphPolicies_H
#define sphXsphPolicies_H

#include "dictionary.H"
#include "sphParameters.H"
#include "sphCheck.H"

namespace Foam
{
namespace sphXsph
{

struct none
{
    static const char* typeName() { return "none"; }
    static constexpr bool enabled = false;

    none(const dictionary&, const sphParameters&) {}

    scalar epsilon() const { return 0; }
};


struct Monaghan
{
    static const char* typeName() { return "XSPH"; }
    static constexpr bool enabled = true;

    scalar epsilon_;

    Monaghan(const dictionary& dict, const sphParameters&)
    :
        epsilon_
        (
            sphCheck::inRange<scalar>(dict.subDict("XSPH"), "epsilon", 0, 0.5)
        )
    {}

    scalar epsilon() const { return epsilon_; }

    //- Contribution before the factor epsilon; uab = u_a - u_b
    inline vector term
    (
        const scalar mb, const scalar rhoA, const scalar rhoB,
        const vector& uab, const scalar W
    ) const
    {
        return (-2*mb*W/(rhoA + rhoB))*uab;
    }
};

} // End namespace sphXsph
} // End namespace Foam

#endif
