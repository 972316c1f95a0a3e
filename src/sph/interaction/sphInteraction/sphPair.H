/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphPair

Description
    What the per-pair policies (viscosity, density diffusion, XSPH) read of
    one pair a-b. The reciprocals of the densities are per-particle arrays
    the formulation fills once per evaluation, so no policy divides by a
    density: a division costs several multiplications, and a fluid particle
    has some 20 to 30 neighbours in 2D.

\*---------------------------------------------------------------------------*/

#ifndef sphPair_H
#define sphPair_H

#include "vector.H"

namespace Foam
{

struct sphPair
{
    //- Mass of b
    scalar mb;

    //- Densities and their reciprocals
    scalar rhoA;
    scalar rhoB;
    scalar invRhoA;
    scalar invRhoB;

    //- x_a - x_b and its squared length
    vector rab;
    scalar r2;

    //- (1/r) dW/dr
    scalar F;
};

} // End namespace Foam

#endif
