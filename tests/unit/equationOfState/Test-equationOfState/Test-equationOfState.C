/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
Application
    Test-equationOfState

Description
    Every equation of state of the run-time selection table, with c0 = 20
    m/s and rho0 = 1000 kg/m^3 given:
    - p(rho) and c(rho) at densities from 0.97 to 1.03 rho0 against the
      reference values in DATA/<type>.dat (golden data, 1e-13 relative) and
      against the closed form (Tait: B((rho/rho0)^gamma - 1), B = rho0
      c0^2/gamma, c^2 = c0^2 (rho/rho0)^(gamma-1); linear: c0^2 (rho -
      rho0), c = c0);
    - rho(p(rho)) = rho, and the array form pressure() equals p();
    - without c0, Liu's estimate c0^2 = max(U0^2, g L)/delta with U0^2 = 2 g L.

    Test-equationOfState DATA [-write]

\*---------------------------------------------------------------------------*/

#include "equationOfState.H"
#include "IFstream.H"
#include "OFstream.H"
#include "IStringStream.H"
#include "sphTest.H"

using namespace Foam;

namespace
{
    const scalar rho0 = 1000;
    const scalar c0 = 20;
    const scalarList densities
    ({
        970, 980, 990, 995, 999, 999.9, 1000, 1000.1, 1001, 1005, 1010,
        1020, 1030
    });

    sphParameters parameters()
    {
        sphParameters p;
        p.g = vector(0, -9.81, 0);
        p.fluidHeight = 0.3;
        return p;
    }

    dictionary eosDict(const word& type, const bool giveC0)
    {
        dictionary coeffs;
        coeffs.add("rho0", rho0);
        if (giveC0) coeffs.add("c0", c0);
        coeffs.add("densityVariation", 0.01);
        dictionary d;
        d.add("equationOfState", type);
        d.add(word(type + "Coeffs"), coeffs);
        return d;
    }

    scalar closedFormP(const word& type, const scalar rho)
    {
        if (type == "Tait")
        {
            return rho0*c0*c0/7*(Foam::pow(rho/rho0, 7) - 1);
        }
        return c0*c0*(rho - rho0);
    }

    scalar closedFormC(const word& type, const scalar rho)
    {
        return type == "Tait" ? c0*Foam::pow(rho/rho0, 3) : c0;
    }
}


int main(int argc, char* argv[])
{
    if (argc < 2)
    {
        Info<< "usage: Test-equationOfState DATA [-write]" << endl;
        return 2;
    }
    const fileName dir(argv[1]);
    const bool writing = argc > 2 && std::string(argv[2]) == "-write";

    for
    (
        const word& type
      : equationOfState::dictionaryConstructorTablePtr_->sortedToc()
    )
    {
        Info<< type << endl;
        const sphParameters params(parameters());
        autoPtr<equationOfState> eos
        (
            equationOfState::New(eosDict(type, true), params)
        );
        SPH_CHECK_CLOSE(eos->c0(), c0, 0);

        const fileName f(dir/(type + ".dat"));
        if (writing)
        {
            OFstream os(f);
            os.precision(17);
            os  << "# Test-equationOfState reference of " << type.c_str()
                << ", rho0 1000, c0 20" << nl << "# rho p c" << nl;
            for (const scalar rho : densities)
            {
                os  << rho << ' ' << eos->p(rho) << ' ' << eos->c(rho) << nl;
            }
            Info<< "wrote " << f << endl;
            continue;
        }

        // Golden data
        IFstream is(f);
        SPH_CHECK(is.good());
        string line;
        label rows = 0;
        while (is.good() && is.getLine(line))
        {
            if (line.empty() || line[0] == '#') continue;
            IStringStream ls(line);
            scalar rho, p, c;
            ls >> rho >> p >> c;
            ++rows;
            const scalar pScale = c0*c0*rho0*0.03;
            SPH_CHECK_CLOSE(eos->p(rho), p, 1e-13*pScale);
            SPH_CHECK_CLOSE(eos->c(rho), c, 1e-13*c0);
        }
        SPH_CHECK(rows == densities.size());

        // Closed form, inverse, array form
        scalarField rho(densities), p(densities.size());
        eos->pressure(rho, p);
        forAll(rho, i)
        {
            const scalar pScale = c0*c0*rho0*0.03;
            SPH_CHECK_CLOSE(eos->p(rho[i]), closedFormP(type, rho[i]), 1e-12*pScale);
            SPH_CHECK_CLOSE(eos->c(rho[i]), closedFormC(type, rho[i]), 1e-12*c0);
            SPH_CHECK_CLOSE(eos->rho(eos->p(rho[i])), rho[i], 1e-12*rho0);
            SPH_CHECK_CLOSE(p[i], eos->p(rho[i]), 1e-14*pScale);

            // Elastic energy: de/drho = p/rho^2 (central difference, error
            // of order d^2 e''' ~ 1e-10 of c0^2), zero at rho0, never
            // negative (the compression work is stored either way)
            const scalar d = 1e-4*rho0;
            const scalar dedrho =
                (eos->elasticEnergy(rho[i] + d) - eos->elasticEnergy(rho[i] - d))/(2*d);
            SPH_CHECK_CLOSE(dedrho, eos->p(rho[i])/sqr(rho[i]), 1e-7*c0*c0/rho0);
            SPH_CHECK(eos->elasticEnergy(rho[i]) >= 0);
        }
        SPH_CHECK_CLOSE(eos->elasticEnergy(rho0), 0, 1e-15*c0*c0);

        // Liu's estimate when c0 is not given: U0^2 = 2 g L dominates g L
        const sphParameters liu(parameters());
        autoPtr<equationOfState> est
        (
            equationOfState::New(eosDict(type, false), liu)
        );
        const scalar gL = 9.81*0.3;
        SPH_CHECK_CLOSE(est->c0(), Foam::sqrt(2*gL/0.01), 1e-12*c0);
    }

    return writing ? 0 : sphTest::summary("Test-equationOfState");
}
