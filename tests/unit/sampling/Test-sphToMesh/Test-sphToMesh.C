/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
Application
    Test-sphToMesh

Description
    The particle-to-mesh interpolation (sphToMesh) on generated clouds:
    - a 2D water column at rest on a lattice (0.5 x 1, dx = 0.01) with 4
      wall layers behind the left wall and the floor: alpha = 1 to 0.02
      at every point inside the water at least one support radius from
      the free surfaces, walls included (the wall correction), alpha = 0
      beyond one radius from the water; the uncorrected sum is below 0.95
      one particle spacing from the wall (0.93)
    - Shepard reproduces a constant to 1e-12 wherever a particle is near
    - MLS reproduces a linear scalar and vector field to 1e-10 at every
      point inside the water, walls and free surfaces included, on a
      jittered cloud in 2D (3x3 system) and 3D (4x4)
    - the particles' empty-direction coordinate does not matter in 2D

\*---------------------------------------------------------------------------*/

#include "sphMeshInterpolation.H"
#include "sphKernel.H"
#include "Random.H"
#include "sphTest.H"

using namespace Foam;

const scalar dx = 0.01, rho0 = 1000;

// Fluid on [0,Lx]x[0,Ly] (x [0,Lz] in 3D), wall layers behind x = 0, y = 0
sphParticles column
(
    const label nDim,
    const scalar Lx,
    const scalar Ly,
    const scalar Lz,
    const scalar jitter,
    const scalar z2D
)
{
    sphParticles P;
    Random rnd(1234);
    const label nx = round(Lx/dx), ny = round(Ly/dx);
    const label nz = nDim == 3 ? round(Lz/dx) : 1;
    const label layers = 4;
    const scalar m = rho0*pow(dx, nDim);
    for (label k = (nDim == 3 ? -layers : 0); k < nz; ++k)
    {
        for (label j = -layers; j < ny; ++j)
        {
            for (label i = -layers; i < nx; ++i)
            {
                const bool wall = i < 0 || j < 0 || k < 0;
                point x
                (
                    (i + 0.5)*dx, (j + 0.5)*dx,
                    nDim == 3 ? (k + 0.5)*dx : z2D
                );
                if (!wall && jitter > 0)
                {
                    x += jitter*dx*(rnd.sample01<vector>() - vector::uniform(0.5));
                    if (nDim == 2) x.z() = z2D;
                }
                P.append
                (
                    x, Zero, rho0, m,
                    wall ? sphParticles::WALL : sphParticles::FLUID, -1
                );
            }
        }
    }
    return P;
}


pointField grid(const label nDim, const scalar L, const scalar s)
{
    const label n = round(L/s);
    DynamicList<point> pts;
    for (label k = 0; k < (nDim == 3 ? n : 1); ++k)
        for (label j = 0; j < n; ++j)
            for (label i = 0; i < n; ++i)
                pts.append(point((i + 0.5)*s, (j + 0.5)*s, nDim == 3 ? (k + 0.5)*s : 0));
    return pointField(std::move(pts));
}


scalar linear(const point& x) { return 2 + 3*x.x() - 5*x.y() + 7*x.z(); }
vector linearV(const point& x) { return vector(x.y() - 1, 4*x.x(), 0.5 - x.z()); }


int main()
{
    dictionary kernelDict;
    kernelDict.add("kernel", "cubicSpline");

    //- 2D column at rest: alpha
    {
        const autoPtr<sphKernel> W(sphKernel::New("cubicSpline", 1.3*dx, 2, kernelDict));
        const scalar R = W->radius();
        const sphParticles P(column(2, 0.5, 1.0, 0, 0, 0.003));
        const pointField targets(grid(2, 1.5, 0.02));
        const Vector<label> solD(1, 1, -1);

        dictionary d;
        d.add("method", "Shepard");
        autoPtr<sphMeshInterpolation> shep(sphMeshInterpolation::New(d));
        shep->update(targets, P, *W, solD);
        const scalarField& alpha = shep->alpha();

        d.add("wallCorrection", false);
        autoPtr<sphMeshInterpolation> plain(sphMeshInterpolation::New(d));
        plain->update(targets, P, *W, solD);

        scalar inErr = 0, outMax = 0, plainWall = 1;
        label nIn = 0, nOut = 0;
        scalarField one(P.size(), 1.0);
        const scalarField c(shep->interpolate(one));
        scalar constErr = 0;
        forAll(targets, i)
        {
            const point& x = targets[i];
            if (x.x() < 0.5 - R && x.y() < 1.0 - R)
            {
                inErr = max(inErr, mag(alpha[i] - 1));
                ++nIn;
                if (x.x() < 0.015 && x.y() > 0.3 && x.y() < 0.7)
                {
                    plainWall = min(plainWall, plain->alpha()[i]);
                }
            }
            if (x.x() > 0.5 + R || x.y() > 1.0 + R)
            {
                outMax = max(outMax, alpha[i]);
                ++nOut;
            }
            if (c[i] != 0) constErr = max(constErr, mag(c[i] - 1));
        }
        Info<< "2D column: " << nIn << " points inside, max |alpha - 1| "
            << inErr << "; " << nOut << " outside, max alpha " << outMax
            << "; uncorrected alpha at the wall " << plainWall << endl;
        SPH_CHECK(nIn > 100 && nOut > 100);
        SPH_CHECK_CLOSE(inErr, 0, 0.02);
        SPH_CHECK(outMax == 0);
        SPH_CHECK(plainWall < 0.95);
        SPH_CHECK_CLOSE(constErr, 0, 1e-12);
    }

    //- MLS reproduces linear fields, 2D and 3D, jittered particles
    for (const label nDim : {2, 3})
    {
        const autoPtr<sphKernel> W(sphKernel::New("cubicSpline", 1.3*dx, nDim, kernelDict));
        const scalar L = nDim == 2 ? 0.3 : 0.1;
        const sphParticles P(column(nDim, L, L, L, 0.4, 0.004));
        const pointField targets(grid(nDim, 1.2*L, nDim == 2 ? 0.01 : 0.02));
        const Vector<label> solD(1, 1, nDim == 3 ? 1 : -1);

        dictionary d;
        d.add("method", "MLS");
        autoPtr<sphMeshInterpolation> mls(sphMeshInterpolation::New(d));
        mls->update(targets, P, *W, solD);

        scalarField f(P.size());
        vectorField U(P.size());
        forAll(f, b)
        {
            point x(P.x[b]);
            if (nDim == 2) x.z() = 0;
            f[b] = linear(x);
            U[b] = linearV(x);
        }
        const scalarField fi(mls->interpolate(f));
        const vectorField Ui(mls->interpolate(U));

        scalar err = 0, errU = 0;
        label n = 0;
        forAll(targets, i)
        {
            const point& x = targets[i];
            if (x.x() < L && x.y() < L && x.z() < (nDim == 3 ? L : 1))
            {
                err = max(err, mag(fi[i] - linear(x)));
                errU = max(errU, mag(Ui[i] - linearV(x)));
                ++n;
            }
        }
        Info<< nDim << "D MLS: " << n << " points in the water, max error "
            << err << " (scalar) " << errU << " (vector), "
            << mls->nFallback() << " fell back" << endl;
        SPH_CHECK(n > 50);
        SPH_CHECK_CLOSE(err, 0, 1e-10);
        SPH_CHECK_CLOSE(errU, 0, 1e-10);
    }

    return sphTest::summary("Test-sphToMesh");
}
