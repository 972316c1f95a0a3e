/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphParameters

Description
    Case-wide constants the pair-loop models are built from: resolution,
    dimension, gravity, the depth of the wall layers, initial fluid height,
    and the reference density and sound speed that the equation of state
    gives. sphCloud fills it once,
    before any model that takes it exists; models take it const and read
    their own coefficients from the dictionary (each keyword once, by its
    owner), so no construction order can change what a model sees.

\*---------------------------------------------------------------------------*/

#ifndef sphParameters_H
#define sphParameters_H

#include "vector.H"
#include "word.H"

namespace Foam
{

struct sphParameters
{
    //- Initial particle spacing
    scalar dx = 0;

    //- Smoothing length
    scalar h = 0;

    //- Number of solution dimensions (2 or 3)
    label nDim = 3;

    //- Gravity
    vector g = Zero;

    //- Wall particle layers behind each wall patch (walls/layers; 0
    //  without walls)
    label wallLayers = 0;

    //- Initial height of the fluid along -g
    scalar fluidHeight = 0;

    //- Reference density (of the equation of state)
    scalar rho0 = 1000;

    //- Reference speed of sound (of the equation of state)
    scalar c0 = 0;

    //- Exponent gamma of the equation of state p = B((rho/rho0)^gamma - 1)
    //  (1: linear, the gamma -> 1 form): c(rho)^2 = c0^2 (rho/rho0)^(gamma-1)
    scalar eosExponent = 1;
};

} // End namespace Foam

#endif
