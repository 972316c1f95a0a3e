/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphCloudFiles.H"
#include "sphParticles.H"
#include "atomicWrite.H"
#include "Time.H"
#include "IFstream.H"
#include "IOdictionary.H"
#include "cloud.H"
#include "OSspecific.H"

namespace
{
    Foam::wordList particleFileNames()
    {
        using namespace Foam;
        DynamicList<word> names;
        const sphParticles none;
        none.forAllFields
        (
            [&names](const sphFieldInfo& f, const auto&)
            {
                names.append(f.name);
            }
        );
        names.append("origProcId");
        return wordList(std::move(names));
    }
}

const Foam::wordList Foam::sphCloudFiles::fieldNames(particleFileNames());

const Foam::word Foam::sphCloudFiles::markerName("cloudProperties");


namespace
{
    bool fileOrGz(const Foam::fileName& f)
    {
        return Foam::isFile(f, false) || Foam::isFile(f + ".gz", false);
    }

    // Fields listed by a marker (older clouds have no list: all fields)
    Foam::wordList markerFields(const Foam::fileName& marker)
    {
        using namespace Foam;
        IFstream is(marker);
        if (!is.good())
        {
            return wordList();
        }
        const dictionary dict(is);
        return dict.getOrDefault<wordList>("fields", sphCloudFiles::fieldNames);
    }

    Foam::string joined(const Foam::wordList& names)
    {
        Foam::string s;
        for (const Foam::word& n : names)
        {
            s += (s.empty() ? "" : " ") + n;
        }
        return s;
    }
}


Foam::sphCloudFiles::sphCloudFiles(const fileName& caseDir, const word& cloudName)
:
    caseDir_(caseDir),
    cloudName_(cloudName)
{}


Foam::fileName Foam::sphCloudFiles::cloudDir(const word& timeName) const
{
    return caseDir_/timeName/cloud::prefix/cloudName_;
}


bool Foam::sphCloudFiles::byDecomposePar(const word& timeName) const
{
    const fileName dir(cloudDir(timeName));
    return isFile(dir/"coordinates") && !fileOrGz(dir/"positions");
}


Foam::fileName Foam::sphCloudFiles::markerPath(const word& timeName) const
{
    return caseDir_/timeName/"uniform"/cloud::prefix/cloudName_/markerName;
}


Foam::sphCloudFiles::stateType Foam::sphCloudFiles::state
(
    const word& timeName,
    wordList& missing
) const
{
    missing.clear();
    const fileName dir(cloudDir(timeName));
    const fileName marker(markerPath(timeName));
    const bool haveMarker = isFile(marker, false);
    const bool absent = !haveMarker && !isDir(dir) && !isDir(marker.path());

    DynamicList<word> lacking;
    if (!haveMarker)
    {
        lacking.append(marker.relative(caseDir_));
    }
    const wordList fields(haveMarker ? markerFields(marker) : fieldNames);
    for (const word& f : fields)
    {
        if (!fileOrGz(dir/f))
        {
            lacking.append((dir/f).relative(caseDir_));
        }
    }
    missing.transfer(lacking);
    return absent ? ABSENT : missing.empty() ? COMPLETE : INCOMPLETE;
}


Foam::instantList Foam::sphCloudFiles::times() const
{
    // findTimes lists constant/ too, first, as time 0
    DynamicList<instant> ts;
    for (const instant& t : Time::findTimes(caseDir_))
    {
        if (t.name() != "constant") ts.append(t);
    }
    return instantList(std::move(ts));
}


Foam::instantList Foam::sphCloudFiles::written() const
{
    DynamicList<instant> w;
    wordList missing;
    for (const instant& t : times())
    {
        if (state(t.name(), missing) != ABSENT)
        {
            w.append(t);
        }
    }
    return instantList(std::move(w));
}


Foam::word Foam::sphCloudFiles::lastComplete() const
{
    const instantList ts(times());
    wordList missing;
    for (label i = ts.size() - 1; i >= 0; --i)
    {
        if (state(ts[i].name(), missing) == COMPLETE)
        {
            return ts[i].name();
        }
    }
    return word::null;
}


Foam::label Foam::sphCloudFiles::setAsideIncomplete() const
{
    const instantList ts(times());
    const word last(lastComplete());
    const scalar tLast = last.empty() ? -GREAT : readScalar(last);

    // A free name: <path>.incomplete, else .incomplete.1, ...
    auto asideName = [](const fileName& p)
    {
        fileName aside(p + ".incomplete");
        for (label k = 1; exists(aside, false); ++k)
        {
            aside = p + ".incomplete." + Foam::name(k);
        }
        return aside;
    };

    label moved = 0;
    wordList missing;
    forAll(ts, i)
    {
        const word& tn = ts[i].name();
        const stateType s = state(tn, missing);
        if (ts[i].value() <= tLast || s == COMPLETE)
        {
            continue;
        }
        if (s == ABSENT && last.empty())
        {
            // Nothing written yet (0 with the initial fields only)
            continue;
        }

        if (i == 0 && last.empty())
        {
            // The initial time of a case that never completed a write may
            // hold its input fields (0/alpha.water): move only the cloud
            for (const fileName& p : {cloudDir(tn), markerPath(tn).path()})
            {
                if (isDir(p) && !Foam::mv(p, asideName(p)))
                {
                    FatalErrorInFunction
                        << "Cannot move " << p << " aside" << exit(FatalError);
                }
            }
            WarningInFunction
                << "Incomplete cloud " << cloudName_ << " of time " << tn
                << " (missing " << joined(missing).c_str() << ") moved aside to "
                << cloudName_ << ".incomplete: no time holds a complete"
                << " cloud, particles will be generated" << endl;
        }
        else
        {
            const fileName dir(caseDir_/tn);
            const fileName aside(asideName(dir));
            if (!Foam::mv(dir, aside))
            {
                FatalErrorInFunction
                    << "Cannot move " << dir << " aside" << exit(FatalError);
            }
            WarningInFunction
                << "Time " << tn << " holds "
                << (s == ABSENT ? "no cloud " : "an incomplete cloud ")
                << cloudName_
                << (s == ABSENT ? "" : " (missing " + joined(missing) + ")").c_str()
                << ": moved aside"
                << " to " << aside.name() << "; restarting from "
                << (last.empty() ? word("the start") : last) << endl;
        }
        ++moved;
    }
    return moved;
}


void Foam::sphCloudFiles::write
(
    const cloud& c,
    const label nParticles,
    const dictionary& properties,
    const IOstream::versionNumber ver,
    const std::function<void()>& writeFiles
) const
{
    const Time& runTime = c.time();

    // The marker goes first and comes back last: a cloud rewritten in part
    // is never taken for a complete one
    const fileName marker(markerPath(runTime.timeName()));
    if (isFile(marker, false) && !rm(marker))
    {
        FatalErrorInFunction
            << "Cannot remove " << marker << " before rewriting the cloud"
            << exit(FatalError);
    }

    writeFiles();

    // Positions format, read by Cloud<passiveParticle> and ParaView; the
    // completeness marker
    IOdictionary props
    (
        IOobject
        (
            markerName, runTime.timeName(),
            "uniform"/cloud::prefix/c.name(), c.db(),
            IOobject::NO_READ, IOobject::NO_WRITE, false
        ),
        properties
    );
    props.add("fields", fieldNames);
    // Every processor's count, as Cloud::writeCloudUniformProperties
    labelList counts(Pstream::nProcs(), 0);
    counts[Pstream::myProcNo()] = nParticles;
    Pstream::gatherList(counts);
    Pstream::scatterList(counts);
    forAll(counts, proci)
    {
        props.subDictOrAdd("processor" + Foam::name(proci))
            .add("particleCount", counts[proci]);
    }
    props.add("nProcs", Pstream::nProcs());
    sphIO::writeAtomic(props, IOstream::ASCII, ver, IOstream::UNCOMPRESSED);
}


bool Foam::sphCloudFiles::checkStart(const word& timeName) const
{
    wordList missing;
    const stateType s = state(timeName, missing);
    if (s == COMPLETE)
    {
        return false;
    }

    const instantList w(written());
    if (s == ABSENT && w.empty())
    {
        return true;
    }

    const word last(lastComplete());
    FatalErrorInFunction
        << "Cannot restart cloud " << cloudName_ << " from time " << timeName
        << " of case " << caseDir_ << ":" << nl;
    if (s == INCOMPLETE)
    {
        FatalError
            << "    its cloud is incomplete (a run stopped while writing it?)."
            << nl;
    }
    else
    {
        FatalError
            << "    it holds no cloud, but " << w.size() << " other time(s),"
            << " from " << w.first().name() << " to " << w.last().name()
            << ", do." << nl;
    }
    FatalError<< "    Missing:" << nl;
    for (const word& f : missing)
    {
        FatalError<< "        " << f << nl;
    }
    FatalError
        << "    Last complete time: "
        << (last.empty() ? word("none") : last) << nl
        << "    Particles are generated only in a case that has never"
        << " written a cloud." << nl
        << "    To restart from the last complete time: sphFoam"
        << " -fallbackToLastComplete (with startFrom latestTime)" << nl
        << "    To start afresh: remove the time directories (Allclean)"
        << exit(FatalError);

    return false;
}
