/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "noDensityReinitialisation.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace densityReinitialisations
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(densityReinitialisation, none, dictionary);
}
}
