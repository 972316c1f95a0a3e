/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::particleShiftings::none

Description
    No shifting (the default): the particles follow the flow alone. The
    cloud never calls shift() (active() is false), so every written byte
    is as without the shifting models.

SourceFiles
    noShifting.C

\*---------------------------------------------------------------------------*/

#ifndef particleShiftings_none_H
#define particleShiftings_none_H

#include "particleShifting.H"

namespace Foam
{
namespace particleShiftings
{

class none
:
    public particleShifting
{
public:

    TypeName("none");

    none(const dictionary&, const sphParameters&, const sphKernel&) {}

    virtual bool active() const { return false; }

    virtual void shift(sphParticles&, const neighbourList&, const scalar) {}
};

} // End namespace particleShiftings
} // End namespace Foam

#endif
