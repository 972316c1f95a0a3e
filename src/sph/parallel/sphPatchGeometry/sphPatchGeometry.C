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
    //- decomposePar's undecomposed index + 1 (signed) of each local face,
    //  read once and kept on the mesh
    const labelList& faceProcAddressing(const polyMesh& mesh)
    {
        const word name("faceProcAddressing");
        if (!mesh.foundObject<labelIOList>(name))
        {
            labelIOList* addr = new labelIOList
            (
                IOobject
                (
                    name, mesh.facesInstance(), polyMesh::meshSubDir, mesh,
                    IOobject::MUST_READ, IOobject::NO_WRITE, true
                )
            );
            addr->store();
        }
        return mesh.lookupObject<labelIOList>(name);
    }

    //- The value of the undecomposed patch's first face, from the
    //  processor that holds it
    template<class Type>
    Type fromFirstFace(const polyPatch& pp, const UList<Type>& values)
    {
        if (!Pstream::parRun())
        {
            return values[0];
        }
        const labelList& addressing =
            faceProcAddressing(pp.boundaryMesh().mesh());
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
        // One processor holds the face: a sum of it and zeros is exact
        const label globalFirst = returnReduce(first, minOp<label>());
        const bool holder = local >= 0 && first == globalFirst;
        return returnReduce(holder ? values[local] : Type(Zero), sumOp<Type>());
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
