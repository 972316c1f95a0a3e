/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::particleShiftings::Fickian

Description
    Fickian particle shifting (Lind, Xu, Stansby & Rogers 2012, J. Comput.
    Phys. 231:1499), in the weakly compressible form of Skillen et al. 2013
    (Comput. Methods Appl. Mech. Eng. 265:163) that DualSPHysics uses
    (Mokos et al. 2017): after each step, fluid particle a moves by

        dr_a = -A h |u_a| dt grad C_a,
        grad C_a = sum_b V_b (1 + R (W_ab/W(dx))^n) grad_a W_ab,

    over its fluid and wall neighbours b (V_b = m_b/rho_b). A is about 2
    (Skillen et al.: 1 to 6); R = 0 is DualSPHysics's choice, R = 0.2,
    n = 4 Lind et al.'s anti-clumping term. The shift's length is capped at
    maxShift dx, as in DualSPHysics (0.1 dx; there per component).

    Free surface, detected by the divergence of the position,
    div r_a = -sum_b V_b r_ab . grad_a W_ab (nDim inside the fluid, about
    half of it at a flat surface, 0 for a lone particle). A first pass
    finds every fluid particle's div r (the listed ghosts' too, from their
    own lists: a parallel run needs no exchange), the second decides:
      - div r < splashThreshold: a splash or isolated particle, no shift;
      - div r < freeSurfaceThreshold: a surface particle, whose shift loses
        its normal component, dr <- (I - n n) dr (Lind et al. 2012 sec.
        3.3), so that the surface does not spread out: grad C points into
        the fluid there;
      - surfaceBand yes (default), a particle with a surface particle
        within the kernel's support: the band below the surface (Sun,
        Colagrossi, Marrone & Zhang 2017, Comput. Methods Appl. Mech. Eng.
        315:25, sec. 2.4: every particle near the surface is treated). Its
        kernel is truncated too (div r above the threshold, grad C
        pointing into the fluid), and with the full shift the second and
        third rows were pushed outwards: the water expanded and gained
        energy (doc/validation.md, particle shifting). Its shift loses the
        component along n = sum_s W_as n_s, the kernel-weighted mean of the
        normals of its surface neighbours s (none if they cancel);
      - otherwise (bulk fluid, or surfaceBand no): the full shift;
      - shiftContactLine no (default): a surface or band particle with a
        wall particle within the support is not shifted. At the contact
        line the wall fills the kernel's wall side, and the tangential
        shift drew surface particles up the wall: the dam break's column
        grew a meniscus 2 dx wide, 3 dx high by T = 3 (doc/validation.md).

    Departures from the papers, and why: the normal is that of the
    renormalised concentration gradient, n ~ B^-1 grad C with
    B = -sum_b V_b r_ab (x) grad_a W_ab (the first-order correction matrix
    of Sun et al. 2017, whose trace is div r); the plain grad C would make
    the projection remove the whole shift, B^-1 tilts the normal towards
    the surface's geometric one and leaves the tangential shift. Lind et al.
    also keep a small normal part; we keep none. Only the density is
    carried along: rho_a <- rho_a + grad rho_a . dr_a with
    grad rho_a = sum_b V_b (rho_b - rho_a) grad_a W_ab (Lind et al.'s
    Taylor correction, applied to rho only, as the continuity equation is
    the one that remembers positions; u is not corrected). Sun et al.
    take the band's normal from the particle's own renormalised gradient;
    deep in the band that gradient is small and the lattice's noise sets
    its direction, the surface neighbours' normals do not depend on it.

    volumeCorrection yes adds the term the Taylor form leaves out, the
    density change of the volume the shifts open or close:
    rho_a <- rho_a - rho_a sum_b V_b (dr_b - dr_a) . grad_a W_ab (walls
    with dr_b = 0), -rho div(dr), for particles below the surface (div r
    at least freeSurfaceThreshold; the MARIN run with it on surface
    particles too stopped at 1.24 s on a splash particle in tension,
    rho 685). With the Taylor term it is, to first
    order, the change of the kernel sum sum_b m_b W_ab under the shifts,
    sum_b m_b (dr_a - dr_b) . grad_a W_ab: what a fixed mass needs, as
    D rho/Dt = -rho div(u + du) for it. Without it, shifts that spread the
    particles out leave their volumes m/rho smaller than the space they
    fill, and the water expands (doc/validation.md, particle shifting).
    It is applied in correctDensity, once the ghosts have copied the
    shifted owners: a ghost's shift is its refreshed position less the one
    the pass kept, so a parallel run needs no exchange of its own and
    equals the serial one bit for bit.

Usage
    \verbatim
        shifting        Fickian;
        FickianCoeffs
        {
            A                     2;    // 0 to 10
            freeSurfaceThreshold  1.5;  // div r; 2D 1.5, 3D 2.75
            splashThreshold       0.5;  // div r; 2D 0.5, 3D 0.75
            tensileCoeff          0;    // R, 0 to 1
            tensileExponent       4;    // n, 1 to 8
            maxShift              0.1;  // times dx, 0 to 0.5
            surfaceBand           yes;  // treat the band below the surface
            shiftContactLine      no;   // shift where surface meets wall
            volumeCorrection      no;   // rho also loses rho div(dr)
            interval              1;    // steps between shifts, 1 to 100
        }
    \endverbatim

    \table
        Property             | Description                         | Required | Default value
        A                    | Shifting coefficient, 0 to 10       | no       | 2
        freeSurfaceThreshold | div r below which a particle is at the surface, 0 to nDim | no | 1.5 (2D), 2.75 (3D)
        splashThreshold      | div r below which it is not shifted, 0 to freeSurfaceThreshold | no | 0.5 (2D), 0.75 (3D)
        tensileCoeff         | R of Lind et al.'s term, 0 to 1     | no       | 0
        tensileExponent      | n of Lind et al.'s term, 1 to 8     | no       | 4
        maxShift             | Cap on one shift / dx, 0 to 0.5     | no       | 0.1
        surfaceBand          | Tangential shift within the support of a surface particle | no | yes
        shiftContactLine     | Shift surface and band particles next to a wall | no | no
        volumeCorrection     | Density change of the volume the shift opens, -rho div(dr) | no | no
        interval             | Shift every interval-th step, by interval times the step's shift, 1 to 100 | no | 1
    \endtable

    interval N > 1 shifts on every N-th step only (those whose index plus
    one is a multiple of N; restarts keep the index), each time with N dt in
    place of dt: the same drift a step at 1/N of the cost of the passes, as
    SPHinXsys corrects the transport velocity once per advection step of
    several acoustic ones. The cap maxShift applies to each shift.

SourceFiles
    FickianShifting.C

\*---------------------------------------------------------------------------*/

#ifndef particleShiftings_Fickian_H
#define particleShiftings_Fickian_H

#include "particleShifting.H"
#include "tensor.H"
#include "vectorField.H"
#include "scalarField.H"
#include "kernelEvaluator.H"

namespace Foam
{
namespace particleShiftings
{

class Fickian
:
    public particleShifting
{
    const sphKernel& kernel_;
    const label nDim_;
    const scalar h_;
    const scalar A_;
    const scalar freeSurface_;
    const scalar splash_;
    const scalar R_;
    const scalar n_;
    const scalar maxShift_;
    const bool surfaceBand_;
    const bool contactLine_;
    const bool volumeCorrection_;

    //- W(dx), the reference of the anti-clumping term
    const scalar Wdx_;

    //- Steps between shifts
    const label interval_;

    //- Per particle (owned and ghosts): div r, and the unit surface
    //  normal of the particles below freeSurfaceThreshold (else zero)
    scalarField divr_;
    vectorField normal_;

    //- Per owned particle: the unprojected shift, grad rho
    vectorField dr_;
    vectorField gradRho_;

    //- volumeCorrection yes: every particle's position before the shift
    //  (owned and ghosts), and per owned particle -rho div(dr), the
    //  density change of the volume the shifts open or close
    vectorField x0_;
    scalarField dRhoVolume_;

    //- The unit normal of a surface particle: its renormalised grad C
    vector surfaceNormal(const tensor& B, const vector& gradC) const;

    //- The first pass (sums over the neighbours) with kernel W inlined
    template<class Shape>
    void sums
    (
        const kernelEvaluator<Shape>& W,
        const sphParticles& P,
        const neighbourList& lists,
        const scalar dt
    );

    //- The second pass: particle a's shift, projected and capped
    template<class Shape>
    vector displacement
    (
        const kernelEvaluator<Shape>& W,
        const sphParticles& P,
        const neighbourList& lists,
        const label a
    ) const;

    //- The third pass: -rho_a div(dr)_a over the final shifts, every
    //  listed particle's dr = x - x0_
    template<class Shape>
    void volumeChange
    (
        const kernelEvaluator<Shape>& W,
        const sphParticles& P,
        const neighbourList& lists
    );

    //- Call f(evaluator) with the kernel's shape inlined
    template<class Func>
    void withKernel(Func&& f) const;

    //- Both passes and the move, with kernel W
    template<class Shape>
    void shiftWith
    (
        const kernelEvaluator<Shape>& W,
        sphParticles& P,
        const neighbourList& lists,
        const scalar dt
    );

public:

    TypeName("Fickian");

    Fickian
    (
        const dictionary& dict,
        const sphParameters& params,
        const sphKernel& kernel
    );

    virtual bool active() const { return true; }

    virtual label interval() const { return interval_; }

    virtual void shift
    (
        sphParticles& P,
        const neighbourList& lists,
        const scalar dt
    );

    virtual bool correctsDensity() const { return volumeCorrection_; }

    virtual void correctDensity(sphParticles& P, const neighbourList& lists);
};

} // End namespace particleShiftings
} // End namespace Foam

#endif
