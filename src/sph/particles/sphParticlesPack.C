/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphParticlesPack.H"

Foam::sphParticlesPack::sphParticlesPack
(
    const sphParticles& P,
    const sphRates& R,
    const labelUList& idx,
    const bool withRates
)
:
    particles(P.subset(idx))
{
    if (withRates)
    {
        rates.forAllFields
        (
            R,
            [&idx](auto& f, const auto& from)
            {
                f.setSize(idx.size());
                forAll(idx, k)
                {
                    f[k] = from[idx[k]];
                }
            }
        );
    }
}


Foam::sphParticlesPack::sphParticlesPack(Istream& is)
{
    // Through a List: v1912's operator>> for DynamicField does not compile
    auto read = [&is](auto& f)
    {
        typedef typename std::decay_t<decltype(f)>::value_type Type;
        List<Type> l(is);
        f.transfer(l);
    };
    particles.forAllFields([&read](const sphFieldInfo&, auto& f) { read(f); });
    rates.forAllFields(read);
}


void Foam::sphParticlesPack::write(Ostream& os) const
{
    particles.forAllFields
    (
        [&os](const sphFieldInfo&, const auto& f) { os << f; }
    );
    rates.forAllFields([&os](const auto& f) { os << f; });
}


void Foam::sphParticlesPack::appendTo(sphParticles& P, sphRates& R) const
{
    const label n0 = P.size();
    P.append(particles);
    R.setSize(P.size());
    // The rates where they travelled (R.setSize zeroed the rest)
    R.forAllFields
    (
        rates,
        [n0](auto& f, const auto& from)
        {
            forAll(from, k)
            {
                f[n0 + k] = from[k];
            }
        }
    );
}
