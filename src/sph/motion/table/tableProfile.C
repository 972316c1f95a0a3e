/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "tableProfile.H"
#include "TableBase.H"
#include "addToRunTimeSelectionTable.H"
#include <algorithm>

namespace Foam
{
namespace sphMotionProfiles
{
    defineTypeNameAndDebug(table, 0);
    addToRunTimeSelectionTable(motionProfile, table, dictionary);
    addNamedToRunTimeSelectionTable(motionProfile, table, dictionary, tableFile);
    addNamedToRunTimeSelectionTable(motionProfile, table, dictionary, csvFile);
}
}


Foam::sphMotionProfiles::table::table
(
    const word& entryName,
    const dictionary& dict
)
:
    motionProfile(entryName),
    function_(Function1<scalar>::New(entryName, dict)),
    repeat_(false)
{
    const dictionary& coeffs = coeffsDict(entryName, dict);
    const word scheme(coeffs.getOrDefault<word>("interpolationScheme", "linear"));
    if (scheme != "linear")
    {
        FatalIOErrorInFunction(coeffs)
            << "Invalid interpolationScheme " << scheme << " for '"
            << entryName << "' in " << coeffs.name() << nl
            << "    allowed values: (linear)  (the derivative is the slope"
            << " of the linear interpolant)" << exit(FatalIOError);
    }
    repeat_ = coeffs.getOrDefault<word>("outOfBounds", "clamp") == "repeat";

    const auto* tab =
        dynamic_cast<const Function1Types::TableBase<scalar>*>(function_.get());
    if (!tab)
    {
        FatalIOErrorInFunction(dict)
            << "'" << entryName << "' in " << dict.name()
            << " is not a table Function1" << exit(FatalIOError);
    }
    t_ = tab->x();
    s_ = tab->y();
    if (t_.size() < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Empty table for '" << entryName << "' in " << dict.name()
            << exit(FatalIOError);
    }
    setAccelerations();
}


void Foam::sphMotionProfiles::table::setAccelerations()
{
    const label n = t_.size();
    if (n < 2)
    {
        return;
    }
    const label nSeg = n - 1;

    // Segment middles and slopes, with one more segment at each end: the
    // mirrored end segment at slope 0 (clamp) or the wrapped one (repeat)
    scalarField mid(nSeg + 2);
    scalarField slope(nSeg + 2);
    for (label i = 0; i < nSeg; ++i)
    {
        mid[i+1] = 0.5*(t_[i] + t_[i+1]);
        slope[i+1] = (s_[i+1] - s_[i])/(t_[i+1] - t_[i]);
    }
    if (repeat_)
    {
        const scalar period = t_[n-1] - t_[0];
        mid[0] = mid[nSeg] - period;
        slope[0] = slope[nSeg];
        mid[nSeg+1] = mid[1] + period;
        slope[nSeg+1] = slope[1];
    }
    else
    {
        mid[0] = t_[0] - 0.5*(t_[1] - t_[0]);
        slope[0] = 0;
        mid[nSeg+1] = t_[n-1] + 0.5*(t_[n-1] - t_[n-2]);
        slope[nSeg+1] = 0;
    }

    edges_ = mid;
    accel_.setSize(nSeg + 1);
    forAll(accel_, j)
    {
        accel_[j] = (slope[j+1] - slope[j])/(mid[j+1] - mid[j]);
    }
}


Foam::scalar Foam::sphMotionProfiles::table::value(const scalar t) const
{
    return function_->value(t);
}


Foam::scalar Foam::sphMotionProfiles::table::derivative(const scalar t) const
{
    const label n = t_.size();
    if (n < 2)
    {
        return 0;
    }

    scalar tt = t;
    if (repeat_)
    {
        // As TableBase: shift into [t_0, t_n)
        const scalar period = t_[n-1] - t_[0];
        tt = t_[0] + std::fmod(t - t_[0], period);
        if (tt < t_[0]) tt += period;
    }
    else if (t < t_[0] || t >= t_[n-1])
    {
        return 0;
    }

    label i = label(std::upper_bound(t_.cbegin(), t_.cend(), tt) - t_.cbegin()) - 1;
    i = max(label(0), min(i, n - 2));
    return (s_[i+1] - s_[i])/(t_[i+1] - t_[i]);
}


Foam::scalar
Foam::sphMotionProfiles::table::secondDerivative(const scalar t) const
{
    if (accel_.empty())
    {
        return 0;
    }
    scalar tt = t;
    if (repeat_)
    {
        // One period of windows: [edges_[0], edges_[0] + period)
        const label n = t_.size();
        const scalar period = t_[n-1] - t_[0];
        tt = edges_[0] + std::fmod(t - edges_[0], period);
        if (tt < edges_[0]) tt += period;
    }
    else if (tt < edges_.first() || tt >= edges_.last())
    {
        return 0;
    }
    label j =
        label
        (
            std::upper_bound(edges_.cbegin(), edges_.cend(), tt)
          - edges_.cbegin()
        ) - 1;
    j = max(label(0), min(j, accel_.size() - 1));
    return accel_[j];
}
