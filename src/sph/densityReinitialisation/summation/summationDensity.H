/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::densityReinitialisations::summation

Description
    Density from the particle positions, every `interval` steps: the
    kernel sum over the support of fluid particle a, a itself included,
    wall particles counted with their geometric volume m_w/rho0 at the
    wall model's density,

        rho_a = max( sum_f m_f W_af + sum_w rho_w (m_w/rho0) W_aw,  rho0 )

    The lower bound is the free surface's: there the support is truncated
    and the sum falls below rho0 (SPHinXsys' free-surface summation takes
    the same bound). Unlike the Shepard filter, which only smooths the
    density the continuity equation carried, this re-synchronises it with
    the spacing the particles have, so that the pressure of water at rest
    is the one its packing holds.

SourceFiles
    summationDensity.C

\*---------------------------------------------------------------------------*/

#ifndef densityReinitialisations_summation_H
#define densityReinitialisations_summation_H

#include "densityReinitialisation.H"

namespace Foam
{
namespace densityReinitialisations
{

class summation
:
    public densityReinitialisation
{
    const sphKernel& kernel_;
    const scalar rho0_;

public:

    TypeName("summation");

    summation(const dictionary& dict, const sphKernel& kernel, const scalar rho0);

    virtual void correct
    (
        sphParticles& P,
        const linkedCellList& search
    ) const;
};

} // End namespace densityReinitialisations
} // End namespace Foam

#endif
