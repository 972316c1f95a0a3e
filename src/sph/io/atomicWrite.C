/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "atomicWrite.H"
#include "OFstream.H"
#include "OSspecific.H"

Foam::fileName Foam::sphIO::temporaryName(const fileName& path)
{
    return path.path()/('.' + path.name() + ".tmp");
}


void Foam::sphIO::commit(const fileName& tmp, const fileName& path)
{
    if (!Foam::mv(tmp, path))
    {
        FatalErrorInFunction
            << "Cannot rename " << tmp << " to " << path
            << ": the previous " << path.name() << " (if any) is unchanged"
            << exit(FatalError);
    }
}


void Foam::sphIO::writeAtomic
(
    const regIOobject& obj,
    IOstream::streamFormat fmt,
    IOstream::versionNumber ver,
    IOstream::compressionType cmp
)
{
    const fileName path(obj.objectPath());
    const fileName tmp(temporaryName(path));
    const bool gz = (cmp == IOstream::COMPRESSED);

    if (!mkDir(path.path()))
    {
        FatalErrorInFunction
            << "Cannot create directory " << path.path() << exit(FatalError);
    }

    {
        // OFstream appends .gz itself when compressing
        OFstream os(tmp, fmt, ver, cmp);
        bool ok = os.good() && obj.writeHeader(os) && obj.writeData(os);
        if (ok)
        {
            IOobject::writeEndDivider(os);
            os.flush();
            ok = os.good();
        }
        if (!ok)
        {
            FatalErrorInFunction
                << "Cannot write " << os.name() << " (disk full?): "
                << path << " is unchanged" << exit(FatalError);
        }
    }

    const fileName gzTmp(tmp + ".gz"), gzPath(path + ".gz");
    commit(gz ? gzTmp : tmp, gz ? gzPath : path);

    // A stale file in the other form would shadow or duplicate this one
    const fileName& other = gz ? path : gzPath;
    if (isFile(other, false))
    {
        rm(other);
    }
}
