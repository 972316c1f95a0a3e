/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.

Class
    Foam::vtpSeriesWriter

Description
    Writes the particles of each output time as a zlib-compressed binary
    VTK PolyData file (with one vertex per particle, so ParaView's Points
    representation draws them) and keeps VTK/<cloud>.pvd, the time series
    index ParaView opens directly:

        VTK/<cloud>/<cloud>_<time>.vtp
        VTK/<cloud>.pvd

    In a parallel run each processor writes its piece and the master the
    file that joins them, which the .pvd lists:

        VTK/<cloud>/<cloud>_<time>_<processor>.vtp
        VTK/<cloud>/<cloud>_<time>.pvtp

    On a restart the entries already in the .pvd up to the start time are
    kept.

SourceFiles
    vtpSeriesWriter.C

\*---------------------------------------------------------------------------*/

#ifndef vtpSeriesWriter_H
#define vtpSeriesWriter_H

#include "Time.H"
#include "sphParticles.H"
#include "Tuple2.H"
#include <type_traits>

namespace Foam
{

//- How a per-particle field of element type Type is written to a .vtp:
//  labels as Int32, the rest as Float64 components
template<class Type>
struct vtpArrayKind
{
    static constexpr bool isInt = std::is_same<Type, label>::value;
    static constexpr int nComponents = pTraits<Type>::nComponents;
    static constexpr label bytes = isInt ? sizeof(int) : sizeof(Type);
    static constexpr const char* name = isInt ? "Int32" : "Float64";
};


class vtpSeriesWriter
{
    const Time& time_;
    const word cloudName_;
    fileName dir_;

    //- (time, file relative to VTK/) of the series
    mutable DynamicList<Tuple2<scalar, fileName>> series_;

    void readSeries();
    void writeSeries() const;

    //- The .pvtp joining the processors' pieces <stem>_<proc>.vtp
    void writePieces
    (
        const fileName& path,
        const word& stem,
        const label nPieces
    ) const;

public:

    //- Bytes per particle that a write holds on top of the particles:
    //  the coordinates, the point-data arrays (the fields marked vtp) and
    //  one vertex cell (offset and connectivity) per particle
    static constexpr label bytesPerParticle()
    {
        #define SPH_VTP_BYTES(Type, member, file, uses)                       \
            + (((uses) & sphField::vtp) ? vtpArrayKind<Type>::bytes : 0)
        return sizeof(point) SPH_PARTICLE_FIELDS(SPH_VTP_BYTES)
            + 2*sizeof(long long);
        #undef SPH_VTP_BYTES
    }

    vtpSeriesWriter(const Time& time, const word& cloudName);

    //- Write the (owned) particles at the current time and update the
    //  .pvd; in parallel, a piece per processor and a .pvtp
    void write(const sphParticles& particles) const;

    //- Path of the .pvd
    fileName pvdPath() const;
};

} // End namespace Foam

#endif
