/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphPatchGeometry.H"
#include "polyMesh.H"
#include "labelIOList.H"
#include "SubField.H"
#include "PstreamReduceOps.H"

namespace
{
    using namespace Foam;

    //- The value of the undecomposed patch's first face, from the
    //  processor that holds it
    template<class Type>
    Type fromFirstFace(const polyPatch& pp, const UList<Type>& values)
    {
        if (!Pstream::parRun())
        {
            return values[0];
        }
        const polyMesh& mesh = pp.boundaryMesh().mesh();
        const labelIOList addressing
        (
            IOobject
            (
                "faceProcAddressing", mesh.facesInstance(),
                polyMesh::meshSubDir, mesh,
                IOobject::MUST_READ, IOobject::NO_WRITE, false
            )
        );
        // Undecomposed face index of each local face: |addressing| - 1
        label first = labelMax, local = -1;
        forAll(pp, k)
        {
            const label global = mag(addressing[pp.start() + k]) - 1;
            if (global < first)
            {
                first = global;
                local = k;
            }
        }
        const label globalFirst = returnReduce(first, minOp<label>());
        Type v = (first == globalFirst && local >= 0) ? values[local] : Zero;
        // One processor holds the face: a sum of it and zeros is exact
        const label holders =
            returnReduce(label(first == globalFirst && local >= 0), sumOp<label>());
        reduce(v, sumOp<Type>());
        return holders > 0 ? v/holders : v;
    }
}


Foam::point Foam::sphPatchGeometry::firstFaceCentre(const polyPatch& pp)
{
    return fromFirstFace(pp, pp.faceCentres());
}


Foam::vector Foam::sphPatchGeometry::firstFaceArea(const polyPatch& pp)
{
    return fromFirstFace(pp, pp.faceAreas());
}
