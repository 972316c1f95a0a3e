/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    makeSphInteraction(formulation, kernel, viscosity, XSPH, wallForce,
    densityDiffusion) compiles and registers one combination, in the manner
    of makeThermo.H: the formulation (weaklyCompressible or Riemann) is the
    class template, the others its policies. The combinations compiled are
    listed, one line each, in combinations/ (one .C per kernel and
    formulation): the one list there is.

\*---------------------------------------------------------------------------*/

#ifndef makeSphInteraction_H
#define makeSphInteraction_H

#include "weaklyCompressible.H"
#include "Riemann.H"
#include "addToRunTimeSelectionTable.H"

#define makeSphInteraction(F, K, V, X, WF, DD)                                \
    namespace Foam                                                            \
    {                                                                         \
        typedef F                                                             \
        <                                                                     \
            sphKernels::K, sphViscosityModels::V, sphXsphModels::X,           \
            sphWallForceModels::WF, sphDensityDiffusionModels::DD             \
        > F##K##V##X##WF##DD;                                                 \
                                                                              \
        defineTemplateTypeNameAndDebugWithName                                \
        (                                                                     \
            F##K##V##X##WF##DD,                                               \
            (                                                                 \
                word(#F "<") + sphKernels::K::typeName() + ','                \
              + sphViscosityModels::V::typeName() + ','                       \
              + sphXsphModels::X::typeName() + ','                            \
              + sphWallForceModels::WF::typeName() + ','                      \
              + sphDensityDiffusionModels::DD::typeName() + '>'               \
            ).c_str(),                                                        \
            0                                                                 \
        );                                                                    \
                                                                              \
        addToRunTimeSelectionTable                                            \
        (                                                                     \
            sphInteraction,                                                   \
            F##K##V##X##WF##DD,                                               \
            dictionary                                                        \
        );                                                                    \
    }

#endif
