/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphViscosityModels::laminarArtificial

Description
    The sum of the laminar term (laminarViscosity.H) and Monaghan's
    artificial viscosity (artificialViscosity.H).

Usage
    \verbatim
        viscosity        laminarArtificial;
        laminarCoeffs    { nu 1e-6; }
        artificialCoeffs { alpha 0.01; }
    \endverbatim

SourceFiles
    laminarArtificialViscosityI.H

\*---------------------------------------------------------------------------*/

#ifndef sphViscosity_laminarArtificialViscosity_H
#define sphViscosity_laminarArtificialViscosity_H

#include "laminarViscosity.H"
#include "artificialViscosity.H"

namespace Foam
{
namespace sphViscosityModels
{

struct laminarArtificial
{
    static const char* typeName() { return "laminarArtificial"; }
    static constexpr bool enabled = true;

    laminar lam_;
    artificial art_;

    laminarArtificial(const dictionary& dict, const sphParameters& params)
    :
        lam_(dict, params),
        art_(dict, params)
    {}

    scalar nu() const { return lam_.nu(); }

    template<class Real>
    inline Vector<Real> accel
    (
        const sphPairOf<Real>& q, const Vector<Real>& uab
    ) const;

    //- Whether the wall pairs take accel with the wall model's velocity
    bool wallMirror() const { return art_.wallMirror(); }

    //- In a fluid-wall pair: the laminar term with the wall model's
    //  velocity, Pi as artificialCoeffs/wallVelocity says
    template<class Real>
    inline Vector<Real> accelWall
    (
        const sphPairOf<Real>& q,
        const Vector<Real>& uabMirror,
        const Vector<Real>& uabWall
    ) const
    {
        return
            lam_.accel(q, uabMirror) + art_.accelWall(q, uabMirror, uabWall);
    }
};

} // End namespace sphViscosityModels
} // End namespace Foam

#include "laminarArtificialViscosityI.H"

#endif
