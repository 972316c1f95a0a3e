/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphWallForceModels::LennardJones

Description
    LennardJones (Monaghan 1994; the paper's eq. 12), per unit mass:

        f_ab = D [(r0/r)^p1 - (r0/r)^p2] rab/r^2    for r < r0, else 0

    The paper prints the condition inverted (r0/r <= 1, which would attract
    every particle farther than r0); Monaghan's form acts only inside r0.
    p1 = 12, p2 = 6 (paper; Monaghan 1994 uses p1 = 12, p2 = 4) and D to
    5 g H (Monaghan 1994, where H is the initial fluid height: the square
    of the largest expected speed with a margin, 2.5 times the dam-break
    bound (sqrt(2 g H))^2).

    The range r0 is a guard against leaks, so its default sits below the
    distance at which the wall model itself holds the fluid (its natural
    gap to the first wall layer), and depends on the wall model:
    - Adami: the extrapolated wall pressure keeps the fluid where it was
      generated, dx from the first layer; r0 = dx would make the force act
      under any compression and carry wall load no probe sees (up to
      3 D/c0^2, 15 %, of the compression-borne load). Default 0.75 dx
      (doc/validation.md: the MARIN sensor with r0 = 1, 0.75, 0.5 dx:
      0.75 dx takes 60 % off the noise; at 0.5 dx a particle leaks
      through the wall at t = 0.63 s, as with no guard).
    - dynamic (the paper's): the wall particles repel through their
      continuity pressure and the first fluid row settles about 2 dx from
      the first layer, so r0 = dx is already a guard below that gap; the
      default stays dx (the paper's set, unchanged).

Usage
    \verbatim
        wallForce           LennardJones;
        LennardJonesCoeffs  { p1 12; p2 6; }   // optional: D, r0
    \endverbatim

    Where the entries comprise (in constant/sphProperties):
    \table
        Property              | Description                      | Required | Default value
        wallForce             | LennardJones or none             | no       | LennardJones
        LennardJonesCoeffs/p1 | Repulsive exponent, 2 to 24      | no       | 12
        LennardJonesCoeffs/p2 | Attractive exponent, 1 to p1 - 1 | no       | 6
        LennardJonesCoeffs/r0 | Range (m), > 0                   | no       | 0.75 dx (Adami), dx (dynamic)
        LennardJonesCoeffs/D  | Strength (m^2/s^2), > 0          | no       | 5 g H
    \endtable

SourceFiles
    LennardJonesI.H

\*---------------------------------------------------------------------------*/

#ifndef sphWallForce_LennardJones_H
#define sphWallForce_LennardJones_H

#include "dictionary.H"
#include "sphParameters.H"
#include "sphCheck.H"

namespace Foam
{
namespace sphWallForceModels
{

struct LennardJones
{
    static const char* typeName() { return "LennardJones"; }
    static constexpr bool enabled = true;

    scalar D_;
    scalar r0_;
    scalar r02_;
    label p1_;
    label p2_;

    LennardJones(const dictionary& dict, const sphParameters& params)
    {
        const dictionary& c = dict.optionalSubDict("LennardJonesCoeffs");
        p1_ = sphCheck::inRange<label>(c, "p1", 2, 24, 12);
        p2_ = sphCheck::inRange<label>(c, "p2", 1, p1_ - 1, 6);
        r0_ = sphCheck::positive<scalar>(c, "r0", defaultRange(dict, params));
        const scalar Ddefault = 5*mag(params.g)*params.fluidHeight;
        D_ = c.found("D") ? sphCheck::positive<scalar>(c, "D") : Ddefault;
        if (!(D_ > 0))
        {
            FatalIOErrorInFunction(c)
                << "LennardJones: D = 5 g H is 0 (no gravity or no fluid"
                << " height); give D > 0 in " << c.name() << exit(FatalIOError);
        }
        r02_ = r0_*r0_;
        Info<< "wallForce LennardJones: D = " << D_
            << (c.found("D") ? " (given)" : " = 5 g H (Monaghan 1994)")
            << ", r0 = " << r0_
            << (c.found("r0") ? " (given)" : " (default for these walls)")
            << ", p1 = " << p1_ << ", p2 = " << p2_
            << endl;
    }

    //- r0 when not given: a guard below the wall model's natural gap
    static scalar defaultRange
    (
        const dictionary& dict,
        const sphParameters& params
    )
    {
        const word wall(dict.getOrDefault<word>("wallBoundary", "dynamic"));
        return (wall == "Adami" ? 0.75 : 1.0)*params.dx;
    }

    template<class Real>
    static inline Real ipow(Real x, label n);

    template<class Real>
    inline Vector<Real> accel(const Vector<Real>& rab, const Real r2) const;
};

} // End namespace sphWallForceModels
} // End namespace Foam

#include "LennardJonesI.H"

#endif
