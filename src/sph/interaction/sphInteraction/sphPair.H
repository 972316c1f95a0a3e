/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphPairOf, Foam::sphPair

Description
    What the per-pair policies (viscosity, density diffusion, XSPH) read of
    one pair a-b. The reciprocals of the densities are per-particle arrays
    the formulation fills once per evaluation, so no policy divides by a
    density: a division costs several multiplications, and a fluid particle
    has some 20 to 30 neighbours in 2D.

    Real is the type of the pair arithmetic: double, or float with
    pairPrecision single (positions and per-particle state stay double;
    differences are taken in double, then rounded).

\*---------------------------------------------------------------------------*/

#ifndef sphPair_H
#define sphPair_H

#include "vector.H"

namespace Foam
{

template<class Real>
struct sphPairOf
{
    //- Mass of b
    Real mb;

    //- Densities and their reciprocals
    Real rhoA;
    Real rhoB;
    Real invRhoA;
    Real invRhoB;

    //- x_a - x_b and its squared length
    Vector<Real> rab;
    Real r2;

    //- (1/r) dW/dr
    Real F;
};

typedef sphPairOf<scalar> sphPair;

} // End namespace Foam

#endif
