/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::functionObjects::sphCloudFunctionObject

Description
    Base of the function objects that measure an sphCloud: the cloud they
    read (keyword `cloud`, default sphCloud) and their CSV file,
    postProcessing/<name>/<startTime>/<file>, so that a restart writes
    beside, not over, the rows of the earlier run.

SourceFiles
    sphCloudFunctionObject.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_sphCloudFunctionObject_H
#define functionObjects_sphCloudFunctionObject_H

#include "fvMeshFunctionObject.H"
#include "OFstream.H"
#include "pointField.H"

namespace Foam
{

class sphCloud;

namespace functionObjects
{

class sphCloudFunctionObject
:
    public fvMeshFunctionObject
{
protected:

    word cloudName_;
    autoPtr<OFstream> file_;

    //- The registered cloud; warns and returns null when there is none
    const sphCloud* findCloud() const;

    //- Open the CSV file unless it is open; true when opened now, for
    //  the caller to write the header
    bool openCsv(const word& file);

    //- Header of a column per point: "# <prefix>_i at <point>" lines,
    //  then "t,<prefix>_0,<prefix>_1,...", then, with an extra name,
    //  "<prefix>_0_<extra>,..."
    void writePointColumns
    (
        const word& prefix,
        const pointField& points,
        const word& extra = word::null
    );

public:

    sphCloudFunctionObject
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );

    //- Reads `cloud`; derived classes call it from their read
    virtual bool read(const dictionary& dict);

    //- Most measure at write times only
    virtual bool execute();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
