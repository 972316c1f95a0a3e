/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    Crash-safe file writes: the file is written in full under a hidden
    temporary name in its own directory (.<name>.tmp, which OpenFOAM's
    directory listings skip) and then renamed over the final name. A
    rename within a directory is atomic, so a reader, or a restart after
    a kill, sees either the whole new file or none (or the old one), never
    a truncated one.

    This protects against the process dying (kill -9, out of memory, a job
    scheduler's time limit). It does not fsync, so after a power cut a file
    system without rename ordering (ext4's default does order a rename
    over an existing file) may still hold an empty file.

SourceFiles
    atomicWrite.C

\*---------------------------------------------------------------------------*/

#ifndef atomicWrite_H
#define atomicWrite_H

#include "regIOobject.H"

namespace Foam
{
namespace sphIO
{

//- Hidden temporary name beside path: dir/.name.tmp
fileName temporaryName(const fileName& path);

//- Rename a complete temporary file over its final name; FatalError if the
//  rename fails
void commit(const fileName& tmp, const fileName& path);

//- Write obj (header, data, end divider) to its objectPath atomically.
//  With compression the final name gets OpenFOAM's .gz and a stale
//  uncompressed file of the same name is removed (and vice versa).
void writeAtomic
(
    const regIOobject& obj,
    IOstream::streamFormat fmt,
    IOstream::versionNumber ver,
    IOstream::compressionType cmp
);

} // End namespace sphIO
} // End namespace Foam

#endif
