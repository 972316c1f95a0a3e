/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    The list of run-time selectable kernels.

\*---------------------------------------------------------------------------*/

#include "sphKernel.H"
#include "addToRunTimeSelectionTable.H"
#include "cubicSpline.H"
#include "wendlandC2.H"
#include "quinticSpline.H"

template<class Shape>
Foam::kernelModel<Shape>::kernelModel(const scalar h, const label nDim)
:
    sphKernel(h, nDim),
    eval_(h, nDim)
{}

#define makeSphKernel(Shape)                                                  \
    namespace Foam                                                            \
    {                                                                         \
        typedef kernelModel<sphKernels::Shape> Shape##Kernel;                 \
        defineTemplateTypeNameAndDebugWithName                                \
        (                                                                     \
            Shape##Kernel, sphKernels::Shape::typeName(), 0                   \
        );                                                                    \
        addToRunTimeSelectionTable(sphKernel, Shape##Kernel, dimension);      \
    }

makeSphKernel(cubicSpline)
makeSphKernel(wendlandC2)
makeSphKernel(quinticSpline)
