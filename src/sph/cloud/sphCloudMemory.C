/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    The guard before the big allocations: the particle count estimated from
    the mesh, the spacing, the wall layers and the fluid regions, times the
    bytes a particle needs at the peak of a step and a write, against the
    memory the machine has available and the optional maxParticles.

    Bytes per particle are summed from the per-particle fields of the
    classes that hold them (state, rates, the integrator's start-of-step
    copy, the wall model, the neighbour search and lists' bookkeeping, the
    per-evaluation reciprocals, the .vtp arrays of a write), plus the
    neighbour lists, estimated from the particles within the radius plus
    the skin of a bulk fluid particle (a wall particle: half as many). The
    measured growth of peak resident memory per particle is in
    doc/benchmark.md; the process holds about 80 MB for the libraries and
    the mesh already when it checks.
\*---------------------------------------------------------------------------*/

#include "sphCloud.H"
#include "sphCheck.H"
#include "vtpSeriesWriter.H"
#include "IFstream.H"
#include "mathematicalConstants.H"
#include <cmath>
#include <fstream>
#include <string>

namespace
{
    // Bytes this process can still allocate: MemAvailable of /proc/meminfo,
    // lowered to the room left under a cgroup (v2) memory limit; negative
    // when unknown
    double availableBytes()
    {
        double avail = -1;
        std::ifstream meminfo("/proc/meminfo");
        std::string key;
        double kB;
        std::string unit;
        while (meminfo >> key >> kB)
        {
            std::getline(meminfo, unit);
            if (key == "MemAvailable:")
            {
                avail = 1024*kB;
                break;
            }
        }

        std::ifstream maxFile("/sys/fs/cgroup/memory.max");
        std::ifstream curFile("/sys/fs/cgroup/memory.current");
        std::string maxStr;
        double current;
        if (maxFile >> maxStr && maxStr != "max" && curFile >> current)
        {
            const double room = std::stod(maxStr) - current;
            avail = avail < 0 ? room : std::min(avail, room);
        }
        return avail;
    }

    Foam::word megabytes(const double bytes)
    {
        return Foam::name(std::round(bytes/1048576.0)) + " MB";
    }
}


Foam::label Foam::sphCloud::bytesPerParticle()
{
    return sphParticles::bytesPerParticle()
        + sphRates::bytesPerParticle()
        + sphTimeIntegration::bytesPerParticle()
        + wallBoundary::bytesPerParticle()
        + densityReinitialisation::bytesPerParticle()
        + linkedCellList::bytesPerParticle()
        + neighbourList::bytesPerParticle()
        + sphInteraction::bytesPerParticle();
}


Foam::scalar Foam::sphCloud::neighbourEntries() const
{
    // Particles within the radius plus the skin of a fluid particle in the
    // bulk, at the initial spacing (a wall particle lists its fluid
    // neighbours only: at most about half as many)
    const scalar reach =
        (kernel_->radius() + neighbourhood_.skinRatio()*params_.h)/params_.dx;
    const scalar pi = constant::mathematical::pi;
    return params_.nDim == 3 ? 4*pi/3*pow3(reach) : pi*sqr(reach);
}


Foam::label Foam::sphCloud::peakBytesPerParticle()
{
    // A write holds the .vtp arrays, the positions' cell list and one
    // field copy (a vector at most) at a time
    return bytesPerParticle() + vtpSeriesWriter::bytesPerParticle()
        + sizeof(label) + sizeof(vector);
}


void Foam::sphCloud::checkMemory(const scalar nFluid, const scalar nWall) const
{
    const scalar n = nFluid + nWall;
    const double bytes =
        n*peakBytesPerParticle()
      + (nFluid + 0.5*nWall)*neighbourEntries()*sizeof(label);
    const label maxParticles =
        sphCheck::inRange<label>(dict_, "maxParticles", 1, labelMax/2, labelMax/2);

    Info<< "sphCloud " << name() << ": about " << nFluid
        << " fluid and " << nWall << " wall particles, "
        << megabytes(bytes) << " (" << label(bytes/max(n, scalar(1)))
        << " B/particle)" << endl;

    const double avail = availableBytes();
    if (avail >= 0 && bytes > avail)
    {
        FatalIOErrorInFunction(dict_)
            << "particleSpacing " << params_.dx << " in " << dict_.name()
            << " gives about " << n << " particles (" << nFluid
            << " fluid, " << nWall << " wall), which need about "
            << megabytes(bytes) << " (" << label(bytes/max(n, scalar(1)))
            << " B/particle); the machine has " << megabytes(avail)
            << " available" << nl
            << "    allowed: particleSpacing >= "
            << params_.dx*Foam::pow(bytes/avail, 1.0/params_.nDim)
            << " on this machine (the count goes as dx^-" << params_.nDim
            << ")" << exit(FatalIOError);
    }

    if (n > maxParticles)
    {
        const bool given = dict_.found("maxParticles");
        FatalIOErrorInFunction(dict_)
            << "particleSpacing " << params_.dx << " in " << dict_.name()
            << " gives about " << n << " particles (" << nFluid
            << " fluid, " << nWall << " wall), more than "
            << (given ? "maxParticles " : "the limit of 32-bit labels ")
            << maxParticles << nl
            << "    allowed: particleSpacing >= "
            << params_.dx*Foam::pow(n/maxParticles, 1.0/params_.nDim)
            << (given ? ", or a larger maxParticles" : "")
            << exit(FatalIOError);
    }
}
