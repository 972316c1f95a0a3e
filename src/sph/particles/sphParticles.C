/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphParticles.H"

const Foam::Enum<Foam::sphParticles::kindType>
Foam::sphParticles::kindNames
({
    { kindType::FLUID, "fluid" },
    { kindType::WALL, "wall" },
    { kindType::MOVING_WALL, "movingWall" },
});


void Foam::sphParticles::clear()
{
    setSize(0);
}


void Foam::sphParticles::setSize(const label n)
{
    nGhosts = max(label(0), min(nGhosts, n - nOwned()));
    forAllFields([n](const sphFieldInfo&, auto& f) { f.setSize(n); });
}


Foam::label Foam::sphParticles::append
(
    const point& pos,
    const vector& vel,
    const scalar density,
    const scalar mass,
    const kindType k,
    const label patchi
)
{
    const label i = size();
    forAllFields
    (
        [](const sphFieldInfo&, auto& f)
        {
            typedef typename std::decay_t<decltype(f)>::value_type Type;
            f.append(pTraits<Type>::zero);
        }
    );
    x[i] = pos;
    U[i] = vel;
    rho[i] = density;
    m[i] = mass;
    kind[i] = k;
    origId[i] = i;
    patch[i] = patchi;
    return i;
}


void Foam::sphParticles::append(const sphParticles& other)
{
    forAllFields
    (
        other,
        [](const sphFieldInfo&, auto& f, const auto& from) { f.append(from); }
    );
}


Foam::sphParticles Foam::sphParticles::subset(const labelUList& idx) const
{
    sphParticles s;
    s.forAllFields
    (
        *this,
        [&idx](const sphFieldInfo&, auto& f, const auto& from)
        {
            f.setSize(idx.size());
            forAll(idx, k)
            {
                f[k] = from[idx[k]];
            }
        }
    );
    return s;
}




void Foam::sphParticles::reorder(const labelUList& order)
{
    forAllFields
    (
        [&order](const sphFieldInfo&, auto& f) { permute(f, order); }
    );
}


Foam::label Foam::sphParticles::count(const kindType k) const
{
    label n = 0;
    for (label i = 0; i < nOwned(); ++i)
    {
        if (kind[i] == k) ++n;
    }
    return n;
}
