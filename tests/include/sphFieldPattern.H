/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
Description
    A distinct value for every listed field, particle and component, so
    that a use that drops, swaps or shifts a field of the list
    (sphParticles' SPH_PARTICLE_FIELDS, sphRates' SPH_RATE_FIELDS) fails
    a check that names the field and the use.

\*---------------------------------------------------------------------------*/

#ifndef sphFieldPattern_H
#define sphFieldPattern_H

#include "sphParticles.H"
#include "sphRates.H"
#include "sphTest.H"
#include <string>
#include <type_traits>

namespace sphFieldPattern
{
    using namespace Foam;

    template<class ListType>
    using elementType = typename std::decay_t<ListType>::value_type;

    //- The value of field k of particle i
    template<class Type>
    Type value(const label k, const label i)
    {
        Type v;
        for (direction c = 0; c < pTraits<Type>::nComponents; ++c)
        {
            setComponent(v, c) =
                typename pTraits<Type>::cmptType(1000*(k + 1) + 10*i + c);
        }
        return v;
    }

    //- Fill every field of P (n particles) and of R (when given)
    inline void fill(sphParticles& P, const label n, sphRates* R = nullptr)
    {
        P.setSize(n);
        label k = 0;
        P.forAllFields
        (
            [&](const sphFieldInfo&, auto& f)
            {
                forAll(f, i)
                {
                    f[i] = value<elementType<decltype(f)>>(k, i);
                }
                ++k;
            }
        );
        if (R)
        {
            R->setSize(n);
            R->forAllFields
            (
                [&](auto& f)
                {
                    forAll(f, i)
                    {
                        f[i] = value<elementType<decltype(f)>>(k, i);
                    }
                    ++k;
                }
            );
        }
    }

    //- Report one field's check, naming it and the use
    inline void check(const bool ok, const std::string& field, const char* use)
    {
        const std::string what(std::string(use) + " carries " + field);
        sphTest::check(ok, what.c_str(), __FILE__, __LINE__);
    }

    //- Does every field of P hold, at i, what fill() put at from[i]
    //  (from[i] < 0: zero, nothing carried)
    inline void checkFrom
    (
        const sphParticles& P,
        const labelUList& from,
        const char* use
    )
    {
        label k = 0;
        P.forAllFields
        (
            [&](const sphFieldInfo& info, const auto& f)
            {
                typedef elementType<decltype(f)> Type;
                bool ok = f.size() == from.size();
                for (label i = 0; ok && i < f.size(); ++i)
                {
                    ok = f[i] == value<Type>(k, from[i]);
                }
                check(ok, info.name, use);
                ++k;
            }
        );
    }

    //- The same for the rates (from[i] < 0: zero)
    inline void checkFrom
    (
        const sphRates& R,
        const labelUList& from,
        const char* use
    )
    {
        label k = sphParticles::nFields();
        label r = 0;
        R.forAllFields
        (
            [&](const auto& f)
            {
                typedef elementType<decltype(f)> Type;
                bool ok = f.size() == from.size();
                for (label i = 0; ok && i < f.size(); ++i)
                {
                    ok = f[i]
                     == (from[i] < 0 ? Type(Zero) : value<Type>(k, from[i]));
                }
                check(ok, "rate " + std::to_string(r), use);
                ++k;
                ++r;
            }
        );
    }
}

#endif
