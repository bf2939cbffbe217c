// vtkPointCloudReader and vtkPointCloudWriter: round trips through every written format,
// hand-written files of every read format with known coordinates, and bad files, which must give
// an error naming the file (and line) and an empty output.
#include "vtkPointCloudReader.h"
#include "vtkPointCloudWriter.h"

#include "Kernels/Random.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointCloudUtilities.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace
{
// The test's files; the run under the expat shim, which may run at the same time, has its own
// folder.
std::string OutputPath(const std::string& name)
{
  const char* folder = std::getenv("PCC_TEST_OUTPUT_DIR");
  return std::string(folder ? folder : PCC_TEST_OUTPUT_DIR) + "/io_" + name;
}

bool Exists(const std::string& path)
{
  return std::ifstream(path).good();
}

std::string WriteFile(const std::string& name, const std::string& contents)
{
  const std::string path = OutputPath(name);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << contents;
  return path;
}

// Little- or big-endian binary data for hand-made PLY and PCD files.
class Bytes
{
public:
  explicit Bytes(bool bigEndian = false)
    : BigEndian(bigEndian)
  {
  }

  template<typename T>
  Bytes& Put(T value)
  {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    const std::uint16_t one = 1;
    const bool hostBig = *reinterpret_cast<const unsigned char*>(&one) == 0;
    if (hostBig != this->BigEndian)
    {
      std::reverse(b, b + sizeof(T));
    }
    this->Data.append(reinterpret_cast<const char*>(b), sizeof(T));
    return *this;
  }

  std::string Data;

private:
  bool BigEndian;
};

// Collects the error and warning messages of an object, so that tests can check their text (and
// the test log stays quiet).
struct Messages
{
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
  vtkNew<vtkCallbackCommand> Command;
  vtkNew<vtkCallbackCommand> Silence;

  Messages()
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback(
      [](vtkObject*, unsigned long event, void* self, void* text)
      {
        auto* m = static_cast<Messages*>(self);
        (event == vtkCommand::ErrorEvent ? m->Errors : m->Warnings)
          .push_back(text ? static_cast<const char*>(text) : "");
      });
    // The executive's "algorithm returned failure" repeats the error: silenced, not collected.
    this->Silence->SetCallback([](vtkObject*, unsigned long, void*, void*) {});
  }

  void Watch(vtkAlgorithm* algorithm)
  {
    algorithm->AddObserver(vtkCommand::ErrorEvent, this->Command);
    algorithm->AddObserver(vtkCommand::WarningEvent, this->Command);
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Silence);
  }

  std::string AllErrors() const
  {
    std::string all;
    for (const std::string& e : this->Errors)
    {
      all += e + "\n";
    }
    return all;
  }
};

struct ReadResult
{
  vtkSmartPointer<vtkPolyData> Cloud;
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
  vtkIdType Dropped = 0;
};

ReadResult Read(const std::string& path, bool faces = false)
{
  vtkNew<vtkPointCloudReader> reader;
  Messages messages;
  messages.Watch(reader);
  reader->SetFileName(path.c_str());
  reader->SetReadFaces(faces);
  reader->Update();
  ReadResult result;
  result.Cloud = vtkSmartPointer<vtkPolyData>::New();
  result.Cloud->ShallowCopy(reader->GetOutput());
  result.Errors = messages.Errors;
  result.Warnings = messages.Warnings;
  result.Dropped = reader->GetNumberOfDroppedPoints();
  return result;
}

// A successful read: no error, `n` points, one vertex cell each and no other cell. A failed
// assertion ends only this helper: callers wrap it in ASSERT_NO_FATAL_FAILURE, so that a failed
// read ends the test instead of crashing it on the empty output.
void ExpectCloud(const ReadResult& r, vtkIdType n)
{
  ASSERT_TRUE(r.Errors.empty()) << r.Errors.front();
  ASSERT_EQ(r.Cloud->GetNumberOfPoints(), n);
  EXPECT_EQ(r.Cloud->GetNumberOfVerts(), n);
  EXPECT_EQ(r.Cloud->GetNumberOfPolys(), 0);
  EXPECT_EQ(r.Cloud->GetNumberOfLines(), 0);
}

// A failed read: exactly one error, which contains every one of `parts`, and an empty output.
void ExpectFailure(const ReadResult& r, const std::vector<std::string>& parts)
{
  ASSERT_EQ(r.Errors.size(), 1u);
  for (const std::string& part : parts)
  {
    EXPECT_NE(r.Errors[0].find(part), std::string::npos)
      << "'" << part << "' not in: " << r.Errors[0];
  }
  EXPECT_EQ(r.Cloud->GetNumberOfPoints(), 0);
  EXPECT_EQ(r.Cloud->GetNumberOfCells(), 0);
  EXPECT_EQ(r.Cloud->GetPointData()->GetNumberOfArrays(), 0);
}

// A successful read of a mesh: no error, `n` points, exactly the polygons `polys` (point ids in
// order) and no other cell.
void ExpectMesh(const ReadResult& r, vtkIdType n, const std::vector<std::vector<vtkIdType>>& polys)
{
  ASSERT_TRUE(r.Errors.empty()) << r.Errors.front();
  ASSERT_EQ(r.Cloud->GetNumberOfPoints(), n);
  EXPECT_EQ(r.Cloud->GetNumberOfVerts(), 0);
  EXPECT_EQ(r.Cloud->GetNumberOfLines(), 0);
  EXPECT_EQ(r.Cloud->GetNumberOfStrips(), 0);
  ASSERT_EQ(r.Cloud->GetNumberOfPolys(), static_cast<vtkIdType>(polys.size()));
  vtkCellArray* cells = r.Cloud->GetPolys();
  for (size_t c = 0; c < polys.size(); ++c)
  {
    vtkNew<vtkIdList> ids;
    cells->GetCellAtId(static_cast<vtkIdType>(c), ids);
    ASSERT_EQ(ids->GetNumberOfIds(), static_cast<vtkIdType>(polys[c].size())) << "face " << c;
    for (size_t k = 0; k < polys[c].size(); ++k)
    {
      EXPECT_EQ(ids->GetId(static_cast<vtkIdType>(k)), polys[c][k]) << "face " << c << " id " << k;
    }
  }
}

void ExpectPoints(vtkPolyData* pd, const std::vector<std::vector<double>>& expected)
{
  ASSERT_EQ(pd->GetNumberOfPoints(), static_cast<vtkIdType>(expected.size()));
  for (size_t i = 0; i < expected.size(); ++i)
  {
    double p[3];
    pd->GetPoint(static_cast<vtkIdType>(i), p);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_EQ(p[c], expected[i][c]) << "point " << i << " component " << c;
    }
  }
}

void ExpectNormals(vtkPolyData* pd, const std::vector<std::vector<double>>& expected)
{
  vtkDataArray* normals = pd->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  EXPECT_STREQ(normals->GetName(), "Normals");
  EXPECT_EQ(normals->GetDataType(), VTK_FLOAT);
  ASSERT_EQ(normals->GetNumberOfTuples(), static_cast<vtkIdType>(expected.size()));
  for (size_t i = 0; i < expected.size(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_EQ(normals->GetComponent(static_cast<vtkIdType>(i), c),
        static_cast<double>(static_cast<float>(expected[i][c])))
        << "normal " << i;
    }
  }
}

// A cloud of n points with normals, scalars of several types, RGB and a 3-component array.
vtkSmartPointer<vtkPolyData> MakeCloud(vtkIdType n, bool doublePoints)
{
  vtkNew<vtkPoints> points;
  points->SetDataType(doublePoints ? VTK_DOUBLE : VTK_FLOAT);
  points->SetNumberOfPoints(n);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(n);
  vtkNew<vtkFloatArray> curvature;
  curvature->SetName("Curvature");
  curvature->SetNumberOfTuples(n);
  vtkNew<vtkIntArray> label;
  label->SetName("Label");
  label->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedCharArray> alive;
  alive->SetName("Alive");
  alive->SetNumberOfTuples(n);
  vtkNew<vtkDoubleArray> distance;
  distance->SetName("Distance");
  distance->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("RGB");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(n);
  vtkNew<vtkDoubleArray> velocity;
  velocity->SetName("Velocity");
  velocity->SetNumberOfComponents(3);
  velocity->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    pcc::CounterRandom random(7, 0, static_cast<std::uint64_t>(i));
    points->SetPoint(i, random.Uniform(-100, 100), random.Uniform(-1, 1), random.Uniform(0, 1e-3));
    double nrm[3] = { random.Gaussian(), random.Gaussian(), random.Gaussian() };
    const double length = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
    normals->SetTuple3(i, nrm[0] / length, nrm[1] / length, nrm[2] / length);
    curvature->SetValue(i, static_cast<float>(random.Uniform()));
    label->SetValue(i, static_cast<int>(random.Below(2000000)) - 1000000);
    alive->SetValue(i, static_cast<unsigned char>(i % 2));
    distance->SetValue(i, random.Uniform(0, 1));
    rgb->SetTuple3(i, static_cast<double>(random.Below(256)),
      static_cast<double>(random.Below(256)), static_cast<double>(random.Below(256)));
    velocity->SetTuple3(i, 1, 2, 3);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->GetPointData()->SetNormals(normals);
  for (vtkDataArray* a :
    std::vector<vtkDataArray*>{ curvature, label, alive, distance, rgb, velocity })
  {
    pd->GetPointData()->AddArray(a);
  }
  vtkPointCloudUtilities::GenerateVertexCells(pd);
  return pd;
}

struct WriteResult
{
  int Status = 0;
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};

WriteResult Write(vtkDataObject* data, const std::string& path)
{
  vtkNew<vtkPointCloudWriter> writer;
  Messages messages;
  messages.Watch(writer);
  if (data)
  {
    writer->SetInputData(data);
  }
  writer->SetFileName(path.c_str());
  WriteResult r;
  r.Status = writer->Write();
  r.Errors = messages.Errors;
  r.Warnings = messages.Warnings;
  return r;
}

// The same values, array by array, tuple by tuple (exact comparison). With `toFloat`, the values
// read are rounded to float first: text read back as double is exact to float, not beyond.
void ExpectSameArray(vtkDataArray* expected, vtkDataArray* actual, bool toFloat = false)
{
  ASSERT_NE(actual, nullptr) << expected->GetName();
  ASSERT_EQ(actual->GetNumberOfTuples(), expected->GetNumberOfTuples());
  ASSERT_EQ(actual->GetNumberOfComponents(), expected->GetNumberOfComponents());
  for (vtkIdType i = 0; i < expected->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < expected->GetNumberOfComponents(); ++c)
    {
      const double value = actual->GetComponent(i, c);
      ASSERT_EQ(toFloat ? static_cast<float>(value) : value, expected->GetComponent(i, c))
        << expected->GetName() << " tuple " << i << " component " << c;
    }
  }
}
} // namespace

//------------------------------------------------------------------------------------------------
// Round trips.

TEST(PointCloudIO, PlyRoundTripKeepsPositionsNormalsScalarsAndColours)
{
  const vtkIdType n = 1000;
  auto cloud = MakeCloud(n, false);
  const std::string path = OutputPath("roundtrip.ply");
  const WriteResult w = Write(cloud, path);
  ASSERT_EQ(w.Status, 1);
  EXPECT_FALSE(Exists(path + ".tmp"));
  EXPECT_TRUE(w.Warnings.empty());

  const ReadResult r = Read(path);
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, n));
  EXPECT_EQ(r.Cloud->GetPoints()->GetDataType(), VTK_FLOAT);
  ExpectSameArray(cloud->GetPoints()->GetData(), r.Cloud->GetPoints()->GetData());
  vtkPointData* pd = r.Cloud->GetPointData();
  ASSERT_NE(pd->GetNormals(), nullptr);
  EXPECT_STREQ(pd->GetNormals()->GetName(), "Normals");
  ExpectSameArray(cloud->GetPointData()->GetNormals(), pd->GetNormals());
  // Velocity (3 components, not RGB) travels as Velocity_0..2 and comes back as one array.
  for (const char* name : { "Curvature", "Label", "Alive", "Distance", "RGB", "Velocity" })
  {
    ASSERT_NE(pd->GetArray(name), nullptr) << name;
    ExpectSameArray(cloud->GetPointData()->GetArray(name), pd->GetArray(name));
    EXPECT_EQ(
      pd->GetArray(name)->GetDataType(), cloud->GetPointData()->GetArray(name)->GetDataType())
      << name;
  }
  EXPECT_EQ(pd->GetArray("Velocity")->GetNumberOfComponents(), 3);
  EXPECT_EQ(pd->GetNumberOfArrays(), 7); // Normals, RGB, Velocity and the 4 scalars
}

TEST(PointCloudIO, PlyWriterSkipsArraysWhosePropertyNamesClash)
{
  auto cloud = MakeCloud(20, false);
  vtkNew<vtkFloatArray> clash; // "x" is taken by the coordinates
  clash->SetName("x");
  clash->SetNumberOfTuples(20);
  clash->Fill(1.0);
  cloud->GetPointData()->AddArray(clash);
  const std::string path = OutputPath("clash.ply");
  const WriteResult w = Write(cloud, path);
  ASSERT_EQ(w.Status, 1);
  ASSERT_EQ(w.Warnings.size(), 1u);
  EXPECT_NE(w.Warnings[0].find("not written: x"), std::string::npos) << w.Warnings[0];
  const ReadResult r = Read(path);
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 20));
  ExpectSameArray(cloud->GetPoints()->GetData(), r.Cloud->GetPoints()->GetData());
}

// The text of a written file up to its "end_header" line.
std::string PlyHeaderOf(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  const std::string text{ std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>() };
  return text.substr(0, text.find("end_header"));
}

TEST(PointCloudIO, PlyRoundTripOfDoublePointsIsExact)
{
  auto cloud = MakeCloud(50, true);
  // UTM-like coordinates, whose last digits a float would lose (2000000.654321 -> 2000000.625).
  cloud->GetPoints()->SetPoint(0, 2000000.654321, 5000000.123456, 123.456789);
  const std::string path = OutputPath("roundtrip_double.ply");
  ASSERT_EQ(Write(cloud, path).Status, 1);
  const std::string header = PlyHeaderOf(path);
  EXPECT_NE(
    header.find("property double x\nproperty double y\nproperty double z\n"), std::string::npos)
    << header;
  const ReadResult r = Read(path);
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 50));
  EXPECT_EQ(r.Cloud->GetPoints()->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(r.Cloud->GetPoint(0)[0], 2000000.654321);
  ExpectSameArray(cloud->GetPoints()->GetData(), r.Cloud->GetPoints()->GetData());
}

TEST(PointCloudIO, PlyWritesFloatPointsAsFloat)
{
  auto cloud = MakeCloud(50, false);
  const std::string path = OutputPath("roundtrip_float.ply");
  ASSERT_EQ(Write(cloud, path).Status, 1);
  const std::string header = PlyHeaderOf(path);
  EXPECT_NE(
    header.find("property float x\nproperty float y\nproperty float z\n"), std::string::npos)
    << header;
  const ReadResult r = Read(path);
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 50));
  EXPECT_EQ(r.Cloud->GetPoints()->GetDataType(), VTK_FLOAT);
  ExpectSameArray(cloud->GetPoints()->GetData(), r.Cloud->GetPoints()->GetData());
}

// An array shorter than the point count would be read past its end: it is left out, with a
// warning naming it, and everything else is written.
TEST(PointCloudIO, WriterSkipsArraysShorterThanThePoints)
{
  for (const char* ext : { ".ply", ".xyz", ".vtp" })
  {
    auto cloud = MakeCloud(20, false);
    vtkNew<vtkFloatArray> shortArray;
    shortArray->SetName("ShortOne");
    shortArray->SetNumberOfTuples(5);
    shortArray->FillValue(1.5f);
    cloud->GetPointData()->AddArray(shortArray);
    const std::string path = OutputPath(std::string("short_array") + ext);
    const WriteResult w = Write(cloud, path);
    ASSERT_EQ(w.Status, 1) << ext;
    EXPECT_TRUE(w.Errors.empty()) << ext;
    ASSERT_EQ(w.Warnings.size(), 1u) << ext;
    EXPECT_NE(w.Warnings[0].find(path), std::string::npos) << w.Warnings[0];
    EXPECT_NE(w.Warnings[0].find("ShortOne"), std::string::npos) << w.Warnings[0];
    const ReadResult r = Read(path);
    ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 20));
    ExpectSameArray(cloud->GetPoints()->GetData(), r.Cloud->GetPoints()->GetData(), true);
    ExpectSameArray(cloud->GetPointData()->GetNormals(), r.Cloud->GetPointData()->GetNormals());
    EXPECT_EQ(r.Cloud->GetPointData()->GetAbstractArray("ShortOne"), nullptr) << ext;
    if (std::string(ext) != ".xyz")
    {
      ExpectSameArray(cloud->GetPointData()->GetArray("Curvature"),
        r.Cloud->GetPointData()->GetArray("Curvature"));
    }
  }
}

TEST(PointCloudIO, WriterSkipsNormalsShorterThanThePoints)
{
  for (const char* ext : { ".ply", ".xyz", ".vtp" })
  {
    auto cloud = MakeCloud(20, false);
    vtkNew<vtkFloatArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(3);
    normals->FillValue(0.5f);
    cloud->GetPointData()->SetNormals(normals);
    const std::string path = OutputPath(std::string("short_normals") + ext);
    const WriteResult w = Write(cloud, path);
    ASSERT_EQ(w.Status, 1) << ext;
    EXPECT_TRUE(w.Errors.empty()) << ext;
    ASSERT_EQ(w.Warnings.size(), 1u) << ext;
    EXPECT_NE(w.Warnings[0].find("Normals"), std::string::npos) << w.Warnings[0];
    const ReadResult r = Read(path);
    ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 20));
    ExpectSameArray(cloud->GetPoints()->GetData(), r.Cloud->GetPoints()->GetData(), true);
    EXPECT_EQ(r.Cloud->GetPointData()->GetNormals(), nullptr) << ext;
    EXPECT_EQ(r.Cloud->GetPointData()->GetAbstractArray("Normals"), nullptr) << ext;
    if (std::string(ext) != ".xyz")
    {
      ExpectSameArray(
        cloud->GetPointData()->GetArray("Label"), r.Cloud->GetPointData()->GetArray("Label"));
    }
  }
}

TEST(PointCloudIO, XyzRoundTripWithAndWithoutNormals)
{
  for (const bool doublePoints : { false, true })
  {
    auto cloud = MakeCloud(500, doublePoints);
    const std::string path = OutputPath("roundtrip.xyz");
    ASSERT_EQ(Write(cloud, path).Status, 1);
    ReadResult r = Read(path);
    ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 500));
    // The text keeps 9 digits for float, 17 for double: the same binary values come back.
    ExpectSameArray(cloud->GetPoints()->GetData(), r.Cloud->GetPoints()->GetData(), !doublePoints);
    ExpectSameArray(cloud->GetPointData()->GetNormals(), r.Cloud->GetPointData()->GetNormals());
    EXPECT_EQ(r.Cloud->GetPointData()->GetNumberOfArrays(), 1);

    cloud->GetPointData()->Initialize();
    ASSERT_EQ(Write(cloud, path).Status, 1);
    r = Read(path);
    ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 500));
    ExpectSameArray(cloud->GetPoints()->GetData(), r.Cloud->GetPoints()->GetData(), !doublePoints);
    EXPECT_EQ(r.Cloud->GetPointData()->GetNormals(), nullptr);
    EXPECT_EQ(r.Cloud->GetPointData()->GetNumberOfArrays(), 0);
  }
  // Without normals a line holds exactly three numbers.
  std::ifstream in(OutputPath("roundtrip.xyz"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(std::count(line.begin(), line.end(), ' '), 2) << line;
}

TEST(PointCloudIO, VtpRoundTripKeepsEveryArray)
{
  auto cloud = MakeCloud(300, true);
  const std::string path = OutputPath("roundtrip.vtp");
  ASSERT_EQ(Write(cloud, path).Status, 1);
  EXPECT_FALSE(Exists(path + ".tmp"));
  const ReadResult r = Read(path);
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 300));
  EXPECT_EQ(r.Cloud->GetPoints()->GetDataType(), VTK_DOUBLE);
  ExpectSameArray(cloud->GetPoints()->GetData(), r.Cloud->GetPoints()->GetData());
  ExpectSameArray(cloud->GetPointData()->GetNormals(), r.Cloud->GetPointData()->GetNormals());
  for (const char* name : { "Curvature", "Label", "Alive", "Distance", "RGB", "Velocity" })
  {
    ExpectSameArray(cloud->GetPointData()->GetArray(name), r.Cloud->GetPointData()->GetArray(name));
  }
}

TEST(PointCloudIO, VtpNormalsOfAnotherNameOrTypeBecomeFloatNormals)
{
  vtkNew<vtkPolyData> pd;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(1, 2, 3);
  points->InsertNextPoint(4, 5, 6);
  pd->SetPoints(points);
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("N");
  normals->SetNumberOfComponents(3);
  normals->InsertNextTuple3(0, 0, 1);
  normals->InsertNextTuple3(0, 1, 0);
  pd->GetPointData()->SetNormals(normals);
  const std::string path = OutputPath("normals.vtp");
  ASSERT_EQ(Write(pd, path).Status, 1);
  const ReadResult r = Read(path);
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 2));
  ExpectNormals(r.Cloud, { { 0, 0, 1 }, { 0, 1, 0 } });
  EXPECT_EQ(r.Cloud->GetPointData()->GetArray("N"), nullptr);
}

namespace
{
// VTK's own writer, in one of its data modes, with a compressor (vtkXMLWriterBase::NONE, ZLIB,
// LZ4, LZMA) and 32- or 64-bit headers; blocks of 8 KiB, so that arrays span several, and the
// fastest level (LZMA's default allocates 64 MiB a block, which the sanitizer build fills).
enum class VtkDataMode
{
  AppendedRaw,
  AppendedBase64,
  InlineBinary,
  Ascii
};

template<class Writer>
std::string WriteWithVtk(
  vtkDataObject* data, const std::string& name, VtkDataMode mode, int compressor, bool header64)
{
  const std::string path = OutputPath(name);
  vtkNew<Writer> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  writer->SetCompressorType(compressor);
  writer->SetBlockSize(8192);
  writer->SetCompressionLevel(1);
  header64 ? writer->SetHeaderTypeToUInt64() : writer->SetHeaderTypeToUInt32();
  switch (mode)
  {
    case VtkDataMode::AppendedRaw:
      writer->SetDataModeToAppended();
      writer->EncodeAppendedDataOff();
      break;
    case VtkDataMode::AppendedBase64:
      writer->SetDataModeToAppended();
      writer->EncodeAppendedDataOn();
      break;
    case VtkDataMode::InlineBinary:
      writer->SetDataModeToBinary();
      break;
    case VtkDataMode::Ascii:
      writer->SetDataModeToAscii();
      break;
  }
  EXPECT_EQ(writer->Write(), 1) << path;
  return path;
}

std::string FileText(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Reads `path` with VTK's own vtkXMLPolyDataReader: its errors, and its output with vertex cells
// made as this project's reader makes them.
ReadResult ReadWithVtk(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  Messages messages;
  messages.Watch(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  ReadResult result;
  result.Cloud = vtkSmartPointer<vtkPolyData>::New();
  result.Cloud->ShallowCopy(reader->GetOutput());
  result.Cloud->SetVerts(nullptr);
  vtkPointCloudUtilities::GenerateVertexCells(result.Cloud);
  result.Errors = messages.Errors;
  return result;
}

// A successful read of every array of MakeCloud's `cloud`, the same to the bit.
void ExpectSameCloud(vtkPolyData* cloud, const ReadResult& r)
{
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, cloud->GetNumberOfPoints()));
  vtkPolyData* read = r.Cloud;
  EXPECT_EQ(read->GetPoints()->GetDataType(), cloud->GetPoints()->GetDataType());
  ExpectSameArray(cloud->GetPoints()->GetData(), read->GetPoints()->GetData());
  ExpectSameArray(cloud->GetPointData()->GetNormals(), read->GetPointData()->GetNormals());
  for (const char* name : { "Curvature", "Label", "Alive", "Distance", "RGB", "Velocity" })
  {
    ExpectSameArray(cloud->GetPointData()->GetArray(name), read->GetPointData()->GetArray(name));
  }
}
} // namespace

// Every way VTK writes a .vtp reads back the same, with any expat: raw appended data is what
// ParaView writes, and what VTK 9.2's own reader fails on with expat's reparse deferral (the
// WithoutReparseDeferral run repeats these tests as an older expat parses).
TEST(PointCloudIO, ReadsVtpOfEveryDataModeAndCompressor)
{
  auto cloud = MakeCloud(3000, true);
  const std::pair<VtkDataMode, const char*> modes[] = { { VtkDataMode::AppendedRaw, "raw" },
    { VtkDataMode::AppendedBase64, "base64" }, { VtkDataMode::InlineBinary, "binary" },
    { VtkDataMode::Ascii, "ascii" } };
  const std::pair<int, const char*> compressors[] = { { vtkXMLWriterBase::NONE, "none" },
    { vtkXMLWriterBase::ZLIB, "zlib" }, { vtkXMLWriterBase::LZ4, "lz4" },
    { vtkXMLWriterBase::LZMA, "lzma" } };
  for (const auto& [mode, modeName] : modes)
  {
    for (const auto& [compressor, compressorName] : compressors)
    {
      for (const bool header64 : { false, true })
      {
        const std::string name = std::string("mode_") + modeName + "_" + compressorName +
          (header64 ? "_64" : "_32") + ".vtp";
        SCOPED_TRACE(name);
        const std::string path =
          WriteWithVtk<vtkXMLPolyDataWriter>(cloud, name, mode, compressor, header64);
        const std::string text = FileText(path);
        EXPECT_EQ(text.find("<AppendedData encoding=\"raw\"") != std::string::npos,
          mode == VtkDataMode::AppendedRaw);
        EXPECT_EQ(text.find("vtkZLibDataCompressor") != std::string::npos,
          compressor == vtkXMLWriterBase::ZLIB);
        ASSERT_NO_FATAL_FAILURE(ExpectSameCloud(cloud, Read(path)));
      }
    }
  }
}

// What this project writes, VTK's own reader reads, whatever the expat: inline binary data.
TEST(PointCloudIO, WrittenVtpIsReadByVtksOwnReader)
{
  auto cloud = MakeCloud(3000, false);
  const std::string path = OutputPath("for_vtk.vtp");
  ASSERT_EQ(Write(cloud, path).Status, 1);
  const std::string text = FileText(path);
  EXPECT_EQ(text.find("<AppendedData"), std::string::npos);
  EXPECT_NE(text.find("format=\"binary\""), std::string::npos);
  EXPECT_NE(text.find("vtkZLibDataCompressor"), std::string::npos);
  ASSERT_NO_FATAL_FAILURE(ExpectSameCloud(cloud, ReadWithVtk(path)));
}

// Run only under the expat shim: with reparse deferral off, even VTK 9.2's own reader reads raw
// appended data, which shows that the shim took effect.
TEST(PointCloudIO, VtksOwnReaderReadsAppendedDataWithoutReparseDeferral)
{
  if (!std::getenv("PCC_EXPAT_WITHOUT_DEFERRAL"))
  {
    GTEST_SKIP() << "only in the run under the expat shim (PointCloudIO.WithoutReparseDeferral)";
  }
  auto cloud = MakeCloud(3000, false);
  const std::string path = WriteWithVtk<vtkXMLPolyDataWriter>(
    cloud, "vtk_raw.vtp", VtkDataMode::AppendedRaw, vtkXMLWriterBase::ZLIB, false);
  ASSERT_NO_FATAL_FAILURE(ExpectSameCloud(cloud, ReadWithVtk(path)));
}

// A .vtu gives its points and point data; with faces, its triangles, quads and polygons.
TEST(PointCloudIO, ReadsVtuPointsAndSurfaceCells)
{
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  for (const auto& p :
    { std::array<double, 3>{ 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0.5, 0.5, 1 } })
  {
    points->InsertNextPoint(p.data());
  }
  grid->SetPoints(points);
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("N");
  normals->SetNumberOfComponents(3);
  for (int i = 0; i < 5; ++i)
  {
    normals->InsertNextTuple3(0, 0, i % 2 ? 1 : -1);
  }
  grid->GetPointData()->SetNormals(normals);
  const vtkIdType triangle[] = { 0, 1, 4 };
  const vtkIdType quad[] = { 0, 1, 2, 3 };
  const vtkIdType tetra[] = { 0, 1, 2, 4 };
  const vtkIdType vertex[] = { 4 };
  grid->InsertNextCell(VTK_TRIANGLE, 3, triangle);
  grid->InsertNextCell(VTK_TETRA, 4, tetra);
  grid->InsertNextCell(VTK_QUAD, 4, quad);
  grid->InsertNextCell(VTK_VERTEX, 1, vertex);
  const std::string path = WriteWithVtk<vtkXMLUnstructuredGridWriter>(
    grid, "grid.vtu", VtkDataMode::AppendedRaw, vtkXMLWriterBase::ZLIB, false);
  const ReadResult cloud = Read(path);
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(cloud, 5));
  ExpectPoints(
    cloud.Cloud, { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0.5, 0.5, 1 } });
  ExpectNormals(
    cloud.Cloud, { { 0, 0, -1 }, { 0, 0, 1 }, { 0, 0, -1 }, { 0, 0, 1 }, { 0, 0, -1 } });
  ASSERT_NO_FATAL_FAILURE(ExpectMesh(Read(path, true), 5, { { 0, 1, 4 }, { 0, 1, 2, 3 } }));
  // A cell using a point the file does not hold.
  const vtkIdType outside[] = { 0, 1, 9 };
  grid->InsertNextCell(VTK_TRIANGLE, 3, outside);
  const std::string bad = WriteWithVtk<vtkXMLUnstructuredGridWriter>(
    grid, "grid_bad_id.vtu", VtkDataMode::AppendedRaw, vtkXMLWriterBase::ZLIB, false);
  ExpectFailure(Read(bad, true), { bad, "cells", "9", "[0, 5)" });
}

//------------------------------------------------------------------------------------------------
// Hand-written files of every format.

TEST(PointCloudIO, ReadsAsciiPly)
{
  const std::string path = WriteFile("ascii.ply",
    "ply\r\nformat ascii 1.0\r\ncomment hand written\r\nelement vertex 3\r\n"
    "property double x\r\nproperty double y\r\nproperty double z\r\n"
    "property float nx\r\nproperty float ny\r\nproperty float nz\r\n"
    "property uchar red\r\nproperty uchar green\r\nproperty uchar blue\r\n"
    "property int label\r\nproperty list uchar int extra\r\n"
    "element face 1\r\nproperty list uchar int vertex_indices\r\nend_header\r\n"
    "0.1 -2.5 1e3 0 0 1 255 0 10 7 2 5 6\r\n"
    "+4 5.25 -6 0 1 0 1 2 3 -8 0\r\n"
    "7 8 9 1 0 0 9 8 7 9 1 4\r\n"
    "3 0 1 2\r\n");
  const ReadResult r = Read(path);
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 3));
  EXPECT_EQ(r.Cloud->GetPoints()->GetDataType(), VTK_DOUBLE);
  ExpectPoints(r.Cloud, { { 0.1, -2.5, 1000 }, { 4, 5.25, -6 }, { 7, 8, 9 } });
  ExpectNormals(r.Cloud, { { 0, 0, 1 }, { 0, 1, 0 }, { 1, 0, 0 } });
  vtkDataArray* rgb = r.Cloud->GetPointData()->GetArray("RGB");
  ASSERT_NE(rgb, nullptr);
  EXPECT_EQ(rgb->GetDataType(), VTK_UNSIGNED_CHAR);
  EXPECT_EQ(rgb->GetComponent(0, 0), 255);
  EXPECT_EQ(rgb->GetComponent(0, 2), 10);
  EXPECT_EQ(rgb->GetComponent(2, 1), 8);
  vtkDataArray* label = r.Cloud->GetPointData()->GetArray("label");
  ASSERT_NE(label, nullptr);
  EXPECT_EQ(label->GetDataType(), VTK_INT);
  EXPECT_EQ(label->GetComponent(1, 0), -8);
  EXPECT_EQ(r.Cloud->GetPointData()->GetArray("extra"), nullptr); // list: skipped
}

// An ascii integer property must hold an integer its type can represent; anything else is an
// error naming the file, the line and the property, never a silent wrap-around or truncation.
TEST(PointCloudIO, AsciiPlyIntegersMustFitTheirType)
{
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                             "property float y\nproperty float z\nproperty uchar s\n"
                             "property int t\nproperty uchar red\nproperty uchar green\n"
                             "property uchar blue\nend_header\n";
  // The extremes of each type are accepted.
  const std::string good = WriteFile(
    "int_range_good.ply", header + "0 0 0 255 2147483647 255 0 1\n1 0 0 0 -2147483648 0 255 254\n");
  const ReadResult r = Read(good);
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 2));
  EXPECT_EQ(r.Cloud->GetPointData()->GetArray("s")->GetComponent(0, 0), 255);
  EXPECT_EQ(r.Cloud->GetPointData()->GetArray("t")->GetComponent(1, 0), -2147483648.0);
  EXPECT_EQ(r.Cloud->GetPointData()->GetArray("RGB")->GetComponent(1, 2), 254);
  struct Case
  {
    const char* Line;
    const char* Property;
  };
  const Case cases[] = { { "0 0 0 300 1 0 0 0", "'s'" }, { "0 0 0 -1 1 0 0 0", "'s'" },
    { "0 0 0 255.9 1 0 0 0", "'s'" }, { "0 0 0 1 1e20 0 0 0", "'t'" },
    { "0 0 0 1 2.7 0 0 0", "'t'" }, { "0 0 0 1 -3e9 0 0 0", "'t'" },
    { "0 0 0 1 2147483648 0 0 0", "'t'" }, { "0 0 0 1 1 0 256 0", "'green'" } };
  for (const Case& c : cases)
  {
    const std::string path =
      WriteFile("int_range_bad.ply", header + "0 0 0 1 1 0 0 0\n" + c.Line + "\n");
    ExpectFailure(Read(path), { path, "line 14", "vertex 1", c.Property });
  }
}

TEST(PointCloudIO, AsciiPcdIntegersMustFitTheirType)
{
  const std::string path = WriteFile("int_range_bad.pcd",
    "VERSION .7\nFIELDS x y z\nSIZE 1 4 4\nTYPE I F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
    "POINTS 2\nDATA ascii\n-128 0 0\n128 0 0\n");
  ExpectFailure(Read(path), { path, "line 11", "point 1", "'x'" });
}

TEST(PointCloudIO, ReadsNumberedPlyPropertiesAsOneArrayOnlyWhenTheyMatch)
{
  // v_0 v_1: one 2-component array; w_0 alone stays w_0; u_0 (float) and u_1 (int) differ in
  // type, and t_1 t_2 do not start at 0: all stay separate.
  const std::string path = WriteFile("numbered.ply",
    "ply\nformat ascii 1.0\nelement vertex 2\n"
    "property float x\nproperty float y\nproperty float z\n"
    "property float v_0\nproperty float v_1\nproperty float w_0\n"
    "property float u_0\nproperty int u_1\nproperty float t_1\nproperty float t_2\n"
    "end_header\n"
    "0 0 0 1 2 3 4 5 6 7\n"
    "1 1 1 8 9 10 11 12 13 14\n");
  const ReadResult r = Read(path);
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 2));
  vtkPointData* pd = r.Cloud->GetPointData();
  vtkDataArray* v = pd->GetArray("v");
  ASSERT_NE(v, nullptr);
  ASSERT_EQ(v->GetNumberOfComponents(), 2);
  EXPECT_EQ(v->GetComponent(0, 0), 1);
  EXPECT_EQ(v->GetComponent(0, 1), 2);
  EXPECT_EQ(v->GetComponent(1, 1), 9);
  for (const char* name : { "w_0", "u_0", "u_1", "t_1", "t_2" })
  {
    ASSERT_NE(pd->GetArray(name), nullptr) << name;
    EXPECT_EQ(pd->GetArray(name)->GetNumberOfComponents(), 1) << name;
  }
  EXPECT_EQ(pd->GetArray("u_1")->GetDataType(), VTK_INT);
  EXPECT_EQ(pd->GetArray("t_2")->GetComponent(1, 0), 14);
  EXPECT_EQ(pd->GetNumberOfArrays(), 6);
}

TEST(PointCloudIO, ReadsBigEndianBinaryPlyWithFaces)
{
  Bytes b(true);
  const float xyz[3][3] = { { 1.5f, -2.f, 3.25f }, { 0.1f, 0.2f, 0.3f }, { -1e6f, 7.f, 0.f } };
  for (int i = 0; i < 3; ++i)
  {
    b.Put(xyz[i][0]).Put(xyz[i][1]).Put(xyz[i][2]);
    b.Put(0.f).Put(0.f).Put(-1.f);
    b.Put<std::uint8_t>(10 * i).Put<std::uint8_t>(20 * i).Put<std::uint8_t>(30 * i);
    b.Put<double>(0.5 * i).Put<std::int16_t>(-i);
  }
  b.Put<std::uint8_t>(3).Put<std::int32_t>(0).Put<std::int32_t>(1).Put<std::int32_t>(2);
  const std::string path = WriteFile("big_endian.ply",
    "ply\nformat binary_big_endian 1.0\nelement vertex 3\n"
    "property float x\nproperty float y\nproperty float z\n"
    "property float nx\nproperty float ny\nproperty float nz\n"
    "property uchar red\nproperty uchar green\nproperty uchar blue\n"
    "property double quality\nproperty short id\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n" +
      b.Data);
  const ReadResult r = Read(path);
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 3));
  EXPECT_EQ(r.Cloud->GetPoints()->GetDataType(), VTK_FLOAT);
  ExpectPoints(r.Cloud, { { 1.5, -2, 3.25 }, { 0.1f, 0.2f, 0.3f }, { -1e6, 7, 0 } });
  ExpectNormals(r.Cloud, { { 0, 0, -1 }, { 0, 0, -1 }, { 0, 0, -1 } });
  vtkDataArray* rgb = r.Cloud->GetPointData()->GetArray("RGB");
  ASSERT_NE(rgb, nullptr);
  EXPECT_EQ(rgb->GetComponent(2, 0), 20);
  EXPECT_EQ(rgb->GetComponent(2, 2), 60);
  ASSERT_NE(r.Cloud->GetPointData()->GetArray("quality"), nullptr);
  EXPECT_EQ(r.Cloud->GetPointData()->GetArray("quality")->GetComponent(2, 0), 1.0);
  ASSERT_NE(r.Cloud->GetPointData()->GetArray("id"), nullptr);
  EXPECT_EQ(r.Cloud->GetPointData()->GetArray("id")->GetComponent(1, 0), -1);
}

TEST(PointCloudIO, ReadsBinaryPlyWhoseVerticesFollowAListElement)
{
  Bytes b(false);
  // Two faces (3 and 4 indices) come first and must be skipped.
  b.Put<std::uint8_t>(3).Put<std::int32_t>(0).Put<std::int32_t>(1).Put<std::int32_t>(2);
  b.Put<std::uint8_t>(4)
    .Put<std::int32_t>(0)
    .Put<std::int32_t>(1)
    .Put<std::int32_t>(2)
    .Put<std::int32_t>(0);
  b.Put(1.f).Put(2.f).Put(3.f).Put(4.f).Put(5.f).Put(6.f);
  const std::string path = WriteFile("faces_first.ply",
    "ply\nformat binary_little_endian 1.0\nelement face 2\n"
    "property list uchar int vertex_indices\nelement vertex 2\n"
    "property float x\nproperty float y\nproperty float z\nend_header\n" +
      b.Data);
  const ReadResult r = Read(path);
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 2));
  ExpectPoints(r.Cloud, { { 1, 2, 3 }, { 4, 5, 6 } });
  EXPECT_EQ(r.Cloud->GetPointData()->GetNumberOfArrays(), 0);
}

TEST(PointCloudIO, ReadsXyzWithCommentsCommasAndBlankLines)
{
  const std::string path = WriteFile("comments.XYZ",
    "# a comment\n"
    "// another comment\n"
    "\n"
    "1, 2, 3, 0, 0, 1\r\n"
    "   \t\n"
    "-1.5,2.5,-3.5,0,1,0\n"
    "  # indented comment\n"
    "1e-3 2E2 -0 1 0 0\n");
  const ReadResult r = Read(path);
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 3));
  ExpectPoints(r.Cloud, { { 1, 2, 3 }, { -1.5, 2.5, -3.5 }, { 1e-3, 200, 0 } });
  ExpectNormals(r.Cloud, { { 0, 0, 1 }, { 0, 1, 0 }, { 1, 0, 0 } });
}

TEST(PointCloudIO, ReadsCsvWithHeaderAndTxt)
{
  ReadResult r = Read(WriteFile("cloud.csv", "x,y,z\n0.25,0.5,0.75\n1,2,3\n"));
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 2));
  ExpectPoints(r.Cloud, { { 0.25, 0.5, 0.75 }, { 1, 2, 3 } });
  EXPECT_EQ(r.Cloud->GetPointData()->GetNormals(), nullptr);

  r = Read(WriteFile("cloud.txt", "10 20 30\n40 50 60\n70 80 90\n"));
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 3));
  ExpectPoints(r.Cloud, { { 10, 20, 30 }, { 40, 50, 60 }, { 70, 80, 90 } });
}

TEST(PointCloudIO, ReadsPtsWithCountLine)
{
  ReadResult r = Read(WriteFile("cloud.pts", "3\n1 1 1\n2 2 2\n3 3 3.5\n"));
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 3));
  ExpectPoints(r.Cloud, { { 1, 1, 1 }, { 2, 2, 2 }, { 3, 3, 3.5 } });
  // Without the count line too.
  r = Read(WriteFile("nocount.pts", "1 1 1\n2 2 2\n"));
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 2));
  // A count that disagrees with the data is an error (a truncated file, most likely).
  const std::string bad = WriteFile("badcount.pts", "5\n1 1 1\n2 2 2\n");
  ExpectFailure(Read(bad), { bad, "line 1", "5" });
}

TEST(PointCloudIO, ReadsAsciiPcdWithColourBetweenCoordinates)
{
  // rgb between y and z; 4278255360 = 0xFF00FF00 (PCL prints the packed colour as an integer);
  // the second point's colour is the float whose bits are 0x00102030.
  float packed;
  const std::uint32_t bits = 0x00102030u;
  std::memcpy(&packed, &bits, 4);
  char floatText[64];
  std::snprintf(floatText, sizeof(floatText), "%.9g", packed);
  const std::string path = WriteFile("ascii.pcd",
    "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"
    "FIELDS x y rgb z normal_z normal_x normal_y curvature\n"
    "SIZE 4 4 4 4 4 4 4 4\nTYPE F F F F F F F F\nCOUNT 1 1 1 1 1 1 1 1\n"
    "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n"
    "1 2 4278255360 3 1 0 0 0.5\n"
    "-4.5 5 " +
      std::string(floatText) + " 6.25 0 1 0 0.25\n");
  const ReadResult r = Read(path);
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 2));
  ExpectPoints(r.Cloud, { { 1, 2, 3 }, { -4.5, 5, 6.25 } });
  ExpectNormals(r.Cloud, { { 0, 0, 1 }, { 1, 0, 0 } });
  vtkDataArray* rgb = r.Cloud->GetPointData()->GetArray("RGB");
  ASSERT_NE(rgb, nullptr);
  EXPECT_EQ(rgb->GetComponent(0, 0), 0);
  EXPECT_EQ(rgb->GetComponent(0, 1), 255);
  EXPECT_EQ(rgb->GetComponent(0, 2), 0);
  EXPECT_EQ(rgb->GetComponent(1, 0), 0x10);
  EXPECT_EQ(rgb->GetComponent(1, 1), 0x20);
  EXPECT_EQ(rgb->GetComponent(1, 2), 0x30);
}

TEST(PointCloudIO, ReadsBinaryPcdWithIntensityBetweenCoordinates)
{
  Bytes b(false);
  const double xyz[2][3] = { { 0.125, -7, 1e-5 }, { 3, 4, 5 } };
  for (int i = 0; i < 2; ++i)
  {
    // x (F8), intensity (F4), y (F8), a 3-count U1 field, z (F8), normals (F4 x3)
    b.Put(xyz[i][0]).Put(100.f * i).Put(xyz[i][1]);
    b.Put<std::uint8_t>(1).Put<std::uint8_t>(2).Put<std::uint8_t>(3);
    b.Put(xyz[i][2]).Put(0.f).Put(1.f).Put(0.f);
  }
  const std::string path = WriteFile("binary.pcd",
    "VERSION .7\nFIELDS x intensity y tag z normal_x normal_y normal_z\n"
    "SIZE 8 4 8 1 8 4 4 4\nTYPE F F F U F F F F\nCOUNT 1 1 1 3 1 1 1 1\n"
    "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA binary\n" +
      b.Data);
  const ReadResult r = Read(path);
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 2));
  EXPECT_EQ(r.Cloud->GetPoints()->GetDataType(), VTK_DOUBLE);
  ExpectPoints(r.Cloud, { { 0.125, -7, 1e-5 }, { 3, 4, 5 } });
  ExpectNormals(r.Cloud, { { 0, 1, 0 }, { 0, 1, 0 } });
  EXPECT_EQ(r.Cloud->GetPointData()->GetNumberOfArrays(), 1); // intensity and tag skipped
}

TEST(PointCloudIO, ReadsOffVertices)
{
  ReadResult r = Read(WriteFile("cube.off",
    "OFF\n# a unit square\n4 2 0\n0 0 0\n1 0 0\n1 1 0 # corner\n0 1 0.5\n3 0 1 2\n3 0 2 3\n"));
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 4));
  ExpectPoints(r.Cloud, { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0.5 } });
  // Counts on the keyword line, normals and colours per vertex.
  r = Read(WriteFile("normals.off", "NCOFF 2 0 0\n1 2 3 0 0 1 255 0 0 255\n4 5 6 1 0 0 0 255 0\n"));
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 2));
  ExpectPoints(r.Cloud, { { 1, 2, 3 }, { 4, 5, 6 } });
  ExpectNormals(r.Cloud, { { 0, 0, 1 }, { 1, 0, 0 } });
}

TEST(PointCloudIO, ReadsObjVertices)
{
  const ReadResult r = Read(WriteFile("mesh.obj",
    "# obj\nmtllib x.mtl\no thing\nv 1 2 3\nv 4.5 5.5 6.5 1.0\nvn 0 0 1\nvt 0.5 0.5\n"
    "v -1 -2 -3 0.5 0.5 0.5\nusemtl m\nf 1//1 2//1 3//1\n"));
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 3));
  ExpectPoints(r.Cloud, { { 1, 2, 3 }, { 4.5, 5.5, 6.5 }, { -1, -2, -3 } });
  EXPECT_EQ(r.Cloud->GetPointData()->GetNumberOfArrays(), 0);
}

//------------------------------------------------------------------------------------------------
// Meshes (ReadFaces): faces become polygons with the file's point ids, checked like the vertices.

namespace
{
// A tetrahedron: corner 0 at the origin, corners 1, 2, 3 on the axes; faces wound outwards.
const std::vector<std::vector<double>> TetraPoints = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 },
  { 0, 0, 1 } };
const std::vector<std::vector<vtkIdType>> TetraFaces = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 },
  { 1, 2, 3 } };

// The tetrahedron as an ascii PLY; each face line carries a flag before the vertex indices and
// a texture-coordinate list after them, both to be skipped.
std::string AsciiTetraPly(bool facesFirst,
  const std::string& faceLines = "7 3 0 2 1 2 0.5 0.5\n7 3 0 1 3 0\n"
                                 "7 3 0 3 2 0\n7 3 1 2 3 0\n")
{
  const std::string vertexHeader =
    "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string faceHeader = "element face 4\nproperty uchar flags\n"
                                 "property list uchar int vertex_indices\n"
                                 "property list uchar float texcoord\n";
  const std::string vertexLines = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  return "ply\nformat ascii 1.0\n" +
    (facesFirst ? faceHeader + vertexHeader : vertexHeader + faceHeader) + "end_header\n" +
    (facesFirst ? faceLines + vertexLines : vertexLines + faceLines);
}

// The tetrahedron (or other `faces` over its 4 corners) as a binary PLY whose vertex-index lists
// have CountT counts and IndexT indices, called `countType` and `indexType` in the header. Each
// face has a uchar flag before its index list and a float list of 2 texture coordinates after.
template<typename CountT, typename IndexT>
std::string BinaryTetraPly(const std::string& countType, const std::string& indexType,
  bool bigEndian, bool facesFirst, const std::string& listName = "vertex_indices",
  const std::vector<std::vector<vtkIdType>>& faces = TetraFaces)
{
  Bytes vertexData(bigEndian);
  for (const auto& p : TetraPoints)
  {
    vertexData.Put(static_cast<float>(p[0]))
      .Put(static_cast<float>(p[1]))
      .Put(static_cast<float>(p[2]));
  }
  Bytes faceData(bigEndian);
  for (const auto& f : faces)
  {
    faceData.Put<std::uint8_t>(7).Put(static_cast<CountT>(f.size()));
    for (const vtkIdType id : f)
    {
      faceData.Put(static_cast<IndexT>(id));
    }
    faceData.Put<std::uint8_t>(2).Put(0.25f).Put(0.75f);
  }
  const std::string vertexHeader =
    "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string faceHeader = "element face " + std::to_string(faces.size()) +
    "\nproperty uchar flags\nproperty list " + countType + " " + indexType + " " + listName +
    "\nproperty list uchar float texcoord\n";
  return std::string("ply\nformat binary_") + (bigEndian ? "big" : "little") + "_endian 1.0\n" +
    (facesFirst ? faceHeader + vertexHeader : vertexHeader + faceHeader) + "end_header\n" +
    (facesFirst ? faceData.Data + vertexData.Data : vertexData.Data + faceData.Data);
}

// A unit cube: 8 corners, 6 quads, some faces followed by a colour (r g b, r g b a, or a
// colour-map index).
const std::string CubeOff = "OFF\n8 6 12\n"
                            "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                            "4 0 3 2 1\n"
                            "4 4 5 6 7 255 0 0\n"
                            "4 0 1 5 4 0.5 0.5 0.5 1\n"
                            "4 1 2 6 5 3\n"
                            "4 2 3 7 6\n"
                            "4 3 0 4 7 # last\n";
const std::vector<std::vector<vtkIdType>> CubeFaces = { { 0, 3, 2, 1 }, { 4, 5, 6, 7 },
  { 0, 1, 5, 4 }, { 1, 2, 6, 5 }, { 2, 3, 7, 6 }, { 3, 0, 4, 7 } };

// Every form of face vertex (i, i/t, i//n, i/t/n), and negative indices, which count back from
// the last vertex defined so far (5 of them for the last two faces).
const std::string FormsObj = "# forms\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                             "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
                             "f 1 2 3\n"
                             "f 1/1 3/3 4/4\n"
                             "f 1//1 2//1 4//1\n"
                             "g side\nf 2/2/1 3/3/1 4/4/1\n"
                             "v 0 0 1\n"
                             "f -1 -5 -4\n"
                             "f -2/1/1 -3//1 5 -4/2\n";
const std::vector<std::vector<vtkIdType>> FormsFaces = { { 0, 1, 2 }, { 0, 2, 3 }, { 0, 1, 3 },
  { 1, 2, 3 }, { 4, 0, 1 }, { 3, 2, 4, 1 } };
} // namespace

TEST(PointCloudIO, ReadFacesIsOffByDefault)
{
  vtkNew<vtkPointCloudReader> reader;
  EXPECT_EQ(reader->GetReadFaces(), 0);
}

TEST(PointCloudIO, ReadsAsciiPlyFaces)
{
  for (const bool facesFirst : { false, true })
  {
    const std::string path =
      WriteFile(facesFirst ? "tetra_faces_first.ply" : "tetra.ply", AsciiTetraPly(facesFirst));
    ASSERT_NO_FATAL_FAILURE(ExpectMesh(Read(path, true), 4, TetraFaces));
    ReadResult r = Read(path, true);
    ExpectPoints(r.Cloud, TetraPoints);
    // Without ReadFaces: the same file is the usual point cloud.
    r = Read(path);
    ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 4));
    ExpectPoints(r.Cloud, TetraPoints);
  }
}

TEST(PointCloudIO, ReadsBinaryPlyFacesOfEveryListType)
{
  struct Case
  {
    std::string Name;
    std::string Contents;
  };
  const std::vector<Case> cases = {
    { "le_uchar_int.ply",
      BinaryTetraPly<std::uint8_t, std::int32_t>("uchar", "int", false, false) },
    { "le_uchar_uint.ply",
      BinaryTetraPly<std::uint8_t, std::uint32_t>("uchar", "uint", false, false, "vertex_index") },
    { "le_faces_first.ply",
      BinaryTetraPly<std::uint8_t, std::int32_t>("uchar", "int", false, true) },
    { "be_ushort_short.ply",
      BinaryTetraPly<std::uint16_t, std::int16_t>("ushort", "short", true, false) },
    { "be_int_uchar_first.ply",
      BinaryTetraPly<std::int32_t, std::uint8_t>("int32", "uint8", true, true) },
  };
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.Name);
    const std::string path = WriteFile(c.Name, c.Contents);
    ReadResult r = Read(path, true);
    ASSERT_NO_FATAL_FAILURE(ExpectMesh(r, 4, TetraFaces));
    ExpectPoints(r.Cloud, TetraPoints);
    r = Read(path);
    ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 4));
    ExpectPoints(r.Cloud, TetraPoints);
  }
}

TEST(PointCloudIO, ReadsPlyPolygonsOfAnySizeAndPlyWithoutFacesAsACloud)
{
  // A quad and a triangle stay as they are (no triangulation).
  const std::string mixed = WriteFile("mixed.ply",
    BinaryTetraPly<std::uint8_t, std::int32_t>(
      "uchar", "int", false, false, "vertex_indices", { { 0, 1, 3, 2 }, { 1, 2, 3 } }));
  ASSERT_NO_FATAL_FAILURE(ExpectMesh(Read(mixed, true), 4, { { 0, 1, 3, 2 }, { 1, 2, 3 } }));
  // No face element, or an empty one: the point cloud with vertex cells.
  const std::string noFaces = WriteFile("no_faces.ply",
    "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
    "property float z\nend_header\n1 2 3\n4 5 6\n");
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(Read(noFaces, true), 2));
  const std::string emptyFaces = WriteFile("empty_faces.ply",
    "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
    "property float z\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n"
    "1 2 3\n4 5 6\n");
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(Read(emptyFaces, true), 2));
}

TEST(PointCloudIO, TruncatedAsciiPlyFacesAreAnError)
{
  // Header: 11 lines, vertices on lines 12-15, faces on lines 16-19.
  const std::string cutLine = WriteFile("tetra_cut_line.ply",
    AsciiTetraPly(false, "7 3 0 2 1 2 0.5 0.5\n7 3 0 1 3 0\n7 3 0 3 2 0\n7 3 1 2\n"));
  ExpectFailure(Read(cutLine, true), { cutLine, "line 19", "face 3", "fewer values" });
  const std::string cutFile =
    WriteFile("tetra_cut_file.ply", AsciiTetraPly(false, "7 3 0 2 1 2 0.5 0.5\n7 3 0 1 3 0\n"));
  ExpectFailure(Read(cutFile, true), { cutFile, "after 2 of the 4 items of element 'face'" });
  // Faces first: the vertices are cut instead, after the faces were read.
  const std::string cutVertices = WriteFile(
    "tetra_cut_vertices.ply", AsciiTetraPly(true).substr(0, AsciiTetraPly(true).size() - 6));
  ExpectFailure(
    Read(cutVertices, true), { cutVertices, "after 3 of the 4 items of element 'vertex'" });
}

TEST(PointCloudIO, TruncatedBinaryPlyFacesAreAnError)
{
  // A face takes 1 (flag) + 1 (count) + 3 x 4 (indices) + 1 + 2 x 4 (texcoord) = 23 bytes.
  const std::string bytes =
    BinaryTetraPly<std::uint8_t, std::int32_t>("uchar", "int", false, false);
  const struct
  {
    size_t Cut;
    const char* Face;
  } cuts[] = { { 1, "face 3 of 4" }, { 23, "face 3 of 4" }, { 24, "face 2 of 4" },
    { 3 * 23 - 5, "face 1 of 4" }, { 4 * 23, "face 0 of 4" } };
  for (const auto& cut : cuts)
  {
    const std::string path =
      WriteFile("tetra_truncated.ply", bytes.substr(0, bytes.size() - cut.Cut));
    ExpectFailure(Read(path, true), { path, "truncated binary PLY", cut.Face });
  }
  // A face count beyond the bytes that follow the header is refused before any reading.
  std::string huge = bytes;
  huge.replace(huge.find("element face 4"), 14, "element face 4000000000000");
  const std::string hugePath = WriteFile("tetra_huge_faces.ply", huge);
  ExpectFailure(Read(hugePath, true), { hugePath, "truncated PLY", "4000000000000 faces" });
}

TEST(PointCloudIO, BadPlyFacesAreErrorsNamingTheFace)
{
  const std::string outside = WriteFile("tetra_outside.ply",
    AsciiTetraPly(false, "7 3 0 2 1 2 0.5 0.5\n7 3 0 1 3 0\n7 3 0 4 2 0\n7 3 1 2 3 0\n"));
  ExpectFailure(
    Read(outside, true), { outside, "line 18", "face 2", "vertex index 4 is outside [0, 4)" });
  const std::string negative = WriteFile("tetra_negative.ply",
    AsciiTetraPly(false, "7 3 0 2 -1 0\n7 3 0 1 3 0\n7 3 0 3 2 0\n7 3 1 2 3 0\n"));
  ExpectFailure(Read(negative, true), { negative, "line 16", "face 0", "-1 is outside" });
  const std::string fraction = WriteFile("tetra_fraction.ply",
    AsciiTetraPly(false, "7 3 0 2 1 0\n7 3 0 1.5 3 0\n7 3 0 3 2 0\n7 3 1 2 3 0\n"));
  ExpectFailure(Read(fraction, true), { fraction, "line 17", "face 1", "1.5 is not an integer" });
  const std::string segment = WriteFile("tetra_segment.ply",
    AsciiTetraPly(false, "7 3 0 2 1 0\n7 3 0 1 3 0\n7 2 0 3 0\n7 3 1 2 3 0\n"));
  ExpectFailure(Read(segment, true), { segment, "line 18", "face 2 has 2 vertices" });

  // Binary: the largest uint, and an int index equal to the vertex count.
  const std::string bigUint = WriteFile("tetra_big_uint.ply",
    BinaryTetraPly<std::uint8_t, std::uint32_t>(
      "uchar", "uint", false, false, "vertex_indices", { { 0, 1, 2 }, { 0, 1, 0xffffffffLL } }));
  ExpectFailure(
    Read(bigUint, true), { bigUint, "face 1", "vertex index 4294967295 is outside [0, 4)" });
  const std::string four = WriteFile("tetra_four.ply",
    BinaryTetraPly<std::uint8_t, std::int32_t>(
      "uchar", "int", true, true, "vertex_indices", { { 0, 1, 2 }, { 1, 2, 3 }, { 4, 1, 2 } }));
  ExpectFailure(Read(four, true), { four, "face 2", "vertex index 4 is outside [0, 4)" });
  const std::string single = WriteFile("tetra_single.ply",
    BinaryTetraPly<std::uint8_t, std::int32_t>(
      "uchar", "int", false, false, "vertex_indices", { { 0 } }));
  ExpectFailure(Read(single, true), { single, "face 0 has 1 vertices" });

  // A face element without a vertex-index list, and float indices.
  const std::string noList = WriteFile("tetra_no_list.ply",
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int corners\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  ExpectFailure(Read(noList, true), { noList, "line 7", "vertex_indices" });
  // Without ReadFaces the face element is not looked at.
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(Read(noList), 3));
  const std::string floatList = WriteFile("tetra_float_list.ply",
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar float vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  ExpectFailure(Read(floatList, true), { floatList, "line 7", "not integers" });
}

TEST(PointCloudIO, ReadsOffFaces)
{
  const std::string path = WriteFile("cube_faces.off", CubeOff);
  ReadResult r = Read(path, true);
  ASSERT_NO_FATAL_FAILURE(ExpectMesh(r, 8, CubeFaces));
  ExpectPoints(r.Cloud,
    { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 },
      { 0, 1, 1 } });
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(Read(path), 8));
  // A face count of 0: the point cloud.
  ASSERT_NO_FATAL_FAILURE(
    ExpectCloud(Read(WriteFile("no_faces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), true), 3));
}

TEST(PointCloudIO, BadOffFacesAreErrorsNamingTheFace)
{
  // Lines 3-10 hold the vertices, lines 11-16 the faces.
  const auto cube = [](const std::string& faces)
  { return CubeOff.substr(0, CubeOff.find("4 0 3 2 1\n")) + faces; };
  const std::string cut = WriteFile("cube_cut.off", cube("4 0 3 2 1\n4 4 5 6 7\n"));
  ExpectFailure(Read(cut, true), { cut, "after 2 of the 6 faces" });
  const std::string outside =
    WriteFile("cube_outside.off", cube("4 0 3 2 1\n4 4 5 6 7\n4 0 1 8 4\n"));
  ExpectFailure(
    Read(outside, true), { outside, "line 13", "face 2", "vertex index 8 is outside [0, 8)" });
  const std::string fewer = WriteFile("cube_fewer.off", cube("4 0 3 2 1\n5 4 5 6 7\n"));
  ExpectFailure(Read(fewer, true), { fewer, "line 12", "face 1", "fewer than the 5" });
  const std::string extra = WriteFile("cube_extra.off", cube("4 0 3 2 1 0.5 0.5\n"));
  ExpectFailure(Read(extra, true), { extra, "line 11", "face 0", "2 values after" });
  const std::string noCount = WriteFile("no_face_count.off", "OFF\n3\n0 0 0\n1 0 0\n0 1 0\n");
  ExpectFailure(Read(noCount, true), { noCount, "line 2", "face count" });
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(Read(noCount), 3));
  // A mesh cannot drop a vertex: its faces would point at the wrong ones.
  const std::string nan =
    WriteFile("nan_mesh.off", "OFF\n4 2 0\n0 0 0\nnan 0 0\n1 1 0\n0 1 inf\n3 0 1 2\n3 0 2 3\n");
  ExpectFailure(Read(nan, true), { nan, "mesh has 2 non-finite vertices" });
  const ReadResult r = Read(nan);
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 2));
  EXPECT_EQ(r.Dropped, 2);
}

TEST(PointCloudIO, ReadsObjFacesOfEveryForm)
{
  const std::string path = WriteFile("forms.obj", FormsObj);
  ReadResult r = Read(path, true);
  ASSERT_NO_FATAL_FAILURE(ExpectMesh(r, 5, FormsFaces));
  ExpectPoints(r.Cloud, { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 } });
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(Read(path), 5));
  // Only v lines: the point cloud.
  ASSERT_NO_FATAL_FAILURE(
    ExpectCloud(Read(WriteFile("no_faces.obj", "v 0 0 0\nv 1 0 0\n"), true), 2));
}

TEST(PointCloudIO, BadObjFacesAreErrorsNamingTheFace)
{
  // 3 vertices on lines 1-3, faces from line 4.
  const std::string vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const struct
  {
    const char* Name;
    const char* Faces;
    std::vector<std::string> Parts;
  } cases[] = {
    { "obj_outside.obj", "f 1 2 3\nf 1 2 4\n", { "line 5", "face 1", "vertex index 4" } },
    { "obj_zero.obj", "f 0 1 2\n", { "line 4", "face 0", "vertex index 0" } },
    { "obj_negative.obj", "f 1 2 3\nf -1 -2 -4\n", { "line 5", "face 1", "vertex index -4" } },
    // A face may only use the vertices defined before it.
    { "obj_forward.obj", "f 1 2 4\nv 1 1 1\n", { "line 4", "face 0", "3 'v' lines" } },
    { "obj_token.obj", "f 1 2/x 3\n", { "line 4", "face 0", "'2/x'" } },
    { "obj_slashes.obj", "f 1 2/1/1/1 3\n", { "line 4", "'2/1/1/1'" } },
    { "obj_empty_normal.obj", "f 1 2// 3\n", { "line 4", "'2//'" } },
    { "obj_segment.obj", "f 1 2\n", { "line 4", "face 0 has 2 vertices" } },
  };
  for (const auto& c : cases)
  {
    SCOPED_TRACE(c.Name);
    const std::string path = WriteFile(c.Name, vertices + c.Faces);
    std::vector<std::string> parts = c.Parts;
    parts.push_back(path);
    ExpectFailure(Read(path, true), parts);
  }
}

TEST(PointCloudIO, ReadsVtpPolygonsAndStrips)
{
  // One vertex cell, one line, two polygons and one strip over 5 points.
  const std::string vtp =
    "<?xml version=\"1.0\"?>\n"
    "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    "<PolyData><Piece NumberOfPoints=\"5\" NumberOfVerts=\"1\" NumberOfLines=\"1\" "
    "NumberOfStrips=\"1\" NumberOfPolys=\"2\">\n"
    "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">"
    "0 0 0 1 0 0 1 1 0 0 1 0 0.5 0.5 1</DataArray></Points>\n"
    "<Verts><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">4</DataArray>"
    "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">1</DataArray></Verts>\n"
    "<Lines><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 4</DataArray>"
    "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">2</DataArray></Lines>\n"
    "<Strips><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 4 2"
    "</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">4</DataArray>"
    "</Strips>\n"
    "<Polys><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">POLYS</DataArray>"
    "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">3 7</DataArray></Polys>\n"
    "</Piece></PolyData></VTKFile>\n";
  const auto withPolys = [&](const std::string& polys)
  {
    std::string text = vtp;
    return text.replace(text.find("POLYS"), 5, polys);
  };
  const std::string path = WriteFile("mesh.vtp", withPolys("0 1 2 0 2 3 4"));
  ReadResult r = Read(path, true);
  ASSERT_TRUE(r.Errors.empty()) << r.Errors.front();
  ASSERT_EQ(r.Cloud->GetNumberOfPoints(), 5);
  EXPECT_EQ(r.Cloud->GetNumberOfVerts(), 0);
  EXPECT_EQ(r.Cloud->GetNumberOfLines(), 0);
  ASSERT_EQ(r.Cloud->GetNumberOfStrips(), 1);
  ASSERT_EQ(r.Cloud->GetNumberOfPolys(), 2);
  vtkNew<vtkIdList> ids;
  r.Cloud->GetPolys()->GetCellAtId(1, ids);
  ASSERT_EQ(ids->GetNumberOfIds(), 4);
  EXPECT_EQ(ids->GetId(0), 0);
  EXPECT_EQ(ids->GetId(1), 2);
  EXPECT_EQ(ids->GetId(2), 3);
  EXPECT_EQ(ids->GetId(3), 4);
  r.Cloud->GetStrips()->GetCellAtId(0, ids);
  ASSERT_EQ(ids->GetNumberOfIds(), 4);
  EXPECT_EQ(ids->GetId(2), 4);
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(Read(path), 5));
  // Strips alone make a mesh too.
  std::string stripsOnly = withPolys("");
  stripsOnly.erase(
    stripsOnly.find("<Polys>"), stripsOnly.find("</Polys>") + 8 - stripsOnly.find("<Polys>"));
  stripsOnly.replace(stripsOnly.find("NumberOfPolys=\"2\""), 17, "NumberOfPolys=\"0\"");
  r = Read(WriteFile("strips.vtp", stripsOnly), true);
  ASSERT_TRUE(r.Errors.empty()) << r.Errors.front();
  EXPECT_EQ(r.Cloud->GetNumberOfVerts(), 0);
  EXPECT_EQ(r.Cloud->GetNumberOfPolys(), 0);
  EXPECT_EQ(r.Cloud->GetNumberOfStrips(), 1);
  // A polygon using a point the file does not hold.
  const std::string bad = WriteFile("mesh_bad_id.vtp", withPolys("0 1 2 0 2 3 9"));
  ExpectFailure(Read(bad, true), { bad, "polygons", "9", "[0, 5)" });
}

TEST(PointCloudIO, ReadFacesOnAPointCloudFormatGivesTheCloud)
{
  const ReadResult r = Read(WriteFile("faces.xyz", "1 2 3\nnan 0 0\n4 5 6\n"), true);
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 2));
  EXPECT_EQ(r.Dropped, 1); // no faces: non-finite points are dropped as usual
}

TEST(PointCloudIO, ExtensionsAreCaseInsensitive)
{
  EXPECT_EQ(vtkPointCloudReader::CanReadFile("a/b.PLY"), 1);
  EXPECT_EQ(vtkPointCloudReader::CanReadFile("b.Pcd"), 1);
  EXPECT_EQ(vtkPointCloudReader::CanReadFile("b.stl"), 0);
  EXPECT_EQ(vtkPointCloudReader::CanReadFile("noextension"), 0);
  EXPECT_EQ(vtkPointCloudReader::CanReadFile(nullptr), 0);
  EXPECT_STREQ(vtkPointCloudReader::GetSupportedExtensions(),
    ".ply .xyz .txt .pts .csv .pcd .vtp .vtu .off .obj");
  EXPECT_EQ(vtkPointCloudWriter::CanWriteFile("c.XYZ"), 1);
  EXPECT_EQ(vtkPointCloudWriter::CanWriteFile("c.pcd"), 0);
  EXPECT_STREQ(vtkPointCloudWriter::GetSupportedExtensions(), ".ply .xyz .vtp");
}

//------------------------------------------------------------------------------------------------
// Bad files: an error naming the file (and line), an empty output, never a crash.

TEST(PointCloudIO, TruncatedBinaryPlyIsAnError)
{
  auto cloud = MakeCloud(100, false);
  const std::string good = OutputPath("to_truncate.ply");
  ASSERT_EQ(Write(cloud, good).Status, 1);
  std::ifstream in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const size_t cut : { size_t(1), size_t(37), bytes.size() / 2 })
  {
    // The vertex element has a fixed size: the header tells how many bytes must follow it.
    const std::string path = WriteFile("truncated.ply", bytes.substr(0, bytes.size() - cut));
    ExpectFailure(Read(path), { path, "truncated", "100 vertices", "bytes" });
  }
}

TEST(PointCloudIO, TruncatedAsciiPlyIsAnError)
{
  // vtkPLYReader crashes on this file.
  const std::string path = WriteFile("truncated_ascii.ply",
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nend_header\n1 2 3\n4 5 6\n7 8\n");
  ExpectFailure(Read(path), { path, "line 10", "vertex 2" });
  const std::string shortFile = WriteFile("short_ascii.ply",
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nend_header\n1.000 2.000 3.000\n4.000 5.000 6.000\n");
  ExpectFailure(Read(shortFile), { shortFile, "after 2 of the 3" });
  // A count far beyond what the data could hold is refused before any allocation.
  const std::string huge = WriteFile("huge_count.ply",
    "ply\nformat ascii 1.0\nelement vertex 4000000000000\nproperty float x\nproperty float y\n"
    "property float z\nend_header\n1 2 3\n");
  ExpectFailure(Read(huge), { huge, "truncated", "4000000000000" });
}

TEST(PointCloudIO, TruncatedVtpIsAnError)
{
  auto cloud = MakeCloud(2000, true);
  const std::string good = OutputPath("to_truncate.vtp");
  ASSERT_EQ(Write(cloud, good).Status, 1);
  std::ifstream in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Cut inside the point and point-data arrays (the cells, replaced by vertex cells, come last).
  for (const size_t keep : { bytes.size() / 4, bytes.size() / 2, 3 * bytes.size() / 4 })
  {
    const std::string path = WriteFile("truncated.vtp", bytes.substr(0, keep));
    ExpectFailure(Read(path), { path });
  }
}

namespace
{
// Base64 (RFC 4648), for the tests that corrupt encoded VTP data.
constexpr char Base64Alphabet[] =
  "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

std::string EncodeBase64(const std::string& bytes)
{
  std::string text;
  for (size_t i = 0; i < bytes.size(); i += 3)
  {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    std::uint32_t group = 0;
    for (size_t k = 0; k < 3; ++k)
    {
      group = group << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    }
    for (size_t k = 0; k < 4; ++k)
    {
      text += k <= n ? Base64Alphabet[(group >> (18 - 6 * k)) & 63] : '=';
    }
  }
  return text;
}

std::string DecodeBase64(const std::string& text)
{
  std::string bytes;
  for (size_t i = 0; i + 4 <= text.size(); i += 4)
  {
    std::uint32_t group = 0;
    size_t n = 3;
    for (size_t k = 0; k < 4; ++k)
    {
      const char* at = std::strchr(Base64Alphabet, text[i + k]);
      n -= text[i + k] == '=' ? 1 : 0;
      group = group << 6 |
        (text[i + k] == '=' || !at ? 0u : static_cast<std::uint32_t>(at - Base64Alphabet));
    }
    for (size_t k = 0; k < n; ++k)
    {
      bytes += static_cast<char>((group >> (16 - 8 * k)) & 255);
    }
  }
  return bytes;
}

// `file` with word `word` of the compression header at byte `at` set to `value` (32-bit words,
// little endian, as written here). With `base64`, the header is the base64 unit that starts at
// `at`: three words, then one per block.
std::string CorruptHeader(
  std::string file, size_t at, bool base64, size_t word, std::uint32_t value)
{
  if (!base64)
  {
    std::memcpy(&file[at + 4 * word], &value, 4);
    return file;
  }
  std::uint32_t blocks = 0;
  std::memcpy(&blocks, DecodeBase64(file.substr(at, 16)).data(), 4);
  const size_t chars = 4 * (((3 + blocks) * 4 + 2) / 3);
  std::string header = DecodeBase64(file.substr(at, chars));
  std::memcpy(&header[4 * word], &value, 4);
  file.replace(at, chars, EncodeBase64(header));
  return file;
}
} // namespace

// vtkXMLDataParser allocates and reads whatever the block headers of binary data say: corrupted
// headers must be an error, not a crash, in each encoding (raw appended as ParaView writes,
// base64 appended, and inline binary as this project writes).
TEST(PointCloudIO, VtpWithCorruptedBlockHeadersIsAnError)
{
  auto cloud = MakeCloud(3000, false);
  const std::string raw = WriteWithVtk<vtkXMLPolyDataWriter>(
    cloud, "to_corrupt_raw.vtp", VtkDataMode::AppendedRaw, vtkXMLWriterBase::ZLIB, false);
  const std::string base64 = WriteWithVtk<vtkXMLPolyDataWriter>(
    cloud, "to_corrupt_base64.vtp", VtkDataMode::AppendedBase64, vtkXMLWriterBase::ZLIB, false);
  const std::string inlined = OutputPath("to_corrupt_inline.vtp");
  ASSERT_EQ(Write(cloud, inlined).Status, 1);
  for (const std::string& good : { raw, base64, inlined })
  {
    SCOPED_TRACE(good);
    const std::string bytes = FileText(good);
    ASSERT_NE(bytes.find("header_type=\"UInt32\""), std::string::npos);
    ASSERT_NE(bytes.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
    // The header of the second array, the curvature (the point data come first, normals first).
    size_t at = 0;
    if (good == inlined)
    {
      const size_t second = bytes.find("format=\"binary\"", bytes.find("format=\"binary\"") + 1);
      ASSERT_NE(second, std::string::npos);
      at = bytes.find_first_not_of(" \t\r\n", bytes.find('>', second) + 1);
    }
    else
    {
      const size_t first = bytes.find(" offset=\"");
      const size_t second = bytes.find(" offset=\"", first + 1);
      ASSERT_NE(second, std::string::npos);
      at = bytes.find('_', bytes.find("<AppendedData")) + 1 + std::stoul(bytes.substr(second + 9));
    }
    // No blocks but a last block of 805306378 bytes (what a reviewed crashing file held), a last
    // block larger than the block size, a block count and a block size beyond the file.
    const bool encoded = good != raw;
    for (const std::string& broken :
      { CorruptHeader(bytes, at, encoded, 0, 0), CorruptHeader(bytes, at, encoded, 2, 1u << 30),
        CorruptHeader(bytes, at, encoded, 0, 1u << 30),
        CorruptHeader(bytes, at, encoded, 3, 1u << 30) })
    {
      ASSERT_EQ(broken.size(), bytes.size());
      const std::string path = WriteFile("corrupted.vtp", broken);
      ExpectFailure(Read(path), { path, "corrupted binary data", "'Curvature'" });
    }
    ASSERT_NO_FATAL_FAILURE(ExpectCloud(Read(good), 3000));
  }
  // Uncompressed data whose byte count runs past the end of the file.
  std::string uncompressed = FileText(WriteWithVtk<vtkXMLPolyDataWriter>(
    cloud, "to_corrupt_plain.vtp", VtkDataMode::AppendedRaw, vtkXMLWriterBase::NONE, false));
  const std::uint32_t huge = 1u << 30;
  std::memcpy(
    &uncompressed[uncompressed.find('_', uncompressed.find("<AppendedData")) + 1], &huge, 4);
  const std::string path = WriteFile("corrupted_plain.vtp", uncompressed);
  ExpectFailure(Read(path), { path, "corrupted binary data", "more bytes than the rest" });
}

TEST(PointCloudIO, PlyHeaderErrorsNameTheLine)
{
  const std::string noZ = WriteFile("noz.ply",
    "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 "
    "2\n");
  ExpectFailure(Read(noZ), { noZ, "line 3", "'z'" });
  const std::string badType = WriteFile(
    "badtype.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n1\n");
  ExpectFailure(Read(badType), { badType, "line 4" });
  const std::string notPly = WriteFile("notply.ply", "hello\n");
  ExpectFailure(Read(notPly), { notPly, "not a PLY file" });
}

TEST(PointCloudIO, LineWithTwoNumbersNamesTheLine)
{
  const std::string path = WriteFile("two_numbers.xyz", "# header\n1 2 3\n4 5\n7 8 9\n");
  ExpectFailure(Read(path), { path, "line 3", "found 2" });
  // The first data line decides: 2 numbers there is an error as well.
  const std::string first = WriteFile("two_first.xyz", "\n\n1 2\n");
  ExpectFailure(Read(first), { first, "line 3" });
  // A line with 6 numbers after lines of 3.
  const std::string mixed = WriteFile("mixed.txt", "1 2 3\n1 2 3 4 5 6\n");
  ExpectFailure(Read(mixed), { mixed, "line 2", "as on line 1" });
}

TEST(PointCloudIO, GarbageTokenNamesTheLine)
{
  const std::string path = WriteFile("garbage.xyz", "1 2 3\n1 2 3\n1 2 abc\n");
  ExpectFailure(Read(path), { path, "line 3", "'abc'" });
  const std::string numberGarbage = WriteFile("garbage2.csv", "1,2,3\n1,2,3x\n");
  ExpectFailure(Read(numberGarbage), { numberGarbage, "line 2", "'3x'" });
  const std::string emptyField = WriteFile("emptyfield.csv", "1,2,3\n1,,3\n");
  ExpectFailure(Read(emptyField), { emptyField, "line 2" });
  const std::string obj = WriteFile("bad.obj", "v 1 2 3\nv 1 2\n");
  ExpectFailure(Read(obj), { obj, "line 2" });
  const std::string off = WriteFile("bad.off", "OFF\n2 0 0\n1 2 3\n1 2 3 4\n");
  ExpectFailure(Read(off), { off, "line 4" });
}

TEST(PointCloudIO, NonFinitePointsAreDroppedAndCounted)
{
  const std::string path =
    WriteFile("nan.xyz", "1 2 3\nnan 0 0\n4 5 6\n0 inf 0\n0 0 -Infinity\n7 8 9\n");
  const ReadResult r = Read(path);
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(r, 3));
  ExpectPoints(r.Cloud, { { 1, 2, 3 }, { 4, 5, 6 }, { 7, 8, 9 } });
  EXPECT_EQ(r.Dropped, 3);
  ASSERT_EQ(r.Warnings.size(), 1u);
  EXPECT_NE(r.Warnings[0].find("3 points"), std::string::npos) << r.Warnings[0];

  // Binary PLY: the arrays of the dropped points go too.
  vtkNew<vtkPolyData> pd;
  vtkNew<vtkPoints> points;
  vtkNew<vtkIntArray> label;
  label->SetName("Label");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double values[5][3] = { { 0, 0, 0 }, { nan, 1, 1 }, { 2, 2, 2 }, { 3, nan, 3 },
    { 4, 4, 4 } };
  for (int i = 0; i < 5; ++i)
  {
    points->InsertNextPoint(values[i]);
    label->InsertNextValue(10 * i);
  }
  pd->SetPoints(points);
  pd->GetPointData()->AddArray(label);
  const std::string ply = OutputPath("nan.ply");
  ASSERT_EQ(Write(pd, ply).Status, 1);
  const ReadResult p = Read(ply);
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(p, 3));
  ExpectPoints(p.Cloud, { { 0, 0, 0 }, { 2, 2, 2 }, { 4, 4, 4 } });
  EXPECT_EQ(p.Dropped, 2);
  vtkDataArray* kept = p.Cloud->GetPointData()->GetArray("Label");
  ASSERT_NE(kept, nullptr);
  EXPECT_EQ(kept->GetComponent(0, 0), 0);
  EXPECT_EQ(kept->GetComponent(1, 0), 20);
  EXPECT_EQ(kept->GetComponent(2, 0), 40);

  // Nothing finite at all: an error.
  const std::string allNan = WriteFile("allnan.xyz", "nan nan nan\n");
  ExpectFailure(Read(allNan), { allNan });
}

TEST(PointCloudIO, EmptyUnknownAndMissingFilesAreErrors)
{
  const std::string empty = WriteFile("empty.xyz", "");
  ExpectFailure(Read(empty), { empty, "empty" });
  const std::string onlyComments = WriteFile("comments_only.xyz", "# nothing\n\n// here\n");
  ExpectFailure(Read(onlyComments), { onlyComments, "no points" });
  const std::string zeroVertices = WriteFile("zero.ply",
    "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\n"
    "property float y\nproperty float z\nend_header\n");
  ExpectFailure(Read(zeroVertices), { zeroVertices, "no points" });
  const std::string unknown = WriteFile("cloud.stl", "1 2 3\n");
  ExpectFailure(Read(unknown), { unknown, "unknown extension" });
  const std::string missing = OutputPath("does_not_exist.ply");
  ExpectFailure(Read(missing), { missing, "no such file" });
  const std::string missingVtp = OutputPath("does_not_exist.vtp");
  ExpectFailure(Read(missingVtp), { missingVtp });
  const std::string notVtp = WriteFile("not_really.vtp", "1 2 3\n");
  ExpectFailure(Read(notVtp), { notVtp });
  ExpectFailure(Read(""), { "no file name" });
}

TEST(PointCloudIO, BadPcdFilesAreErrors)
{
  const std::string header = "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                             "WIDTH 3\nHEIGHT 1\nPOINTS 3\n";
  Bytes b;
  for (int i = 0; i < 3; ++i)
  {
    b.Put(1.f).Put(2.f).Put(3.f);
  }
  const std::string truncated =
    WriteFile("truncated.pcd", header + "DATA binary\n" + b.Data.substr(0, 30));
  ExpectFailure(Read(truncated), { truncated, "truncated" });
  const std::string ok = WriteFile("complete.pcd", header + "DATA binary\n" + b.Data);
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(Read(ok), 3));
  const std::string compressed =
    WriteFile("compressed.pcd", header + "DATA binary_compressed\n" + b.Data);
  ExpectFailure(Read(compressed), { compressed, "not supported", "line 9" });
  const std::string noZ = WriteFile("noz.pcd",
    "VERSION .7\nFIELDS x y intensity\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\n"
    "HEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  ExpectFailure(Read(noZ), { noZ, "FIELDS", "line 2" });
  const std::string shortAscii = WriteFile("short.pcd", header + "DATA ascii\n1 2 3\n4 5\n7 8 9\n");
  ExpectFailure(Read(shortAscii), { shortAscii, "line 11" });
}

TEST(PointCloudIO, FailureAfterSuccessLeavesAnEmptyOutput)
{
  const std::string good = WriteFile("good.xyz", "1 2 3\n4 5 6\n");
  const std::string bad = WriteFile("bad.xyz", "1 2 3\n4 5\n");
  vtkNew<vtkPointCloudReader> reader;
  Messages messages;
  messages.Watch(reader);
  reader->SetFileName(good.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 2);
  reader->SetFileName(bad.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfVerts(), 0);
  ASSERT_EQ(messages.Errors.size(), 1u);
  reader->SetFileName(good.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 2);
  EXPECT_EQ(messages.Errors.size(), 1u);
}

//------------------------------------------------------------------------------------------------
// Writer failures: an error, Write() == 0, nothing on disk.

TEST(PointCloudIO, WriterRefusesUnknownExtensionNoInputAndEmptyName)
{
  auto cloud = MakeCloud(10, false);
  const std::string unknown = OutputPath("cloud.las");
  std::remove(unknown.c_str());
  WriteResult w = Write(cloud, unknown);
  EXPECT_EQ(w.Status, 0);
  ASSERT_EQ(w.Errors.size(), 1u);
  EXPECT_NE(w.Errors[0].find(unknown), std::string::npos);
  EXPECT_NE(w.Errors[0].find("unknown extension"), std::string::npos);
  EXPECT_FALSE(Exists(unknown));
  EXPECT_FALSE(Exists(unknown + ".tmp"));

  const std::string noInput = OutputPath("no_input.ply");
  std::remove(noInput.c_str());
  w = Write(nullptr, noInput);
  EXPECT_EQ(w.Status, 0);
  EXPECT_EQ(w.Errors.size(), 1u);
  EXPECT_FALSE(Exists(noInput));
  EXPECT_FALSE(Exists(noInput + ".tmp"));

  w = Write(cloud, "");
  EXPECT_EQ(w.Status, 0);
  EXPECT_EQ(w.Errors.size(), 1u);
}

TEST(PointCloudIO, WriterFailureLeavesNothingAndSuccessReplaces)
{
  auto cloud = MakeCloud(10, false);
  for (const char* ext : { ".ply", ".xyz", ".vtp" })
  {
    const std::string path = OutputPath("no_such_dir/cloud") + ext;
    const WriteResult w = Write(cloud, path);
    EXPECT_EQ(w.Status, 0) << ext;
    ASSERT_FALSE(w.Errors.empty()) << ext;
    // The user's file is named, not the temporary one written in its place.
    EXPECT_NE(w.Errors[0].find(path + ":"), std::string::npos) << w.Errors[0];
    EXPECT_EQ(w.Errors[0].find(".tmp"), std::string::npos) << w.Errors[0];
    EXPECT_FALSE(Exists(path + ".tmp"));
  }
  // An existing file is replaced, and no temporary file stays behind.
  const std::string path = WriteFile("replace.xyz", "this is not a point cloud\n");
  ASSERT_EQ(Write(cloud, path).Status, 1);
  EXPECT_FALSE(Exists(path + ".tmp"));
  ASSERT_NO_FATAL_FAILURE(ExpectCloud(Read(path), 10));
}

TEST(PointCloudIO, WritesAndReadsAnEmptyCloudConsistently)
{
  vtkNew<vtkPolyData> empty;
  const std::string path = OutputPath("empty_cloud.ply");
  ASSERT_EQ(Write(empty, path).Status, 1);
  ExpectFailure(Read(path), { path, "no points" });
}
