/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphRates

Description
    Time derivatives from one evaluation of the pair interactions: dU/dt,
    drho/dt, and the XSPH velocity correction (zero when XSPH is off).

\*---------------------------------------------------------------------------*/

#ifndef sphRates_H
#define sphRates_H

#include "vectorField.H"
#include "scalarField.H"

namespace Foam
{

struct sphRates
{
    vectorField dUdt;
    scalarField drhodt;
    vectorField xsph;

    //- Bytes per particle of the fields above
    static constexpr label bytesPerParticle()
    {
        return 2*sizeof(vector) + sizeof(scalar);
    }

    void setSize(const label n)
    {
        dUdt.setSize(n, Zero);
        drhodt.setSize(n, Zero);
        xsph.setSize(n, Zero);
    }

    //- Zero the rates of particles [start, size): the ghosts, whose rates
    //  are their owners' business (the refresh overwrites their state)
    void zeroFrom(const label start)
    {
        for (label i = start; i < dUdt.size(); ++i)
        {
            dUdt[i] = Zero;
            drhodt[i] = 0;
            xsph[i] = Zero;
        }
    }
};

} // End namespace Foam

#endif
