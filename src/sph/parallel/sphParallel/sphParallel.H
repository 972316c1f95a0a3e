/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Namespace
    Foam::sphParallel

Description
    Reductions shared by the samplers and the checks.

    fromLowest: each entry of a list is given to every processor by the
    lowest processor that holds it (the owner of a sample point, the
    processor of the nearest wall face). No arithmetic is done on the
    values, so the result is the holder's bits, as a serial run's. The
    whole list travels in one collective (a tree gather and scatter), so a
    caller gathering its values into one list pays one reduction however
    many points it samples.

\*---------------------------------------------------------------------------*/

#ifndef sphParallel_H
#define sphParallel_H

#include "Pstream.H"
#include "Tuple2.H"
#include "labelList.H"
#include "boolList.H"

namespace Foam
{
namespace sphParallel
{

//- Keeps the entry of the lower processor (listCombineGather's op)
template<class T>
struct lowestEqOp
{
    void operator()(Tuple2<label, T>& x, const Tuple2<label, T>& y) const
    {
        if (y.first() < x.first())
        {
            x = y;
        }
    }
};


//- Every processor's values[i] becomes that of the lowest processor with
//  holds[i] (unchanged where none holds it). Collective, one reduction;
//  no communication in serial. Returns the giving processor of each
//  entry, labelMax where no processor holds it.
template<class T>
labelList fromLowest(const UList<bool>& holds, UList<T>& values)
{
    labelList from(values.size(), labelMax);
    if (!Pstream::parRun())
    {
        forAll(values, i)
        {
            if (holds[i]) from[i] = 0;
        }
        return from;
    }

    List<Tuple2<label, T>> held(values.size());
    forAll(values, i)
    {
        held[i].first() = holds[i] ? Pstream::myProcNo() : labelMax;
        held[i].second() = values[i];
    }
    Pstream::listCombineGather(held, lowestEqOp<T>());
    Pstream::listCombineScatter(held);
    forAll(values, i)
    {
        from[i] = held[i].first();
        if (from[i] != labelMax) values[i] = held[i].second();
    }
    return from;
}

} // End namespace sphParallel
} // End namespace Foam

#endif
