/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Namespace
    Foam::sphGeneration

Description
    Helpers the particle generator's parts share: a spatial hash that finds
    points placed closer than a tolerance (duplicate corner points, the
    clearance of fluid from inclined walls) and a unit vector perpendicular
    to a direction (the wall lattices, the hydrostatic columns).

\*---------------------------------------------------------------------------*/

#ifndef sphGenerationTools_H
#define sphGenerationTools_H

#include "point.H"
#include <unordered_map>
#include <vector>
#include <cmath>

namespace Foam
{
namespace sphGeneration
{

//- Spatial hash that finds points placed closer than tol
class pointHash
{
    scalar cell_;
    scalar tol2_;
    std::unordered_map<long long, std::vector<point>> bins_;

    long long key(const label i, const label j, const label k) const
    {
        return ((static_cast<long long>(i) + (1 << 20)) << 42)
             | ((static_cast<long long>(j) + (1 << 20)) << 21)
             | (static_cast<long long>(k) + (1 << 20));
    }

public:

    pointHash(const scalar cell, const scalar tol)
    :
        cell_(cell), tol2_(tol*tol)
    {}

    bool near(const point& p) const
    {
        const label i = floor(p.x()/cell_);
        const label j = floor(p.y()/cell_);
        const label k = floor(p.z()/cell_);
        for (label a = i - 1; a <= i + 1; ++a)
        for (label b = j - 1; b <= j + 1; ++b)
        for (label c = k - 1; c <= k + 1; ++c)
        {
            auto it = bins_.find(key(a, b, c));
            if (it == bins_.end()) continue;
            for (const point& q : it->second)
            {
                if (magSqr(p - q) < tol2_) return true;
            }
        }
        return false;
    }

    void insert(const point& p)
    {
        bins_[key(floor(p.x()/cell_), floor(p.y()/cell_), floor(p.z()/cell_))]
            .push_back(p);
    }
};


//- Unit vector perpendicular to n
inline vector perpendicular(const vector& n)
{
    const vector trial =
        mag(n.x()) < 0.6 ? vector(1, 0, 0)
      : mag(n.y()) < 0.6 ? vector(0, 1, 0) : vector(0, 0, 1);
    vector t = trial - (trial & n)*n;
    return t/mag(t);
}

} // End namespace sphGeneration
} // End namespace Foam

#endif
