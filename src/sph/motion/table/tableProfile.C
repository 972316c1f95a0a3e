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
