/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    Macros that compile and register weaklyCompressible combinations,
    in the manner of makeThermo.H.

\*---------------------------------------------------------------------------*/

#ifndef makeSphInteraction_H
#define makeSphInteraction_H

#include "weaklyCompressible.H"
#include "viscosityPolicies.H"
#include "xsphPolicies.H"
#include "wallForcePolicies.H"
#include "densityDiffusionPolicies.H"
#include "addToRunTimeSelectionTable.H"

#define makeSphInteraction(K, V, X, WF, DD)                                       \
    namespace Foam                                                            \
    {                                                                         \
        typedef weaklyCompressible                                            \
        <                                                                     \
            sphKernels::K, sphViscosity::V, sphXsph::X, sphWallForce::WF,     \
            sphDensityDiffusion::DD                                           \
        > weaklyCompressible##K##V##X##WF##DD;                                \
                                                                              \
        defineTemplateTypeNameAndDebugWithName                                \
        (                                                                     \
            weaklyCompressible##K##V##X##WF##DD,                                  \
            (                                                                 \
                word("weaklyCompressible<") + sphKernels::K::typeName() + ',' \
              + sphViscosity::V::typeName() + ','                             \
              + sphXsph::X::typeName() + ','                                  \
              + sphWallForce::WF::typeName() + ','                            \
              + sphDensityDiffusion::DD::typeName() + '>'                     \
            ).c_str(),                                                        \
            0                                                                 \
        );                                                                    \
                                                                              \
        addToRunTimeSelectionTable                                            \
        (                                                                     \
            sphInteraction,                                                   \
            weaklyCompressible##K##V##X##WF##DD,                                  \
            dictionary                                                        \
        );                                                                    \
    }

#define makeSphInteractionsXW(K, V, DD)                                       \
    makeSphInteraction(K, V, none, none, DD)                                  \
    makeSphInteraction(K, V, none, LennardJones, DD)                          \
    makeSphInteraction(K, V, Monaghan, none, DD)                              \
    makeSphInteraction(K, V, Monaghan, LennardJones, DD)

//- All policy combinations of one kernel and density diffusion
#define makeSphInteractions(K, DD)                                            \
    makeSphInteractionsXW(K, none, DD)                                        \
    makeSphInteractionsXW(K, laminar, DD)                                     \
    makeSphInteractionsXW(K, artificial, DD)                                  \
    makeSphInteractionsXW(K, laminarArtificial, DD)

#endif
