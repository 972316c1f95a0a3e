/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphDivergenceCheck

Description
    The divergence stop of sphCloud (a CloudFunctionObject counterpart):
    after every step, and on the state read or generated at the start
    time, it stops the run with a diagnosis (the particle, the quantity,
    the likely cause) when a fluid particle has a non-finite position,
    velocity or density, has left the mesh through a wall (outside its
    bounding box, or behind a wall patch's plane within the patch's
    bounding box: a slope), moves faster than maxMach c0, or has
    |rho/rho0 - 1| above maxDensityVariation. The last written time is
    kept and sphFoam exits with a non-zero status.

    Collective: the most severe failure of any processor is told by the
    lowest processor that has it, and the master stops the run.

Usage
    \verbatim
        maxDensityVariation 0.3;     // |rho/rho0 - 1|, 1e-3 to 10
        maxMach          1;          // max|U|/c0, 0.1 to 10
        openTop          true;       // fluid above the mesh is spray
    \endverbatim

SourceFiles
    sphDivergenceCheck.C

\*---------------------------------------------------------------------------*/

#ifndef sphDivergenceCheck_H
#define sphDivergenceCheck_H

#include "sphCloudSurvey.H"
#include "dictionary.H"
#include "fvMesh.H"

namespace Foam
{

class sphCloud;

class sphDivergenceCheck
{
    // Limits

        //- Largest |rho/rho0 - 1| of a fluid particle
        const scalar maxDensityVariation_;

        //- Largest |U|/c0
        const scalar maxMach_;

        //- Where the fluid may be (the leak check)
        sphCloudSurvey::domain domain_;

    // Private Member Functions

        //- What probably made cloud's run fail, for the message
        string likelyCause
        (
            const sphCloud& cloud,
            const word& failure,
            const sphCloudSurvey& s
        ) const;

public:

    //- Read the limits of dict; the domain comes with setDomain
    explicit sphDivergenceCheck(const dictionary& dict);

    //- The domain of mesh's walls listed in dict (walls/patches), open
    //  above (against g) unless openTop is false; a particle is through a
    //  wall dx/4 behind its plane, halfway to the first wall layer
    void setDomain
    (
        const fvMesh& mesh,
        const dictionary& dict,
        const vector& g,
        const scalar dx
    );

    // Access

        scalar maxDensityVariation() const { return maxDensityVariation_; }

        //- Where the fluid may be: the mesh bounds and walls
        const sphCloudSurvey::domain& domain() const { return domain_; }

    // Check

        //- Stop with a diagnosis if cloud's state is not finite, has
        //  leaked or diverged (collective); otherwise whether fluid has
        //  gone over a wall's top on any processor (the cloud removes it)
        bool check(const sphCloud& cloud) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
