/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::wallMotion

Description
    Prescribed translation of the wall particles of chosen patches (wave
    makers, pistons): a particle of a moving patch sits at

        x(t) = x_rest + s(t) d,     U(t) = ds/dt(t) d

    with d the unit direction of the patch and s a motionProfile (Function1
    syntax, exact derivative). The pair loop uses U of wall particles in
    continuity and viscosity, so the force of a moving wall on the fluid
    uses the exact wall velocity; the density of moving wall particles
    still follows continuity as for fixed walls.

    The cloud calls move(t) at every stage time of the integrator (before
    each evaluation of the rates) and at the end of the step. A move adds
    (s(t) - s(t_last)) d, so nothing per particle is stored and fixed wall
    particles are never visited beyond a kind test. On a restart the
    particles read are at x_rest + s(t_start) d already.

    Corners: the generator extends the layers of a patch over an edge it
    shares with another listed patch, the first listed patch taking the
    corner. List a piston before the floor: its layers then reach below
    the floor and slide over the floor's layers (wall particles do not
    interact with each other), closing the corner for s >= 0. Keep
    s(t) >= 0 (rest = the position farthest from the fluid): moving back
    past the rest position would open a gap at the corner.

Usage
    In constant/sphProperties:
    \verbatim
        walls
        {
            patches     (piston lowerWall slope);
            layers      4;
            motion
            {
                piston
                {
                    direction       (1 0 0);
                    displacement    sine;       // any supported Function1
                    displacementCoeffs
                    { amplitude 0.05; frequency 1.25; t0 0.2; level 0.05; }
                }
            }
        }
    \endverbatim

SourceFiles
    wallMotion.C

\*---------------------------------------------------------------------------*/

#ifndef wallMotion_H
#define wallMotion_H

#include "motionProfile.H"
#include "sphParticles.H"
#include "fvMesh.H"
#include "PtrList.H"

namespace Foam
{

class wallMotion
{
    //- Moving patch ids, their names, directions and displacements
    labelList patchIds_;
    wordList names_;
    List<vector> direction_;
    PtrList<motionProfile> displacement_;

    //- Displacement s the particles carry now, per moving patch
    scalarList applied_;

    //- Moving patch index of each mesh patch (-1: fixed or not a wall)
    labelList motionOf_;

public:

    //- Read walls.motion; the patches must be listed in walls.patches
    wallMotion(const fvMesh& mesh, const dictionary& wallsDict);

    //- A wallMotion when walls has a motion sub-dictionary, else null
    static autoPtr<wallMotion> New
    (
        const fvMesh& mesh,
        const dictionary& dict
    );

    label size() const { return patchIds_.size(); }
    const labelList& patchIds() const { return patchIds_; }

    //- Moving patch index of mesh patch patchi, -1 if it does not move
    label motionIndex(const label patchi) const
    {
        return patchi >= 0 && patchi < motionOf_.size() ? motionOf_[patchi] : -1;
    }

    //- Mark the wall particles of moving patches MOVING_WALL. atRest:
    //  the particles are at their rest positions (generated), else at
    //  x_rest + s(t) d (read at time t). Then move them to t.
    void initialise(sphParticles& P, const scalar t, const bool atRest);

    //- Place the moving wall particles at time t, velocity ds/dt(t) d
    void move(sphParticles& P, const scalar t);

    //- Current displacement s(t) d of moving patch index i
    vector displacement(const label i) const
    {
        return applied_[i]*direction_[i];
    }

    scalar value(const label i, const scalar t) const
    {
        return displacement_[i].value(t);
    }

    scalar derivative(const label i, const scalar t) const
    {
        return displacement_[i].derivative(t);
    }

    //- Acceleration of moving patch index i, for Adami's wall pressure
    //  and the probes (not the motion): the profile's second derivative,
    //  exact for smooth profiles, bounded for tables (motionProfile.H).
    //  Not a finite difference of the velocity: across a table's knot
    //  that gives slope jump/(2 e), some 1e4 m/s^2 for e = 1e-6 s
    vector acceleration(const label i, const scalar t) const
    {
        return displacement_[i].secondDerivative(t)*direction_[i];
    }
};

} // End namespace Foam

#endif
