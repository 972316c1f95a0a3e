/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphTimeIntegration.H"

namespace Foam
{
    defineTypeNameAndDebug(sphTimeIntegration, 0);
    defineRunTimeSelectionTable(sphTimeIntegration, dictionary);
}


Foam::sphTimeIntegration::sphTimeIntegration(const dictionary&)
{}


Foam::autoPtr<Foam::sphTimeIntegration> Foam::sphTimeIntegration::New
(
    const dictionary& dict
)
{
    const word type(dict.getOrDefault<word>("timeIntegration", "symplectic"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown timeIntegration " << type
            << " for keyword 'timeIntegration'" << nl << nl
            << "Valid timeIntegration types are:" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return cstrIter()(dict);
}


void Foam::sphTimeIntegration::saveState(const sphParticles& P)
{
    const label n = P.size();
    U0_.setSize(n);
    rho0_.setSize(n);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        U0_[i] = P.U[i];
        rho0_[i] = P.rho[i];
    }
    if (keepPositions_)
    {
        x0_.setSize(n);
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            x0_[i] = P.x[i];
        }
    }
}


void Foam::sphTimeIntegration::halfStep
(
    sphParticles& P,
    const sphRates& R,
    const scalar dt
)
{
    const label n = P.size();
    const scalar hdt = 0.5*dt;
    saveState(P);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        P.rho[i] += hdt*R.drhodt[i];
        if (P.kind[i] == sphParticles::FLUID)
        {
            P.x[i] += hdt*(P.U[i] + R.xsph[i]);
            P.U[i] += hdt*R.dUdt[i];
        }
    }
}
