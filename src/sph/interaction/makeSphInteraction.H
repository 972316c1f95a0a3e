/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    makeSphInteraction(kernel, viscosity, XSPH, wallForce, densityDiffusion)
    compiles and registers one weaklyCompressible combination, in the
    manner of makeThermo.H. The combinations compiled are listed, one line
    each, in combinations/ (one .C per kernel): the one list there is.

\*---------------------------------------------------------------------------*/

#ifndef makeSphInteraction_H
#define makeSphInteraction_H

#include "weaklyCompressible.H"
#include "addToRunTimeSelectionTable.H"

#define makeSphInteraction(K, V, X, WF, DD)                                       \
    namespace Foam                                                            \
    {                                                                         \
        typedef weaklyCompressible                                            \
        <                                                                     \
            sphKernels::K, sphViscosityModels::V, sphXsphModels::X, sphWallForceModels::WF,     \
            sphDensityDiffusionModels::DD                                           \
        > weaklyCompressible##K##V##X##WF##DD;                                \
                                                                              \
        defineTemplateTypeNameAndDebugWithName                                \
        (                                                                     \
            weaklyCompressible##K##V##X##WF##DD,                                  \
            (                                                                 \
                word("weaklyCompressible<") + sphKernels::K::typeName() + ',' \
              + sphViscosityModels::V::typeName() + ','                             \
              + sphXsphModels::X::typeName() + ','                                  \
              + sphWallForceModels::WF::typeName() + ','                            \
              + sphDensityDiffusionModels::DD::typeName() + '>'                     \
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

#endif
