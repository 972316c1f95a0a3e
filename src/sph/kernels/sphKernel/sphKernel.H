/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::sphKernel

Description
    Run-time selectable SPH smoothing kernel. Used where a virtual call per
    evaluation is acceptable (initialisation, interpolation, tests); the pair
    loops use the same shapes through kernelEvaluator at compile time.

Usage
    In constant/sphProperties:
    \verbatim
        kernel          cubicSpline;    // cubicSpline | wendlandC2 | quinticSpline
        smoothingRatio  1.3;            // h = smoothingRatio * particleSpacing
    \endverbatim

SourceFiles
    sphKernel.C
    sphKernelNew.C
    sphKernels.C

\*---------------------------------------------------------------------------*/

#ifndef sphKernel_H
#define sphKernel_H

#include "runTimeSelectionTables.H"
#include "typeInfo.H"
#include "vector.H"
#include "autoPtr.H"
#include "kernelEvaluator.H"

namespace Foam
{

class sphKernel
{
protected:

    const scalar h_;
    const label nDim_;

public:

    TypeName("sphKernel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        sphKernel,
        dimension,
        (const scalar h, const label nDim),
        (h, nDim)
    );

    sphKernel(const scalar h, const label nDim);

    //- Select by name; a FatalIOError names dict, keyword and the choices
    static autoPtr<sphKernel> New
    (
        const word& kernelType,
        const scalar h,
        const label nDim,
        const dictionary& dict
    );

    virtual ~sphKernel() = default;

    scalar h() const { return h_; }
    label nDim() const { return nDim_; }

    //- Support radius
    virtual scalar radius() const = 0;

    virtual scalar W(const scalar r) const = 0;

    virtual scalar dWdr(const scalar r) const = 0;

    //- grad_a W(x_a - x_b) for rab = x_a - x_b
    virtual vector gradW(const vector& rab) const = 0;
};


//- The run-time selectable wrapper of a kernel shape
template<class Shape>
class kernelModel
:
    public sphKernel
{
    kernelEvaluator<Shape> eval_;

public:

    TypeName(Shape::typeName());

    kernelModel(const scalar h, const label nDim);

    virtual scalar radius() const { return eval_.radius(); }
    virtual scalar W(const scalar r) const { return eval_.W(r); }
    virtual scalar dWdr(const scalar r) const { return eval_.dWdr(r); }
    virtual vector gradW(const vector& rab) const { return eval_.gradW(rab); }
};

} // End namespace Foam

#endif
