/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
Application
    Test-sphInteraction

Description
    Golden-data test of the pair loop (LAMMPS style): for every compiled
    combination of sphInteraction's run-time selection table, the rates
    dU/dt, drho/dt and the XSPH correction of a fixed 30-particle scene are
    compared with the reference values in DATA/<combination>.dat.

    The scene (2D, dx = 0.01, h = 1.3 dx): two layers of wall particles
    (7 per layer; the two in the middle of the top layer move, so that
    wall-fluid pairs have u_ab != 0) under a 4 x 4 block of fluid whose
    bottom row sits 0.3 dx above the wall plane, within the wall force's
    range, and whose top row is a free surface. Positions are jittered by up to 0.15 dx, velocities by up to
    0.1 m/s and densities by up to 0.5 % with a fixed pseudo-random
    sequence; p = B((rho/rho0)^7 - 1). The coefficients are large enough
    that every term moves the rates well above round-off: nu 1e-3 m^2/s,
    alpha 0.1, epsilon 0.3, delta 0.1, c0 20 m/s.

    A value passes when it is within 1e-11 of the reference, relative to
    the largest magnitude of that quantity in the scene; with pairPrecision
    single, within 2e-5 (and above 1e-9: it is computed in float). The program also
    checks that it can fail: a pressure changed by one part in 10^6 must
    be detected in every combination, and any two combinations that differ
    in one model only must give different rates (so every term acts in the
    scene). The fluid-wall pair options of the coeffs dictionaries
    (deltaSPHCoeffs/wallPairs, artificialCoeffs/wallVelocity,
    weaklyCompressibleCoeffs/wallTension, RiemannCoeffs' four) have their
    own references in DATA/options/, and each must move the rates.
    And the wall model's inputs act where they should: without
    wall density evolution (Adami) the walls get no density rate and the
    fluid the same rates; a wall velocity for the viscous term changes the
    rates of the combinations with a viscosity and of no other.

    Test-sphInteraction DATA            compare (the suite)
    Test-sphInteraction DATA -write     write the references: only for a
                                        deliberate change of the physics,
                                        stated in the commit

\*---------------------------------------------------------------------------*/

#include "sphInteraction.H"
#include "neighbourList.H"
#include "IFstream.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "sphTest.H"
#include <cstdint>
#include <cstdlib>

using namespace Foam;

namespace
{

const scalar dx = 0.01;
const scalar rho0 = 1000;
const scalar c0 = 20;
const vector g(0, -9.81, 0);
const scalar relTol = 1e-11;

// pairPrecision single against the double reference
const scalar singleTol = 2e-5;

// Fixed pseudo-random sequence in [-1, 1] (64-bit LCG, Knuth's MMIX)
struct jitter
{
    std::uint64_t s = 12345;
    scalar operator()()
    {
        s = 6364136223846793005ULL*s + 1442695040888963407ULL;
        return 2*scalar(s >> 11)/scalar(1ULL << 53) - 1;
    }
};


sphParticles scene()
{
    sphParticles P;
    jitter rnd;
    const scalar m = rho0*dx*dx;
    const scalar B = rho0*c0*c0/7;

    // Walls: layers at y = -dx/2, -3dx/2; x = 0 .. 6 dx
    for (label layer = 0; layer < 2; ++layer)
    {
        for (label i = 0; i < 7; ++i)
        {
            const bool moving = layer == 0 && (i == 3 || i == 4);
            P.append
            (
                point(i*dx, -(layer + 0.5)*dx, 0),
                moving ? vector(0.2, 0, 0) : vector::zero,
                rho0*(1 + 0.002*rnd()), m,
                moving ? sphParticles::MOVING_WALL : sphParticles::WALL,
                moving ? 1 : 0
            );
        }
    }
    // Fluid: 4 x 4 block from x = dx, y = 0.3 dx (the bottom row inside
    // the wall force's range, r0 = dx); free surface on top
    for (label j = 0; j < 4; ++j)
    {
        for (label i = 0; i < 4; ++i)
        {
            const point x0((1 + i)*dx, (0.3 + j)*dx, 0);
            const point x = x0 + 0.15*dx*vector(rnd(), rnd(), 0);
            P.append
            (
                x, 0.1*vector(rnd(), rnd(), 0), rho0*(1 + 0.005*rnd()), m,
                sphParticles::FLUID, -1
            );
        }
    }
    forAll(P.origId, i) P.origId[i] = i;
    forAll(P.p, i) P.p[i] = B*(Foam::pow(P.rho[i]/rho0, 7) - 1);
    return P;
}


// formulation, kernel, viscosity, XSPH|none, wallForce, densityDiffusion
// of a table key
wordList parts(const word& key)
{
    return sphInteraction::parts(key);
}


dictionary caseDict(const wordList& w)
{
    dictionary d;
    d.add("formulation", w[0]);
    d.add("kernel", w[1]);
    d.add("viscosity", w[2]);
    dictionary lam; lam.add("nu", 1e-3); d.add("laminarCoeffs", lam);
    dictionary art; art.add("alpha", 0.1); d.add("artificialCoeffs", art);
    dictionary xs; xs.add("epsilon", w[3] == "XSPH" ? 0.3 : 0); d.add("XSPH", xs);
    d.add("wallForce", w[4]);
    dictionary lj; lj.add("p1", 12); lj.add("p2", 6); d.add("LennardJonesCoeffs", lj);
    d.add("densityDiffusion", w[5]);
    dictionary dd; dd.add("delta", 0.1); d.add("deltaSPHCoeffs", dd);
    // the whole scene is near a free surface: correct every particle
    dictionary kgc; kgc.add("blendFrom", 0); kgc.add("blendTo", 1e-3);
    d.add("correctedWeaklyCompressibleCoeffs", kgc);
    return d;
}


sphParameters parameters()
{
    sphParameters p;
    p.dx = dx;
    p.h = 1.3*dx;
    p.nDim = 2;
    p.rho0 = rho0;
    p.c0 = c0;
    p.g = g;
    p.fluidHeight = 4*dx;
    p.eosExponent = 7;      // the scene's p = B((rho/rho0)^7 - 1)
    return p;
}


// Dynamic walls by default: they evolve a density and show their own
// velocity to the viscous term
sphRates evaluate
(
    const sphInteraction& I,
    const sphParticles& P,
    const UList<vector>* Uwall = nullptr,
    const bool wallDensity = true
)
{
    boundBox bb(P.x, false);
    bb.inflate(0.1);
    // A skin, so that the lists hold pairs beyond the radius to be skipped
    neighbourList nbrs(bb, I.radius(), 0.15*I.radius(), Vector<label>(1, 1, 0));
    nbrs.build(P);
    sphRates R;
    R.setSize(P.size());
    I.rates(P, nbrs, g, Uwall ? *Uwall : P.U, wallDensity, R);
    return R;
}


fileName dataFile(const fileName& dir, const word& key)
{
    std::string name;
    for (const word& w : parts(key)) name += (name.empty() ? "" : "_") + w;
    return dir/(name + ".dat");
}


// Columns: dUdt (3), drhodt, xsph (3)
List<FixedList<scalar, 7>> columns(const sphRates& R)
{
    List<FixedList<scalar, 7>> c(R.dUdt.size());
    forAll(c, i)
    {
        for (direction d = 0; d < 3; ++d) c[i][d] = R.dUdt[i][d];
        c[i][3] = R.drhodt[i];
        for (direction d = 0; d < 3; ++d) c[i][4 + d] = R.xsph[i][d];
    }
    return c;
}


// Number of values off the reference by more than relTol of the column's
// largest magnitude; worst relative deviation in worst
label compare
(
    const List<FixedList<scalar, 7>>& a,
    const List<FixedList<scalar, 7>>& ref,
    scalar& worst,
    const scalar tol = relTol
)
{
    worst = 0;
    if (a.size() != ref.size()) return max(a.size(), ref.size());
    label bad = 0;
    for (label k = 0; k < 7; ++k)
    {
        scalar scale = VSMALL;
        forAll(ref, i) scale = max(scale, mag(ref[i][k]));
        forAll(ref, i)
        {
            const scalar dev = mag(a[i][k] - ref[i][k])/scale;
            worst = max(worst, dev);
            if (!(dev <= tol)) ++bad;
        }
    }
    return bad;
}


List<FixedList<scalar, 7>> read(const fileName& f)
{
    IFstream is(f);
    List<FixedList<scalar, 7>> c;
    if (!is.good()) return c;
    string line;
    DynamicList<FixedList<scalar, 7>> rows;
    while (is.getLine(line))
    {
        if (line.empty() || line[0] == '#') continue;
        IStringStream ls(line);
        label i;
        FixedList<scalar, 7> row;
        ls >> i;
        for (scalar& v : row) ls >> v;
        rows.append(row);
    }
    c.transfer(rows);
    return c;
}


void write
(
    const fileName& f,
    const std::string& key,
    const List<FixedList<scalar, 7>>& c
)
{
    OFstream os(f);
    os.precision(17);
    os  << "# Test-sphInteraction reference rates of " << key.c_str() << nl
        << "# particle dUdt_x dUdt_y dUdt_z drhodt xsph_x xsph_y xsph_z" << nl;
    forAll(c, i)
    {
        os  << i;
        for (const scalar v : c[i]) os << ' ' << v;
        os  << nl;
    }
}

} // End anonymous namespace


int main(int argc, char* argv[])
{
    if (argc < 2)
    {
        Info<< "usage: Test-sphInteraction DATA [-write]" << endl;
        return 2;
    }
    const fileName dir(argv[1]);
    const bool writing = argc > 2 && std::string(argv[2]) == "-write";

    const sphParticles P(scene());
    Info<< "scene: " << P.size() << " particles ("
        << P.count(sphParticles::FLUID) << " fluid, "
        << P.count(sphParticles::WALL) << " wall, "
        << P.count(sphParticles::MOVING_WALL) << " moving wall)" << endl;

    // The pressure of the fluid particle nearest the wall, one part in 10^6
    sphParticles Pperturbed(scene());
    Pperturbed.p[14] *= 1 + 1e-6;

    const wordList keys(sphInteraction::dictionaryConstructorTablePtr_->sortedToc());
    List<List<FixedList<scalar, 7>>> all(keys.size());
    label nWritten = 0;
    scalar worstSingle = 0;
    forAll(keys, ki)
    {
        const word& key = keys[ki];
        const wordList w(parts(key));
        const sphParameters params(parameters());
        const dictionary dict(caseDict(w));
        autoPtr<sphInteraction> I(sphInteraction::New(dict, params, w[1], true));

        const List<FixedList<scalar, 7>> c(columns(evaluate(*I, P)));
        all[ki] = c;
        const fileName f(dataFile(dir, key));
        if (writing)
        {
            write(f, key, c);
            ++nWritten;
            continue;
        }


        const List<FixedList<scalar, 7>> ref(read(f));
        if (ref.empty())
        {
            Info<< "    no reference data " << f << " for " << key << endl;
            SPH_CHECK(!ref.empty());
            continue;
        }
        scalar worst = 0;
        const label bad = compare(c, ref, worst);
        if (bad)
        {
            Info<< "    " << key << ": " << bad << " values off, worst "
                << worst << " (tol " << relTol << ')' << endl;
        }
        SPH_CHECK(bad == 0);

        // pairPrecision single: within float round-off of the double
        // reference (the scene's pair sums cancel to about 1e-3 of their
        // terms), and really computed in float
        {
            dictionary dictSingle(dict);
            dictSingle.add("pairPrecision", "single");
            autoPtr<sphInteraction> Is
            (
                sphInteraction::New(dictSingle, params, w[1], true)
            );
            scalar worstS = 0;
            const label badS =
                compare(columns(evaluate(*Is, P)), ref, worstS, singleTol);
            if (badS || worstS < 1e-9)
            {
                Info<< "    " << key << " in single precision: " << badS
                    << " values off, worst " << worstS << " (tol "
                    << singleTol << ", and above 1e-9)" << endl;
            }
            SPH_CHECK(badS == 0 && worstS > 1e-9);
            worstSingle = max(worstSingle, worstS);
        }

        // It can fail: the perturbed pressure is seen
        scalar worstP = 0;
        const label badP =
            compare(columns(evaluate(*I, Pperturbed)), ref, worstP);
        if (badP == 0)
        {
            Info<< "    " << key << ": a pressure perturbed by 1e-6 is not"
                << " detected (worst " << worstP << ')' << endl;
        }
        SPH_CHECK(badP > 0);

        // Adami's walls: no wall density rate, the fluid's rates as with
        // dynamic walls (the wall state is the wall model's)
        const List<FixedList<scalar, 7>> cA(columns(evaluate(*I, P, nullptr, false)));
        bool wallsIdle = true, fluidSame = true;
        forAll(cA, i)
        {
            if (P.isFluid(i)) fluidSame = fluidSame && cA[i] == c[i];
            else wallsIdle = wallsIdle && cA[i][3] == 0;
        }
        SPH_CHECK(wallsIdle && fluidSame);

        // A wall velocity for the viscous term (the no-slip mirror) acts
        // through the viscosity and nothing else
        vectorField ghost(P.U);
        forAll(ghost, i) if (!P.isFluid(i)) ghost[i] = vector(-0.3, 0.1, 0);
        scalar worstG = 0;
        const label badG =
            compare(columns(evaluate(*I, P, &ghost)), ref, worstG);
        if ((badG > 0) != (w[2] != "none"))
        {
            Info<< "    " << key << ": the wall velocity of the viscous"
                << " term changes " << badG << " values" << endl;
        }
        SPH_CHECK((badG > 0) == (w[2] != "none"));
    }

    // The fluid-wall pair options (coeffs keywords, off by default): each
    // against its reference in DATA/options/, and each acts (differs from
    // the same combination without it). Evaluated with the ghost wall
    // velocity, so that artificial viscosity's wallVelocity can act
    {
        vectorField ghost(P.U);
        forAll(ghost, i) if (!P.isFluid(i)) ghost[i] = vector(-0.3, 0.1, 0);
        const word wc("weaklyCompressible_cubicSpline_laminarArtificial_none_none_deltaSPH");
        const word rc("Riemann_cubicSpline_laminar_none_none_none");
        // name, combination, coeffs dictionary, keyword, value
        struct option { const char* name; const char* key; const char* dict;
            const char* keyword; const char* value; };
        const char* wcKey = wc.c_str();
        const char* rcKey = rc.c_str();
        const option options[] =
        {
            {"deltaSPHWallPairs", wcKey, "deltaSPHCoeffs", "wallPairs", "yes"},
            {"artificialWallVelocityWall", wcKey, "artificialCoeffs", "wallVelocity", "wall"},
            {"artificialWallVelocityNone", wcKey, "artificialCoeffs", "wallVelocity", "none"},
            {"weaklyCompressibleWallTension", wcKey, "weaklyCompressibleCoeffs", "wallTension", "no"},
            {"RiemannWallPressureDissipation", rcKey, "RiemannCoeffs", "wallPressureDissipation", "no"},
            {"RiemannWallDensityDissipation", rcKey, "RiemannCoeffs", "wallDensityDissipation", "no"},
            {"RiemannWallTension", rcKey, "RiemannCoeffs", "wallTension", "no"},
            {"RiemannWallDissipationVelocity", rcKey, "RiemannCoeffs", "wallDissipationVelocity", "model"}
        };
        const fileName optDir(dir/"options");
        if (writing) mkDir(optDir);
        for (const option& o : options)
        {
            // The table key whose parts joined by '_' are o.key
            word key;
            for (const word& k : keys)
            {
                if (dataFile(dir, k).nameLessExt() == o.key) key = k;
            }
            SPH_CHECK(!key.empty());
            if (key.empty()) continue;
            const wordList w(parts(key));
            const sphParameters params(parameters());
            dictionary dict(caseDict(w));
            autoPtr<sphInteraction> Ioff(sphInteraction::New(dict, params, w[1], true));
            dict.subDictOrAdd(o.dict).add(word(o.keyword), word(o.value), true);
            autoPtr<sphInteraction> Ion(sphInteraction::New(dict, params, w[1], true));
            const List<FixedList<scalar, 7>> off(columns(evaluate(*Ioff, P, &ghost)));
            const List<FixedList<scalar, 7>> on(columns(evaluate(*Ion, P, &ghost)));
            const fileName f(optDir/(word(o.name) + ".dat"));
            if (writing)
            {
                write
                (
                    f,
                    std::string(o.key) + " " + o.dict + "/" + o.keyword + " "
                  + o.value,
                    on
                );
                ++nWritten;
                continue;
            }
            scalar worst = 0;
            const List<FixedList<scalar, 7>> ref(read(f));
            const label bad = ref.empty() ? 1 : compare(on, ref, worst);
            scalar worstOff = 0;
            const label acts = compare(on, off, worstOff);
            Info<< "    option " << o.name << ": " << bad << " values off the"
                << " reference (worst " << worst << "), " << acts
                << " values moved by it (largest " << worstOff << ')' << endl;
            SPH_CHECK(!ref.empty() && bad == 0 && acts > 0);
        }
    }

    // Every model acts: combinations one model apart differ
    label nPairs = 0;
    forAll(keys, ki)
    {
        const wordList wi(parts(keys[ki]));
        for (label kj = ki + 1; kj < keys.size(); ++kj)
        {
            const wordList wj(parts(keys[kj]));
            label nDiff = 0;
            forAll(wi, k) nDiff += (wi[k] != wj[k]);
            if (nDiff != 1) continue;
            ++nPairs;
            scalar worst = 0;
            const bool differ = compare(all[ki], all[kj], worst) > 0;
            if (!differ)
            {
                Info<< "    " << keys[ki] << " and " << keys[kj]
                    << " give the same rates: the scene does not exercise"
                    << " the model that differs" << endl;
            }
            SPH_CHECK(differ);
        }
    }
    Info<< nPairs << " pairs of combinations one model apart differ" << endl;

    if (writing)
    {
        Info<< "wrote " << nWritten << " reference files to " << dir << endl;
        return 0;
    }
    // No reference left over from a combination no longer compiled
    const fileNameList files(readDir(dir, fileName::FILE));
    label nData = 0;
    for (const fileName& f : files) nData += f.hasExt("dat");
    if (nData != keys.size())
    {
        Info<< "    " << nData << " reference files for " << keys.size()
            << " compiled combinations" << endl;
    }
    SPH_CHECK(nData == keys.size());

    Info<< keys.size() << " combinations compared with " << dir << endl;
    Info<< "pairPrecision single: worst deviation from the double reference "
        << worstSingle << " of the largest magnitude (tol " << singleTol
        << ')' << endl;
    return sphTest::summary("Test-sphInteraction");
}
