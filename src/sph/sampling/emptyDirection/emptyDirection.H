/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::emptyDirection

Description
    The empty direction of a 2D case (one cell thick, empty front and back)
    and its mid-plane, where the particles lie: the one place the generator,
    the sampling and the mesh interpolation take them from. In 3D there is
    none, and every function leaves a point as it is.

\*---------------------------------------------------------------------------*/

#ifndef emptyDirection_H
#define emptyDirection_H

#include "boundBox.H"

namespace Foam
{

class emptyDirection
{
    //- Component index of the empty direction, -1 in 3D
    label dir_;
    scalar midPlane_;

public:

    //- From the mesh's solution directions (< 0: empty) and bounds
    emptyDirection(const Vector<label>& solutionD, const boundBox& bounds)
    :
        dir_(-1),
        midPlane_(0)
    {
        for (direction d = 0; d < 3; ++d)
        {
            if (solutionD[d] < 0)
            {
                dir_ = d;
                midPlane_ = 0.5*(bounds.min()[d] + bounds.max()[d]);
            }
        }
    }

    //- Component index, -1 in 3D
    label dir() const { return dir_; }

    bool empty() const { return dir_ < 0; }

    //- Unit vector along the empty direction (zero in 3D)
    vector unit() const
    {
        vector e(Zero);
        if (dir_ >= 0) e[dir_] = 1;
        return e;
    }

    //- p moved onto the mid-plane
    point onPlane(const point& p) const
    {
        point q(p);
        if (dir_ >= 0) q[dir_] = midPlane_;
        return q;
    }

    //- p with its empty-direction coordinate zeroed (separations in the
    //  solved directions only)
    point project(const point& p) const
    {
        point q(p);
        if (dir_ >= 0) q[dir_] = 0;
        return q;
    }
};

} // End namespace Foam

#endif
