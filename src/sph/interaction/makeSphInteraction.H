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
#include "addToRunTimeSelectionTable.H"

#define makeSphInteraction(K, V, X, WF)                                       \
    namespace Foam                                                            \
    {                                                                         \
        typedef weaklyCompressible                                            \
        <                                                                     \
            sphKernels::K, sphViscosity::V, sphXsph::X, sphWallForce::WF      \
        > weaklyCompressible##K##V##X##WF;                                    \
                                                                              \
        defineTemplateTypeNameAndDebugWithName                                \
        (                                                                     \
            weaklyCompressible##K##V##X##WF,                                  \
            (                                                                 \
                word("weaklyCompressible<") + sphKernels::K::typeName() + ',' \
              + sphViscosity::V::typeName() + ','                             \
              + sphXsph::X::typeName() + ','                                  \
              + sphWallForce::WF::typeName() + '>'                            \
            ).c_str(),                                                        \
            0                                                                 \
        );                                                                    \
                                                                              \
        addToRunTimeSelectionTable                                            \
        (                                                                     \
            sphInteraction,                                                   \
            weaklyCompressible##K##V##X##WF,                                  \
            dictionary                                                        \
        );                                                                    \
    }

#define makeSphInteractionsXW(K, V)                                           \
    makeSphInteraction(K, V, none, none)                                      \
    makeSphInteraction(K, V, none, LennardJones)                              \
    makeSphInteraction(K, V, Monaghan, none)                                  \
    makeSphInteraction(K, V, Monaghan, LennardJones)

//- All policy combinations of one kernel
#define makeSphInteractions(K)                                                \
    makeSphInteractionsXW(K, none)                                            \
    makeSphInteractionsXW(K, laminar)                                         \
    makeSphInteractionsXW(K, artificial)                                      \
    makeSphInteractionsXW(K, laminarArtificial)

#endif
