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
#include "cubicSpline.H"
#include "wendlandC2.H"
#include "quinticSpline.H"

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
    surfaceBand_(dict.getOrDefault<bool>("surfaceBand", true)),
    contactLine_(dict.getOrDefault<bool>("shiftContactLine", false)),
    volumeCorrection_(dict.getOrDefault<bool>("volumeCorrection", false)),
    Wdx_(kernel.W(params.dx)),
    interval_(sphCheck::inRange<label>(dict, "interval", 1, 100, 1))
{
    // The volume term is for the particles below the surface: on surface
    // and splash particles (truncated kernel, div r about nDim/2 or less)
    // it puts them in tension (the MARIN run stopped on one at rho 685)
    if (volumeCorrection_ && freeSurface_ <= 0.5*nDim_)
    {
        FatalIOErrorInFunction(dict)
            << "volumeCorrection yes needs freeSurfaceThreshold above "
            << 0.5*nDim_ << " (a flat surface's div r) in " << dict.name()
            << ", not " << freeSurface_ << nl
            << "    (it corrects the particles below the surface only;"
            << " default " << (nDim_ == 2 ? 1.5 : 2.75)
            << ", or volumeCorrection no)" << exit(FatalIOError);
    }

    Info<< "shifting Fickian: A " << A_ << ", div r thresholds "
        << splash_ << " (splash) " << freeSurface_ << " (surface)";
    if (R_ > 0)
    {
        Info<< ", anti-clumping R " << R_ << " n " << n_;
    }
    Info<< ", at most " << maxShift_ << " m a step";
    if (surfaceBand_)
    {
        Info<< ", the band within the support of the surface tangential";
    }
    if (!contactLine_)
    {
        Info<< ", none at the contact line";
    }
    if (volumeCorrection_)
    {
        Info<< ", density corrected for the shift's divergence";
    }
    if (interval_ > 1)
    {
        Info<< ", every " << interval_ << " steps";
    }
    Info<< endl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::vector Foam::particleShiftings::Fickian::surfaceNormal
(
    const tensor& B0,
    const vector& gradC
) const
{
    // The renormalised gradient's direction is the surface normal.
    // A 2D lattice has no extent along the empty direction: B's row
    // and column there are zero, and its inverse takes 1 there
    tensor B = B0;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (B[4*d] == 0)
        {
            B[4*d] = 1;
        }
    }
    const scalar detB = det(B);
    const vector n = mag(detB) > 1e-6 ? (inv(B) & gradC) : gradC;
    const scalar magN = mag(n);
    return magN > VSMALL ? n/magN : vector::zero;
}


template<class Shape>
void Foam::particleShiftings::Fickian::sums
(
    const kernelEvaluator<Shape>& W,
    const sphParticles& P,
    const neighbourList& lists,
    const scalar dt
)
{
    // Every listed fluid particle, ghosts included: the second pass reads
    // the surface flags and normals of its neighbours. An unlisted ghost
    // has an empty list (div r 0) and is no owned particle's neighbour
    const label nOwned = P.nOwned();
    #pragma omp parallel for schedule(dynamic, 256)
    for (label a = 0; a < P.size(); ++a)
    {
        divr_[a] = nDim_;
        normal_[a] = Zero;
        if (a < nOwned)
        {
            dr_[a] = Zero;
            gradRho_[a] = Zero;
        }
        if (!P.isFluid(a))
        {
            continue;
        }
        vector gradC(Zero);
        vector gradRho(Zero);
        tensor B(Zero);
        const scalar rhoa = P.rho[a];
        const auto add = [&](const label b, const vector& rab, const scalar r2)
        {
            const scalar r = Foam::sqrt(r2);
            const vector gW = W.gradFactor(r)*rab;
            const scalar Vb = P.m[b]/P.rho[b];
            const scalar tensile =
                R_ > 0 ? 1 + R_*Foam::pow(W.W(r)/Wdx_, n_) : 1;
            gradC += (Vb*tensile)*gW;
            gradRho += (Vb*(P.rho[b] - rhoa))*gW;
            B -= Vb*(rab*gW);
        };
        lists.forEachFluidNeighbour(a, P.x, add);
        lists.forEachWallNeighbour(a, P.x, add);
        divr_[a] = tr(B);
        if (divr_[a] < freeSurface_)
        {
            normal_[a] = surfaceNormal(B, gradC);
        }
        if (a < nOwned)
        {
            dr_[a] = -(A_*h_*mag(P.U[a])*dt)*gradC;
            gradRho_[a] = gradRho;
        }
    }
}


template<class Shape>
Foam::vector Foam::particleShiftings::Fickian::displacement
(
    const kernelEvaluator<Shape>& W,
    const sphParticles& P,
    const neighbourList& lists,
    const label a
) const
{
    if (divr_[a] < splash_)
    {
        return Zero;
    }
    vector dr = dr_[a];
    bool nearSurface = divr_[a] < freeSurface_;
    if (nearSurface)
    {
        dr -= (dr & normal_[a])*normal_[a];
    }
    else if (surfaceBand_)
    {
        // In the band when a surface particle is within the support; the
        // normal is its surface neighbours' weighted by the kernel
        bool band = false;
        vector n(Zero);
        lists.forEachFluidNeighbour
        (
            a, P.x,
            [&](const label b, const vector&, const scalar r2)
            {
                if (divr_[b] < freeSurface_)
                {
                    band = true;
                    n += W.W(Foam::sqrt(r2))*normal_[b];
                }
            }
        );
        if (band)
        {
            nearSurface = true;
            const scalar magN = mag(n);
            if (magN < VSMALL)
            {
                return Zero;
            }
            n /= magN;
            dr -= (dr & n)*n;
        }
    }
    if (nearSurface && !contactLine_)
    {
        // Where the surface meets a wall: no shift
        bool wall = false;
        lists.forEachWallNeighbour
        (
            a, P.x,
            [&](const label, const vector&, const scalar) { wall = true; }
        );
        if (wall)
        {
            return Zero;
        }
    }
    const scalar magDr = mag(dr);
    if (magDr > maxShift_)
    {
        dr *= maxShift_/magDr;
    }
    return dr;
}


template<class Shape>
void Foam::particleShiftings::Fickian::volumeChange
(
    const kernelEvaluator<Shape>& W,
    const sphParticles& P,
    const neighbourList& lists
)
{
    // -rho_a div(dr)_a, div f_a = sum_b V_b (f_b - f_a) . grad_a W_ab, over
    // the final (projected, capped) shifts, at the positions of the shift
    // pass; walls do not move
    const label nOwned = P.nOwned();
    #pragma omp parallel for schedule(dynamic, 256)
    for (label a = 0; a < nOwned; ++a)
    {
        dRhoVolume_[a] = 0;
        if (!P.isFluid(a) || divr_[a] < freeSurface_)
        {
            // A surface or splash particle's volume is open on the free
            // side: its truncated sums do not measure it, and a splash
            // particle whose neighbours are shifted away went into tension
            continue;
        }
        const vector dra = P.x[a] - x0_[a];
        scalar div = 0;
        lists.forEachFluidNeighbour
        (
            a, x0_,
            [&](const label b, const vector& rab, const scalar r2)
            {
                const vector drb = P.x[b] - x0_[b];
                const vector gW = W.gradFactor(Foam::sqrt(r2))*rab;
                div += (P.m[b]/P.rho[b])*((drb - dra) & gW);
            }
        );
        lists.forEachWallNeighbour
        (
            a, x0_,
            [&](const label b, const vector& rab, const scalar r2)
            {
                const vector gW = W.gradFactor(Foam::sqrt(r2))*rab;
                div -= (P.m[b]/P.rho[b])*(dra & gW);
            }
        );
        dRhoVolume_[a] = -P.rho[a]*div;
    }
}


template<class Shape>
void Foam::particleShiftings::Fickian::shiftWith
(
    const kernelEvaluator<Shape>& W,
    sphParticles& P,
    const neighbourList& lists,
    const scalar dt
)
{
    // Every owned fluid particle's shift from the positions the step left,
    // then all applied: the result does not depend on the order
    const label n = P.nOwned();
    divr_.setSize(P.size());
    normal_.setSize(P.size());
    dr_.setSize(n);
    gradRho_.setSize(n);

    sums(W, P, lists, dt);

    #pragma omp parallel for schedule(dynamic, 256)
    for (label a = 0; a < n; ++a)
    {
        if (P.isFluid(a) && magSqr(P.U[a]) > 0)
        {
            dr_[a] = displacement(W, P, lists, a);
        }
        else
        {
            dr_[a] = Zero;
        }
    }

    if (volumeCorrection_)
    {
        x0_ = P.x;
    }

    #pragma omp parallel for schedule(static)
    for (label a = 0; a < n; ++a)
    {
        if (P.isFluid(a))
        {
            P.x[a] += dr_[a];
            P.rho[a] += gradRho_[a] & dr_[a];
        }
    }
}


template<class Func>
void Foam::particleShiftings::Fickian::withKernel(Func&& f) const
{
    // The kernel's shape inlined, as in the pair loops (pairSweep): the
    // virtual sphKernel calls cost 40 % of a cheap step
    const word& shape = kernel_.type();
    const scalar h = kernel_.h();
    if (shape == sphKernels::cubicSpline::typeName())
    {
        f(kernelEvaluator<sphKernels::cubicSpline>(h, nDim_));
    }
    else if (shape == sphKernels::wendlandC2::typeName())
    {
        f(kernelEvaluator<sphKernels::wendlandC2>(h, nDim_));
    }
    else if (shape == sphKernels::quinticSpline::typeName())
    {
        f(kernelEvaluator<sphKernels::quinticSpline>(h, nDim_));
    }
    else
    {
        FatalErrorInFunction
            << "shifting Fickian has no inlined form of kernel " << shape
            << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::particleShiftings::Fickian::shift
(
    sphParticles& P,
    const neighbourList& lists,
    const scalar dt
)
{
    withKernel([&](const auto& W) { shiftWith(W, P, lists, dt); });
}


void Foam::particleShiftings::Fickian::correctDensity
(
    sphParticles& P,
    const neighbourList& lists
)
{
    if (!volumeCorrection_ || x0_.size() != P.size())
    {
        FatalErrorInFunction
            << "correctDensity without the shift it follows (" << x0_.size()
            << " positions kept, " << P.size() << " particles)"
            << exit(FatalError);
    }
    const label n = P.nOwned();
    dRhoVolume_.setSize(n);
    withKernel([&](const auto& W) { volumeChange(W, P, lists); });
    #pragma omp parallel for schedule(static)
    for (label a = 0; a < n; ++a)
    {
        P.rho[a] += dRhoVolume_[a];
    }
}


// ************************************************************************* //
