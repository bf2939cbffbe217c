#include "vtkPointCloudWriter.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkEndian.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointCloudUtilities.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataWriter.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkPointCloudWriter);

namespace
{
constexpr const char* SupportedExtensions = ".ply .xyz .vtp";

#ifdef VTK_WORDS_BIGENDIAN
constexpr bool HostIsBigEndian = true;
#else
constexpr bool HostIsBigEndian = false;
#endif

// Points written per buffered block: bounds the memory and paces progress reports.
constexpr vtkIdType BlockSize = 65536;

enum class Format
{
  Unknown,
  PLY,
  XYZ,
  VTP
};

Format FormatOf(const std::string& fileName)
{
  const std::string ext =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(fileName));
  return ext == ".ply" ? Format::PLY
    : ext == ".xyz"    ? Format::XYZ
    : ext == ".vtp"    ? Format::VTP
                       : Format::Unknown;
}

// A failure while writing: the message names the file; the error code says what kind.
struct WriteError : std::runtime_error
{
  WriteError(const std::string& message, unsigned long code)
    : std::runtime_error(message)
    , Code(code)
  {
  }
  unsigned long Code;
};

// The user asked to abort: the temporary file is removed, and nothing is reported.
struct WriteAborted
{
};

std::string SystemError()
{
  return std::strerror(errno);
}

// Lets the writer report progress and see an abort request without exposing its protected API.
struct Monitor
{
  vtkAlgorithm* Algorithm;

  void Block(vtkIdType done, vtkIdType total) const
  {
    this->Algorithm->UpdateProgress(total > 0 ? static_cast<double>(done) / total : 1.0);
    if (this->Algorithm->CheckAbort())
    {
      throw WriteAborted{};
    }
  }
};

// The active normals, else a 3-component array named "Normals"; nullptr when there is neither.
vtkDataArray* FindNormals(vtkPointData* pd)
{
  vtkDataArray* normals = pd->GetNormals();
  if (!normals || normals->GetNumberOfComponents() != 3)
  {
    normals = pd->GetArray("Normals");
  }
  return normals && normals->GetNumberOfComponents() == 3 ? normals : nullptr;
}

// `input` without the point-data arrays that have fewer tuples than it has points (reading them
// for every point would run past their end), as a shallow copy; their names go to `shortArrays`.
// `input` itself when every array is complete.
vtkSmartPointer<vtkPointSet> WithoutShortArrays(
  vtkPointSet* input, std::vector<std::string>& shortArrays)
{
  const vtkIdType n = input->GetNumberOfPoints();
  vtkPointData* pd = input->GetPointData();
  std::vector<std::string> names;
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = pd->GetAbstractArray(a);
    if (array->GetNumberOfTuples() < n)
    {
      names.push_back(array->GetName() ? array->GetName() : "(unnamed)");
    }
  }
  if (names.empty())
  {
    return input;
  }
  auto copy = vtkSmartPointer<vtkPointSet>::Take(input->NewInstance());
  copy->ShallowCopy(input);
  // Removing shifts the indices: remove from the last array down.
  vtkPointData* copyData = copy->GetPointData();
  for (int a = copyData->GetNumberOfArrays() - 1; a >= 0; --a)
  {
    if (copyData->GetAbstractArray(a)->GetNumberOfTuples() < n)
    {
      copyData->RemoveArray(a);
    }
  }
  shortArrays = names;
  return copy;
}

//------------------------------------------------------------------------------------------------
// PLY, binary little endian.

// One property of the vertex element: which component of which array, and the PLY type.
struct PlyColumn
{
  std::string Name;
  int Type;
  vtkDataArray* Array;
  int Component;
};

const char* PlyTypeName(int type)
{
  switch (type)
  {
    case VTK_SIGNED_CHAR:
      return "char";
    case VTK_UNSIGNED_CHAR:
      return "uchar";
    case VTK_SHORT:
      return "short";
    case VTK_UNSIGNED_SHORT:
      return "ushort";
    case VTK_INT:
      return "int";
    case VTK_UNSIGNED_INT:
      return "uint";
    case VTK_FLOAT:
      return "float";
    default:
      return "double";
  }
}

// The PLY type that holds every value of a VTK type; -1 for a type that is not numeric.
int PlyTypeFor(int vtkType)
{
  switch (vtkType)
  {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
      return VTK_SIGNED_CHAR;
    case VTK_UNSIGNED_CHAR:
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT:
    case VTK_INT:
    case VTK_UNSIGNED_INT:
    case VTK_FLOAT:
    case VTK_DOUBLE:
      return vtkType;
    case VTK_LONG:
    case VTK_UNSIGNED_LONG:
    case VTK_LONG_LONG:
    case VTK_UNSIGNED_LONG_LONG:
    case VTK_ID_TYPE:
      return VTK_DOUBLE; // PLY has no 64-bit integer type
    default:
      return -1;
  }
}

template<typename T>
void Put(unsigned char*& p, double v)
{
  const T value = static_cast<T>(v);
  std::memcpy(p, &value, sizeof(T));
  if (HostIsBigEndian)
  {
    std::reverse(p, p + sizeof(T));
  }
  p += sizeof(T);
}

void PutValue(unsigned char*& p, int type, double v)
{
  switch (type)
  {
    case VTK_SIGNED_CHAR:
      Put<std::int8_t>(p, v);
      break;
    case VTK_UNSIGNED_CHAR:
      Put<std::uint8_t>(p, v);
      break;
    case VTK_SHORT:
      Put<std::int16_t>(p, v);
      break;
    case VTK_UNSIGNED_SHORT:
      Put<std::uint16_t>(p, v);
      break;
    case VTK_INT:
      Put<std::int32_t>(p, v);
      break;
    case VTK_UNSIGNED_INT:
      Put<std::uint32_t>(p, v);
      break;
    case VTK_FLOAT:
      Put<float>(p, v);
      break;
    default:
      Put<double>(p, v);
      break;
  }
}

// The vertex properties for `input`; the names of the point-data arrays PLY cannot hold go to
// `skipped`.
std::vector<PlyColumn> PlanPly(vtkPointSet* input, std::vector<std::string>& skipped)
{
  std::vector<PlyColumn> columns;
  vtkDataArray* coordinates = input->GetPoints()->GetData();
  // Float points stay float; any other type needs double to keep every digit.
  const int coordinateType = coordinates->GetDataType() == VTK_FLOAT ? VTK_FLOAT : VTK_DOUBLE;
  const char* xyz[3] = { "x", "y", "z" };
  for (int c = 0; c < 3; ++c)
  {
    columns.push_back({ xyz[c], coordinateType, coordinates, c });
  }
  vtkPointData* pd = input->GetPointData();
  vtkDataArray* normals = FindNormals(pd);
  if (normals)
  {
    const char* n[3] = { "nx", "ny", "nz" };
    for (int c = 0; c < 3; ++c)
    {
      columns.push_back({ n[c], VTK_FLOAT, normals, c });
    }
  }
  vtkDataArray* rgb = pd->GetArray("RGB");
  if (rgb && (rgb->GetNumberOfComponents() != 3 || rgb->GetDataType() != VTK_UNSIGNED_CHAR))
  {
    rgb = nullptr;
  }
  if (rgb)
  {
    const char* n[3] = { "red", "green", "blue" };
    for (int c = 0; c < 3; ++c)
    {
      columns.push_back({ n[c], VTK_UNSIGNED_CHAR, rgb, c });
    }
  }
  std::set<std::string> used = { "x", "y", "z", "nx", "ny", "nz", "red", "green", "blue" };
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* abstract = pd->GetAbstractArray(a);
    vtkDataArray* array = vtkDataArray::SafeDownCast(abstract);
    if (array == normals || array == rgb)
    {
      continue;
    }
    std::string name = abstract->GetName() ? abstract->GetName() : "";
    // A PLY property name is one word.
    std::replace_if(
      name.begin(), name.end(), [](unsigned char c) { return std::isspace(c) != 0; }, '_');
    const int type = array ? PlyTypeFor(array->GetDataType()) : -1;
    const int components = array ? array->GetNumberOfComponents() : 0;
    // A k-component array becomes the properties <name>_0 ... <name>_(k-1), which
    // vtkPointCloudReader joins back into one array.
    std::vector<std::string> names;
    for (int c = 0; c < components; ++c)
    {
      names.push_back(components == 1 ? name : name + "_" + std::to_string(c));
    }
    const bool clash = std::any_of(
      names.begin(), names.end(), [&](const std::string& n) { return used.count(n) != 0; });
    if (type < 0 || components == 0 || name.empty() || clash)
    {
      skipped.push_back(abstract->GetName() ? abstract->GetName() : "(unnamed)");
      continue;
    }
    for (int c = 0; c < components; ++c)
    {
      used.insert(names[c]);
      columns.push_back({ names[c], type, array, c });
    }
  }
  return columns;
}

// `path` is the temporary file written; messages name `file`, the one the user asked for.
void WritePLY(vtkPointSet* input, const std::string& path, const std::string& file,
  const Monitor& monitor, std::vector<std::string>& skipped)
{
  const vtkIdType n = input->GetNumberOfPoints();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out)
  {
    throw WriteError(
      file + ": cannot create the file: " + SystemError(), vtkErrorCode::CannotOpenFileError);
  }
  const std::vector<PlyColumn> columns = n > 0 ? PlanPly(input, skipped) : std::vector<PlyColumn>{};
  std::ostringstream header;
  header << "ply\nformat binary_little_endian 1.0\n"
         << "comment written by vtkPointCloudWriter (PointCloudConsolidation)\n"
         << "element vertex " << n << "\n";
  if (columns.empty())
  {
    header << "property float x\nproperty float y\nproperty float z\n";
  }
  size_t stride = 0;
  for (const PlyColumn& column : columns)
  {
    header << "property " << PlyTypeName(column.Type) << " " << column.Name << "\n";
    stride += static_cast<size_t>(vtkAbstractArray::GetDataTypeSize(column.Type));
  }
  header << "end_header\n";
  out << header.str();

  std::vector<unsigned char> block(static_cast<size_t>(std::min(n, BlockSize)) * stride);
  for (vtkIdType start = 0; start < n && out; start += BlockSize)
  {
    const vtkIdType end = std::min(n, start + BlockSize);
    unsigned char* p = block.data();
    for (vtkIdType i = start; i < end; ++i)
    {
      for (const PlyColumn& column : columns)
      {
        PutValue(p, column.Type, column.Array->GetComponent(i, column.Component));
      }
    }
    out.write(reinterpret_cast<const char*>(block.data()), p - block.data());
    monitor.Block(end, n);
  }
  out.close();
  if (!out)
  {
    throw WriteError(
      file + ": writing failed (disk full?): " + SystemError(), vtkErrorCode::OutOfDiskSpaceError);
  }
}

//------------------------------------------------------------------------------------------------
// XYZ, ascii.

void WriteXYZ(
  vtkPointSet* input, const std::string& path, const std::string& file, const Monitor& monitor)
{
  const vtkIdType n = input->GetNumberOfPoints();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out)
  {
    throw WriteError(
      file + ": cannot create the file: " + SystemError(), vtkErrorCode::CannotOpenFileError);
  }
  if (n == 0)
  {
    out.close();
    return;
  }
  vtkDataArray* points = input->GetPoints()->GetData();
  vtkDataArray* normals = FindNormals(input->GetPointData());
  // 9 significant digits round-trip any float, 17 any double.
  const auto digits = [](vtkDataArray* a) { return a->GetDataType() == VTK_DOUBLE ? 17 : 9; };
  const int pointDigits = digits(points);
  const int normalDigits = normals ? digits(normals) : 0;
  std::string text;
  char line[256];
  for (vtkIdType start = 0; start < n && out; start += BlockSize)
  {
    const vtkIdType end = std::min(n, start + BlockSize);
    text.clear();
    for (vtkIdType i = start; i < end; ++i)
    {
      int length =
        std::snprintf(line, sizeof(line), "%.*g %.*g %.*g", pointDigits, points->GetComponent(i, 0),
          pointDigits, points->GetComponent(i, 1), pointDigits, points->GetComponent(i, 2));
      text.append(line, static_cast<size_t>(length));
      if (normals)
      {
        length = std::snprintf(line, sizeof(line), " %.*g %.*g %.*g", normalDigits,
          normals->GetComponent(i, 0), normalDigits, normals->GetComponent(i, 1), normalDigits,
          normals->GetComponent(i, 2));
        text.append(line, static_cast<size_t>(length));
      }
      text += '\n';
    }
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    monitor.Block(end, n);
  }
  out.close();
  if (!out)
  {
    throw WriteError(
      file + ": writing failed (disk full?): " + SystemError(), vtkErrorCode::OutOfDiskSpaceError);
  }
}

//------------------------------------------------------------------------------------------------
// VTP through vtkXMLPolyDataWriter, whose errors become this writer's own.

void CollectError(vtkObject*, unsigned long, void* clientData, void* callData)
{
  std::string& errors = *static_cast<std::string*>(clientData);
  std::string text = callData ? static_cast<const char*>(callData) : "unknown error";
  // Drop VTK's "ERROR: In file.cxx, line N\nclass (0x...): " preamble.
  const size_t preamble = text.find("): ");
  text = preamble == std::string::npos ? text : text.substr(preamble + 3);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
  {
    text.pop_back();
  }
  errors += (errors.empty() ? "" : "; ") + text;
}

void WriteVTP(
  vtkPointSet* input, const std::string& path, const std::string& file, vtkAlgorithm* self)
{
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(input->GetPoints());
  cloud->GetPointData()->ShallowCopy(input->GetPointData());
  cloud->GetFieldData()->ShallowCopy(input->GetFieldData());
  vtkPointCloudUtilities::GenerateVertexCells(cloud);

  vtkNew<vtkXMLPolyDataWriter> writer;
  std::string errors;
  vtkNew<vtkCallbackCommand> collect;
  collect->SetCallback(CollectError);
  collect->SetClientData(&errors);
  writer->AddObserver(vtkCommand::ErrorEvent, collect);
  writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, collect);
  writer->SetContainerAlgorithm(self);
  writer->SetInputData(cloud);
  writer->SetFileName(path.c_str());
  // Inline binary (base64) data, not VTK's default of raw appended data: VTK 9.2's XML readers
  // fail on raw or base64 appended data with expat 2.6's reparse deferral (Debian 12 since
  // libexpat1 2.5.0-1+deb12u2; see vtkPointCloudReader.cxx), ParaView 5.11's among them, while
  // inline data read with every expat and every VTK.
  writer->SetDataModeToBinary();
  // zlib's fastest level: for the 494k points of a consolidation 0.4 s less CPU than VTK's
  // default (5), for a file 0.2 % larger (the coordinates' mantissas hardly compress).
  writer->SetCompressionLevel(1);
  const int ok = writer->Write();
  if (writer->GetAbortOutput())
  {
    throw WriteAborted{};
  }
  if (!ok || !errors.empty() || writer->GetErrorCode() != vtkErrorCode::NoError)
  {
    // vtkXMLPolyDataWriter names the temporary file; the user knows only theirs.
    for (size_t at = errors.find(path); at != std::string::npos;
         at = errors.find(path, at + file.size()))
    {
      errors.replace(at, path.size(), file);
    }
    throw WriteError(file + ": " + (errors.empty() ? "vtkXMLPolyDataWriter failed" : errors),
      writer->GetErrorCode() != vtkErrorCode::NoError
        ? writer->GetErrorCode()
        : static_cast<unsigned long>(vtkErrorCode::UnknownError));
  }
}
} // anonymous namespace

//------------------------------------------------------------------------------------------------
vtkPointCloudWriter::vtkPointCloudWriter() = default;

vtkPointCloudWriter::~vtkPointCloudWriter()
{
  this->SetFileName(nullptr);
}

int vtkPointCloudWriter::CanWriteFile(const char* fileName)
{
  return fileName && FormatOf(fileName) != Format::Unknown ? 1 : 0;
}

const char* vtkPointCloudWriter::GetSupportedExtensions()
{
  return SupportedExtensions;
}

int vtkPointCloudWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

int vtkPointCloudWriter::Write()
{
  this->Succeeded = false;
  // Checked before the pipeline runs, so that nothing upstream executes for a write that
  // cannot happen.
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "no FileName was set");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return 0;
  }
  if (FormatOf(this->FileName) == Format::Unknown)
  {
    vtkErrorMacro(<< this->FileName << ": unknown extension '"
                  << vtksys::SystemTools::GetFilenameLastExtension(this->FileName)
                  << "' (supported: " << SupportedExtensions << ")");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 0;
  }
  if (this->GetNumberOfInputConnections(0) == 0)
  {
    vtkErrorMacro(<< this->FileName << ": no input to write");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return 0;
  }
  this->Superclass::Write();
  return this->Succeeded ? 1 : 0;
}

void vtkPointCloudWriter::WriteData()
{
  this->Succeeded = false;
  this->SetErrorCode(vtkErrorCode::NoError);
  const std::string file = this->FileName ? this->FileName : "";
  const std::string temp = file + ".tmp";
  vtkPointSet* original = vtkPointSet::SafeDownCast(this->GetInput());
  try
  {
    if (!original)
    {
      throw WriteError(file + ": no input to write", vtkErrorCode::UnknownError);
    }
    std::vector<std::string> shortArrays;
    const vtkSmartPointer<vtkPointSet> input = WithoutShortArrays(original, shortArrays);
    const Monitor monitor{ this };
    std::vector<std::string> skipped;
    switch (FormatOf(file))
    {
      case Format::PLY:
        WritePLY(input, temp, file, monitor, skipped);
        break;
      case Format::XYZ:
        WriteXYZ(input, temp, file, monitor);
        break;
      case Format::VTP:
        WriteVTP(input, temp, file, this);
        break;
      case Format::Unknown:
        throw WriteError(file + ": unknown extension", vtkErrorCode::FileFormatError);
    }
    if (std::rename(temp.c_str(), file.c_str()) != 0)
    {
      throw WriteError(file + ": cannot replace the file with " + temp + ": " + SystemError(),
        vtkErrorCode::CannotOpenFileError);
    }
    const auto list = [](const std::vector<std::string>& names)
    {
      std::string text;
      for (const std::string& s : names)
      {
        text += (text.empty() ? "" : ", ") + s;
      }
      return text;
    };
    if (!shortArrays.empty())
    {
      vtkWarningMacro(<< file << ": point-data arrays with fewer tuples than the "
                      << original->GetNumberOfPoints()
                      << " points are not written: " << list(shortArrays));
    }
    if (!skipped.empty())
    {
      vtkWarningMacro(<< file << ": PLY holds only numeric arrays with unique names; not written: "
                      << list(skipped));
    }
    this->Succeeded = true;
  }
  catch (const WriteError& e)
  {
    std::remove(temp.c_str());
    vtkErrorMacro(<< e.what());
    this->SetErrorCode(e.Code);
  }
  catch (const WriteAborted&)
  {
    std::remove(temp.c_str());
  }
  catch (const std::exception& e)
  {
    // Out of memory, mostly.
    std::remove(temp.c_str());
    vtkErrorMacro(<< file << ": cannot be written: " << e.what());
    this->SetErrorCode(vtkErrorCode::UnknownError);
  }
}

void vtkPointCloudWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Succeeded: " << (this->Succeeded ? "true" : "false") << "\n";
}
