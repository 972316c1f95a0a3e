/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::functionObjects::damBreakGauges

Description
    Dam-break observables of an sphCloud at every write, in the
    non-dimensional form of Martin & Moyce (1952):

        T    = t sqrt(2 g / a)
        Z/a  = (furthest fluid particle along the floor - wall)/a, measured
               over particles within `band` of the floor, plus dx/2 (a
               particle stands for a cell of width dx)
        H/2a = (highest fluid particle within `band` of the wall - floor)/(2a),
               plus dx/2

    Written to postProcessing/<name>/<startTime>/damBreak.csv with columns
    t, T, Z_a, H_2a.

Usage
    In system/controlDict:
    \verbatim
        functions
        {
            damBreak
            {
                type        damBreakGauges;
                libs        (sph);
                writeControl writeTime;    // default: every time step
                cloud       sphCloud;
                a           0.146;     // column width
                wall        0;         // x of the wall behind the column
                floor       0;         // y of the floor
                band        2;         // in particle spacings, default 2
            }
        }
    \endverbatim

SourceFiles
    damBreakGauges.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_damBreakGauges_H
#define functionObjects_damBreakGauges_H

#include "fvMeshFunctionObject.H"
#include "OFstream.H"

namespace Foam
{
namespace functionObjects
{

class damBreakGauges
:
    public fvMeshFunctionObject
{
    word cloudName_;
    scalar a_;
    scalar wall_;
    scalar floor_;
    scalar band_;
    autoPtr<OFstream> file_;

public:

    TypeName("damBreakGauges");

    damBreakGauges(const word& name, const Time& runTime, const dictionary& dict);

    virtual bool read(const dictionary& dict);
    virtual bool execute();
    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
