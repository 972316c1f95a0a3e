/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
Application
    Test-wallBoundary

Description
    The wall-boundary models on a known state, run in a case with a mesh
    (tests/cases/stillTank: the floor patch lowerWall at y = 0):

    - Adami: a block of water 0.2 m deep over three layers of floor
      particles, at rest in the hydrostatic state of the Tait equation,
      moving uniformly at u = (0.3, -0.2). Each floor particle under the
      block's interior with water in its support must read p_w = rho0 g (H - y_w), its own depth
      below the surface (the extrapolation carries the fluid's pressure to
      it through gravity), and rho_w = rho(p_w); the velocity it presents
      must be the no-slip mirror -u, or with freeSlip the mirror of the
      normal part only, (0.3, 0.2). A floor particle with no water in its
      support (beyond the block, or the third layer) reads p = 0, rho0
      and its own velocity. With a suction in the water
      the wall pressure is clipped at 0 unless clipNegativePressure is off.
    - dynamic: the wall density evolves (evolvesWallDensity), the velocity
      presented is the particles' own, and constrain() keeps wall densities
      at or above rho0 and leaves the fluid's alone.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "wallBoundary.H"
#include "sphTest.H"

using namespace Foam;

namespace
{

const scalar dx = 0.01;
const scalar H = 0.2;
const vector g(0, -9.81, 0);
const vector u(0.3, -0.2, 0);

sphParameters parameters()
{
    sphParameters p;
    p.dx = dx;
    p.h = 1.3*dx;
    p.nDim = 2;
    p.g = g;
    p.fluidHeight = H;
    p.rho0 = 1000;
    p.c0 = 20;
    return p;
}

// Water x in [0.1, 0.7], y in [0, H]; floor layers under x in [0.1, 0.8]
sphParticles scene(const fvMesh& mesh, const equationOfState& eos)
{
    const label floor = mesh.boundaryMesh().findPatchID("lowerWall");
    const scalar z = mesh.bounds().centre().z();
    const scalar m = 1000*dx*dx;
    sphParticles P;
    for (label k = 0; k < 3; ++k)
    {
        for (label i = 0; i < 70; ++i)
        {
            P.append
            (
                point(0.1 + (i + 0.5)*dx, -(k + 0.5)*dx, z), Zero, 1000, m,
                sphParticles::WALL, floor
            );
        }
    }
    for (label j = 0; j < label(H/dx + 0.5); ++j)
    {
        for (label i = 0; i < 60; ++i)
        {
            const point x(0.1 + (i + 0.5)*dx, (j + 0.5)*dx, z);
            const scalar rho = eos.rho(1000*9.81*(H - x.y()));
            P.append(x, u, rho, m, sphParticles::FLUID, -1);
        }
    }
    forAll(P.origId, i) P.origId[i] = i;
    return P;
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const sphParameters params(parameters());
    dictionary eosDict;
    eosDict.add("equationOfState", "Tait");
    dictionary tait;
    tait.add("rho0", 1000);
    tait.add("gamma", 7);
    tait.add("c0", params.c0);
    eosDict.add("TaitCoeffs", tait);
    autoPtr<equationOfState> eos(equationOfState::New(eosDict, params));
    autoPtr<sphKernel> kernel
    (
        sphKernel::New("cubicSpline", params.h, 2, eosDict)
    );

    sphParticles P(scene(mesh, *eos));
    boundBox bb(P.x, false);
    bb.inflate(0.05);
    neighbourList search(bb, kernel->radius(), 0.3*params.h, mesh.solutionD());
    search.build(P);

    const scalar rhogH = 1000*9.81*H;

    for (const word slip : {"noSlip", "freeSlip"})
    {
        dictionary d;
        d.add("wallBoundary", "Adami");
        dictionary c;
        c.add("slip", slip);
        d.add("AdamiCoeffs", c);
        autoPtr<wallBoundary> walls(wallBoundary::New(d, mesh, params, *kernel));
        SPH_CHECK(!walls->evolvesWallDensity());

        eos->pressure(P.rho, P.p);
        walls->correct(P, search, *eos, params.g, nullptr, 0);
        const UList<vector>& ghost = walls->velocity(P);
        const vector expected = slip == "noSlip" ? -u : vector(0.3, 0.2, 0);

        scalar worstP = 0, worstU = 0, worstRho = 0;
        label nInterior = 0;
        forAll(P.x, i)
        {
            if (P.isFluid(i)) continue;
            const scalar x = P.x[i].x();
            // Floor particles under the block's interior with water in
            // their support (the third layer, 2.5 dx down, has none)
            const bool reached = P.x[i].y() > 0.5*dx - 2*params.h;
            if (x > 0.13 && x < 0.67 && reached)
            {
                ++nInterior;
                const scalar pExact = 1000*9.81*(H - P.x[i].y());
                worstP = max(worstP, mag(P.p[i] - pExact)/rhogH);
                worstU = max(worstU, mag(ghost[i] - expected));
                worstRho = max(worstRho, mag(P.rho[i] - eos->rho(P.p[i])));
            }
            if (x > 0.75 || !reached)
            {
                // No water within the support
                SPH_CHECK(P.p[i] == 0 && P.rho[i] == 1000);
                SPH_CHECK(mag(ghost[i]) == 0);
            }
        }
        Info<< "Adami " << slip << ": " << nInterior << " floor particles,"
            << " worst |p_w - rho0 g (H - y_w)| = " << worstP << " rho0 g H,"
            << " worst ghost velocity error " << worstU << " m/s" << endl;
        // The fluid's own compression (rho/rho0 - 1 up to 0.5 %) is all
        // that separates the extrapolation from rho0 g depth
        SPH_CHECK(worstP < 2e-3);
        SPH_CHECK(worstU < 1e-12);
        SPH_CHECK(worstRho < 1e-9);
    }

    // Suction in the water: clipped at the wall unless asked otherwise
    for (const bool clip : {true, false})
    {
        dictionary d;
        d.add("wallBoundary", "Adami");
        dictionary c;
        c.add("clipNegativePressure", clip);
        d.add("AdamiCoeffs", c);
        autoPtr<wallBoundary> walls(wallBoundary::New(d, mesh, params, *kernel));
        sphParticles S(P);
        forAll(S.p, i) if (S.isFluid(i)) S.p[i] = -5000;
        walls->correct(S, search, *eos, params.g, nullptr, 0);
        scalar pMin = GREAT;
        forAll(S.p, i) if (!S.isFluid(i) && S.x[i].x() < 0.7) pMin = min(pMin, S.p[i]);
        Info<< "Adami, suction, clipNegativePressure " << clip
            << ": lowest wall pressure " << pMin << endl;
        SPH_CHECK(clip ? pMin == 0 : pMin < -1000);
    }

    // dynamic: the paper's walls
    {
        dictionary d;
        d.add("wallBoundary", "dynamic");
        autoPtr<wallBoundary> walls(wallBoundary::New(d, mesh, params, *kernel));
        SPH_CHECK(walls->evolvesWallDensity());
        SPH_CHECK(&walls->velocity(P) == &static_cast<const UList<vector>&>(P.U));
        sphParticles D(P);
        forAll(D.rho, i) D.rho[i] = 990;
        walls->constrain(D);
        bool ok = true;
        forAll(D.rho, i)
        {
            ok = ok && D.rho[i] == (D.isFluid(i) ? 990 : 1000);
        }
        SPH_CHECK(ok);
    }

    return sphTest::summary("Test-wallBoundary");
}
