/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphSampling

Description
    Kernel interpolation of an sphCloud's fluid particles at arbitrary
    points, for the measuring function objects. Built at a write from the
    current positions (its own linked-cell grid, one kernel radius per
    cell: a query visits 9 cells in 2D, 27 in 3D). Only fluid particles
    contribute; V_b = m_b/rho_b and p_b = p(rho_b) of the current density.

        fluid fraction   phi(x) = sum_b V_b W(|x - x_b|)
        wet fraction     phi(x)/(1 - sum_w V_w W(|x - x_w|)), over the
                         wall particles w (alpha.sph's wall correction)
        surface level    where the wet fraction falls through 1/2 along
                         a line (the gauges)

        pressure, shepard:
            p(x) = sum_b p_b V_b W / sum_b V_b W

        pressure, linear (first-order moving least squares, kernelFit.H,
        the implementation sphToMesh's MLS uses): the weighted linear fit
        of p_b about x, w_b = V_b W, evaluated at x or at another point

    Wall pressure at a wall point xw of outward normal n: the fluid next to
    dynamic boundary particles is noisy and over-compressed (within about
    dx of the wall particles, several hundred Pa above the bulk in a still
    tank), and a support centred on the wall sees only that layer, on one
    side. So the support is centred `offset` inside, xs = xw - offset n
    (the kernel radius by default: the support then lies in the fluid), and

        momentum (default; Adami et al. 2012's wall pressure):
            p(xw) = sum_b [p_b + rho_b (g - a_w).(xw - x_b)] w_b / sum_b w_b,
            w_b = V_b W(|xs - x_b|): each particle's pressure carried to
            the wall by the momentum balance normal to it (exact for
            hydrostatics, a_w the wall's acceleration)
        linear:   the fit about xs extrapolated to xw (sensitive to the
                  near-wall layer through the fitted gradient)
        shepard:  the average about xs, no correction (reads low by
                  rho g times the vertical part of the offset at rest)
        wallParticles: the wall particles' own pressures about xw (the
                  pressure the wall model makes the fluid feel: Adami's
                  extrapolation), each carried to xw through
                  rho_b (g - a_w).(xw - x_b); no offset

    The fit falls back to Shepard where too few particles span the
    support (the moment matrix's eigenvalues more than 10^3 apart, as
    sphToMesh's default minRcond). A point with no fluid in its support
    reads 0.

SourceFiles
    sphSampling.C

\*---------------------------------------------------------------------------*/

#ifndef sphSampling_H
#define sphSampling_H

#include "sphCloud.H"
#include "emptyDirection.H"

namespace Foam
{

class sphSampling
{
    const sphCloud& cloud_;
    linkedCellList search_;

    //- A 2D case's particles lie on the mid-plane: so must the queries
    const emptyDirection empty_;
    const Vector<label> solutionD_;

    point onPlane(const point& x) const { return empty_.onPlane(x); }

    //- A sample's value on every processor: the owner's (collective)
    scalar fromOwner(const scalar v) const;

public:

    enum interpolationType { MOMENTUM, SHEPARD, LINEAR, WALL };

    static const Enum<interpolationType> interpolationNames;

    explicit sphSampling(const sphCloud& cloud);

    //- Interpolation type from keyword 'interpolation' (default momentum)
    static interpolationType readInterpolation(const dictionary& dict);

    //- The wall particles' pressure at a wall point: their own
    //  pressures (set by the wall model), each carried to the point by
    //  p_b + rho_b (g - a_w).(x_w - x_b), Shepard-averaged over the
    //  support centred on it; 0 with no fluid in the support (dry)
    scalar wallParticlePressure(const point& xw, const vector& aw) const;

    //- Centre of the wall-pressure support inside the wall: offsetInH
    //  smoothing lengths, or the kernel radius when negative
    scalar supportOffset(const scalar offsetInH) const;

    //- Displacement and acceleration at time t of mesh patch patchi
    //  (zero for a fixed patch)
    void patchMotion
    (
        const label patchi,
        const scalar t,
        vector& shift,
        vector& aw
    ) const;

    //- sum_b V_b W over fluid particles
    scalar fluidFraction(const point& x) const;

    //- The volume fraction of water corrected for the part of the support
    //  behind walls, as sphToMesh's alpha.sph: S_f/(1 - S_w) clipped to
    //  [0, 1], S_w = sum V_w W over the wall particles, so
    //  that it reads 1 in water on a wall as well as in the open
    scalar wetFraction(const point& x) const;

    //- The correction itself (shared with sphMeshInterpolation)
    static scalar wallCorrected(const scalar Sf, const scalar Sw)
    {
        return min(max(Sf/max(1 - Sw, 0.1), scalar(0)), scalar(1));
    }

    //- Free-surface level along a line: the distance from start along
    //  the unit vector dir at which the wet fraction, the largest across a
    //  band of the given width along `across` (0: the line itself), first
    //  falls through 1/2; sampled every ds up to length and interpolated
    //  linearly between samples. A kernel-sum gauge with sub-particle
    //  resolution, as DualSPHysics' GaugeSwl, but wall-corrected so that
    //  it may sit on a wall; the band lets water held off the line by a
    //  gap (dynamic walls' stand-off) count. A line that
    //  starts dry (a layer held off the bed by dynamic walls' stand-off)
    //  is walked to its first wet sample first. 0 when never wet, length
    //  when wet to the end.
    scalar level
    (
        const point& start,
        const vector& dir,
        const scalar length,
        const scalar ds,
        const vector& across = Zero,
        const scalar width = 0
    ) const;

    //- Kernel-interpolated fluid pressure at x (0 with no fluid near)
    scalar pressure(const point& x, const interpolationType type) const;

    //- Pressure fitted over the support about x, evaluated at `at`
    //  (linear: extrapolated along the fitted gradient; shepard: p at x)
    scalar pressure
    (
        const point& at,
        const point& x,
        const interpolationType type
    ) const;

    //- Wall pressure at a point xw on a wall of outward normal n: fitted
    //  about xw - offset n (offset >= the kernel radius keeps the support
    //  in the fluid, clear of the near-wall particle layer)
    //  aw: acceleration of the wall (momentum)
    scalar wallPressure
    (
        const point& xw,
        const vector& n,
        const scalar offset,
        const interpolationType type,
        const vector& aw = Zero
    ) const;
};

} // End namespace Foam

#endif
