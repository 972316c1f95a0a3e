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
    x.setSize(n);
    U.setSize(n);
    rho.setSize(n);
    p.setSize(n);
    m.setSize(n);
    kind.setSize(n);
    origId.setSize(n);
    patch.setSize(n);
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
    x.append(pos);
    U.append(vel);
    rho.append(density);
    p.append(0);
    m.append(mass);
    kind.append(k);
    origId.append(i);
    patch.append(patchi);
    return i;
}


void Foam::sphParticles::reorder(const labelUList& order)
{
    permute(x, order);
    permute(U, order);
    permute(rho, order);
    permute(p, order);
    permute(m, order);
    permute(kind, order);
    permute(origId, order);
    permute(patch, order);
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
