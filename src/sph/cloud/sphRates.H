/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphRates

Description
    Time derivatives from one evaluation of the pair interactions: dU/dt,
    drho/dt, and the XSPH velocity correction (zero when XSPH is off).

    The fields are listed once, in SPH_RATE_FIELDS (as sphParticles lists
    its own): the members, setSize, zeroFrom, reorder, the byte count and
    the rates a migrant carries (sphParticlesPack) are derived from it.
    Adding a rate is one line of the list.

\*---------------------------------------------------------------------------*/

#ifndef sphRates_H
#define sphRates_H

#include "vectorField.H"
#include "scalarField.H"
#include "sphParticles.H"

// The rates, one line each: FIELD(element type, member)
#define SPH_RATE_FIELDS(FIELD)                                                \
    FIELD(vector, dUdt)                                                       \
    FIELD(scalar, drhodt)                                                     \
    FIELD(vector, xsph)                                                       \
    /* end of the list: a new rate is one more line above */

namespace Foam
{

struct sphRates
{
    #define SPH_RATE_MEMBER(Type, member) Field<Type> member;
    SPH_RATE_FIELDS(SPH_RATE_MEMBER)
    #undef SPH_RATE_MEMBER

    //- Number of listed fields
    static constexpr label nFields()
    {
        #define SPH_RATE_COUNT(Type, member) + 1
        return 0 SPH_RATE_FIELDS(SPH_RATE_COUNT);
        #undef SPH_RATE_COUNT
    }

    //- Bytes per particle of the fields above
    static constexpr label bytesPerParticle()
    {
        #define SPH_RATE_BYTES(Type, member) + label(sizeof(Type))
        return 0 SPH_RATE_FIELDS(SPH_RATE_BYTES);
        #undef SPH_RATE_BYTES
    }

    //- Call visit(field) for every field, in list order
    template<class Visitor>
    void forAllFields(Visitor&& visit)
    {
        #define SPH_RATE_VISIT(Type, member) visit(member);
        SPH_RATE_FIELDS(SPH_RATE_VISIT)
    }

    template<class Visitor>
    void forAllFields(Visitor&& visit) const
    {
        SPH_RATE_FIELDS(SPH_RATE_VISIT)
        #undef SPH_RATE_VISIT
    }

    //- Call visit(field, otherField) for every field of this and other
    template<class Other, class Visitor>
    void forAllFields(Other& other, Visitor&& visit)
    {
        #define SPH_RATE_VISIT2(Type, member) visit(member, other.member);
        SPH_RATE_FIELDS(SPH_RATE_VISIT2)
        #undef SPH_RATE_VISIT2
    }

    //- Resize every field; new entries are zero
    void setSize(const label n)
    {
        forAllFields([n](auto& f) { f.setSize(n, Zero); });
    }

    //- Zero the rates of particles [start, size): the ghosts, whose rates
    //  are their owners' business (the refresh overwrites their state)
    void zeroFrom(const label start)
    {
        forAllFields
        (
            [start](auto& f)
            {
                for (label i = start; i < f.size(); ++i)
                {
                    f[i] = Zero;
                }
            }
        );
    }

    //- Permute every field as the particles: new[i] = old[order[i]]
    void reorder(const labelUList& order)
    {
        forAllFields
        (
            [&order](auto& f) { sphParticles::permute(f, order); }
        );
    }
};

} // End namespace Foam

#endif
