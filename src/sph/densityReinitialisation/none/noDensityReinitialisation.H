/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::densityReinitialisations::none

Description
    No re-initialisation: the density comes from the continuity equation
    alone (the paper's choice). Costs nothing: it is never due.

SourceFiles
    noDensityReinitialisation.C

\*---------------------------------------------------------------------------*/

#ifndef densityReinitialisations_none_H
#define densityReinitialisations_none_H

#include "densityReinitialisation.H"

namespace Foam
{
namespace densityReinitialisations
{

class none
:
    public densityReinitialisation
{
public:

    TypeName("none");

    none(const dictionary&, const sphKernel&, const scalar)
    :
        densityReinitialisation(dictionary())
    {
        interval_ = 0;
    }

    virtual void correct(sphParticles&, const linkedCellList&) const {}
};

} // End namespace densityReinitialisations
} // End namespace Foam

#endif
