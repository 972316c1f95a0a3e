/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "constantProfile.H"
#include "Function1.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace sphMotionProfiles
{
    defineTypeNameAndDebug(constant, 0);
    addToRunTimeSelectionTable(motionProfile, constant, dictionary);
    addNamedToRunTimeSelectionTable(motionProfile, constant, dictionary, zero);
    addNamedToRunTimeSelectionTable(motionProfile, constant, dictionary, one);
}
}


Foam::sphMotionProfiles::constant::constant
(
    const word& entryName,
    const dictionary& dict
)
:
    motionProfile(entryName),
    value_(Function1<scalar>::New(entryName, dict)->value(0))
{}
