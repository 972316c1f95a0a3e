/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphMeshInterpolations::Shepard

Description
    Shepard-normalised kernel sum (Shepard 1968):
    f(x) = sum_b V_b W f_b / sum_b V_b W. Exact for constants, bounded by
    the particle values, first-order error at free surfaces and walls.

Usage
    \verbatim
        method  Shepard;
    \endverbatim

SourceFiles
    Shepard.C

\*---------------------------------------------------------------------------*/

#ifndef sphMeshInterpolations_Shepard_H
#define sphMeshInterpolations_Shepard_H

#include "sphMeshInterpolation.H"

namespace Foam
{
namespace sphMeshInterpolations
{

class Shepard
:
    public sphMeshInterpolation
{
protected:

    virtual void coefficients
    (
        const scalar S,
        const vector& m,
        const symmTensor& Q,
        scalar& c0,
        vector& c,
        bool& fallback
    ) const;

public:

    TypeName("Shepard");

    Shepard(const word& type, const dictionary& dict);
};

} // End namespace sphMeshInterpolations
} // End namespace Foam

#endif
