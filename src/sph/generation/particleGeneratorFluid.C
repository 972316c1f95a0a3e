/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Description
    Fluid sources: setFields-style regions (system/setFieldsDict or an inline
    list, fluid below alpha 0.5 skipped) or the cells where 0/alpha.water >
    0.5, filled with a lattice at spacing dx.

\*---------------------------------------------------------------------------*/

#include "particleGenerator.H"
#include "sphGenerationTools.H"
#include "sphCheck.H"
#include "volFields.H"
#include "IOdictionary.H"

using Foam::sphGeneration::pointHash;
using Foam::sphGeneration::perpendicular;


Foam::PtrList<Foam::fluidRegion> Foam::particleGenerator::readRegions
(
    const dictionary& fluidDict
) const
{
    const word source
    (
        sphCheck::oneOf
        (
            fluidDict, "source", {"setFieldsDict", "regions", "alpha"},
            "setFieldsDict"
        )
    );

    PtrList<fluidRegion> regions;

    if (source == "alpha")
    {
        const word fieldName(fluidDict.getOrDefault<word>("field", "alpha.water"));
        IOobject io
        (
            fieldName, mesh_.time().timeName(), mesh_,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        );
        if (!io.typeHeaderOk<volScalarField>(true))
        {
            FatalIOErrorInFunction(fluidDict)
                << "fluid source alpha: cannot read " << io.objectPath()
                << " (keyword 'field' " << fieldName << ')'
                << exit(FatalIOError);
        }
        const volScalarField alpha(io, mesh_);
        bitSet cells(mesh_.nCells());
        forAll(alpha, celli)
        {
            if (alpha[celli] > 0.5) cells.set(celli);
        }
        regions.append(new fluidRegion(fieldName + " > 0.5", cells, mesh_));
        return regions;
    }

    autoPtr<IOdictionary> setFieldsPtr;
    const dictionary* regionsDict = &fluidDict;
    if (source == "setFieldsDict")
    {
        const word dictName(fluidDict.getOrDefault<word>("dict", "setFieldsDict"));
        IOobject io
        (
            dictName, mesh_.time().system(), mesh_,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        );
        if (!io.typeHeaderOk<IOdictionary>(false))
        {
            FatalIOErrorInFunction(fluidDict)
                << "fluid source setFieldsDict: cannot read "
                << io.objectPath() << " (keyword 'dict' " << dictName << ')'
                << nl << "    allowed sources: (setFieldsDict regions alpha)"
                << exit(FatalIOError);
        }
        setFieldsPtr.reset(new IOdictionary(io));
        regionsDict = setFieldsPtr.get();
    }

    PtrList<entry> entries(regionsDict->lookup("regions"));
    for (const entry& e : entries)
    {
        if (!e.isDict()) continue;
        const dictionary& rd = e.dict();

        // Regions that set a phase fraction below 0.5 are not fluid
        bool isFluid = true;
        if (rd.found("fieldValues"))
        {
            ITstream& is = rd.lookup("fieldValues");
            token tok;
            while (is.read(tok).good())
            {
                if (tok.isWord() && tok.wordToken().starts_with("alpha"))
                {
                    token v(is);
                    isFluid = v.isNumber() && v.number() >= 0.5;
                }
            }
        }
        if (isFluid)
        {
            regions.append(new fluidRegion(mesh_, e.keyword(), rd));
        }
    }

    if (regions.empty())
    {
        FatalIOErrorInFunction(*regionsDict)
            << "No fluid region in " << regionsDict->name()
            << ": 'regions' needs at least one entry such as" << nl
            << "    boxToCell { box (xmin ymin zmin) (xmax ymax zmax); }"
            << exit(FatalIOError);
    }
    return regions;
}


Foam::label Foam::particleGenerator::fluid
(
    const dictionary& fluidDict,
    const scalar rho0,
    sphParticles& particles
) const
{
    const PtrList<fluidRegion> regions(readRegions(fluidDict));
    const scalar m = mass(rho0);
    pointHash placed(dx_, 0.5*dx_);
    const label n0 = particles.size();

    for (const fluidRegion& region : regions)
    {
        const boundBox& rb = region.bounds();
        boundBox bb(max(rb.min(), meshBounds_.min()), min(rb.max(), meshBounds_.max()));

        if (empty_.dir() >= 0 && region.shape() != fluidRegion::CELLS)
        {
            const label e = empty_.dir();
            if (region.shape() == fluidRegion::SPHERE)
            {
                FatalIOErrorInFunction(fluidDict)
                    << "Fluid region " << region.name() << " is a 3D shape but"
                    << " the mesh is 2D (empty direction " << e << ")" << nl
                    << "    use boxToCell or cylinderToCell with its axis"
                    << " along the empty direction" << exit(FatalIOError);
            }
            const scalar tol = 1e-9*mag(meshBounds_.span());
            if
            (
                rb.min()[e] > meshBounds_.min()[e] + tol
             || rb.max()[e] < meshBounds_.max()[e] - tol
            )
            {
                FatalIOErrorInFunction(fluidDict)
                    << "Fluid region " << region.name() << " with bounds " << rb
                    << " does not span the empty direction " << e
                    << " of the 2D mesh (" << meshBounds_.min()[e] << " to "
                    << meshBounds_.max()[e] << "): a 3D region in a 2D case"
                    << nl << "    allowed: min <= " << meshBounds_.min()[e]
                    << " and max >= " << meshBounds_.max()[e]
                    << " in that direction" << exit(FatalIOError);
            }
        }

        if (!bb.valid())
        {
            FatalIOErrorInFunction(fluidDict)
                << "Fluid region " << region.name() << " with bounds " << rb
                << " lies outside the mesh, whose bounds are " << meshBounds_
                << exit(FatalIOError);
        }

        Vector<label> n(1, 1, 1);
        for (direction d = 0; d < 3; ++d)
        {
            if (label(d) != empty_.dir())
            {
                n[d] = label(bb.span()[d]/dx_ + 1e-6);
            }
        }

        label added = 0;
        for (label k = 0; k < n.z(); ++k)
        for (label j = 0; j < n.y(); ++j)
        for (label i = 0; i < n.x(); ++i)
        {
            point p = bb.min() + dx_*vector(i + 0.5, j + 0.5, k + 0.5);
            p = empty_.onPlane(p);

            const label celli = findCell(p);
            if (celli < 0 || !region.contains(p, celli) || placed.near(p))
            {
                continue;
            }
            placed.insert(p);
            particles.append(p, Zero, rho0, m, sphParticles::FLUID, -1);
            ++added;
        }

        if (added == 0)
        {
            FatalIOErrorInFunction(fluidDict)
                << "Fluid region " << region.name() << " with bounds " << rb
                << " holds no particle inside the mesh (bounds "
                << meshBounds_ << ") at particleSpacing " << dx_
                << exit(FatalIOError);
        }
        Info<< "    fluid region " << region.name() << ": " << added
            << " particles" << endl;
    }

    return particles.size() - n0;
}
