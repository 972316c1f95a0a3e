/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::densityReinitialisations::Shepard

Description
    Shepard filter of the fluid density (Colagrossi & Landrini 2003),
    every `interval` steps:

        rho_a = sum_b m_b W_ab / sum_b (m_b/rho_b) W_ab

    over every particle b within the support of fluid particle a, a
    itself and wall particles included (their density is the wall
    model's). Wall densities are left to the wall model.

SourceFiles
    ShepardDensity.C

\*---------------------------------------------------------------------------*/

#ifndef densityReinitialisations_Shepard_H
#define densityReinitialisations_Shepard_H

#include "densityReinitialisation.H"

namespace Foam
{
namespace densityReinitialisations
{

class Shepard
:
    public densityReinitialisation
{
    const sphKernel& kernel_;

public:

    TypeName("Shepard");

    Shepard(const dictionary& dict, const sphKernel& kernel, const scalar);

    virtual void correct
    (
        sphParticles& P,
        const linkedCellList& search
    ) const;
};

} // End namespace densityReinitialisations
} // End namespace Foam

#endif
