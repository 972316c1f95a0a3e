/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
Application
    Test-particles

Description
    The structure of arrays: append fills every field, count() per kind,
    reorder() permutes every field together (new[i] = old[order[i]]) and
    keeps each particle whole, setSize() and clear().

    The field list (SPH_PARTICLE_FIELDS, SPH_RATE_FIELDS): every listed
    field, filled with a distinct pattern (sphFieldPattern.H), is carried
    by setSize, append, subset, reorder, the rates' reorder, the
    migration's and ghosts' pack written to a binary stream and read back,
    and the ghosts' refresh (the fields marked refresh, the rest kept);
    every member is in the list (the class holds nothing else), the byte
    counts and the cloud's file names are the list's. Test-cloud checks the
    write and read back of every field.

\*---------------------------------------------------------------------------*/

#include "sphParticles.H"
#include "sphParticlesPack.H"
#include "sphCloudFiles.H"
#include "vtpSeriesWriter.H"
#include "StringStream.H"
#include "sphTest.H"
#include "sphFieldPattern.H"

using namespace Foam;
using namespace sphFieldPattern;

namespace
{
    // The kinds and counts of the old hand-written checks
    void checkAppendAndReorder()
    {
        sphParticles P;
        for (label i = 0; i < 6; ++i)
        {
            const sphParticles::kindType k =
                i < 3 ? sphParticles::FLUID
              : i < 5 ? sphParticles::WALL : sphParticles::MOVING_WALL;
            const label a = P.append
            (
                point(i, 2*i, 3*i), vector(-i, i, 0), 1000 + i, 0.1*i, k,
                k == sphParticles::FLUID ? -1 : i
            );
            SPH_CHECK(a == i);
            P.origId[a] = 100 + i;
            P.p[a] = 10*i;
        }
        SPH_CHECK(P.size() == 6);
        // append() gives every field, the ones not named zero
        P.forAllFields
        (
            [](const sphFieldInfo& info, const auto& f)
            {
                check(f.size() == 6, info.name, "append(particle)");
            }
        );
        SPH_CHECK(P.count(sphParticles::FLUID) == 3);
        SPH_CHECK(P.count(sphParticles::WALL) == 2);
        SPH_CHECK(P.count(sphParticles::MOVING_WALL) == 1);
        SPH_CHECK(P.isFluid(0) && !P.isFluid(4));

        const labelList order({5, 3, 0, 4, 1, 2});
        P.reorder(order);
        forAll(order, i)
        {
            const label o = order[i];
            SPH_CHECK(P.origId[i] == 100 + o);
            SPH_CHECK(P.x[i] == point(o, 2*o, 3*o));
            SPH_CHECK(P.U[i] == vector(-o, o, 0));
            SPH_CHECK(P.rho[i] == 1000 + o);
            SPH_CHECK(P.m[i] == 0.1*o);
            SPH_CHECK(P.p[i] == 10*o);
            SPH_CHECK(P.patch[i] == (o < 3 ? -1 : o));
        }
        SPH_CHECK(P.count(sphParticles::FLUID) == 3);

        P.setSize(2);
        SPH_CHECK(P.size() == 2 && P.U.size() == 2 && P.kind.size() == 2);
        P.clear();
        SPH_CHECK(P.size() == 0 && P.m.size() == 0);
    }

    // Every use of the list, on every listed field
    void checkFieldList()
    {
        const label n = 8;
        sphParticles P;
        sphRates R;
        fill(P, n, &R);
        checkFrom(P, identity(n), "fill");
        checkFrom(R, identity(n), "fill");

        // setSize keeps the first entries of every field
        {
            sphParticles Q(P);
            Q.setSize(n + 3);
            Q.setSize(5);
            checkFrom(Q, identity(5), "setSize");
        }

        // subset and append(particles)
        {
            const labelList a({6, 2, 7}), b({0, 3});
            sphParticles Q(P.subset(a));
            checkFrom(Q, a, "subset");
            Q.append(P.subset(b));
            checkFrom(Q, labelList({6, 2, 7, 0, 3}), "append(particles)");
        }

        // reorder, the particles' and the rates'
        const labelList order({3, 7, 0, 5, 1, 6, 2, 4});
        {
            sphParticles Q(P);
            sphRates S(R);
            Q.reorder(order);
            S.reorder(order);
            checkFrom(Q, order, "reorder");
            checkFrom(S, order, "sphRates::reorder");
        }

        // The migration's and the ghosts' pack through a binary stream
        // (as PstreamBuffers), appended after particles already there
        for (const bool withRates : {true, false})
        {
            const labelList sent({4, 1, 6});
            OStringStream os(IOstream::BINARY);
            sphParticlesPack(P, R, sent, withRates).write(os);
            IStringStream is(os.str(), IOstream::BINARY);
            const sphParticlesPack pack(is);
            SPH_CHECK(pack.size() == sent.size());

            const labelList here({0, 5});
            sphParticles Q(P.subset(here));
            sphRates S;
            S.setSize(2);
            S.forAllFields
            (
                R,
                [&here](auto& f, const auto& from)
                {
                    forAll(here, k) f[k] = from[here[k]];
                }
            );
            pack.appendTo(Q, S);
            const char* use = withRates ? "migration pack" : "ghost pack";
            checkFrom(Q, labelList({0, 5, 4, 1, 6}), use);
            checkFrom
            (
                S,
                withRates ? labelList({0, 5, 4, 1, 6})
                          : labelList({0, 5, -1, -1, -1}),
                use
            );
        }
    }

    // The ghosts' refresh: the fields marked refresh are sent, the rest
    // kept (a ghost's kind, mass, ... are fixed between rebuilds)
    void checkRefresh()
    {
        const label n = 4;
        sphParticles P;
        fill(P, n);
        const labelList reversed({3, 2, 1, 0});
        sphParticles Q(P.subset(reversed));
        List<scalar> buf(sphParticles::refreshWidth());
        for (label i = 0; i < n; ++i)
        {
            P.packRefresh(i, buf.begin());
            Q.unpackRefresh(i, buf.cbegin());
        }
        label k = 0, width = 0;
        Q.forAllFields
        (
            [&](const sphFieldInfo& info, const auto& f)
            {
                typedef elementType<decltype(f)> Type;
                const bool sent = info.has(sphField::refresh);
                bool ok = true;
                forAll(f, i)
                {
                    ok = ok && f[i] == value<Type>(k, sent ? i : reversed[i]);
                }
                check(ok, info.name, "refresh");
                if (sent) width += pTraits<Type>::nComponents;
                ++k;
            }
        );
        SPH_CHECK(width == sphParticles::refreshWidth());
    }

    // The class holds nothing but the list, and the counts are the list's
    void checkBytesAndNames()
    {
        sphParticles P;
        size_t members = sizeof(label);     // nGhosts
        label bytes = 0, vtpBytes = 0;
        DynamicList<word> names;
        P.forAllFields
        (
            [&](const sphFieldInfo& info, const auto& f)
            {
                typedef elementType<decltype(f)> Type;
                members += sizeof(f);
                bytes += sizeof(Type);
                if (info.has(sphField::vtp))
                {
                    vtpBytes += vtpArrayKind<Type>::bytes;
                }
                names.append(info.name);
            }
        );
        const size_t align = alignof(sphParticles);
        SPH_CHECK(sizeof(sphParticles) == (members + align - 1)/align*align);
        SPH_CHECK(sphParticles::bytesPerParticle() == bytes);
        SPH_CHECK(names.size() == sphParticles::nFields());
        SPH_CHECK
        (
            vtpSeriesWriter::bytesPerParticle()
         == label(sizeof(point) + vtpBytes + 2*sizeof(long long))
        );
        names.append("origProcId");
        SPH_CHECK(sphCloudFiles::fieldNames == wordList(names));
        SPH_CHECK(sphCloudFiles::fieldNames.first() == "positions");

        sphRates R;
        size_t rateMembers = 0;
        label rateBytes = 0, nRates = 0;
        R.forAllFields
        (
            [&](const auto& f)
            {
                rateMembers += sizeof(f);
                rateBytes += sizeof(elementType<decltype(f)>);
                ++nRates;
            }
        );
        SPH_CHECK(sizeof(sphRates) == rateMembers);
        SPH_CHECK(sphRates::bytesPerParticle() == rateBytes);
        SPH_CHECK(sphRates::nFields() == nRates);
    }
}


int main()
{
    checkAppendAndReorder();
    checkFieldList();
    checkRefresh();
    checkBytesAndNames();

    return sphTest::summary("Test-particles");
}
