/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "noShifting.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace particleShiftings
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(particleShifting, none, dictionary);
}
}


// ************************************************************************* //
