/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "sphCloudFunctionObject.H"
#include "sphCloud.H"
#include "OSspecific.H"


Foam::functionObjects::sphCloudFunctionObject::sphCloudFunctionObject
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict)
{}


const Foam::sphCloud*
Foam::functionObjects::sphCloudFunctionObject::findCloud() const
{
    const sphCloud* c = mesh_.findObject<sphCloud>(cloudName_);
    if (!c)
    {
        WarningInFunction
            << "No sphCloud " << cloudName_ << " registered" << endl;
    }
    return c;
}


bool Foam::functionObjects::sphCloudFunctionObject::openCsv(const word& file)
{
    if (file_.valid()) return false;

    const fileName dir
    (
        time_.globalPath()/"postProcessing"/name()
       /time_.timeName(time_.startTime().value())
    );
    // The master writes; the others' rows, the same figures, go nowhere
    if (Pstream::master())
    {
        mkDir(dir);
        file_.reset(new OFstream(dir/file));
    }
    else
    {
        file_.reset(new OFstream("/dev/null"));
    }
    file_().precision(8);
    return true;
}


void Foam::functionObjects::sphCloudFunctionObject::writePointColumns
(
    const word& prefix,
    const pointField& points,
    const word& extra
)
{
    forAll(points, i)
    {
        file_() << "# " << prefix << '_' << i << " at " << points[i] << nl;
    }
    file_() << 't';
    forAll(points, i)
    {
        file_() << ',' << prefix << '_' << i;
    }
    if (!extra.empty())
    {
        forAll(points, i)
        {
            file_() << ',' << prefix << '_' << i << '_' << extra;
        }
    }
    file_() << nl;
}


bool Foam::functionObjects::sphCloudFunctionObject::read
(
    const dictionary& dict
)
{
    fvMeshFunctionObject::read(dict);
    cloudName_ = dict.getOrDefault<word>("cloud", "sphCloud");
    return true;
}


bool Foam::functionObjects::sphCloudFunctionObject::execute()
{
    return true;
}
