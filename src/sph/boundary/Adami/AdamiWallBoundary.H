/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphWallBoundaries::Adami

Description
    The generalized wall boundary of Adami, Hu & Adams (2012), J. Comput.
    Phys. 231, 7057, eqs. 22-28. For each wall particle w, over its fluid
    neighbours f (r_wf = x_w - x_f):

        p_w   = [ sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf ] / sum_f W_wf
        rho_w = rho(p_w)                      (inverse equation of state)
        u~_w  = sum_f u_f W_wf / sum_f W_wf

    where a_w is the wall's prescribed acceleration (a piston), so that a
    wall pushing the water carries the pressure gradient that accelerates
    it. The velocity the wall presents to the fluid's viscous term mirrors
    the fluid's about the wall velocity u_w:

        noSlip    u_ghost = 2 u_w - u~_w
        freeSlip  u_ghost = u~_w + 2 ((u_w - u~_w) . n) n    (normal only)

    with n the wall patch's normal. u_ghost serves the viscous term only:
    the continuity and pressure terms of both formulations, and the
    Riemann states, take the prescribed u_w (pairSweep.H says why).

    Wall particles with no fluid in their support get p = 0, rho0 and u_w.
    clipNegativePressure keeps p_w >= 0, so that a wall never pulls water
    (a free surface that touches a wall would otherwise stick to it);
    unclipped, p_w is bounded below by p(rho0/2) so rho(p) stays defined.

    The pass costs one sweep over the wall particles' neighbours: the same
    as the dynamic model's wall continuity, which this model skips.

Usage
    \verbatim
        wallBoundary    Adami;
        AdamiCoeffs
        {
            slip                 noSlip;  // noSlip | freeSlip
            clipNegativePressure yes;
        }
    \endverbatim

    Where the entries comprise (in constant/sphProperties):
    \table
        Property                         | Description          | Required | Default value
        AdamiCoeffs/slip                 | noSlip or freeSlip   | no       | noSlip
        AdamiCoeffs/clipNegativePressure | p_w >= 0             | no       | yes
    \endtable

SourceFiles
    AdamiWallBoundary.C

\*---------------------------------------------------------------------------*/

#ifndef sphWallBoundaries_Adami_H
#define sphWallBoundaries_Adami_H

#include "wallBoundary.H"

namespace Foam
{
namespace sphWallBoundaries
{

class Adami
:
    public wallBoundary
{
    const sphKernel& kernel_;

    bool noSlip_;
    bool clip_;

    //- Unit normal of each mesh patch (planar wall patches)
    List<vector> normal_;

    //- Velocity each wall particle presents to the viscous term
    vectorField ghostU_;

public:

    TypeName("Adami");

    Adami
    (
        const dictionary& dict,
        const fvMesh& mesh,
        const sphParameters& params,
        const sphKernel& kernel
    );

    virtual bool evolvesWallDensity() const { return false; }

    virtual void correct
    (
        sphParticles& P,
        const neighbourList& nbrs,
        const equationOfState& eos,
        const vector& g,
        const wallMotion* motion,
        const scalar t
    );

    virtual const UList<vector>& velocity(const sphParticles&) const
    {
        return ghostU_;
    }

    //- Nothing: the wall state is set by the wall pass
    virtual void constrain(sphParticles&) const {}
};

} // End namespace sphWallBoundaries
} // End namespace Foam

#endif
