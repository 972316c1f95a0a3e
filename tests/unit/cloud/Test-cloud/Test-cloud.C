/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
Application
    Test-cloud

Description
    On tests/cases/inclinedTank (dx = 0.01, 3 wall layers, a 15-degree
    slope; run with no time directory but 0 absent):
    - fluid count and lattice of the box region (20 x 30 at dx/2 offsets);
    - wall particles of every patch lie at distances (k + 1/2) dx behind
      the patch plane, k < layers, also on the inclined wall; counts per
      patch as designed (straight rows along the slope);
    - the memory guard's particle-count estimate against the generated
      counts;
    - write, then read back into a new cloud: every field bit-identical
      (binary format), i.e. the restart reads the cloud exactly;
    - every field of the list (sphFieldPattern.H), each with its own
      pattern, written and read back bit for bit, the cloud complete.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "sphCloud.H"
#include "sphCloudFiles.H"
#include "sphParticlesIO.H"
#include "particleGenerator.H"
#include "sphTest.H"
#include "sphFieldPattern.H"
#include <cstring>

template<class ListType>
bool sameBits(const ListType& a, const ListType& b)
{
    return a.size() == b.size()
        && std::memcmp(a.cdata(), b.cdata(), a.byteSize()) == 0;
}


int main(int argc, char *argv[])
{
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    sphParticles first;
    {
        sphCloud cloud(mesh);
        first = cloud.particles();
        const scalar dx = cloud.parameters().dx;

        // Fluid: 20 x 30 lattice points, at dx/2 offsets from the box corner
        SPH_CHECK(first.count(sphParticles::FLUID) == 600);

        // The memory guard's estimate: exact for a box inside the mesh, an
        // upper bound within 30 % for the wall layers
        {
            const particleGenerator gen(mesh, dx);
            const dictionary& walls = cloud.dict().subDict("walls");
            const Pair<scalar> est
            (
                gen.estimate
                (
                    cloud.dict().subDict("fluid"), &walls,
                    walls.get<label>("layers")
                )
            );
            const label nWall = first.size() - 600;
            Info<< "estimate: " << est.first() << " fluid, " << est.second()
                << " wall (generated 600, " << nWall << ")" << endl;
            SPH_CHECK_CLOSE(est.first(), 600, 1e-9);
            SPH_CHECK(est.second() >= nWall && est.second() <= 1.3*nWall);
        }
        forAll(first.x, i)
        {
            if (first.kind[i] != sphParticles::FLUID) continue;
            const scalar fx = first.x[i].x()/dx - 0.5, fy = first.x[i].y()/dx - 0.5;
            SPH_CHECK_CLOSE(fx - std::round(fx), 0, 1e-9);
            SPH_CHECK_CLOSE(fy - std::round(fy), 0, 1e-9);
        }

        // Walls: depth behind each planar patch is (k + 1/2) dx
        const polyBoundaryMesh& pbm = mesh.boundaryMesh();
        labelList perPatch(pbm.size(), 0);
        label offPlane = 0;
        forAll(first.x, i)
        {
            if (first.kind[i] != sphParticles::WALL) continue;
            const polyPatch& pp = pbm[first.patch[i]];
            ++perPatch[pp.index()];
            vector n = sum(pp.faceAreas());
            n /= mag(n);
            const scalar d = ((first.x[i] - pp.faceCentres()[0]) & n)/dx - 0.5;
            if (mag(d - std::round(d)) > 1e-9 || d < -1e-9 || d > 2 + 1e-9)
            {
                ++offPlane;
            }
        }
        SPH_CHECK(offPlane == 0);
        Info<< "wall particles per patch " << perPatch << endl;

        // leftWall: 50 along + 3 extension at the floor, 3 layers
        SPH_CHECK(perPatch[pbm.findPatchID("leftWall")] == 3*53);
        // slope: length 0.5/cos(15) = 0.5176 -> 52 rows 0.00995 apart, and
        // ceil(3 dx/0.00995) = 4 more below the floor
        SPH_CHECK(perPatch[pbm.findPatchID("slope")] == 3*56);
        // lowerWall: 50 + 3 + 3, less corner points already placed
        SPH_CHECK(perPatch[pbm.findPatchID("lowerWall")] > 3*50);
        SPH_CHECK(perPatch[pbm.findPatchID("lowerWall")] <= 3*56);
        Info<< "first cloud: " << first.size() << " particles written" << endl;
    }

    // A second cloud reads what the first wrote
    {
        sphCloud cloud(mesh);
        const sphParticles& second = cloud.particles();
        first.forAllFields
        (
            second,
            [](const sphFieldInfo& info, const auto& a, const auto& b)
            {
                sphFieldPattern::check(sameBits(a, b), info.name, "restart");
            }
        );
    }

    // Every listed field, each with its own pattern, written (binary) and
    // read back bit for bit; every file the marker lists is there
    {
        const label n = 40;
        sphParticles P;
        sphFieldPattern::fill(P, n);
        const cloud c(mesh, "fieldList");
        sphParticlesIO::write
        (
            c, mesh, P, 0.25, 7, IOstream::BINARY, runTime.writeVersion(),
            IOstream::UNCOMPRESSED
        );
        wordList missing;
        const sphCloudFiles files(runTime.path(), c.name());
        SPH_CHECK
        (
            files.state(runTime.timeName(), missing) == sphCloudFiles::COMPLETE
        );
        sphParticles Q;
        scalar fluidHeight = 0;
        label stepIndex = 0;
        sphParticlesIO::read(c, Q, fluidHeight, stepIndex);
        SPH_CHECK(fluidHeight == 0.25 && stepIndex == 7);
        sphFieldPattern::checkFrom(Q, identity(n), "write and read");
    }

    return sphTest::summary("Test-cloud");
}
