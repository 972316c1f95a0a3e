/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::densityReinitialisation

Description
    Run-time selectable periodic re-initialisation of the fluid density
    from the particle positions, applied by the cloud after every
    `interval` steps:

      - none (default): the continuity equation alone;
      - Shepard: the Shepard-filtered kernel sum (Colagrossi & Landrini
        2003), rho_a = sum_b m_b W_ab / sum_b (m_b/rho_b) W_ab over all
        particles within the support, a itself included: a smoothing of
        the density the continuity equation carried;
      - summation: the kernel sum of the masses, bounded below by rho0 at
        the free surface: the density the particles' spacing implies.

    The continuity equation drifts from the density the positions imply
    (the packing a still tank settles into, impacts); the filter brings it
    back and smooths pressure noise, at the cost of one kernel sum per
    interval. A free-surface particle keeps its density: the Shepard
    normalisation makes the truncated support harmless.

Usage
    \verbatim
        densityReinitialisation
        {
            type        Shepard;    // none | Shepard | summation
            interval    30;         // steps, 1 to 10000
        }
    \endverbatim

SourceFiles
    densityReinitialisation.C

\*---------------------------------------------------------------------------*/

#ifndef densityReinitialisation_H
#define densityReinitialisation_H

#include "runTimeSelectionTables.H"
#include "sphParticles.H"
#include "linkedCellList.H"
#include "sphKernel.H"
#include "scalarField.H"

namespace Foam
{

class densityReinitialisation
{
protected:

    label interval_;

    //- The new densities, all computed before any is replaced
    mutable scalarField rhoNew_;

    //- Replace each fluid particle's density by densityOf(a), computed
    //  from the old densities of all particles; walls keep theirs
    template<class DensityOf>
    void replaceFluidDensities
    (
        sphParticles& P,
        const DensityOf& densityOf
    ) const
    {
        const label n = P.size();
        rhoNew_.setSize(n);
        #pragma omp parallel for schedule(dynamic, 256)
        for (label a = 0; a < n; ++a)
        {
            rhoNew_[a] =
                P.kind[a] == sphParticles::FLUID ? densityOf(a) : P.rho[a];
        }
        P.rho = rhoNew_;
    }

public:

    TypeName("densityReinitialisation");

    declareRunTimeSelectionTable
    (
        autoPtr,
        densityReinitialisation,
        dictionary,
        (const dictionary& dict, const sphKernel& kernel, const scalar rho0),
        (dict, kernel, rho0)
    );

    densityReinitialisation(const dictionary& dict);

    //- The model of sub-dictionary densityReinitialisation (none when
    //  absent)
    static autoPtr<densityReinitialisation> New
    (
        const dictionary& dict,
        const sphKernel& kernel,
        const scalar rho0
    );

    virtual ~densityReinitialisation() = default;

    //- Bytes per particle of the new densities (the memory guard)
    static constexpr label bytesPerParticle()
    {
        return sizeof(scalar);
    }

    //- Whether step stepIndex re-initialises
    bool due(const label stepIndex) const
    {
        return interval_ > 0 && stepIndex % interval_ == 0;
    }

    //- Re-initialise the fluid densities; search holds the current
    //  positions
    virtual void correct
    (
        sphParticles& P,
        const linkedCellList& search
    ) const = 0;
};

} // End namespace Foam

#endif
