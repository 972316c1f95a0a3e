/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphParticles

Description
    Per-particle state stored as flat arrays (structure of arrays): the
    pair loops stream through contiguous positions, velocities and densities.

    The fields are listed once, in SPH_PARTICLE_FIELDS, as OpenFOAM's
    parcels list theirs in one IO file. Every use is derived from that
    list through forAllFields: the members, setSize, append, reorder, the
    byte count, the particles in transit between processors
    (sphParticlesPack: migration and ghosts), the cloud's files and restart
    (sphParticlesIO, sphCloudFiles), the .vtp arrays (vtpSeriesWriter) and
    sphReconstructPar. Adding a field is one line of the list; the unit
    tests (Test-particles, Test-cloud) fill every listed field and check
    that each use carries it.

    Every field is restart state and travels whole with its particle (a
    migrant or a ghost is the particle, not part of it). The uses column
    says what else is done with it (sphField):
    - positions: the positions, written with their cells (sphPositionsIO)
      and as the .vtp points;
    - vtp:       a point-data array of the .vtp files, in list order;
    - refresh:   sent to the ghosts at every refresh (sphDecomposition),
                 packed as scalars, refreshWidth() per particle.

    Particle kinds: fluid, fixed wall, moving wall. Wall particles remember
    the mesh patch they were generated from (patch = -1 for fluid).

    In a parallel run the particles this processor owns come first,
    [0, nOwned()), and the ghosts (copies of other processors' particles
    within reach, sphDecomposition) last: integrators and the pair loops
    run over all, reductions and writes over the owned ones only.

SourceFiles
    sphParticles.C

\*---------------------------------------------------------------------------*/

#ifndef sphParticles_H
#define sphParticles_H

#include "DynamicField.H"
#include "labelList.H"
#include "pointField.H"
#include "Enum.H"

// The per-particle fields, one line each, in the order of the cloud's
// files and of the .vtp arrays: FIELD(element type, member, file name, uses)
#define SPH_PARTICLE_FIELDS(FIELD)                                            \
    FIELD(point,  x,      "positions", sphField::positions | sphField::refresh)\
    FIELD(vector, U,      "U",         sphField::vtp | sphField::refresh)     \
    FIELD(scalar, rho,    "rho",       sphField::vtp | sphField::refresh)     \
    FIELD(scalar, p,      "p",         sphField::vtp)                         \
    FIELD(scalar, m,      "mass",      0)                                     \
    FIELD(label,  kind,   "kind",      sphField::vtp)                         \
    FIELD(label,  patch,  "patch",     sphField::vtp)                         \
    FIELD(label,  origId, "origId",    sphField::vtp)                         \
    /* end of the list: a new field is one more line above */

namespace Foam
{

//- The array holding one per-particle field of element type Type
template<class Type>
struct sphParticleArray { typedef DynamicField<Type> type; };

template<>
struct sphParticleArray<label> { typedef DynamicList<label> type; };

//- What is done with a per-particle field beyond restart and transfer
namespace sphField
{
    //- The positions: written with their cells, the .vtp points
    constexpr unsigned positions = 1;

    //- A point-data array of the .vtp files
    constexpr unsigned vtp = 2;

    //- Sent to the ghosts again at every refresh, between rebuilds (the
    //  state a stage changes; the rest is fixed or recomputed from it)
    constexpr unsigned refresh = 4;
}

//- Name and uses of one field of a list of per-particle fields
struct sphFieldInfo
{
    const char* name;
    unsigned uses;

    bool has(const unsigned use) const { return (uses & use) != 0; }
};


class sphParticles
{
public:

    enum kindType : label
    {
        FLUID = 0,
        WALL = 1,
        MOVING_WALL = 2
    };

    static const Enum<kindType> kindNames;

    #define SPH_PARTICLE_MEMBER(Type, member, file, uses)                     \
        sphParticleArray<Type>::type member;
    SPH_PARTICLE_FIELDS(SPH_PARTICLE_MEMBER)
    #undef SPH_PARTICLE_MEMBER

    //- Ghosts at the end of the arrays (0 in a serial run)
    label nGhosts = 0;

    //- Number of listed fields
    static constexpr label nFields()
    {
        #define SPH_PARTICLE_COUNT(Type, member, file, uses) + 1
        return 0 SPH_PARTICLE_FIELDS(SPH_PARTICLE_COUNT);
        #undef SPH_PARTICLE_COUNT
    }

    //- Bytes of per-particle state held here
    static constexpr label bytesPerParticle()
    {
        #define SPH_PARTICLE_BYTES(Type, member, file, uses)                  \
            + label(sizeof(Type))
        return 0 SPH_PARTICLE_FIELDS(SPH_PARTICLE_BYTES);
        #undef SPH_PARTICLE_BYTES
    }

    //- Scalars per particle of the fields marked refresh
    static constexpr label refreshWidth()
    {
        #define SPH_PARTICLE_WIDTH(Type, member, file, uses)                  \
            + (((uses) & sphField::refresh) ? pTraits<Type>::nComponents : 0)
        return 0 SPH_PARTICLE_FIELDS(SPH_PARTICLE_WIDTH);
        #undef SPH_PARTICLE_WIDTH
    }

    //- Call visit(info, field) for every field, in list order
    template<class Visitor>
    void forAllFields(Visitor&& visit)
    {
        #define SPH_PARTICLE_VISIT(Type, member, file, uses)                  \
            visit(sphFieldInfo{file, uses}, member);
        SPH_PARTICLE_FIELDS(SPH_PARTICLE_VISIT)
    }

    template<class Visitor>
    void forAllFields(Visitor&& visit) const
    {
        SPH_PARTICLE_FIELDS(SPH_PARTICLE_VISIT)
        #undef SPH_PARTICLE_VISIT
    }

    //- Call visit(info, field, otherField) for every field of this and
    //  the same field of other (sphParticles or another holder of the
    //  same members, as sphParticlesPack)
    template<class Other, class Visitor>
    void forAllFields(Other& other, Visitor&& visit)
    {
        #define SPH_PARTICLE_VISIT2(Type, member, file, uses)                 \
            visit(sphFieldInfo{file, uses}, member, other.member);
        SPH_PARTICLE_FIELDS(SPH_PARTICLE_VISIT2)
    }

    template<class Other, class Visitor>
    void forAllFields(Other& other, Visitor&& visit) const
    {
        SPH_PARTICLE_FIELDS(SPH_PARTICLE_VISIT2)
        #undef SPH_PARTICLE_VISIT2
    }

    label size() const { return x.size(); }

    //- Particles owned here: [0, nOwned())
    label nOwned() const { return x.size() - nGhosts; }

    void clear();

    void setSize(const label n);

    //- Append one particle, returns its index; the fields not given are
    //  zero, origId is the index
    label append
    (
        const point& pos,
        const vector& vel,
        const scalar density,
        const scalar mass,
        const kindType k,
        const label patchi
    );

    //- Append every particle of other (nGhosts unchanged)
    void append(const sphParticles& other);

    //- Copy of the particles idx (nGhosts 0)
    sphParticles subset(const labelUList& idx) const;

    //- The fields marked refresh of particle i, b[0, refreshWidth())
    inline void packRefresh(const label i, scalar* b) const;

    //- Set the fields marked refresh of particle i from b
    inline void unpackRefresh(const label i, const scalar* b);

    //- Permute every field: new[i] = old[order[i]]
    void reorder(const labelUList& order);

    //- Permute one per-particle field the same way
    template<class ListType>
    static void permute(ListType& f, const labelUList& order)
    {
        const ListType old(f);
        const label n = order.size();
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            f[i] = old[order[i]];
        }
    }

    //- Owned particles of kind k
    label count(const kindType k) const;

    bool isFluid(const label i) const { return kind[i] == FLUID; }
};

} // End namespace Foam


// Inline: called per ghost at every refresh, the field branches fold away

inline void Foam::sphParticles::packRefresh(const label i, scalar* b) const
{
    forAllFields
    (
        [i, &b](const sphFieldInfo& info, const auto& f)
        {
            typedef typename std::decay_t<decltype(f)>::value_type Type;
            if (!info.has(sphField::refresh)) return;
            for (direction c = 0; c < pTraits<Type>::nComponents; ++c)
            {
                *b++ = component(f[i], c);
            }
        }
    );
}


inline void Foam::sphParticles::unpackRefresh(const label i, const scalar* b)
{
    forAllFields
    (
        [i, &b](const sphFieldInfo& info, auto& f)
        {
            typedef typename std::decay_t<decltype(f)>::value_type Type;
            typedef typename pTraits<Type>::cmptType cmptType;
            if (!info.has(sphField::refresh)) return;
            for (direction c = 0; c < pTraits<Type>::nComponents; ++c)
            {
                setComponent(f[i], c) = static_cast<cmptType>(*b++);
            }
        }
    );
}


#endif
