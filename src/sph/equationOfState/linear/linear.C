/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "linear.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphEquationsOfState
{
    defineTypeNameAndDebug(linear, 0);
    addToRunTimeSelectionTable(equationOfState, linear, dictionary);
}
}


Foam::sphEquationsOfState::linear::linear(const dictionary& dict, const sphParameters& params)
:
    equationOfState(typeName, dict, params),
    c02_(sqr(c0_))
{}


void Foam::sphEquationsOfState::linear::pressure
(
    const UList<scalar>& rho,
    UList<scalar>& p
) const
{
    const label n = rho.size();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        p[i] = c02_*(rho[i] - rho0_);
    }
}
