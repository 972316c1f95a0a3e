/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    makeSphInteraction(formulation, kernel, viscosity, XSPH, wallForce,
    densityDiffusion) compiles and registers one combination, in the manner
    of makeThermo.H: pairSweep with the formulation's flux policy
    (sphFormulations::weaklyCompressible = monaghanFlux, Riemann =
    acousticRiemannFlux) and the other models as its policies, under the
    name formulation<kernel,viscosity,XSPH,wallForce,densityDiffusion>.
    The combinations compiled are listed, one line each, in combinations/
    (one .C per kernel, delta-SPH and formulation): the one list there is.

    A new formulation is a flux policy in formulation/<name>/ (see
    monaghanFlux.H), its typedef sphFormulations::<name>, its include
    below and its lines in combinations/.

\*---------------------------------------------------------------------------*/

#ifndef makeSphInteraction_H
#define makeSphInteraction_H

#include "pairSweep.H"
#include "monaghanFlux.H"
#include "correctedMonaghanFlux.H"
#include "acousticRiemannFlux.H"
#include "addToRunTimeSelectionTable.H"

#define makeSphInteraction(F, K, V, X, WF, DD)                                \
    namespace Foam                                                            \
    {                                                                         \
        typedef pairSweep                                                     \
        <                                                                     \
            sphFormulations::F,                                               \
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
