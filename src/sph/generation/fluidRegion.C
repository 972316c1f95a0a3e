/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "fluidRegion.H"
#include "topoSetSource.H"
#include "cellSet.H"
#include "mathematicalConstants.H"

Foam::fluidRegion::fluidRegion
(
    const polyMesh& mesh,
    const word& type,
    const dictionary& dict
)
:
    name_(type),
    shape_(CELLS),
    p1_(Zero),
    p2_(Zero),
    radius_(0)
{
    if (type == "boxToCell")
    {
        shape_ = BOX;
        if (!dict.readIfPresent("boxes", boxes_))
        {
            boxes_.setSize(1);
            boxes_[0] = dict.get<boundBox>("box");
        }
        bounds_ = boundBox::invertedBox;
        for (const boundBox& bb : boxes_)
        {
            if (!bb.valid())
            {
                FatalIOErrorInFunction(dict)
                    << "Invalid box " << bb << " in " << dict.name()
                    << ": min must be below max in every direction"
                    << exit(FatalIOError);
            }
            bounds_.add(bb);
        }
    }
    else if (type == "sphereToCell")
    {
        shape_ = SPHERE;
        p1_ = dict.getCompat<point>("origin", {{"centre", -1806}});
        radius_ = dict.get<scalar>("radius");
        bounds_ = boundBox(p1_ - radius_*vector::one, p1_ + radius_*vector::one);
    }
    else if (type == "cylinderToCell")
    {
        shape_ = CYLINDER;
        p1_ = dict.get<point>("p1");
        p2_ = dict.get<point>("p2");
        radius_ = dict.get<scalar>("radius");
        bounds_ = boundBox(min(p1_, p2_) - radius_*vector::one,
                           max(p1_, p2_) + radius_*vector::one);
    }
    else
    {
        // Any other topoSetSource selects mesh cells
        autoPtr<topoSetSource> source = topoSetSource::New(type, mesh, dict);
        cellSet selected(mesh, "sphFluid_" + type, mesh.nCells()/10 + 1);
        source->applyToSet(topoSetSource::ADD, selected);
        cells_.setSize(mesh.nCells());
        cells_.set(selected.sortedToc());
        bounds_ = boundBox(mesh.points(), false);
    }

    if (shape_ != CELLS && !(radius_ > 0) && shape_ != BOX)
    {
        FatalIOErrorInFunction(dict)
            << "Invalid radius " << radius_ << " in " << dict.name()
            << nl << "    allowed range: radius > 0" << exit(FatalIOError);
    }
}


Foam::fluidRegion::fluidRegion
(
    const word& name,
    const bitSet& cells,
    const polyMesh& mesh
)
:
    name_(name),
    shape_(CELLS),
    p1_(Zero),
    p2_(Zero),
    radius_(0),
    cells_(cells),
    bounds_(mesh.points(), false)
{}


bool Foam::fluidRegion::contains(const point& p, const label celli) const
{
    switch (shape_)
    {
        case BOX:
        {
            for (const boundBox& bb : boxes_)
            {
                if (bb.contains(p)) return true;
            }
            return false;
        }
        case SPHERE:
            return magSqr(p - p1_) <= sqr(radius_);
        case CYLINDER:
        {
            const vector axis = p2_ - p1_;
            const scalar L2 = magSqr(axis);
            const scalar s = ((p - p1_) & axis)/L2;
            if (s < 0 || s > 1) return false;
            return magSqr(p - p1_ - s*axis) <= sqr(radius_);
        }
        case CELLS:
            return celli >= 0 && cells_.test(celli);
    }
    return false;
}


Foam::scalar Foam::fluidRegion::volume(const polyMesh& mesh) const
{
    switch (shape_)
    {
        case BOX:
        {
            scalar v = 0;
            for (const boundBox& bb : boxes_) v += bb.volume();
            return v;
        }
        case SPHERE:
            return 4.0/3.0*constant::mathematical::pi*pow3(radius_);
        case CYLINDER:
            return constant::mathematical::pi*sqr(radius_)*mag(p2_ - p1_);
        case CELLS:
        {
            const scalarField& V = mesh.cellVolumes();
            scalar v = 0;
            for (const label celli : cells_) v += V[celli];
            return v;
        }
    }
    return 0;
}
