/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphParticlesPack

Description
    Particles in transit between processors (sphDecomposition's migration
    and ghosts): every field of the list of sphParticles, and the rates of
    the list of sphRates when they travel (a migrant whose end-of-step
    rates the integrator reuses). Written to and read from a Pstream, field
    by field in list order.

SourceFiles
    sphParticlesPack.C

\*---------------------------------------------------------------------------*/

#ifndef sphParticlesPack_H
#define sphParticlesPack_H

#include "sphParticles.H"
#include "sphRates.H"
#include "Istream.H"
#include "Ostream.H"

namespace Foam
{

class sphParticlesPack
{
public:

    //- The particles, nGhosts 0
    sphParticles particles;

    //- Their rates, or empty when the rates do not travel
    sphRates rates;

    //- Particles idx of P, with their rates in R when withRates
    sphParticlesPack
    (
        const sphParticles& P,
        const sphRates& R,
        const labelUList& idx,
        const bool withRates
    );

    //- Read what write() wrote
    explicit sphParticlesPack(Istream& is);

    void write(Ostream& os) const;

    label size() const { return particles.size(); }

    //- Append to P (nGhosts unchanged) and to R, with the rates carried
    //  or zero
    void appendTo(sphParticles& P, sphRates& R) const;
};

} // End namespace Foam

#endif
