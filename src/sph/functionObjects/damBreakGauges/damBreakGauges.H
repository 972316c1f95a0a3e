/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::functionObjects::damBreakGauges

Description
    Dam-break observables in the non-dimensional form of Martin & Moyce
    (1952), from an sphCloud or, with `field`, from a volume fraction on
    the mesh (interFoam's alpha.water, sphToMesh's alpha.sph):

        T    = t sqrt(2 g / a)
        Z/a  = (front - wall)/a
        H/2a = (top - floor)/(2a)

    Particles (kernel-sum gauges, sphSampling::level): front = where the
    wall-corrected water fraction, the largest over a band of `band`
    particle spacings above the floor, first falls through 1/2 going from
    the wall (where no continuous row of particles is left: a lone particle
    reads about 0.4); top = the same up the wall, over `band` from the wall
    into the tank, so that water held off the wall by a gap counts. Sampled
    every dx/4 and interpolated: sub-particle resolution. The columns
    Z_a_highest, H_2a_highest give the older gauge: the furthest fluid
    particle within `band` of the floor, the highest within `band` of the
    wall, both plus dx/2 (a particle stands for a cell of width dx), which
    moves in steps of one particle row (a quantisation error of about
    dx/sqrt(12)).

    Field: along the bottom row of cells (centres within the first cell
    layer above the floor) front is the last alpha = 0.5 crossing,
    interpolated linearly between the cell centres on either side of it;
    top likewise up the column of cells next to the wall. A row that is
    wet up to its last cell gives that cell's outer face. The rows are
    gathered over processors, so it runs in parallel (interFoam -parallel)
    and in postProcess, which reads the field when it is not registered.
    g comes from constant/g.

    Written to postProcessing/<name>/<startTime>/damBreak.csv with columns
    t, T, Z_a, H_2a (and Z_a_highest, H_2a_highest from a cloud).

Usage
    In system/controlDict:
    \verbatim
        functions
        {
            damBreak
            {
                type        damBreakGauges;
                libs        (sph);
                writeControl writeTime;    // default: every time step
                cloud       sphCloud;
                a           0.146;     // column width
                wall        0;         // x of the wall behind the column
                floor       0;         // y of the floor
                band        2;         // in particle spacings, default 2
                // field    alpha.water;  // volume fraction instead of cloud
            }
        }
    \endverbatim

    Where the entries comprise:
    \table
        Property | Description                                    | Required | Default value
        type     | Type name: damBreakGauges                      | yes      |
        libs     | Library: (sph)                                 | yes      |
        cloud    | Name of the sphCloud                           | no       | sphCloud
        a        | Width of the water column (m)                  | yes      |
        wall     | x of the wall behind the column                | no       | 0
        floor    | y of the floor                                 | no       | 0
        band     | Height of the band that finds the front, in dx | no       | 2
        field    | Volume fraction to read instead of the cloud   | no       | none
    \endtable

SourceFiles
    damBreakGauges.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_damBreakGauges_H
#define functionObjects_damBreakGauges_H

#include "sphCloudFunctionObject.H"

namespace Foam
{
namespace functionObjects
{

class damBreakGauges
:
    public sphCloudFunctionObject
{
    scalar a_;
    scalar wall_;
    scalar floor_;
    scalar band_;
    word fieldName_;

    //- front and top from the particles of the cloud; false if none
    //- Kernel-sum front and top, and the highest-particle ones
    bool fromCloud
    (
        scalar& front,
        scalar& top,
        scalar& frontHighest,
        scalar& topHighest
    ) const;

    //- front and top from the volume fraction field; false if none
    bool fromField(scalar& front, scalar& top) const;

    //- Last 0.5 crossing along a row of (position, alpha) pairs
    static scalar crossing(List<vector>& row, const scalar start);

    //- |g| from the registry or constant/g
    scalar magG() const;

public:

    TypeName("damBreakGauges");

    damBreakGauges(const word& name, const Time& runTime, const dictionary& dict);

    virtual bool read(const dictionary& dict);
    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
