/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphToMesh.H"
#include "sphCloud.H"
#include "zeroGradientFvPatchFields.H"
#include "IFstream.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sphToMesh, 0);
    addToRunTimeSelectionTable(functionObject, sphToMesh, dictionary);
}
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

template<class Type>
Foam::GeometricField<Type, Foam::fvPatchField, Foam::volMesh>&
Foam::functionObjects::sphToMesh::field
(
    const word& name,
    const dimensionSet& dims
)
{
    typedef GeometricField<Type, fvPatchField, volMesh> fieldType;
    fieldType* ptr = mesh_.getObjectPtr<fieldType>(name);
    if (!ptr)
    {
        // Written by write() after the update, not by runTime.write(),
        // which comes before the function objects of the same time
        ptr = new fieldType
        (
            IOobject
            (
                name, time_.timeName(), mesh_,
                IOobject::NO_READ, IOobject::NO_WRITE, true
            ),
            mesh_,
            dimensioned<Type>(dims, Zero),
            zeroGradientFvPatchField<Type>::typeName
        );
        ptr->store();
    }
    return *ptr;
}


void Foam::functionObjects::sphToMesh::compare(const volScalarField& alpha)
{
    if (reference_.empty()) return;

    const fileName path(reference_/time_.timeName()/referenceField_);
    if (!isFile(path)) return;

    // The header sets the stream format (ascii or binary)
    IFstream is(path);
    IOobject header(referenceField_, time_.timeName(), mesh_);
    if (!header.readHeader(is))
    {
        WarningInFunction << "Cannot read the header of " << path << endl;
        return;
    }
    const dictionary dict(is);
    const label nCells = mesh_.nCells();
    const scalarField ref("internalField", dict, nCells);

    const scalarField& V = mesh_.V();
    const scalar L1 =
        gSum(mag(alpha.primitiveField() - ref)*V)/gSum(V);

    Info<< type() << ' ' << name() << ": L1(" << alpha.name() << " - "
        << referenceField_ << ") = " << L1 << " at t = " << time_.timeName()
        << " (reference " << reference_ << ')' << endl;

    if (Pstream::master())
    {
        if (openCsv("L1.csv"))
        {
            file_() << "t,L1" << nl;
        }
        file_() << time_.value() << ',' << L1 << endl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::sphToMesh::sphToMesh
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    sphCloudFunctionObject(name, runTime, dict)
{
    read(dict);

    // The solver's time loop calls write() from the first step on: the
    // start time (the initial column) is done here
    if (mesh_.foundObject<sphCloud>(cloudName_))
    {
        write();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::sphToMesh::read(const dictionary& dict)
{
    sphCloudFunctionObject::read(dict);
    interp_ = sphMeshInterpolation::New(dict);
    referenceField_ = dict.getOrDefault<word>("referenceField", "alpha.water");

    reference_ = dict.getOrDefault<fileName>("reference", fileName::null);
    if (!reference_.empty())
    {
        reference_.expand();
        if (!reference_.isAbsolute())
        {
            reference_ = time_.globalPath()/reference_;
        }
        reference_.clean();
        if (!isDir(reference_))
        {
            WarningInFunction
                << "reference " << reference_ << " in " << dict.name()
                << " is not a directory: no L1 difference" << endl;
        }
    }
    return true;
}



bool Foam::functionObjects::sphToMesh::write()
{
    const sphCloud* cloudPtr = findCloud();
    if (!cloudPtr) return false;
    // In parallel the processor needs the particles about its cells, not
    // only about its own particles: once, at a write (the neighbour lists
    // are rebuilt after it anyway, so the run sums as before)
    const_cast<sphCloud&>(*cloudPtr).requireMeshHalo();
    const sphParticles& P = cloudPtr->particles();

    interp_->update(mesh_.C(), P, cloudPtr->kernel(), mesh_.solutionD());

    volScalarField& alpha = field<scalar>("alpha.sph", dimless);
    volVectorField& U = field<vector>("U.sph", dimVelocity);
    volScalarField& p = field<scalar>("p.sph", dimPressure);

    alpha.primitiveFieldRef() = interp_->alpha();
    U.primitiveFieldRef() = interp_->interpolate(P.U);
    p.primitiveFieldRef() = interp_->interpolate(P.p);
    alpha.correctBoundaryConditions();
    U.correctBoundaryConditions();
    p.correctBoundaryConditions();

    alpha.write();
    U.write();
    p.write();

    if (interp_->nFallback())
    {
        Info<< type() << ' ' << name() << ": " << interp_->nFallback()
            << " cells fell back to Shepard" << endl;
    }

    compare(alpha);
    return true;
}
