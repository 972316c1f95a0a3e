/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphMeshInterpolation.H"
#include "sphSampling.H"
#include "emptyDirection.H"
#include "sphCheck.H"
#include "boundBox.H"

namespace Foam
{
    defineTypeNameAndDebug(sphMeshInterpolation, 0);
    defineRunTimeSelectionTable(sphMeshInterpolation, dictionary);
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

template<class Type>
Foam::tmp<Foam::Field<Type>>
Foam::sphMeshInterpolation::interpolateType(const UList<Type>& f) const
{
    auto tres = tmp<Field<Type>>::New(targets_.size(), Zero);
    Field<Type>& res = tres.ref();
    const scalar h = kernel_->h();

    const label n = targets_.size();
    #pragma omp parallel for schedule(dynamic, 64)
    for (label i = 0; i < n; ++i)
    {
        if (c0_[i] == 0 && magSqr(c_[i]) == 0) continue;
        Type sum(Zero);
        search_->forEachNear
        (
            targets_[i], x_,
            [&](const label b, const vector& rpb, const scalar r2)
            {
                if (vol_[b] > 0)
                {
                    const scalar w = vol_[b]*kernel_->W(Foam::sqrt(r2));
                    sum += w*(c0_[i] - (c_[i] & rpb)/h)*f[b];
                }
            }
        );
        res[i] = sum;
    }
    return tres;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphMeshInterpolation::sphMeshInterpolation
(
    const word& type,
    const dictionary& dict
)
:
    coeffs_(dict.optionalSubDict(type + "Coeffs")),
    wallCorrection_(dict.getOrDefault<bool>("wallCorrection", true)),
    kernel_(nullptr),
    solutionD_(1, 1, 1),
    nFallback_(0)
{}


Foam::autoPtr<Foam::sphMeshInterpolation>
Foam::sphMeshInterpolation::New(const dictionary& dict)
{
    const word type(dict.getOrDefault<word>("method", "Shepard"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown method " << type << " for keyword 'method' in "
            << dict.name() << nl << nl
            << "Valid methods are:" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return cstrIter()(type, dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphMeshInterpolation::update
(
    const UList<point>& targets,
    const sphParticles& P,
    const sphKernel& kernel,
    const Vector<label>& solutionD
)
{
    kernel_ = &kernel;
    solutionD_ = solutionD;

    // Separations in the solved directions only: in 2D the particles and
    // the cell centres need not share the empty-direction coordinate
    const emptyDirection e(solutionD, boundBox(targets, true));
    auto project = [&e](const point& p) { return e.project(p); };

    targets_.setSize(targets.size());
    forAll(targets, i)
    {
        targets_[i] = project(targets[i]);
    }
    const label nP = P.size();
    x_.setSize(nP);
    vol_.setSize(nP);
    scalarField wallVol(nP, 0);
    for (label b = 0; b < nP; ++b)
    {
        x_[b] = project(P.x[b]);
        const scalar V = P.m[b]/P.rho[b];
        vol_[b] = P.isFluid(b) ? V : 0;
        wallVol[b] = P.isFluid(b) ? 0 : V;
    }

    // Of all processors: the serial run's lattice, the same sums
    boundBox bb(x_, true);
    bb.add(boundBox(targets_, true));
    bb.inflate(1e-6);
    search_.reset(new linkedCellList(bb, kernel.radius(), solutionD));
    search_->buildSorted(x_, P.origId);

    const label n = targets_.size();
    alpha_.setSize(n);
    c0_.setSize(n);
    c_.setSize(n);
    const scalar h = kernel.h();
    label nFallback = 0;

    #pragma omp parallel for schedule(dynamic, 64) reduction(+:nFallback)
    for (label i = 0; i < n; ++i)
    {
        scalar S = 0, Sw = 0;
        vector m(Zero);
        symmTensor Q(Zero);
        search_->forEachNear
        (
            targets_[i], x_,
            [&](const label b, const vector& rpb, const scalar r2)
            {
                const scalar W = kernel.W(Foam::sqrt(r2));
                if (vol_[b] > 0)
                {
                    const scalar w = vol_[b]*W;
                    const vector r(-rpb/h);
                    S += w;
                    m += w*r;
                    Q += w*sqr(r);
                }
                else
                {
                    Sw += wallVol[b]*W;
                }
            }
        );

        alpha_[i] = sphSampling::wallCorrected(S, wallCorrection_ ? Sw : 0);

        bool fallback = false;
        coefficients(S, m, Q, c0_[i], c_[i], fallback);
        if (fallback) ++nFallback;
    }
    nFallback_ = nFallback;
}


Foam::tmp<Foam::scalarField>
Foam::sphMeshInterpolation::interpolate(const UList<scalar>& f) const
{
    return interpolateType(f);
}


Foam::tmp<Foam::vectorField>
Foam::sphMeshInterpolation::interpolate(const UList<vector>& f) const
{
    return interpolateType(f);
}
