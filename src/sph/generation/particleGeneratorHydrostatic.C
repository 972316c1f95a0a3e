/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    The hydrostatic start (the paper's eq. 13, any equation of state): each
    particle gets p = rho0 |g| d below the free surface of its fluid column,
    the density of that pressure and, with initialMasses consistent, the
    mass of that density on its generated volume (m = rho V: the kernel sum
    of the masses is the density; uniform, the default, keeps m = rho0 V);
    and the initial fluid height.

\*---------------------------------------------------------------------------*/

#include "particleGenerator.H"
#include "PstreamReduceOps.H"
#include "sphGenerationTools.H"
#include "equationOfState.H"
#include <map>

using Foam::sphGeneration::pointHash;
using Foam::sphGeneration::perpendicular;


Foam::scalar Foam::particleGenerator::fluidHeight
(
    const sphParticles& particles,
    const vector& g,
    const scalar dx
)
{
    const vector up = mag(g) > 0 ? -g/mag(g) : vector(0, 1, 0);
    scalar lo = GREAT, hi = -GREAT;
    forAll(particles.x, i)
    {
        if (particles.kind[i] != sphParticles::FLUID) continue;
        const scalar e = particles.x[i] & up;
        lo = min(lo, e);
        hi = max(hi, e);
    }
    // Of the whole cloud in a parallel run
    reduce(lo, minOp<scalar>());
    reduce(hi, maxOp<scalar>());
    return hi >= lo ? hi - lo + dx : 0;
}


void Foam::particleGenerator::hydrostatic
(
    sphParticles& particles,
    const vector& g,
    const scalar dx,
    const label nWallLayers,
    const equationOfState& eos,
    const bool consistentMasses
)
{
    const scalar gMag = mag(g);
    if (gMag <= 0) return;

    const vector up = -g/gMag;
    const vector t1 = perpendicular(up);
    const vector t2 = up ^ t1;

    typedef std::pair<label, label> binKey;
    auto bin = [&](const point& p)
    {
        return binKey(floor((p & t1)/dx), floor((p & t2)/dx));
    };

    // Free-surface elevation of each fluid column
    std::map<binKey, scalar> top;
    forAll(particles.x, i)
    {
        if (particles.kind[i] != sphParticles::FLUID) continue;
        const binKey k = bin(particles.x[i]);
        const scalar e = (particles.x[i] & up) + 0.5*dx;
        auto it = top.find(k);
        if (it == top.end() || it->second < e) top[k] = e;
    }

    const label reach = nWallLayers + 2;
    forAll(particles.x, i)
    {
        const binKey k = bin(particles.x[i]);
        auto it = top.find(k);
        scalar surface = -GREAT;
        if (it != top.end())
        {
            surface = it->second;
        }
        else if (particles.kind[i] != sphParticles::FLUID)
        {
            // Wall beside the fluid: the nearest column within the layers
            for (label d = 1; d <= reach && surface == -GREAT; ++d)
            for (label a = -d; a <= d; ++a)
            for (label b = -d; b <= d; ++b)
            {
                auto jt = top.find(binKey(k.first + a, k.second + b));
                if (jt != top.end()) surface = max(surface, jt->second);
            }
        }
        const scalar depth = surface - (particles.x[i] & up);
        if (depth > 0)
        {
            // The mass follows the density (m = rho V on the generated
            // volume V = m/rho0), so that the kernel sum of the masses is
            // the density set here: SPH continuity keeps rho - sum m W of
            // each particle, and a start with uniform masses froze the
            // hydrostatic compression in as an excess pressure
            // (1 + 2 g depth/c0^2; doc/validation.md, still tank)
            const scalar rho = eos.rho(eos.rho0()*gMag*depth);
            if (consistentMasses)
            {
                particles.m[i] *= rho/particles.rho[i];
            }
            particles.rho[i] = rho;
        }
    }
}
