/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphSampling

Description
    Kernel interpolation of an sphCloud's fluid particles at arbitrary
    points, for the measuring function objects. The particles are found
    through the cloud's sampleSearch(): one linked-cell list per time
    step (one kernel radius per cell: a query visits 9 cells in 2D, 27 in
    3D), shared by every function object. Only fluid particles
    contribute; V_b = m_b/rho_b and p_b = p(rho_b) of the current density.

        wet fraction     phi(x)/(1 - sum_w V_w W(|x - x_w|)), phi(x) =
                         sum_b V_b W(|x - x_b|), over the wall particles w
                         (alpha.sph's wall correction)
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

    Queries are batched, so that a function-object call costs one
    reduction however many points it samples: each query evaluates its
    points where this processor samples them (the owner of the point's
    bin, whose ghosts hold every particle within reach) and appends the
    values, returning the index of its first; share() then gives every
    processor each value of its owner (sphParallel::fromLowest, one
    collective); values() reads them.

Usage
    \verbatim
    sphSampling sampling(cloud);
    const label first = sampling.wetFraction(line);   // local
    sampling.share();                                 // collective
    const scalar eta = sampling.level(line, first);
    \endverbatim

SourceFiles
    sphSampling.C

\*---------------------------------------------------------------------------*/

#ifndef sphSampling_H
#define sphSampling_H

#include "sphCloud.H"
#include "emptyDirection.H"
#include "DynamicList.H"

namespace Foam
{

class sphSampling
{
public:

    enum interpolationType { MOMENTUM, SHEPARD, LINEAR, WALL };

    static const Enum<interpolationType> interpolationNames;

    //- A line along which level() finds the free surface: from start
    //  along the unit vector dir, sampled every ds up to length, each
    //  sample the wettest of a band of the given width along `across`
    //  (0: the line itself)
    struct line
    {
        point start;
        vector dir;
        scalar length;
        scalar ds;
        vector across;
        scalar width;

        //- Samples after the start
        label nSteps() const { return max(label(length/ds), 1); }

        //- Points across the band: evenly spread, about ds apart
        label nBand() const
        {
            return width > 0 ? max(label(width/ds + 0.5), 1) : 1;
        }
    };


private:

    const sphCloud& cloud_;

    //- The cloud's cell list of this time step
    const linkedCellList& search_;

    //- A 2D case's particles lie on the mid-plane: so must the queries
    const emptyDirection empty_;
    const Vector<label> solutionD_;

    //- The batch: each value and whether this processor sampled it
    DynamicList<scalar> values_;
    DynamicList<bool> held_;

    point onPlane(const point& x) const { return empty_.onPlane(x); }

    //- Append a value evaluated here (held) or elsewhere (0); its index
    label append(const bool held, const scalar v);

    // Local evaluations at one point (x on the plane already): false,
    // with v untouched, where this processor does not sample it

        bool wetFraction(const point& x, scalar& v) const;

        bool pressure
        (
            const point& at,
            const point& x,
            const interpolationType type,
            scalar& v
        ) const;

        bool momentumPressure
        (
            const point& xw,
            const point& xs,
            const vector& aw,
            scalar& v
        ) const;

        bool wallParticlePressure
        (
            const point& xw,
            const vector& aw,
            scalar& v
        ) const;


public:

    //- Borrows the cloud's sampleSearch() (collective: it may build it)
    explicit sphSampling(const sphCloud& cloud);

    //- Interpolation type from keyword 'interpolation' (default momentum)
    static interpolationType readInterpolation(const dictionary& dict);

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

    //- The correction itself (shared with sphMeshInterpolation)
    static scalar wallCorrected(const scalar Sf, const scalar Sw)
    {
        return min(max(Sf/max(1 - Sw, 0.1), scalar(0)), scalar(1));
    }

    // Batched queries: local, each returns the index of its first value

        //- The volume fraction of water corrected for the part of the
        //  support behind walls, as sphToMesh's alpha.sph: S_f/(1 - S_w)
        //  clipped to [0, 1], S_w = sum V_w W over the wall particles, so
        //  that it reads 1 in water on a wall as well as in the open. At
        //  the line's samples, k = 0..nSteps() (the start, then
        //  min(k ds, length) along dir), each at the nBand() points of its
        //  band: value k*nBand() + j.
        label wetFraction(const line& l);

        //- Wall pressure at points xw on a wall of outward normal n:
        //  fitted about xw - offset n (offset >= the kernel radius keeps
        //  the support in the fluid, clear of the near-wall particle
        //  layer); aw: acceleration of the wall (momentum, wallParticles)
        label wallPressure
        (
            const UList<point>& xw,
            const vector& n,
            const scalar offset,
            const interpolationType type,
            const vector& aw = Zero
        );

        //- One value per processor, v on this one (a value to take the
        //  maximum of, say): nProcs values, value p from processor p
        label perProcessor(const scalar v);

    //- Give every processor each value of the processor that sampled it:
    //  one collective for everything appended since the last share
    void share();

    //- The values, all of them after share()
    const UList<scalar>& values() const { return values_; }

    //- Free-surface level along l from its wet fractions (after share(),
    //  from index first): the distance from the start at which the wet
    //  fraction first falls through 1/2, interpolated linearly between
    //  samples. A kernel-sum gauge with sub-particle resolution, as
    //  DualSPHysics' GaugeSwl, but wall-corrected so that it may sit on a
    //  wall; the band lets water held off the line by a gap (dynamic
    //  walls' stand-off) count. A line that starts dry (a layer held off
    //  the bed by dynamic walls' stand-off) is walked to its first wet
    //  sample first. 0 when never wet, length when wet to the end.
    scalar level(const line& l, const label first) const;
};

} // End namespace Foam

#endif
