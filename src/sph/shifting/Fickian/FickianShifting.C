/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "FickianShifting.H"
#include "sphCheck.H"
#include "addToRunTimeSelectionTable.H"
#include "PstreamReduceOps.H"

namespace Foam
{
namespace particleShiftings
{
    defineTypeNameAndDebug(Fickian, 0);
    addToRunTimeSelectionTable(particleShifting, Fickian, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleShiftings::Fickian::Fickian
(
    const dictionary& dict,
    const sphParameters& params,
    const sphKernel& kernel
)
:
    kernel_(kernel),
    nDim_(params.nDim),
    h_(params.h),
    A_(sphCheck::inRange<scalar>(dict, "A", 0, 10, 2)),
    freeSurface_
    (
        sphCheck::inRange<scalar>
        (
            dict, "freeSurfaceThreshold", 0, params.nDim,
            params.nDim == 2 ? 1.5 : 2.75
        )
    ),
    splash_
    (
        sphCheck::inRange<scalar>
        (
            dict, "splashThreshold", 0, freeSurface_,
            min(params.nDim == 2 ? 0.5 : 0.75, freeSurface_)
        )
    ),
    R_(sphCheck::inRange<scalar>(dict, "tensileCoeff", 0, 1, 0)),
    n_(sphCheck::inRange<scalar>(dict, "tensileExponent", 1, 8, 4)),
    maxShift_
    (
        params.dx*sphCheck::inRange<scalar>(dict, "maxShift", 0, 0.5, 0.1)
    ),
    Wdx_(kernel.W(params.dx))
{
    Info<< "shifting Fickian: A " << A_ << ", div r thresholds "
        << splash_ << " (splash) " << freeSurface_ << " (surface)";
    if (R_ > 0)
    {
        Info<< ", anti-clumping R " << R_ << " n " << n_;
    }
    Info<< ", at most " << maxShift_ << " m a step" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::particleShiftings::Fickian::sums
Foam::particleShiftings::Fickian::sum
(
    const sphParticles& P,
    const neighbourList& lists,
    const label a
) const
{
    sums s;
    const scalar rhoa = P.rho[a];
    const auto add = [&](const label b, const vector& rab, const scalar r2)
    {
        const vector gW = kernel_.gradW(rab);
        const scalar Vb = P.m[b]/P.rho[b];
        const scalar tensile =
            R_ > 0
          ? 1 + R_*Foam::pow(kernel_.W(Foam::sqrt(r2))/Wdx_, n_)
          : 1;
        s.gradC += (Vb*tensile)*gW;
        s.gradRho += (Vb*(P.rho[b] - rhoa))*gW;
        s.B -= Vb*(rab*gW);
    };
    lists.forEachFluidNeighbour(a, P.x, add);
    lists.forEachWallNeighbour(a, P.x, add);
    s.divr = tr(s.B);
    return s;
}


Foam::vector Foam::particleShiftings::Fickian::displacement
(
    const sums& s,
    const vector& U,
    const scalar dt
) const
{
    if (s.divr < splash_)
    {
        return Zero;
    }
    vector dr = -(A_*h_*mag(U)*dt)*s.gradC;

    if (s.divr < freeSurface_)
    {
        // The renormalised gradient's direction is the surface normal.
        // A 2D lattice has no extent along the empty direction: B's row
        // and column there are zero, and its inverse takes 1 there
        tensor B = s.B;
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (B[4*d] == 0)
            {
                B[4*d] = 1;
            }
        }
        const scalar detB = det(B);
        vector n = mag(detB) > 1e-6 ? (inv(B) & s.gradC) : s.gradC;
        const scalar magN = mag(n);
        if (magN > VSMALL)
        {
            n /= magN;
            dr -= (dr & n)*n;
        }
    }

    const scalar magDr = mag(dr);
    if (magDr > maxShift_)
    {
        dr *= maxShift_/magDr;
    }
    return dr;
}


void Foam::particleShiftings::Fickian::shift
(
    sphParticles& P,
    const neighbourList& lists,
    const scalar dt
)
{
    // Every owned fluid particle's shift from the positions the step left,
    // then all applied: the result does not depend on the order
    const label n = P.nOwned();
    dr_.setSize(n);
    drho_.setSize(n);

    scalar largest = 0;
    #pragma omp parallel for schedule(dynamic, 256) reduction(max: largest)
    for (label a = 0; a < n; ++a)
    {
        dr_[a] = Zero;
        drho_[a] = 0;
        if (P.isFluid(a) && magSqr(P.U[a]) > 0)
        {
            const sums s(sum(P, lists, a));
            dr_[a] = displacement(s, P.U[a], dt);
            drho_[a] = s.gradRho & dr_[a];
            largest = max(largest, mag(dr_[a]));
        }
    }
    lastMax_ = returnReduce(largest, maxOp<scalar>());

    #pragma omp parallel for schedule(static)
    for (label a = 0; a < n; ++a)
    {
        if (P.isFluid(a))
        {
            P.x[a] += dr_[a];
            P.rho[a] += drho_[a];
        }
    }
}


// ************************************************************************* //
