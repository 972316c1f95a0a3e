/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "AdamiWallBoundary.H"
#include "sphPatchGeometry.H"
#include "sphCheck.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphWallBoundaries
{
    defineTypeNameAndDebug(Adami, 0);
    addToRunTimeSelectionTable(wallBoundary, Adami, dictionary);
}
}


Foam::sphWallBoundaries::Adami::Adami
(
    const dictionary& dict,
    const fvMesh& mesh,
    const sphParameters& params,
    const sphKernel& kernel
)
:
    wallBoundary(params),
    kernel_(kernel),
    noSlip_(true),
    clip_(true),
    normal_(mesh.boundaryMesh().size(), Zero)
{
    const dictionary& c = dict.optionalSubDict("AdamiCoeffs");
    noSlip_ =
        sphCheck::oneOf(c, "slip", {"noSlip", "freeSlip"}, "noSlip") == "noSlip";
    clip_ = c.getOrDefault<bool>("clipNegativePressure", true);

    // The undecomposed mesh's first face of each patch, also on a
    // processor that holds none (processor patches come last)
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    for (label patchi = 0; patchi < pbm.nNonProcessor(); ++patchi)
    {
        const polyPatch& pp = pbm[patchi];
        if (returnReduce(pp.size(), sumOp<label>()))
        {
            normal_[patchi] = normalised(sphPatchGeometry::firstFaceArea(pp));
        }
    }

    Info<< "wallBoundary Adami: " << (noSlip_ ? "noSlip" : "freeSlip")
        << ", clipNegativePressure " << clip_ << endl;
}


void Foam::sphWallBoundaries::Adami::correct
(
    sphParticles& P,
    const neighbourList& nbrs,
    const equationOfState& eos,
    const vector& g,
    const wallMotion* motion,
    const scalar t
)
{
    const label n = P.size();
    ghostU_.setSize(n);

    // The acceleration of each moving patch at this stage time
    List<vector> acc(motion ? motion->size() : 0);
    forAll(acc, i)
    {
        acc[i] = motion->acceleration(i, t);
    }

    const UList<point>& x = P.x;
    const UList<vector>& U = P.U;
    const UList<label>& kind = P.kind;
    UList<scalar>& p = P.p;
    UList<scalar>& rho = P.rho;
    // gravity in the walls' frame (with a frameAcceleration, g - a(t))
    const scalar rho0 = params_.rho0;
    const scalar pMin = clip_ ? 0 : eos.p(0.5*rho0);

    // Walls read fluid p, rho, U and write wall entries only: no race
    #pragma omp parallel for schedule(dynamic, 256)
    for (label w = 0; w < n; ++w)
    {
        if (kind[w] == sphParticles::FLUID) continue;

        scalar sumW = 0, sumPW = 0;
        vector sumRhoRW = Zero, sumUW = Zero;
        nbrs.forEachFluidNeighbour
        (
            w, x,
            [&](const label f, const vector& rwf, const scalar r2)
            {
                const scalar W = kernel_.W(Foam::sqrt(r2));
                sumW += W;
                sumPW += p[f]*W;
                sumRhoRW += (rho[f]*W)*rwf;
                sumUW += W*U[f];
            }
        );

        const vector& uw = U[w];
        if (sumW > 0)
        {
            vector aw = Zero;
            if (motion && kind[w] == sphParticles::MOVING_WALL)
            {
                aw = acc[motion->motionIndex(P.patch[w])];
            }
            const scalar pw = (sumPW + ((g - aw) & sumRhoRW))/sumW;
            p[w] = max(pw, pMin);
            rho[w] = eos.rho(p[w]);

            const vector uf = sumUW/sumW;
            if (noSlip_)
            {
                ghostU_[w] = 2*uw - uf;
            }
            else
            {
                const vector& nw = normal_[P.patch[w]];
                ghostU_[w] = uf + (2*((uw - uf) & nw))*nw;
            }
        }
        else
        {
            p[w] = 0;
            rho[w] = rho0;
            ghostU_[w] = uw;
        }
    }
}
