/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphXsphModels::XSPH

Description
    XSPH velocity smoothing (Monaghan 1989): particles move with

        dx_a/dt = u_a + epsilon sum_b (2 m_b/(rho_a + rho_b)) (u_b - u_a) W_ab

    epsilon = 0.03 is the paper's choice; large values make particles
    "explode" (the paper), hence 0 <= epsilon <= 0.5.

Usage
    \verbatim
        XSPH        { epsilon 0.03; }       // 0 <= epsilon <= 0.5
    \endverbatim

    Where the entries comprise (in constant/sphProperties):
    \table
        Property     | Description                                                    | Required | Default value
        XSPH/epsilon | Coefficient epsilon, 0 to 0.5 (0: the term is not compiled in) | no       | 0
    \endtable

SourceFiles
    XSPHI.H

\*---------------------------------------------------------------------------*/

#ifndef sphXsph_XSPH_H
#define sphXsph_XSPH_H

#include "dictionary.H"
#include "sphParameters.H"
#include "sphCheck.H"

namespace Foam
{
namespace sphXsphModels
{

struct XSPH
{
    static const char* typeName() { return "XSPH"; }
    static constexpr bool enabled = true;

    scalar epsilon_;

    //- epsilon of XSPH { epsilon ...; }, 0 without the entry: the one
    //  place the keyword is read and checked (sphInteraction::New selects
    //  the loop without the term when it is 0)
    static scalar readEpsilon(const dictionary& dict)
    {
        return
            dict.found("XSPH")
          ? sphCheck::inRange<scalar>(dict.subDict("XSPH"), "epsilon", 0, 0.5)
          : 0;
    }

    XSPH(const dictionary& dict, const sphParameters&)
    :
        epsilon_(readEpsilon(dict))
    {}

    scalar epsilon() const { return epsilon_; }

    //- Contribution before the factor epsilon; uab = u_a - u_b
    template<class Real>
    inline Vector<Real> term
    (
        const Real mb, const Real rhoA, const Real rhoB,
        const Vector<Real>& uab, const Real W
    ) const;
};

} // End namespace sphXsphModels
} // End namespace Foam

#include "XSPHI.H"

#endif
