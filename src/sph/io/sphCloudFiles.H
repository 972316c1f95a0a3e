/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphCloudFiles

Description
    Which files make up a written cloud, and whether a time's cloud is
    complete: the rule a restart follows so that it never guesses.

    A time's cloud is

        <time>/lagrangian/<cloud>/positions U rho p mass kind patch origId
                                  origProcId
        <time>/uniform/lagrangian/<cloud>/cloudProperties

    (the particle files are the fields of sphParticles' list, positions
    first, then origProcId). Each file is written atomically
    (atomicWrite.H), and cloudProperties, the completeness marker, is
    removed before the first file of a write and written after the last:
    write() does both. So the cloud is

    - complete:   the marker and every field it lists are there;
    - incomplete: something of it is there but not all (the run died while
                  writing, or files were removed by hand);
    - absent:     nothing of it is there.

    Particles are generated only when no time of the case holds any trace
    of the cloud. A start time whose cloud is incomplete or absent while
    other times hold one is a fatal error naming the missing files and the
    last complete time. `sphFoam -fallbackToLastComplete` moves the
    incomplete times after the last complete one aside, to
    <time>.incomplete (ignored by OpenFOAM's time listing, kept for
    inspection), so that startFrom latestTime restarts from it.

SourceFiles
    sphCloudFiles.C

\*---------------------------------------------------------------------------*/

#ifndef sphCloudFiles_H
#define sphCloudFiles_H

#include "fileName.H"
#include "wordList.H"
#include "instantList.H"
#include "IOstream.H"
#include <functional>

namespace Foam
{

class cloud;
class dictionary;

class sphCloudFiles
{
    const fileName caseDir_;
    const word cloudName_;

public:

    enum stateType { ABSENT, INCOMPLETE, COMPLETE };

    //- Particle files of a cloud: the fields of sphParticles' list,
    //  positions first, then origProcId
    static const wordList fieldNames;

    //- Name of the completeness marker under uniform/lagrangian/<cloud>
    static const word markerName;

    sphCloudFiles(const fileName& caseDir, const word& cloudName);

    //- <time>/lagrangian/<cloud>
    fileName cloudDir(const word& timeName) const;

    //- Does the time hold decomposePar's cloud (coordinates, no
    //  positions: the particles moved onto the mesh), not sphFoam's
    bool byDecomposePar(const word& timeName) const;

    //- <time>/uniform/lagrangian/<cloud>/cloudProperties
    fileName markerPath(const word& timeName) const;

    //- State of the cloud of a time; missing receives the files that lack
    //  (relative to the case) when it is incomplete
    stateType state(const word& timeName, wordList& missing) const;

    //- Time directories of the case, ascending
    instantList times() const;

    //- Times whose directory holds any trace of the cloud
    instantList written() const;

    //- Latest time with a complete cloud; word::null when there is none
    word lastComplete() const;

    //- Move the time directories later than the last complete time that
    //  hold an incomplete cloud aside to <time>.incomplete, with a warning
    //  for each. Of the first time of a case that never completed a write
    //  (0, which may hold the initial fields) only the cloud's files are
    //  moved, to <cloud>.incomplete. Returns how many were moved.
    label setAsideIncomplete() const;

    //- Write the cloud c at its time crash-safe: remove the marker, call
    //  writeFiles (which writes the particle files, each atomically), then
    //  write the marker: the entries of properties, the field list and
    //  every processor's particle count nParticles. Collective.
    void write
    (
        const cloud& c,
        const label nParticles,
        const dictionary& properties,
        const IOstream::versionNumber ver,
        const std::function<void()>& writeFiles
    ) const;

    //- Fatal error when the cloud of timeName cannot be restarted from:
    //  incomplete, or absent while other times hold a cloud. Returns true
    //  when the case never wrote a cloud (particles are to be generated),
    //  false when the cloud of timeName is complete.
    bool checkStart(const word& timeName) const;
};

} // End namespace Foam

#endif
