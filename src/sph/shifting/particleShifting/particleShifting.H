/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::particleShifting

Description
    Run-time selectable particle shifting: once per time step, after the
    integrator has moved the particles, each fluid particle is displaced
    a little down the gradient of the particle concentration, so that the
    particles do not form the clumps and voids that a Lagrangian SPH
    lattice develops (and that carry pressure noise), and its density is
    moved with it (a Taylor expansion about the old position) so that the
    shift itself creates no density error.

      - none (default): no shift; costs nothing and changes nothing.
      - Fickian: Lind et al. 2012 (J. Comput. Phys. 231:1499) as Skillen
        et al. 2013 and DualSPHysics (Mokos et al. 2017) use it in weakly
        compressible SPH, dr = -A h |u| dt grad C, with a free-surface
        treatment (FickianShifting).

    Only fluid particles move; wall particles count in the sums (their
    volumes fill the wall side of the kernel), so that fluid next to a
    wall is not pushed into it. The pass reads the neighbour lists of the
    owned particles, ghosts included, so that it needs no communication
    beyond the ghost refresh that follows it.

Usage
    \verbatim
        shifting        Fickian;    // none | Fickian
        FickianCoeffs   { A 2; }    // see FickianShifting
    \endverbatim

    \table
        Property   | Description                               | Required | Default value
        shifting   | none or Fickian                           | no       | none
    \endtable

SourceFiles
    particleShifting.C

\*---------------------------------------------------------------------------*/

#ifndef particleShifting_H
#define particleShifting_H

#include "runTimeSelectionTables.H"
#include "sphParticles.H"
#include "sphParameters.H"
#include "sphKernel.H"
#include "neighbourList.H"

namespace Foam
{

class particleShifting
{
public:

    TypeName("particleShifting");

    declareRunTimeSelectionTable
    (
        autoPtr,
        particleShifting,
        dictionary,
        (
            const dictionary& dict,
            const sphParameters& params,
            const sphKernel& kernel
        ),
        (dict, params, kernel)
    );

    particleShifting() = default;

    //- The model of keyword 'shifting' (none when absent); its
    //  coefficients in <type>Coeffs
    static autoPtr<particleShifting> New
    (
        const dictionary& dict,
        const sphParameters& params,
        const sphKernel& kernel
    );

    virtual ~particleShifting() = default;

    //- Whether the model moves anything (none: false, and the cloud then
    //  skips the pass and its ghost refresh)
    virtual bool active() const = 0;

    //- Steps between shifts: each shift moves the particles by this many
    //  times the step's dt
    virtual label interval() const { return 1; }

    //- Whether the step that ends with index stepIndex (counted from 1,
    //  kept by restarts) shifts, as densityReinitialisation::due
    bool due(const label stepIndex) const
    {
        return active() && stepIndex % interval() == 0;
    }

    //- Shift the owned fluid particles and correct their densities.
    //  lists hold every pair within the kernel's support at the current
    //  positions; dt is the step just taken.
    virtual void shift
    (
        sphParticles& P,
        const neighbourList& lists,
        const scalar dt
    ) = 0;

    //- Whether the model corrects the densities once the ghosts have
    //  copied the shifted owners (the cloud then calls correctDensity
    //  and refreshes the ghosts again)
    virtual bool correctsDensity() const { return false; }

    //- The second density correction, from every listed particle's shift
    //  (the ghosts' read from their refreshed positions): lists as in the
    //  last shift, whose positions the model kept
    virtual void correctDensity(sphParticles&, const neighbourList&) {}
};

} // End namespace Foam

#endif
