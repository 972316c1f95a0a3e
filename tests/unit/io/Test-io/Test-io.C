/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
Application
    Test-io

Description
    Crash-safe writes and the restart rule, in a scratch case (argument):
    - writeAtomic leaves the complete file under its name and no temporary
      beside it; a rewrite replaces it whole; with compression the .gz
      replaces a stale uncompressed file;
    - sphCloudFiles: a time with nothing is absent, one without its marker
      or a field incomplete (naming the missing files), one with all files
      complete; lastComplete and written() over several times;
    - checkStart: a fresh case generates, a complete start reads, an
      incomplete start and an absent start beside written times are fatal
      (FatalError caught as an exception);
    - setAsideIncomplete moves the incomplete times after the last complete
      one to <time>.incomplete and keeps the others.

\*---------------------------------------------------------------------------*/

#include "atomicWrite.H"
#include "sphCloudFiles.H"
#include "IOdictionary.H"
#include "Time.H"
#include "OFstream.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "sphTest.H"

using namespace Foam;

namespace
{
    void touch(const fileName& f)
    {
        mkDir(f.path());
        OFstream os(f);
        os << "dummy 1;" << nl;
    }

    // A complete cloud of time t in caseDir
    void writeCloud(const sphCloudFiles& files, const word& t)
    {
        for (const word& f : sphCloudFiles::fieldNames)
        {
            touch(files.cloudDir(t)/f);
        }
        touch(files.markerPath(t));
    }

    bool fatal(const std::function<void()>& f)
    {
        try
        {
            f();
        }
        catch (const Foam::error&)
        {
            return true;
        }
        return false;
    }
}


int main(int argc, char* argv[])
{
    if (argc < 2)
    {
        Info<< "usage: Test-io SCRATCH_DIR" << endl;
        return 2;
    }
    const fileName dir(fileName(argv[1]).toAbsolute());
    rmDir(dir);
    mkDir(dir/"system");
    mkDir(dir/"constant");
    FatalError.throwExceptions();

    // writeAtomic
    {
        autoPtr<Time> runTime(Time::New(dir));
        IOdictionary d
        (
            IOobject
            (
                "props", "0.5", "uniform", runTime(),
                IOobject::NO_READ, IOobject::NO_WRITE, false
            )
        );
        d.add("value", 1);
        sphIO::writeAtomic(d, IOstream::ASCII, IOstream::currentVersion, IOstream::UNCOMPRESSED);
        const fileName f(dir/"0.5"/"uniform"/"props");
        SPH_CHECK(isFile(f, false));
        SPH_CHECK(!isFile(sphIO::temporaryName(f), false));
        SPH_CHECK(readDir(f.path(), fileName::FILE, false).size() == 1);

        d.set("value", 2);
        sphIO::writeAtomic(d, IOstream::ASCII, IOstream::currentVersion, IOstream::UNCOMPRESSED);
        IFstream is(f);
        const dictionary back(is);
        SPH_CHECK(back.get<label>("value") == 2);

        sphIO::writeAtomic(d, IOstream::ASCII, IOstream::currentVersion, IOstream::COMPRESSED);
        SPH_CHECK(isFile(f + ".gz", false));
        SPH_CHECK(!isFile(f, false));
        SPH_CHECK(readDir(f.path(), fileName::FILE, false).size() == 1);
        rmDir(dir/"0.5");
    }

    // States
    const sphCloudFiles files(dir, "sphCloud");
    wordList missing;
    SPH_CHECK(files.state("0", missing) == sphCloudFiles::ABSENT);
    SPH_CHECK(files.checkStart("0"));                 // fresh: generate
    SPH_CHECK(files.lastComplete().empty());

    writeCloud(files, "0");
    writeCloud(files, "0.1");
    writeCloud(files, "0.2");
    SPH_CHECK(files.state("0.2", missing) == sphCloudFiles::COMPLETE);
    SPH_CHECK(!files.checkStart("0.2"));              // complete: read

    rm(files.cloudDir("0.2")/"rho");
    SPH_CHECK(files.state("0.2", missing) == sphCloudFiles::INCOMPLETE);
    SPH_CHECK(missing.size() == 1 && missing[0] == "0.2/lagrangian/sphCloud/rho");

    writeCloud(files, "0.3");
    rm(files.markerPath("0.3"));
    SPH_CHECK(files.state("0.3", missing) == sphCloudFiles::INCOMPLETE);
    SPH_CHECK
    (
        missing.size() == 1
     && missing[0] == "0.3/uniform/lagrangian/sphCloud/cloudProperties"
    );

    mkDir(dir/"0.4"/"uniform");
    touch(dir/"0.4"/"uniform"/"time");
    SPH_CHECK(files.state("0.4", missing) == sphCloudFiles::ABSENT);

    SPH_CHECK(files.lastComplete() == "0.1");
    SPH_CHECK(files.written().size() == 4);
    SPH_CHECK(fatal([&]{ files.checkStart("0.3"); }));   // incomplete
    SPH_CHECK(fatal([&]{ files.checkStart("0.4"); }));   // absent, others written

    // 0.2, 0.3 and 0.4 come after the last complete time 0.1
    SPH_CHECK(files.setAsideIncomplete() == 3);
    SPH_CHECK(isDir(dir/"0.2.incomplete") && isDir(dir/"0.3.incomplete"));
    SPH_CHECK(isDir(dir/"0.4.incomplete") && !isDir(dir/"0.2"));
    SPH_CHECK(isDir(dir/"0.1") && isDir(dir/"0"));
    SPH_CHECK(files.times().size() == 2);
    SPH_CHECK(!files.checkStart("0.1"));

    // A case that never completed a write: of 0 (which may hold the
    // initial fields) only the cloud is moved aside
    const fileName dir2(dir/"fresh");
    mkDir(dir2/"constant");
    const sphCloudFiles fresh(dir2, "sphCloud");
    touch(dir2/"0"/"alpha.water");
    touch(fresh.cloudDir("0")/"positions");
    SPH_CHECK(fresh.state("0", missing) == sphCloudFiles::INCOMPLETE);
    SPH_CHECK(fresh.setAsideIncomplete() == 1);
    SPH_CHECK(isFile(dir2/"0"/"alpha.water", false));
    SPH_CHECK(fresh.state("0", missing) == sphCloudFiles::ABSENT);
    SPH_CHECK(fresh.checkStart("0"));                 // generate

    return sphTest::summary("Test-io");
}
