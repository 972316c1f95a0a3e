/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
Application
    Test-shifting

Description
    The particle-shifting models on fixed 2D scenes (no mesh): a block of
    water 16 x 12 dx over three layers of floor particles, moving at
    u = (0.5, 0) with rho = 1000 - 50 y (a linear field the density
    correction must follow).

    - Golden data: the lattice perturbed by 0.1 dx (a fixed pattern); the
      shift and density change of every fluid particle against
      data/Fickian.dat (the defaults: the band below the surface treated,
      the block's bottom corners, where the surface meets the floor, not
      shifted) and data/FickianNoBand.dat (surfaceBand no,
      shiftContactLine yes: the model before both, whose reference was
      written with the kernel's virtual calls),
      relative 1e-9 of the largest.
    - A clean lattice with one interior particle displaced by 0.2 dx in x
      and one in y: each is pulled back towards its site, not sideways;
      the one displaced in y changes its density by grad rho . dr.
    - The flat top row: untreated (freeSurfaceThreshold 0) it is pushed
      out of the water (dr_y > 0), the default removes the normal part;
      a displaced top-row particle keeps its tangential pull back.
    - The second and third rows (truncated kernels, div r above the
      threshold): surfaceBand no pushes them out of the water, the default
      band treatment removes the normal part and keeps the tangential.
    - The bottom row next to the floor: not pushed into the wall.
    - A side wall at the top-left corner: the surface and band particles
      next to it are not shifted (shiftContactLine no, the default),
      shifted with shiftContactLine yes.
    - A lone particle far off (splash): not shifted; walls never move.
    - A large dt: the shift is capped at maxShift dx.
    - volumeCorrection yes: on the perturbed block, the interior
      particles' density changes equal the change of the kernel sum
      sum_b m_b W_ab under the shifts, to 5 % of its largest; the Taylor
      correction alone misses it.
    - none: inactive, nothing to add to the lists' reach.

    Test-shifting DATA            compare with DATA/Fickian*.dat
    Test-shifting DATA -write     write the references (a deliberate change)

\*---------------------------------------------------------------------------*/

#include "particleShifting.H"
#include "FickianShifting.H"
#include "IFstream.H"
#include "OFstream.H"
#include "IStringStream.H"
#include "sphTest.H"
#include <cmath>

using namespace Foam;

namespace
{

const scalar dx = 0.01;
const label nx = 16, ny = 12;
const vector u(0.5, 0, 0);
const scalar dt = 1e-3;

sphParameters parameters()
{
    sphParameters p;
    p.dx = dx;
    p.h = 1.3*dx;
    p.nDim = 2;
    p.rho0 = 1000;
    p.c0 = 20;
    return p;
}

scalar density(const point& x) { return 1000 - 50*x.y(); }

// The fluid particle of lattice site (i, j) is index 3*(nx + 6) + j*nx + i
label site(const label i, const label j) { return 3*(nx + 6) + j*nx + i; }

sphParticles scene(const scalar perturb)
{
    const scalar m = 1000*dx*dx;
    sphParticles P;
    for (label k = 0; k < 3; ++k)
    {
        for (label i = -3; i < nx + 3; ++i)
        {
            const point x((i + 0.5)*dx, -(k + 0.5)*dx, 0);
            P.append(x, Zero, density(x), m, sphParticles::WALL, 0);
        }
    }
    for (label j = 0; j < ny; ++j)
    {
        for (label i = 0; i < nx; ++i)
        {
            const point x
            (
                (i + 0.5 + perturb*std::sin(1.7*i + 2.3*j))*dx,
                (j + 0.5 + perturb*std::cos(2.9*i - 1.1*j))*dx,
                0
            );
            P.append(x, u, density(x), m, sphParticles::FLUID, -1);
        }
    }
    // A splash particle far above
    const point far(0.5*nx*dx, 3*ny*dx, 0);
    P.append(far, u, 1000, m, sphParticles::FLUID, -1);
    return P;
}

void displace(sphParticles& P, const label a, const vector& d)
{
    P.x[a] += d;
    P.rho[a] = density(P.x[a]);
}

// The shifts and density changes of one pass of model S over P
List<FixedList<scalar, 3>> shifts
(
    particleShifting& S, sphParticles& P, const scalar step = dt
)
{
    const sphParameters params(parameters());
    boundBox bb(P.x, false);
    bb.inflate(0.05);
    autoPtr<sphKernel> kernel
    (
        sphKernel::New("cubicSpline", params.h, 2, dictionary())
    );
    neighbourList lists(bb, kernel->radius(), 0.3*params.h, Vector<label>(1, 1, -1));
    lists.build(P);
    const sphParticles before(P);
    S.shift(P, lists, step);
    if (S.correctsDensity())
    {
        // As the cloud does, once the ghosts (none here) are refreshed
        S.correctDensity(P, lists);
    }
    List<FixedList<scalar, 3>> c(P.size());
    forAll(c, a)
    {
        c[a][0] = P.x[a].x() - before.x[a].x();
        c[a][1] = P.x[a].y() - before.x[a].y();
        c[a][2] = P.rho[a] - before.rho[a];
    }
    return c;
}

autoPtr<particleShifting> model(const word& type, const dictionary& coeffs)
{
    const sphParameters params(parameters());
    static autoPtr<sphKernel> kernel
    (
        sphKernel::New("cubicSpline", params.h, 2, dictionary())
    );
    dictionary d;
    d.add("shifting", type);
    d.add(word(type + "Coeffs"), coeffs);
    return particleShifting::New(d, params, *kernel);
}

List<FixedList<scalar, 3>> read(const fileName& f)
{
    IFstream is(f);
    DynamicList<FixedList<scalar, 3>> rows;
    if (!is.good()) return List<FixedList<scalar, 3>>();
    string line;
    while (is.getLine(line))
    {
        if (line.empty() || line[0] == '#') continue;
        IStringStream ls(line);
        label i;
        FixedList<scalar, 3> row;
        ls >> i >> row[0] >> row[1] >> row[2];
        rows.append(row);
    }
    return List<FixedList<scalar, 3>>(rows);
}

void write
(
    const fileName& f,
    const List<FixedList<scalar, 3>>& c,
    const string& what
)
{
    OFstream os(f);
    os.precision(17);
    os  << "# Test-shifting reference of Fickian (" << what.c_str()
        << ") on the perturbed block" << nl << "# particle dx dy drho" << nl;
    forAll(c, i)
    {
        os << i << ' ' << c[i][0] << ' ' << c[i][1] << ' ' << c[i][2] << nl;
    }
}

// The shifts of S on the perturbed block against reference f
void golden(particleShifting& S, const fileName& f)
{
    sphParticles P(scene(0.1));
    const List<FixedList<scalar, 3>> c(shifts(S, P));
    const List<FixedList<scalar, 3>> ref(read(f));
    SPH_CHECK(ref.size() == c.size());
    if (ref.size() != c.size())
    {
        return;
    }
    scalar scale[3] = {VSMALL, VSMALL, VSMALL};
    forAll(ref, a)
    {
        for (label k = 0; k < 3; ++k)
        {
            scale[k] = max(scale[k], mag(ref[a][k]));
        }
    }
    scalar worst = 0;
    forAll(ref, a)
    {
        for (label k = 0; k < 3; ++k)
        {
            worst = max(worst, mag(c[a][k] - ref[a][k])/scale[k]);
        }
    }
    Info<< f.name() << ": largest shift " << scale[0] << ", " << scale[1]
        << " m, density change " << scale[2] << ", worst relative"
        << " deviation " << worst << endl;
    SPH_CHECK(worst < 1e-9);
    // The pattern moves every interior particle
    SPH_CHECK(scale[0] > 1e-3*dx);
}

// Largest |drho_a - dK_a| over the interior particles (full support, no
// surface within it) and the largest |dK_a|, with K_a = sum_b m_b W_ab the
// kernel sum over every particle, recomputed from the positions
Pair<scalar> againstKernelSum(particleShifting& S)
{
    const sphParameters params(parameters());
    autoPtr<sphKernel> kernel
    (
        sphKernel::New("cubicSpline", params.h, 2, dictionary())
    );
    const auto K = [&](const sphParticles& P, const label a)
    {
        scalar k = 0;
        forAll(P.x, b)
        {
            k += P.m[b]*kernel->W(mag(P.x[a] - P.x[b]));
        }
        return k;
    };
    sphParticles P(scene(0.1));
    const sphParticles before(P);
    shifts(S, P);
    scalar worst = 0, largest = 0;
    for (label j = 3; j < ny - 5; ++j)
    {
        for (label i = 3; i < nx - 3; ++i)
        {
            const label a = site(i, j);
            const scalar dK = K(P, a) - K(before, a);
            worst = max(worst, mag(P.rho[a] - before.rho[a] - dK));
            largest = max(largest, mag(dK));
        }
    }
    return Pair<scalar>(worst, largest);
}

} // End anonymous namespace


int main(int argc, char* argv[])
{
    if (argc < 2)
    {
        Info<< "usage: Test-shifting DATA [-write]" << endl;
        return 2;
    }
    const fileName dir(argv[1]);
    const bool writing = argc > 2 && std::string(argv[2]) == "-write";

    // none: nothing at all
    {
        autoPtr<particleShifting> S(model("none", dictionary()));
        SPH_CHECK(!S->active());
        SPH_CHECK(S->interval() == 1);
    }

    autoPtr<particleShifting> S(model("Fickian", dictionary()));
    SPH_CHECK(S->active());
    SPH_CHECK(S->interval() == 1);
    {
        dictionary every3;
        every3.add("interval", 3);
        SPH_CHECK(model("Fickian", every3)->interval() == 3);
    }

    // Golden data on the perturbed block: the defaults, and without the
    // band (the reference of the model before it)
    dictionary noBand;
    noBand.add("surfaceBand", false);
    noBand.add("shiftContactLine", true);
    autoPtr<particleShifting> N(model("Fickian", noBand));
    if (writing)
    {
        sphParticles P(scene(0.1)), Q(scene(0.1));
        write(dir/"Fickian.dat", shifts(*S, P), "defaults");
        write
        (
            dir/"FickianNoBand.dat", shifts(*N, Q),
            "surfaceBand no, shiftContactLine yes"
        );
        Info<< "wrote " << dir/"Fickian*.dat" << endl;
        return 0;
    }
    golden(*S, dir/"Fickian.dat");
    golden(*N, dir/"FickianNoBand.dat");

    // volumeCorrection: the density follows the kernel sum's change under
    // the shifts (to first order in the shift, about 1e-2 h here), which
    // the Taylor correction alone misses: it carries only the field's
    // gradient, the shifts' divergence changes the volumes
    {
        dictionary vc;
        vc.add("volumeCorrection", true);
        autoPtr<particleShifting> V(model("Fickian", vc));
        SPH_CHECK(V->correctsDensity() && !S->correctsDensity());
        const Pair<scalar> withV(againstKernelSum(*V));
        const Pair<scalar> taylor(againstKernelSum(*S));
        Info<< "kernel sum's change, largest " << withV.second()
            << ": volumeCorrection off by " << withV.first()
            << ", Taylor alone by " << taylor.first() << endl;
        SPH_CHECK(withV.second() > 1e-3);
        SPH_CHECK(withV.first() < 0.05*withV.second());
        SPH_CHECK(taylor.first() > 0.5*taylor.second());
    }

    // Displaced particles are pulled back, along the displacement
    {
        sphParticles P(scene(0));
        const label ax = site(5, 5), ay = site(10, 6);
        displace(P, ax, vector(0.2*dx, 0, 0));
        displace(P, ay, vector(0, 0.2*dx, 0));
        const List<FixedList<scalar, 3>> c(shifts(*S, P));
        Info<< "displaced in x: dr " << c[ax][0] << ' ' << c[ax][1]
            << "; in y: dr " << c[ay][0] << ' ' << c[ay][1] << " drho "
            << c[ay][2] << endl;
        // Along the displacement: in x up to the small y part that the
        // volumes m/rho, which vary with y, give grad C (6e-3 of it)
        SPH_CHECK(c[ax][0] < 0 && mag(c[ax][1]) < 0.02*mag(c[ax][0]));
        SPH_CHECK(c[ay][1] < 0 && mag(c[ay][0]) < 1e-6*mag(c[ay][1]));
        // The density follows the linear field: d rho/dy = -50, within the
        // first-order gradient's error on a lattice with one particle off
        SPH_CHECK_CLOSE(c[ay][2], -50*c[ay][1], 0.05*mag(50*c[ay][1]));

        // The bottom row over the floor: not pushed into the wall
        const label b = site(8, 0);
        Info<< "bottom row: dr " << c[b][0] << ' ' << c[b][1] << endl;
        SPH_CHECK(c[b][1] > -1e-4*dx);

        // The splash particle and the walls stay where they are
        const label lone = P.size() - 1;
        SPH_CHECK(c[lone][0] == 0 && c[lone][1] == 0 && c[lone][2] == 0);
        bool wallsStill = true;
        for (label a = 0; a < 3*(nx + 6); ++a)
        {
            wallsStill = wallsStill && c[a][0] == 0 && c[a][1] == 0;
        }
        SPH_CHECK(wallsStill);
    }

    // The free surface: the top row, flat, and one of it displaced in x
    {
        dictionary untreated;
        untreated.add("freeSurfaceThreshold", 0);
        autoPtr<particleShifting> U(model("Fickian", untreated));

        sphParticles P0(scene(0));
        const label top = site(3, ny - 1), moved = site(10, ny - 1);
        displace(P0, moved, vector(0.2*dx, 0, 0));
        sphParticles P1(P0);
        const List<FixedList<scalar, 3>> plain(shifts(*U, P0));
        const List<FixedList<scalar, 3>> c(shifts(*S, P1));
        Info<< "top row untreated: dr " << plain[top][0] << ' '
            << plain[top][1] << "; treated: " << c[top][0] << ' '
            << c[top][1] << nl << "displaced top particle untreated: dr "
            << plain[moved][0] << ' ' << plain[moved][1] << "; treated: "
            << c[moved][0] << ' ' << c[moved][1] << endl;
        SPH_CHECK(plain[top][1] > 0.01*dx);
        SPH_CHECK(mag(c[top][1]) < 1e-6*plain[top][1]);
        SPH_CHECK(c[moved][0] < 0);
        SPH_CHECK(mag(c[moved][1]) < 0.2*mag(c[moved][0]));
        SPH_CHECK(mag(c[moved][1]) < 0.2*plain[moved][1]);
    }

    // The band: the second and third rows on a clean lattice (no shift
    // at all there unless the truncated kernel pushes them out)
    {
        sphParticles P0(scene(0));
        const label second = site(6, ny - 2), third = site(6, ny - 3);
        const label moved = site(12, ny - 2);
        displace(P0, moved, vector(0.2*dx, 0, 0));
        sphParticles P1(P0);
        const List<FixedList<scalar, 3>> plain(shifts(*N, P0));
        const List<FixedList<scalar, 3>> c(shifts(*S, P1));
        Info<< "second / third row, surfaceBand no: dr_y " << plain[second][1]
            << " / " << plain[third][1] << "; band: " << c[second][1] << " / "
            << c[third][1] << nl << "displaced second-row particle, no band:"
            << " dr " << plain[moved][0] << ' ' << plain[moved][1]
            << "; band: " << c[moved][0] << ' ' << c[moved][1] << endl;
        SPH_CHECK(plain[second][1] > 1e-3*dx);
        SPH_CHECK(mag(c[second][1]) < 1e-6*plain[second][1]);
        SPH_CHECK(mag(c[third][1]) <= 1e-6*mag(plain[third][1]) + VSMALL);
        SPH_CHECK(c[moved][0] < 0);
        SPH_CHECK(mag(c[moved][1]) < 0.2*mag(c[moved][0]));
    }

    // The contact line: a side wall left of the block's top rows
    {
        sphParticles P0(scene(0));
        const scalar m = 1000*dx*dx;
        for (label k = 0; k < 3; ++k)
        {
            for (label j = ny - 6; j < ny + 3; ++j)
            {
                const point x(-(k + 0.5)*dx, (j + 0.5)*dx, 0);
                P0.append(x, Zero, 1000, m, sphParticles::WALL, 1);
            }
        }
        const label corner = site(0, ny - 1), below = site(1, ny - 3);
        const label away = site(8, ny - 1);
        displace(P0, corner, vector(0.2*dx, 0, 0));
        displace(P0, below, vector(0.2*dx, 0, 0));
        displace(P0, away, vector(0.2*dx, 0, 0));
        dictionary shifted;
        shifted.add("shiftContactLine", true);
        autoPtr<particleShifting> C(model("Fickian", shifted));
        sphParticles P1(P0);
        const List<FixedList<scalar, 3>> c(shifts(*S, P0));
        const List<FixedList<scalar, 3>> free(shifts(*C, P1));
        Info<< "contact line: corner dr " << c[corner][0] << ' '
            << c[corner][1] << ", band below " << c[below][0] << ' '
            << c[below][1] << "; shiftContactLine yes: " << free[corner][0]
            << ' ' << free[corner][1] << ", " << free[below][0] << ' '
            << free[below][1] << endl;
        SPH_CHECK(c[corner][0] == 0 && c[corner][1] == 0);
        SPH_CHECK(c[below][0] == 0 && c[below][1] == 0);
        SPH_CHECK(mag(free[corner][0]) > 1e-3*dx);
        SPH_CHECK(mag(free[below][0]) > 1e-3*dx);
        // Away from the wall the surface keeps its tangential pull back
        SPH_CHECK(c[away][0] < 0 && c[away][0] == free[away][0]);
    }

    // The cap
    {
        sphParticles P(scene(0));
        const label a = site(5, 5);
        displace(P, a, vector(0.2*dx, 0, 0));
        const List<FixedList<scalar, 3>> c(shifts(*S, P, 10));
        SPH_CHECK_CLOSE(std::hypot(c[a][0], c[a][1]), 0.1*dx, 1e-12);
    }

    return sphTest::summary("Test-shifting");
}
