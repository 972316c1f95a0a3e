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

        pressure, shepard:
            p(x) = sum_b p_b V_b W / sum_b V_b W

        pressure, linear (first-order moving least squares, default):
            p(x) = pbar - g . rbar,  with the weighted means pbar, rbar of
            p_b and r_b = x_b - x and the least-squares gradient
            g = C^-1 sum_b w_b (r_b - rbar)(p_b - pbar),
            C = sum_b w_b (r_b - rbar)(r_b - rbar), w_b = V_b W

    At a point on a wall the fluid lies on one side only: Shepard's
    average then stands for the fluid about 0.4 h inside, and reads low by
    rho g times the vertical part of that offset (3 % of the mean wall
    pressure at H/20 on a 15 degree slope). The linear fit removes that
    first-order bias exactly for a hydrostatic field; it falls back to
    Shepard where too few particles span the support (C singular).

SourceFiles
    sphSampling.C

\*---------------------------------------------------------------------------*/

#ifndef sphSampling_H
#define sphSampling_H

#include "sphCloud.H"
#include "OFstream.H"

namespace Foam
{

class sphSampling
{
    const sphCloud& cloud_;
    linkedCellList search_;
    vector emptyDir_;

public:

    enum interpolationType { SHEPARD, LINEAR };

    static const Enum<interpolationType> interpolationNames;

    explicit sphSampling(const sphCloud& cloud);

    //- The registered cloud; warns and returns null when there is none
    static const sphCloud* findCloud(const fvMesh& mesh, const word& name);

    //- CSV file postProcessing/<name>/<startTime>/<file>
    static autoPtr<OFstream> newCsv
    (
        const Time& runTime,
        const word& name,
        const word& file
    );

    //- Interpolation type from keyword 'interpolation' (default linear)
    static interpolationType readInterpolation(const dictionary& dict);

    //- sum_b V_b W over fluid particles
    scalar fluidFraction(const point& x) const;

    //- Kernel-interpolated fluid pressure at x (0 with no fluid near)
    scalar pressure(const point& x, const interpolationType type) const;
};

} // End namespace Foam

#endif
