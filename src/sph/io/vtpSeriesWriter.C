/*---------------------------------------------------------------------------*\
  sphFoam | weakly compressible SPH for free-surface flow, built on OpenFOAM
-------------------------------------------------------------------------------
License
    GNU General Public License v3 or later, as OpenFOAM.
\*---------------------------------------------------------------------------*/

// VTK first: OpenFOAM's Foam::vtk namespace would make ::vtk ambiguous
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include "vtpSeriesWriter.H"
#include "atomicWrite.H"
#include "OFstream.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "PstreamReduceOps.H"
#include <fstream>
#include <regex>
#include <sstream>

namespace
{
    template<class ArrayType, class ListType>
    vtkSmartPointer<ArrayType> makeArray
    (
        const char* name,
        const ListType& values,
        const int nCmpt
    )
    {
        auto arr = vtkSmartPointer<ArrayType>::New();
        arr->SetName(name);
        arr->SetNumberOfComponents(nCmpt);
        arr->SetNumberOfTuples(values.size());
        auto* data = arr->GetPointer(0);
        for (Foam::label i = 0; i < values.size(); ++i)
        {
            for (int c = 0; c < nCmpt; ++c)
            {
                data[nCmpt*i + c] = Foam::component(values[i], c);
            }
        }
        return arr;
    }
}


Foam::vtpSeriesWriter::vtpSeriesWriter(const Time& time, const word& cloudName)
:
    time_(time),
    cloudName_(cloudName),
    dir_(time.globalPath()/"VTK")
{
    readSeries();
}


Foam::fileName Foam::vtpSeriesWriter::pvdPath() const
{
    return dir_/cloudName_ + ".pvd";
}


void Foam::vtpSeriesWriter::readSeries()
{
    // Keep the entries of an earlier run up to the start time
    std::ifstream is(pvdPath());
    if (!is.good()) return;
    std::stringstream buf;
    buf << is.rdbuf();
    const std::string text = buf.str();
    const std::regex entry
    (
        "<DataSet timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\""
    );
    const scalar t0 = time_.value();
    for (std::sregex_iterator it(text.begin(), text.end(), entry), end; it != end; ++it)
    {
        const scalar t = std::stod((*it)[1].str());
        if (t < t0 - 0.5*time_.deltaTValue())
        {
            series_.append(Tuple2<scalar, fileName>(t, (*it)[2].str()));
        }
    }
}


void Foam::vtpSeriesWriter::writeSeries() const
{
    const fileName tmp(sphIO::temporaryName(pvdPath()));
    {
        OFstream os(tmp);
        os  << "<?xml version=\"1.0\"?>" << nl
            << "<VTKFile type=\"Collection\" version=\"0.1\">" << nl
            << "  <Collection>" << nl;
        for (const auto& e : series_)
        {
            os  << "    <DataSet timestep=\"" << e.first()
                << "\" group=\"\" part=\"0\" file=\"" << e.second().c_str()
                << "\"/>" << nl;
        }
        os  << "  </Collection>" << nl << "</VTKFile>" << nl;
    }
    // Atomic replace: the index is never half written
    sphIO::commit(tmp, pvdPath());
}


void Foam::vtpSeriesWriter::writePieces
(
    const fileName& path,
    const word& stem,
    const label nPieces
) const
{
    const fileName tmp(sphIO::temporaryName(path));
    {
        OFstream os(tmp);
        os  << "<?xml version=\"1.0\"?>" << nl
            << "<VTKFile type=\"PPolyData\" version=\"0.1\""
            << " byte_order=\"LittleEndian\">" << nl
            << "  <PPolyData GhostLevel=\"0\">" << nl
            << "    <PPoints>" << nl
            << "      <PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>"
            << nl << "    </PPoints>" << nl
            << "    <PPointData>" << nl;
        const sphParticles none;
        none.forAllFields
        (
            [&os](const sphFieldInfo& info, const auto& f)
            {
                typedef typename std::decay_t<decltype(f)>::value_type Type;
                typedef vtpArrayKind<Type> vtp;
                if (!info.has(sphField::vtp)) return;
                os  << "      <PDataArray type=\"" << vtp::name
                    << "\" Name=\"" << info.name << '"';
                if (vtp::nComponents > 1)
                {
                    os  << " NumberOfComponents=\"" << vtp::nComponents
                        << '"';
                }
                os  << "/>" << nl;
            }
        );
        os  << "    </PPointData>" << nl;
        for (label proci = 0; proci < nPieces; ++proci)
        {
            os  << "    <Piece Source=\"" << stem.c_str() << '_' << proci
                << ".vtp\"/>" << nl;
        }
        os  << "  </PPolyData>" << nl << "</VTKFile>" << nl;
    }
    sphIO::commit(tmp, path);
}


void Foam::vtpSeriesWriter::write(const sphParticles& P) const
{
    // The owned particles: in parallel each processor writes its piece
    // and the master the .pvtp that joins them
    const label n = P.nOwned();

    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    double* xp = static_cast<double*>(points->GetVoidPointer(0));
    for (label i = 0; i < n; ++i)
    {
        for (direction c = 0; c < 3; ++c) xp[3*i + c] = P.x[i][c];
    }

    auto verts = vtkSmartPointer<vtkCellArray>::New();
    for (label i = 0; i < n; ++i)
    {
        const vtkIdType id = i;
        verts->InsertNextCell(1, &id);
    }

    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetVerts(verts);
    // The fields of the list marked vtp, in list order
    vtkPointData* pd = poly->GetPointData();
    P.forAllFields
    (
        [pd, n](const sphFieldInfo& info, const auto& f)
        {
            typedef typename std::decay_t<decltype(f)>::value_type Type;
            typedef vtpArrayKind<Type> vtp;
            typedef std::conditional_t
            <
                vtp::isInt, vtkIntArray, vtkDoubleArray
            > ArrayType;
            if (info.has(sphField::vtp))
            {
                pd->AddArray
                (
                    makeArray<ArrayType>
                    (
                        info.name, SubList<Type>(f, n), vtp::nComponents
                    )
                );
            }
        }
    );

    const word stem(cloudName_ + "_" + time_.timeName());
    const bool parallel = Pstream::parRun();
    const fileName piece
    (
        cloudName_/stem
      + (parallel ? word("_" + Foam::name(Pstream::myProcNo())) : word::null)
      + ".vtp"
    );
    const fileName rel(parallel ? fileName(cloudName_/stem + ".pvtp") : piece);
    mkDir(dir_/cloudName_);

    // Written whole under a hidden name, then renamed (atomicWrite.H)
    const fileName tmp(sphIO::temporaryName(dir_/piece));
    auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(poly);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    writer->SetCompressionLevel(1);
    if (!writer->Write())
    {
        FatalErrorInFunction
            << "Cannot write " << tmp << exit(FatalError);
    }
    sphIO::commit(tmp, dir_/piece);

    if (parallel)
    {
        // Every piece is complete before the master names them
        returnReduce(true, andOp<bool>());
        if (!Pstream::master())
        {
            return;
        }
        writePieces(dir_/rel, stem, Pstream::nProcs());
    }

    // Replace an entry of the same time, else append
    const scalar t = time_.value();
    bool replaced = false;
    for (auto& e : series_)
    {
        if (mag(e.first() - t) < 0.5*time_.deltaTValue() || e.second() == rel)
        {
            e = Tuple2<scalar, fileName>(t, rel);
            replaced = true;
        }
    }
    if (!replaced)
    {
        series_.append(Tuple2<scalar, fileName>(t, rel));
    }
    writeSeries();
}
