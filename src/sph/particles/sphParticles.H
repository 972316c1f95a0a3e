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
    Every field is permuted together by reorder().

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

namespace Foam
{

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

    DynamicField<point> x;
    DynamicField<vector> U;
    DynamicField<scalar> rho;
    DynamicField<scalar> p;
    DynamicField<scalar> m;
    DynamicList<label> kind;
    DynamicList<label> origId;
    DynamicList<label> patch;

    //- Ghosts at the end of the arrays (0 in a serial run)
    label nGhosts = 0;

    label size() const { return x.size(); }

    //- Particles owned here: [0, nOwned())
    label nOwned() const { return x.size() - nGhosts; }

    void clear();

    void setSize(const label n);

    //- Append one particle, returns its index
    label append
    (
        const point& pos,
        const vector& vel,
        const scalar density,
        const scalar mass,
        const kindType k,
        const label patchi
    );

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

    //- Bytes of per-particle state held here
    static constexpr label bytesPerParticle()
    {
        return 2*sizeof(vector) + 3*sizeof(scalar) + 3*sizeof(label);
    }
};

} // End namespace Foam

#endif
