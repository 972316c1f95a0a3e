/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Namespace
    Foam::sphCheck

Description
    Dictionary look-ups that validate before any work is done. A bad value
    ends in a FatalIOError that names the file, the keyword, the value read
    and the allowed range.

\*---------------------------------------------------------------------------*/

#ifndef sphCheck_H
#define sphCheck_H

#include "dictionary.H"
#include "error.H"

namespace Foam
{
namespace sphCheck
{

//- Value in [lo, hi]; mandatory
template<class T>
T inRange(const dictionary& dict, const word& key, const T& lo, const T& hi)
{
    const T v(dict.get<T>(key));
    if (!(v >= lo && v <= hi))
    {
        FatalIOErrorInFunction(dict)
            << "Invalid " << key << ' ' << v << " in " << dict.name()
            << nl << "    allowed range: " << lo << " <= " << key
            << " <= " << hi << exit(FatalIOError);
    }
    return v;
}

//- Value in [lo, hi]; default when absent
template<class T>
T inRange
(
    const dictionary& dict,
    const word& key,
    const T& lo,
    const T& hi,
    const T& deflt
)
{
    return dict.found(key) ? inRange<T>(dict, key, lo, hi) : deflt;
}

//- Value > 0; mandatory
template<class T>
T positive(const dictionary& dict, const word& key)
{
    const T v(dict.get<T>(key));
    if (!(v > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Invalid " << key << ' ' << v << " in " << dict.name()
            << nl << "    allowed range: " << key << " > 0"
            << exit(FatalIOError);
    }
    return v;
}

//- Value > 0; default when absent
template<class T>
T positive(const dictionary& dict, const word& key, const T& deflt)
{
    return dict.found(key) ? positive<T>(dict, key) : deflt;
}

//- Word from a list of allowed words; default when absent
inline word oneOf
(
    const dictionary& dict,
    const word& key,
    const wordList& allowed,
    const word& deflt
)
{
    const word v(dict.getOrDefault<word>(key, deflt));
    if (!allowed.found(v))
    {
        FatalIOErrorInFunction(dict)
            << "Invalid " << key << ' ' << v << " in " << dict.name()
            << nl << "    allowed values: " << allowed << exit(FatalIOError);
    }
    return v;
}

} // End namespace sphCheck
} // End namespace Foam

#endif
