/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphParameters

Description
    Case-wide constants the models are built from: resolution, dimension,
    reference density and sound speed, gravity, initial fluid height.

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

    //- Reference density
    scalar rho0 = 1000;

    //- Reference speed of sound (set by the equation of state)
    scalar c0 = 0;

    //- Gravity
    vector g = Zero;

    //- Initial height of the fluid along -g
    scalar fluidHeight = 0;

    //- Characteristic speed, default sqrt(2 g H)
    scalar U0 = 0;

    //- Kinematic viscosity of the laminar model (0 when none)
    scalar nu = 0;

    //- Kernel name
    word kernel;
};

} // End namespace Foam

#endif
