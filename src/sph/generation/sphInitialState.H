/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphInitialState

Description
    The start-time state of an sphCloud (the InjectionModel counterpart):
    the cloud of the start time read back, or, in a case that has never
    written one, the particles generated from the mesh patches and the
    fluid regions (after the memory guard) at unit density, then scaled to
    the equation of state's rho0 and given the hydrostatic density.

    In a parallel run every processor reads its own cloud
    (processorN/<time>/lagrangian/<cloud>), or, where none has one, the
    master reads the undecomposed case's cloud of the start time or
    generates it on the undecomposed mesh: the wall layers are made from
    whole patches and the hydrostatic start needs whole columns. The
    sphDecomposition then sends every particle to its owner
    (sphInitialStateParallel.C).

    The steps are called in the cloud's order, which is load-bearing: the
    particles give the fluid height, which gives the equation of state
    (rho0, c0), which gives the masses; the wall motion places the moving
    walls before the hydrostatic start.

SourceFiles
    sphInitialState.C
    sphInitialStateParallel.C

\*---------------------------------------------------------------------------*/

#ifndef sphInitialState_H
#define sphInitialState_H

#include "fvMesh.H"
#include "equationOfState.H"

namespace Foam
{

class sphCloud;

class sphInitialState
{
    //- The cloud whose particles, fluid height and step index are set
    sphCloud& cloud_;

    //- Read back (a restart), not generated
    bool restart_;

    // Private Member Functions

        //- Generate the particles on mesh (the undecomposed one in a
        //  parallel run), after the memory guard
        void generate(const fvMesh& mesh);

        //- Parallel start: each processor reads its cloud, or the master
        //  reads the undecomposed case's cloud or generates it, to be
        //  distributed. True for a restart.
        bool readOrGenerateParallel();

public:

    //- Nothing read or generated yet
    explicit sphInitialState(sphCloud& cloud);

    // Steps, in this order

        //- Read the start time's cloud, or generate the particles;
        //  fatal when the cloud of the start time is incomplete or holds
        //  no fluid. Returns whether it was read (a restart).
        bool readOrGenerate();

        //- The initial fluid height (kept across restarts)
        void setFluidHeight();

        //- Generated at unit density: mass = rho0 x volume, and rho0 where
        //  the hydrostatic start leaves the density (walls above the water)
        void scaleToDensity();

        //- Generated: the hydrostatic density under gravity g
        void hydrostatic(const vector& g, const equationOfState& eos);
};

} // End namespace Foam

#endif

// ************************************************************************* //
