/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "damBreakGauges.H"
#include "sphCloud.H"
#include "sphCheck.H"
#include "sphSampling.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "uniformDimensionedFields.H"
#include "ListListOps.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(damBreakGauges, 0);
    addToRunTimeSelectionTable(functionObject, damBreakGauges, dictionary);
}
}


Foam::functionObjects::damBreakGauges::damBreakGauges
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    sphCloudFunctionObject(name, runTime, dict)
{
    read(dict);
}


bool Foam::functionObjects::damBreakGauges::read(const dictionary& dict)
{
    sphCloudFunctionObject::read(dict);
    a_ = sphCheck::positive<scalar>(dict, "a");
    wall_ = dict.getOrDefault<scalar>("wall", 0);
    floor_ = dict.getOrDefault<scalar>("floor", 0);
    band_ = sphCheck::positive<scalar>(dict, "band", 2);
    fieldName_ = dict.getOrDefault<word>("field", word::null);
    return true;
}



bool Foam::functionObjects::damBreakGauges::fromCloud
(
    scalar& front,
    scalar& top,
    scalar& frontHighest,
    scalar& topHighest
) const
{
    const sphCloud* cloudPtr = findCloud();
    if (!cloudPtr) return false;
    const sphParticles& P = cloudPtr->particles();
    const scalar dx = cloudPtr->parameters().dx;
    const scalar band = band_*dx;

    frontHighest = wall_;
    topHighest = floor_;
    for (label i = 0; i < P.nOwned(); ++i)
    {
        if (P.kind[i] != sphParticles::FLUID) continue;
        const point& x = P.x[i];
        if (x.y() - floor_ < band) frontHighest = max(frontHighest, x.x() + 0.5*dx);
        if (x.x() - wall_ < band) topHighest = max(topHighest, x.y() + 0.5*dx);
    }

    // Along the floor and up the wall, to the far side of the mesh; the
    // highest of each processor and the wet fractions in one batch: one
    // reduction for the row
    const boundBox bb(mesh_.bounds());
    sphSampling sampling(*cloudPtr);
    const point corner(wall_, floor_, bb.centre().z());
    const vector ex(1, 0, 0), ey(0, 1, 0);
    const scalar ds = 0.25*dx;
    const sphSampling::line floorLine
    {
        corner, ex, bb.max().x() - wall_, ds, ey, band
    };
    const sphSampling::line wallLine
    {
        corner, ey, bb.max().y() - floor_, ds, ex, band
    };
    const label frontOf = sampling.perProcessor(frontHighest);
    const label topOf = sampling.perProcessor(topHighest);
    const label floorFirst = sampling.wetFraction(floorLine);
    const label wallFirst = sampling.wetFraction(wallLine);
    sampling.share();

    const UList<scalar>& v = sampling.values();
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        frontHighest = max(frontHighest, v[frontOf + proci]);
        topHighest = max(topHighest, v[topOf + proci]);
    }
    front = wall_ + sampling.level(floorLine, floorFirst);
    top = floor_ + sampling.level(wallLine, wallFirst);
    return true;
}


Foam::scalar Foam::functionObjects::damBreakGauges::crossing
(
    List<vector>& row,
    const scalar start
)
{
    // Gathered from all processors: order by position along the row
    Foam::sort
    (
        row,
        [](const vector& a, const vector& b) { return a.x() < b.x(); }
    );

    label k = -1;
    forAll(row, i)
    {
        if (row[i].y() >= 0.5) k = i;
    }
    if (k < 0) return start;

    const scalar sk = row[k].x(), ak = row[k].y();
    if (k == row.size() - 1)
    {
        // Wet to the end: the outer face of the last cell
        const scalar prev = k > 0 ? row[k - 1].x() : start;
        return sk + 0.5*(sk - prev);
    }
    const scalar s1 = row[k + 1].x(), a1 = row[k + 1].y();
    return sk + (ak - 0.5)/max(ak - a1, SMALL)*(s1 - sk);
}


bool Foam::functionObjects::damBreakGauges::fromField
(
    scalar& front,
    scalar& top
) const
{
    // Registered by the solver or sphToMesh; read it in postProcess
    tmp<volScalarField> talpha;
    if (mesh_.foundObject<volScalarField>(fieldName_))
    {
        talpha.cref(mesh_.lookupObject<volScalarField>(fieldName_));
    }
    else
    {
        IOobject io
        (
            fieldName_, time_.timeName(), mesh_,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        );
        if (!io.typeHeaderOk<volScalarField>(false))
        {
            WarningInFunction
                << "No field " << fieldName_ << " registered or in "
                << time_.timeName() << endl;
            return false;
        }
        talpha = tmp<volScalarField>::New(io, mesh_);
    }
    const scalarField& alpha = talpha().primitiveField();
    const volVectorField& C = mesh_.C();

    // Centres of the first cell layer: below 1.5 x the lowest centre
    scalar dyMin = GREAT, dxMin = GREAT;
    forAll(alpha, i)
    {
        dyMin = min(dyMin, C[i].y() - floor_);
        dxMin = min(dxMin, C[i].x() - wall_);
    }
    reduce(dyMin, minOp<scalar>());
    reduce(dxMin, minOp<scalar>());

    // (position along the row, alpha, 0) of each cell of the row/column
    typedef List<vector> rowType;
    List<rowType> rows(Pstream::nProcs()), cols(Pstream::nProcs());
    DynamicList<vector> row, col;
    forAll(alpha, i)
    {
        const point& c = C[i];
        if (c.y() - floor_ < 1.5*dyMin) row.append(vector(c.x(), alpha[i], 0));
        if (c.x() - wall_ < 1.5*dxMin) col.append(vector(c.y(), alpha[i], 0));
    }
    rows[Pstream::myProcNo()] = row;
    cols[Pstream::myProcNo()] = col;
    Pstream::gatherList(rows);
    Pstream::gatherList(cols);

    rowType allRow(ListListOps::combine<rowType>(rows, accessOp<rowType>()));
    rowType allCol(ListListOps::combine<rowType>(cols, accessOp<rowType>()));
    front = crossing(allRow, wall_);
    top = crossing(allCol, floor_);
    return true;
}


Foam::scalar Foam::functionObjects::damBreakGauges::magG() const
{
    const sphCloud* cloudPtr = mesh_.findObject<sphCloud>(cloudName_);
    if (cloudPtr)
    {
        return mag(cloudPtr->parameters().g);
    }
    if (mesh_.foundObject<uniformDimensionedVectorField>("g"))
    {
        return mag
        (
            mesh_.lookupObject<uniformDimensionedVectorField>("g").value()
        );
    }
    const uniformDimensionedVectorField g
    (
        IOobject
        (
            "g", time_.constant(), mesh_,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    );
    return mag(g.value());
}


bool Foam::functionObjects::damBreakGauges::write()
{
    scalar front = wall_, top = floor_;
    scalar frontHighest = wall_, topHighest = floor_;
    const bool cloud = fieldName_.empty();
    const bool ok =
        cloud
      ? fromCloud(front, top, frontHighest, topHighest)
      : fromField(front, top);
    if (!ok)
    {
        return false;
    }
    const scalar t = time_.value();
    const scalar T = t*Foam::sqrt(2*magG()/a_);
    if (!Pstream::master())
    {
        return true;
    }

    if (openCsv("damBreak.csv"))
    {
        file_() << "t,T,Z_a,H_2a" << (cloud ? ",Z_a_highest,H_2a_highest" : "")
            << nl;
    }

    file_() << t << ',' << T << ',' << (front - wall_)/a_ << ','
            << (top - floor_)/(2*a_);
    if (cloud)
    {
        file_() << ',' << (frontHighest - wall_)/a_ << ','
            << (topHighest - floor_)/(2*a_);
    }
    file_() << endl;
    return true;
}
