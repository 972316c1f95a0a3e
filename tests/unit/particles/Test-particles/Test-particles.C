/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
Application
    Test-particles

Description
    The structure of arrays: append fills every field, count() per kind,
    reorder() permutes every field together (new[i] = old[order[i]]) and
    keeps each particle whole, setSize() and clear().

\*---------------------------------------------------------------------------*/

#include "sphParticles.H"
#include "sphTest.H"

using namespace Foam;

int main()
{
    sphParticles P;
    for (label i = 0; i < 6; ++i)
    {
        const sphParticles::kindType k =
            i < 3 ? sphParticles::FLUID
          : i < 5 ? sphParticles::WALL : sphParticles::MOVING_WALL;
        const label a = P.append
        (
            point(i, 2*i, 3*i), vector(-i, i, 0), 1000 + i, 0.1*i, k,
            k == sphParticles::FLUID ? -1 : i
        );
        SPH_CHECK(a == i);
        P.origId[a] = 100 + i;
        P.p[a] = 10*i;
    }
    SPH_CHECK(P.size() == 6);
    SPH_CHECK(P.count(sphParticles::FLUID) == 3);
    SPH_CHECK(P.count(sphParticles::WALL) == 2);
    SPH_CHECK(P.count(sphParticles::MOVING_WALL) == 1);
    SPH_CHECK(P.isFluid(0) && !P.isFluid(4));

    const labelList order({5, 3, 0, 4, 1, 2});
    P.reorder(order);
    forAll(order, i)
    {
        const label o = order[i];
        SPH_CHECK(P.origId[i] == 100 + o);
        SPH_CHECK(P.x[i] == point(o, 2*o, 3*o));
        SPH_CHECK(P.U[i] == vector(-o, o, 0));
        SPH_CHECK(P.rho[i] == 1000 + o);
        SPH_CHECK(P.m[i] == 0.1*o);
        SPH_CHECK(P.p[i] == 10*o);
        SPH_CHECK(P.patch[i] == (o < 3 ? -1 : o));
    }
    SPH_CHECK(P.count(sphParticles::FLUID) == 3);

    P.setSize(2);
    SPH_CHECK(P.size() == 2 && P.U.size() == 2 && P.kind.size() == 2);
    P.clear();
    SPH_CHECK(P.size() == 0 && P.m.size() == 0);

    return sphTest::summary("Test-particles");
}
