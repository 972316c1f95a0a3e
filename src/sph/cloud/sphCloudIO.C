/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    Reading and writing the cloud as an OpenFOAM lagrangian cloud: the
    files are sphParticlesIO's, written crash-safe (sphCloudFiles), and
    the .vtp series (vtpSeriesWriter).

\*---------------------------------------------------------------------------*/

#include "sphCloud.H"
#include "sphCloudFiles.H"
#include "sphParticlesIO.H"
#include "vtpSeriesWriter.H"

bool Foam::sphCloud::readParticles()
{
    // Fatal unless the start time's cloud is complete or the case has
    // never written one
    if (sphCloudFiles(time().path(), name()).checkStart(time().timeName()))
    {
        return false;
    }
    readParticles(*this);
    return true;
}


void Foam::sphCloud::readParticles(const cloud& c)
{
    sphParticlesIO::read(c, particles_, params_.fluidHeight, stepIndex_);
}


bool Foam::sphCloud::writeObject
(
    IOstream::streamFormat fmt,
    IOstream::versionNumber ver,
    IOstream::compressionType cmp,
    const bool valid
) const
{
    sphParticlesIO::write
    (
        *this, mesh_, particles_, params_.fluidHeight, stepIndex_,
        fmt, ver, cmp
    );
    vtp_->write(particles_);
    lastWriteTime_ = time().timeName();
    return true;
}
