/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphMeshInterpolation

Description
    Run-time selectable interpolation of SPH particle fields onto points
    (the cell centres of the background mesh). Every method is a corrected
    kernel sum over the fluid particles b within the support of the point x:

        f(x) = sum_b V_b W(x - x_b) (c0 + c . (x_b - x)) f_b,   V_b = m_b/rho_b

    Shepard: c0 = 1/sum_b V_b W, c = 0 (reproduces constants). MLS (first
    order): (c0, c) from the moment matrix, which reproduces linear fields.
    The coefficients depend only on the particle positions, so update()
    computes them once per cloud state and each field costs one more sweep.

    The volume fraction is the kernel sum of the fluid particle volumes,
    corrected for the part of the support that lies behind a wall:

        alpha = clip(S_f/(1 - S_w), 0, 1),   S_f, S_w = sum V_b W over the
                                             fluid, wall particles

    The wall particles fill the support behind the wall at the fluid's
    spacing, so S_w is the fraction of the support outside the domain and
    water touching a wall gets alpha = 1 instead of about 1/2. At a free
    surface S_w = 0 and alpha falls from 1 to 0 over the kernel support:
    alpha = 0.5 lies on the surface of the particle set (no air particles).
    wallCorrection off gives the plain kernel sum clip(S_f, 0, 1).

Usage
    \verbatim
        method          MLS;        // Shepard | MLS
        wallCorrection  yes;        // default yes
        MLSCoeffs       { minRcond 1e-3; }
    \endverbatim

SourceFiles
    sphMeshInterpolation.C

\*---------------------------------------------------------------------------*/

#ifndef sphMeshInterpolation_H
#define sphMeshInterpolation_H

#include "runTimeSelectionTables.H"
#include "dictionary.H"
#include "pointField.H"
#include "scalarField.H"
#include "symmTensor.H"
#include "sphKernel.H"
#include "sphParticles.H"
#include "linkedCellList.H"

namespace Foam
{

class sphMeshInterpolation
{
protected:

    const dictionary coeffs_;
    bool wallCorrection_;

    //- Kernel and solution directions of the last update
    const sphKernel* kernel_;
    Vector<label> solutionD_;

    //- Points and particles with the empty direction (2D) zeroed
    pointField targets_;
    pointField x_;

    //- Particle volumes m/rho (0 for wall particles: they carry no fluid)
    scalarField vol_;

    autoPtr<linkedCellList> search_;

    scalarField alpha_;
    scalarField c0_;
    vectorField c_;

    //- Points where a method fell back to Shepard
    label nFallback_;

    //- (c0, c) of a point from the moment sums of its fluid neighbours:
    //  S = sum V W, m = sum V W r, Q = sum V W r r, r = (x_b - x)/h
    virtual void coefficients
    (
        const scalar S,
        const vector& m,
        const symmTensor& Q,
        scalar& c0,
        vector& c,
        bool& fallback
    ) const = 0;

    template<class Type>
    tmp<Field<Type>> interpolateType(const UList<Type>& f) const;

public:

    TypeName("sphMeshInterpolation");

    declareRunTimeSelectionTable
    (
        autoPtr,
        sphMeshInterpolation,
        dictionary,
        (const word& type, const dictionary& dict),
        (type, dict)
    );

    sphMeshInterpolation(const word& type, const dictionary& dict);

    //- Select by the keyword 'method' of dict (default Shepard)
    static autoPtr<sphMeshInterpolation> New(const dictionary& dict);

    virtual ~sphMeshInterpolation() = default;

    //- Coefficients and alpha at targets for the particles P. Directions
    //  with solutionD < 0 (2D empty direction) are ignored.
    void update
    (
        const UList<point>& targets,
        const sphParticles& P,
        const sphKernel& kernel,
        const Vector<label>& solutionD
    );

    //- Volume fraction at the targets
    const scalarField& alpha() const { return alpha_; }

    //- Number of targets where MLS fell back to Shepard in the last update
    label nFallback() const { return nFallback_; }

    //- A particle field (size of P) at the targets; 0 where no fluid
    //  particle is within the support
    tmp<scalarField> interpolate(const UList<scalar>& f) const;
    tmp<vectorField> interpolate(const UList<vector>& f) const;
};

} // End namespace Foam

#endif
