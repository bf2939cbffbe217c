#include "vtkPointCloudReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkEndian.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkInputStream.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointCloudUtilities.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

vtkStandardNewMacro(vtkPointCloudReader);

namespace
{
constexpr const char* SupportedExtensions = ".ply .xyz .txt .pts .csv .pcd .vtp .vtu .off .obj";

#ifdef VTK_WORDS_BIGENDIAN
constexpr bool HostIsBigEndian = true;
#else
constexpr bool HostIsBigEndian = false;
#endif

// Progress is reported (and abort checked) once per this many points: often enough for a
// responsive GUI, rarely enough to cost nothing.
constexpr vtkIdType ProgressInterval = 65536;

// A failure while reading. The message is complete (file name, line or header field) and
// RequestData reports it once, after which the output is left empty.
struct ReadError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

// The user asked to abort: not an error, the output is simply left empty.
struct ReadAborted
{
};

template<typename... Parts>
std::string Cat(const Parts&... parts)
{
  std::ostringstream s;
  (s << ... << parts);
  return s.str();
}

std::string At(const std::string& file, size_t line)
{
  return Cat(file, ", line ", line);
}

// Shows a token in a message: quoted, and cut short so that binary garbage stays readable.
std::string Quote(std::string_view token)
{
  std::string s(token.substr(0, 40));
  for (char& c : s)
  {
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126)
    {
      c = '?';
    }
  }
  return "'" + s + (token.size() > 40 ? "...'" : "'");
}

enum class Format
{
  Unknown,
  PLY,
  XYZ,
  PTS,
  CSV,
  PCD,
  VTP,
  VTU,
  OFF,
  OBJ
};

Format FormatOf(const std::string& fileName)
{
  static const std::map<std::string, Format> byExtension = { { ".ply", Format::PLY },
    { ".xyz", Format::XYZ }, { ".txt", Format::XYZ }, { ".pts", Format::PTS },
    { ".csv", Format::CSV }, { ".pcd", Format::PCD }, { ".vtp", Format::VTP },
    { ".vtu", Format::VTU }, { ".off", Format::OFF }, { ".obj", Format::OBJ } };
  const std::string ext =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(fileName));
  const auto it = byExtension.find(ext);
  return it == byExtension.end() ? Format::Unknown : it->second;
}

void CheckIsReadableFile(const std::string& file)
{
  if (!vtksys::SystemTools::FileExists(file))
  {
    throw ReadError(Cat(file, ": no such file"));
  }
  if (vtksys::SystemTools::FileIsDirectory(file))
  {
    throw ReadError(Cat(file, ": is a directory, not a file"));
  }
}

std::string ReadWholeFile(const std::string& file)
{
  CheckIsReadableFile(file);
  std::ifstream in(file, std::ios::binary);
  if (!in)
  {
    throw ReadError(Cat(file, ": cannot open the file for reading"));
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size < 0 || !in)
  {
    throw ReadError(Cat(file, ": cannot read the file"));
  }
  if (size == 0)
  {
    throw ReadError(Cat(file, ": the file is empty"));
  }
  std::string text(static_cast<size_t>(size), '\0');
  in.read(&text[0], size);
  if (in.gcount() != size)
  {
    throw ReadError(Cat(file, ": cannot read the file"));
  }
  return text;
}

// What the format readers share: the file name for messages, the reader for progress, abort and
// warnings, and whether faces are read.
struct Context
{
  vtkPointCloudReader* Reader;
  std::string File;
  bool Faces;

  // Called once per point (and face): every ProgressInterval calls, reports `fraction` and checks
  // abort.
  void Progress(vtkIdType counter, double fraction) const
  {
    if (counter % ProgressInterval != 0)
    {
      return;
    }
    this->Reader->UpdateProgress(std::min(1.0, fraction));
    if (this->Reader->CheckAbort())
    {
      throw ReadAborted{};
    }
  }
};

//------------------------------------------------------------------------------------------------
// Text: lines and numbers.

bool IsSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

std::string_view Trim(std::string_view s)
{
  while (!s.empty() && IsSpace(s.front()))
  {
    s.remove_prefix(1);
  }
  while (!s.empty() && IsSpace(s.back()))
  {
    s.remove_suffix(1);
  }
  return s;
}

// Cuts `line` at the first '#' (OFF, OBJ and PCD allow comments at the end of a line).
std::string_view StripHashComment(std::string_view line)
{
  const size_t hash = line.find('#');
  return Trim(hash == std::string_view::npos ? line : line.substr(0, hash));
}

class LineCursor
{
public:
  explicit LineCursor(std::string_view text, size_t start = 0, size_t firstLineNumber = 1)
    : Text(text)
    , Pos(start)
    , Number(firstLineNumber - 1)
  {
  }

  // The next line without its end-of-line characters; false at the end of the text.
  bool Next(std::string_view& line)
  {
    if (this->Pos >= this->Text.size())
    {
      return false;
    }
    size_t end = this->Text.find('\n', this->Pos);
    const size_t next = end == std::string_view::npos ? this->Text.size() : end + 1;
    end = end == std::string_view::npos ? this->Text.size() : end;
    line = this->Text.substr(this->Pos, end - this->Pos);
    if (!line.empty() && line.back() == '\r')
    {
      line.remove_suffix(1);
    }
    this->Pos = next;
    ++this->Number;
    return true;
  }

  // The next line that is not blank once `clean` has removed its comments.
  template<typename Clean>
  bool NextContent(std::string_view& line, Clean clean)
  {
    while (this->Next(line))
    {
      line = clean(line);
      if (!line.empty())
      {
        return true;
      }
    }
    return false;
  }

  size_t LineNumber() const { return this->Number; }
  size_t Position() const { return this->Pos; }

private:
  std::string_view Text;
  size_t Pos;
  size_t Number;
};

// The whole of `token` as a number in the C locale (a leading '+' allowed); false if it is not.
bool ParseNumber(std::string_view token, double& value)
{
  const char* begin = token.data();
  const char* end = begin + token.size();
  // std::from_chars refuses the leading '+' that some exporters write.
  if (begin != end && *begin == '+')
  {
    ++begin;
    if (begin != end && *begin == '-')
    {
      return false;
    }
  }
  if (begin == end)
  {
    return false;
  }
  const auto result = std::from_chars(begin, end, value);
  if (result.ptr != end)
  {
    return false;
  }
  if (result.ec == std::errc::result_out_of_range)
  {
    // 1e999 and the like: strtod gives the infinity or zero a reader would expect.
    value = std::strtod(std::string(begin, end).c_str(), nullptr);
    return true;
  }
  return result.ec == std::errc();
}

// Walks over the numbers of one line. Separators are white space, plus single commas when
// `commas` is set (an empty comma-separated field is an error, not a silently skipped value).
class NumberCursor
{
public:
  NumberCursor(std::string_view line, bool commas, const std::string& file, size_t lineNumber)
    : Line(line)
    , Commas(commas)
    , File(file)
    , LineNumber(lineNumber)
  {
  }

  // The next number; false at the end of the line. A token that is not a number is an error.
  bool Next(double& value)
  {
    bool comma = false;
    while (this->Pos < this->Line.size())
    {
      const char c = this->Line[this->Pos];
      if (IsSpace(c))
      {
        ++this->Pos;
      }
      else if (this->Commas && c == ',')
      {
        if (comma || this->Count == 0)
        {
          this->EmptyField();
        }
        comma = true;
        ++this->Pos;
      }
      else
      {
        break;
      }
    }
    if (this->Pos >= this->Line.size())
    {
      if (comma)
      {
        this->EmptyField();
      }
      return false;
    }
    if (this->Count > 0 && this->Commas && !comma && this->SawComma)
    {
      // "1, 2 3": a comma-separated line whose fields are not all separated by commas.
      this->EmptyField();
    }
    this->SawComma = this->SawComma || comma;
    const size_t start = this->Pos;
    while (this->Pos < this->Line.size() && !IsSpace(this->Line[this->Pos]) &&
      !(this->Commas && this->Line[this->Pos] == ','))
    {
      ++this->Pos;
    }
    const std::string_view token = this->Line.substr(start, this->Pos - start);
    if (!ParseNumber(token, value))
    {
      throw ReadError(
        Cat(At(this->File, this->LineNumber), ": ", Quote(token), " is not a number"));
    }
    ++this->Count;
    return true;
  }

  // Reads the rest of the line into `values` (at most `capacity`); returns how many numbers the
  // rest of the line holds, which may exceed `capacity`.
  size_t ReadAll(double* values, size_t capacity)
  {
    size_t n = 0;
    double v;
    while (this->Next(v))
    {
      if (n < capacity)
      {
        values[n] = v;
      }
      ++n;
    }
    return n;
  }

private:
  [[noreturn]] void EmptyField() const
  {
    throw ReadError(Cat(At(this->File, this->LineNumber), ": empty or badly separated field"));
  }

  std::string_view Line;
  bool Commas;
  const std::string& File;
  size_t LineNumber;
  size_t Pos = 0;
  size_t Count = 0;
  bool SawComma = false;
};

// Points as double (text keeps every digit), optional normals as float.
struct TextCloud
{
  std::vector<double> Points;
  std::vector<float> Normals;
};

vtkSmartPointer<vtkPolyData> ToPolyData(const TextCloud& cloud)
{
  const vtkIdType n = static_cast<vtkIdType>(cloud.Points.size() / 3);
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(n);
  std::copy(cloud.Points.begin(), cloud.Points.end(), coordinates->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  if (!cloud.Normals.empty())
  {
    vtkNew<vtkFloatArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(n);
    std::copy(cloud.Normals.begin(), cloud.Normals.end(), normals->GetPointer(0));
    pd->GetPointData()->SetNormals(normals);
  }
  return pd;
}

bool IsCommentLine(std::string_view line)
{
  return line[0] == '#' || (line.size() > 1 && line[0] == '/' && line[1] == '/');
}

// A CSV header: every field is a name, not a number.
bool IsHeaderLine(std::string_view line)
{
  size_t start = 0;
  while (start <= line.size())
  {
    size_t end = line.find_first_of(", \t", start);
    end = end == std::string_view::npos ? line.size() : end;
    const std::string_view field = Trim(line.substr(start, end - start));
    double v;
    if (!field.empty() && ParseNumber(field, v))
    {
      return false;
    }
    start = end + 1;
  }
  return true;
}

// One non-negative integer alone (a PTS count line, a PCD header value).
bool ParseCount(std::string_view line, long long& count)
{
  long long value = -1;
  const auto result = std::from_chars(line.data(), line.data() + line.size(), value);
  if (result.ec != std::errc() || result.ptr != line.data() + line.size() || value < 0)
  {
    return false;
  }
  count = value;
  return true;
}

vtkSmartPointer<vtkPolyData> ReadXYZ(const Context& ctx, Format format)
{
  const std::string text = ReadWholeFile(ctx.File);
  LineCursor lines(text);
  TextCloud cloud;
  size_t columns = 0;
  size_t firstDataLine = 0;
  long long announced = -1;
  size_t announcedLine = 0;
  bool firstLine = true;
  std::string_view line;
  const auto clean = [](std::string_view l)
  {
    l = Trim(l);
    return !l.empty() && IsCommentLine(l) ? std::string_view() : l;
  };
  while (lines.NextContent(line, clean))
  {
    if (firstLine)
    {
      firstLine = false;
      if (format == Format::CSV && IsHeaderLine(line))
      {
        continue;
      }
      if (format == Format::PTS && ParseCount(line, announced))
      {
        announcedLine = lines.LineNumber();
        continue;
      }
    }
    double v[6];
    NumberCursor numbers(line, true, ctx.File, lines.LineNumber());
    const size_t n = numbers.ReadAll(v, 6);
    if (columns == 0)
    {
      if (n != 3 && n != 6)
      {
        throw ReadError(Cat(At(ctx.File, lines.LineNumber()), ": expected 3 numbers (x y z) or 6 ",
          "(x y z nx ny nz), found ", n));
      }
      columns = n;
      firstDataLine = lines.LineNumber();
    }
    else if (n != columns)
    {
      throw ReadError(Cat(At(ctx.File, lines.LineNumber()), ": expected ", columns,
        " numbers as on line ", firstDataLine, ", found ", n));
    }
    cloud.Points.insert(cloud.Points.end(), v, v + 3);
    if (columns == 6)
    {
      cloud.Normals.insert(cloud.Normals.end(),
        { static_cast<float>(v[3]), static_cast<float>(v[4]), static_cast<float>(v[5]) });
    }
    ctx.Progress(static_cast<vtkIdType>(cloud.Points.size() / 3),
      static_cast<double>(lines.Position()) / static_cast<double>(text.size()));
  }
  const long long found = static_cast<long long>(cloud.Points.size() / 3);
  if (announced >= 0 && announced != found)
  {
    throw ReadError(Cat(At(ctx.File, announcedLine), ": the count line announces ", announced,
      " points but the file holds ", found));
  }
  return ToPolyData(cloud);
}

//------------------------------------------------------------------------------------------------
// Faces (ReadFaces): polygons checked as they are read.

// A number as a message shows it: an integer without an exponent, whatever its size.
std::string NumberText(double v)
{
  return v == std::floor(v) && std::fabs(v) < 9e18 ? std::to_string(static_cast<long long>(v))
                                                   : Cat(v);
}

// `where()` names the face (file, line, face number); a polygon needs at least 3 vertices.
template<typename Where>
void CheckFaceSize(double size, const Where& where)
{
  if (!(size >= 3) || size != std::floor(size))
  {
    throw ReadError(
      Cat(where(), " has ", NumberText(size), " vertices; a polygon needs at least 3"));
  }
}

// `index` as a point id: an integer in [0, vertices), else an error naming the face.
template<typename Where>
vtkIdType CheckedIndex(double index, vtkIdType vertices, const Where& where)
{
  if (index != std::floor(index))
  {
    throw ReadError(Cat(where(), ": vertex index ", NumberText(index), " is not an integer"));
  }
  if (!(index >= 0 && index < static_cast<double>(vertices)))
  {
    throw ReadError(
      Cat(where(), ": vertex index ", NumberText(index), " is outside [0, ", vertices, ")"));
  }
  return static_cast<vtkIdType>(index);
}

// Faces in VTK's layout: one list of point ids, and where each face starts in it.
class Polygons
{
public:
  void Add(vtkIdType pointId) { this->Connectivity.push_back(pointId); }

  // Ends the face whose point ids were added since the last Close().
  void Close() { this->Offsets.push_back(static_cast<vtkIdType>(this->Connectivity.size())); }

  // Sets the faces, if any were read, as the polygons of `pd`.
  void AddTo(vtkPolyData* pd) const
  {
    if (this->Offsets.size() < 2)
    {
      return;
    }
    const auto toArray = [](const std::vector<vtkIdType>& ids)
    {
      vtkNew<vtkIdTypeArray> array;
      array->SetNumberOfValues(static_cast<vtkIdType>(ids.size()));
      std::copy(ids.begin(), ids.end(), array->GetPointer(0));
      return array;
    };
    vtkNew<vtkCellArray> polys;
    polys->SetData(toArray(this->Offsets), toArray(this->Connectivity));
    pd->SetPolys(polys);
  }

private:
  std::vector<vtkIdType> Offsets{ 0 };
  std::vector<vtkIdType> Connectivity;
};

//------------------------------------------------------------------------------------------------
// OFF and OBJ: vertex positions, and with ReadFaces the faces.

// Reads the `faces` face lines "n i0 ... i(n-1) [colour]" that follow the `vertices` vertices
// (progress counts both).
void ReadOffFaces(
  const Context& ctx, LineCursor& lines, vtkIdType faces, vtkIdType vertices, Polygons& polygons)
{
  const double items = static_cast<double>(vertices + faces);
  std::string_view line;
  for (vtkIdType f = 0; f < faces; ++f)
  {
    if (!lines.NextContent(line, StripHashComment))
    {
      throw ReadError(Cat(ctx.File, ": the file ends at line ", lines.LineNumber(), " after ", f,
        " of the ", faces, " faces its header announces"));
    }
    const size_t lineNumber = lines.LineNumber();
    const auto where = [&]() { return Cat(At(ctx.File, lineNumber), ": face ", f); };
    NumberCursor numbers(line, false, ctx.File, lineNumber);
    double size = 0;
    numbers.Next(size);
    CheckFaceSize(size, where);
    // A double counter: `size` may be any huge number, the line's end stops the loop.
    for (double k = 0; k < size; ++k)
    {
      double index;
      if (!numbers.Next(index))
      {
        throw ReadError(Cat(
          where(), " has fewer than the ", NumberText(size), " vertex indices its line announces"));
      }
      polygons.Add(CheckedIndex(index, vertices, where));
    }
    polygons.Close();
    // A colour may follow: a colour-map index, or r g b, or r g b a.
    double colour[4];
    const size_t extra = numbers.ReadAll(colour, 4);
    if (extra == 2 || extra > 4)
    {
      throw ReadError(Cat(where(), " has ", extra, " values after its ", NumberText(size),
        " indices (a colour of 1, 3 or 4 values may follow them)"));
    }
    ctx.Progress(vertices + f, static_cast<double>(vertices + f) / items);
  }
}

vtkSmartPointer<vtkPolyData> ReadOFF(const Context& ctx)
{
  const std::string text = ReadWholeFile(ctx.File);
  LineCursor lines(text);
  std::string_view line;
  if (!lines.NextContent(line, StripHashComment))
  {
    throw ReadError(Cat(ctx.File, ": holds only comments"));
  }
  const size_t space = line.find_first_of(" \t");
  const std::string_view keyword = line.substr(0, space);
  if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF")
  {
    throw ReadError(Cat(
      At(ctx.File, lines.LineNumber()), ": not an OFF file (the header is ", Quote(keyword), ")"));
  }
  const std::string_view prefix = keyword.substr(0, keyword.size() - 3);
  const bool hasColours = prefix.find('C') != std::string_view::npos;
  const bool hasNormals = prefix.find('N') != std::string_view::npos;
  if (prefix.size() != static_cast<size_t>(hasColours) + static_cast<size_t>(hasNormals))
  {
    throw ReadError(Cat(At(ctx.File, lines.LineNumber()), ": unsupported OFF variant ",
      Quote(keyword), " (OFF, COFF, NOFF and NCOFF are read)"));
  }
  // The counts "vertices faces edges" follow the keyword, on its line or the next.
  std::string_view counts =
    Trim(space == std::string_view::npos ? std::string_view() : line.substr(space));
  if (counts.empty() && !lines.NextContent(counts, StripHashComment))
  {
    throw ReadError(Cat(ctx.File, ": the OFF header has no vertex count"));
  }
  const size_t countsLine = lines.LineNumber();
  double c[3];
  const size_t nc = NumberCursor(counts, false, ctx.File, countsLine).ReadAll(c, 3);
  if (nc < 1 || !(c[0] >= 0) || c[0] != std::floor(c[0]))
  {
    throw ReadError(Cat(At(ctx.File, countsLine), ": expected the counts ",
      "'vertices faces edges', found ", Quote(counts)));
  }
  // A vertex line takes at least 6 characters ("0 0 0\n"): a larger count cannot be true, and is
  // refused before it becomes an allocation.
  if (c[0] > static_cast<double>(text.size() / 6))
  {
    throw ReadError(Cat(At(ctx.File, countsLine), ": the header announces ", c[0],
      " vertices, more than the file can hold"));
  }
  if (ctx.Faces && (nc < 2 || !(c[1] >= 0) || c[1] != std::floor(c[1])))
  {
    throw ReadError(Cat(At(ctx.File, countsLine), ": expected the counts 'vertices faces edges' ",
      "(reading faces needs the face count), found ", Quote(counts)));
  }
  // Likewise a face line takes at least 8 ("3 0 1 2\n").
  if (ctx.Faces && c[1] > static_cast<double>(text.size() / 8))
  {
    throw ReadError(Cat(At(ctx.File, countsLine), ": the header announces ", c[1],
      " faces, more than the file can hold"));
  }
  const vtkIdType nv = static_cast<vtkIdType>(c[0]);
  const vtkIdType nf = ctx.Faces ? static_cast<vtkIdType>(c[1]) : 0;
  const size_t expected = hasNormals ? 6 : 3;
  TextCloud cloud;
  cloud.Points.reserve(static_cast<size_t>(nv) * 3);
  for (vtkIdType i = 0; i < nv; ++i)
  {
    if (!lines.NextContent(line, StripHashComment))
    {
      throw ReadError(Cat(ctx.File, ": the file ends at line ", lines.LineNumber(), " after ", i,
        " of the ", nv, " vertices its header announces"));
    }
    double v[10];
    const size_t n = NumberCursor(line, false, ctx.File, lines.LineNumber()).ReadAll(v, 10);
    // A coloured vertex carries r g b or r g b a after its position (and normal).
    const bool ok = n == expected || (hasColours && (n == expected + 3 || n == expected + 4));
    if (!ok)
    {
      throw ReadError(Cat(At(ctx.File, lines.LineNumber()), ": vertex ", i, " has ", n,
        " numbers, expected ", expected, hasColours ? " plus 3 or 4 colour values" : ""));
    }
    cloud.Points.insert(cloud.Points.end(), v, v + 3);
    if (hasNormals)
    {
      cloud.Normals.insert(cloud.Normals.end(),
        { static_cast<float>(v[3]), static_cast<float>(v[4]), static_cast<float>(v[5]) });
    }
    ctx.Progress(i, static_cast<double>(i) / static_cast<double>(nv + nf));
  }
  vtkSmartPointer<vtkPolyData> pd = ToPolyData(cloud);
  if (ctx.Faces)
  {
    Polygons polygons;
    ReadOffFaces(ctx, lines, nf, nv, polygons);
    polygons.AddTo(pd);
  }
  return pd;
}

// The whole of `token` as an integer; false if it is not one.
bool ParseInteger(std::string_view token, long long& value)
{
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end && !token.empty();
}

// The vertex index of one vertex of an OBJ face: `i`, `i/t`, `i//n` or `i/t/n`. The texture and
// normal indices are not used, but must be integers, so that a garbled face is not half read.
bool ParseObjFaceVertex(std::string_view token, long long& index)
{
  const size_t slash = token.find('/');
  if (!ParseInteger(token.substr(0, slash), index))
  {
    return false;
  }
  if (slash == std::string_view::npos)
  {
    return true;
  }
  const std::string_view rest = token.substr(slash + 1);
  const size_t second = rest.find('/');
  const std::string_view texture = rest.substr(0, second);
  long long unused;
  if (second == std::string_view::npos)
  {
    return ParseInteger(texture, unused);
  }
  return (texture.empty() || ParseInteger(texture, unused)) &&
    ParseInteger(rest.substr(second + 1), unused);
}

// Reads the face `f` of an `f` line (without its "f "). Indices count from 1; a negative one counts
// back from the last of the `vertices` vertices read so far, which are the ones a face may use.
void ReadObjFace(const Context& ctx, std::string_view line, size_t lineNumber, vtkIdType f,
  vtkIdType vertices, Polygons& polygons)
{
  const auto where = [&]() { return Cat(At(ctx.File, lineNumber), ": face ", f); };
  vtkIdType size = 0;
  size_t pos = 0;
  while (true)
  {
    while (pos < line.size() && IsSpace(line[pos]))
    {
      ++pos;
    }
    if (pos >= line.size())
    {
      break;
    }
    const size_t start = pos;
    while (pos < line.size() && !IsSpace(line[pos]))
    {
      ++pos;
    }
    const std::string_view token = line.substr(start, pos - start);
    long long index = 0;
    if (!ParseObjFaceVertex(token, index))
    {
      throw ReadError(Cat(where(), ": ", Quote(token),
        " is not a face vertex (expected i, i/t, i//n or i/t/n with integers)"));
    }
    const long long id = index > 0 ? index - 1 : vertices + index;
    if (index == 0 || id < 0 || id >= vertices)
    {
      throw ReadError(Cat(where(), ": vertex index ", index, " refers to no vertex (", vertices,
        " 'v' lines precede it)"));
    }
    polygons.Add(static_cast<vtkIdType>(id));
    ++size;
  }
  CheckFaceSize(static_cast<double>(size), where);
  polygons.Close();
}

vtkSmartPointer<vtkPolyData> ReadOBJ(const Context& ctx)
{
  const std::string text = ReadWholeFile(ctx.File);
  LineCursor lines(text);
  TextCloud cloud;
  Polygons polygons;
  vtkIdType faces = 0;
  vtkIdType items = 0; // lines read, for progress
  std::string_view line;
  while (lines.NextContent(line, StripHashComment))
  {
    // Only "v x y z [w]" or "v x y z r g b" lines matter, and with ReadFaces "f" lines; vn, vt,
    // l, g, usemtl... are ignored.
    if (line.size() < 2 || !IsSpace(line[1]) || (line[0] != 'v' && line[0] != 'f'))
    {
      continue;
    }
    const vtkIdType vertices = static_cast<vtkIdType>(cloud.Points.size() / 3);
    if (line[0] == 'f')
    {
      if (ctx.Faces)
      {
        ReadObjFace(ctx, line.substr(2), lines.LineNumber(), faces++, vertices, polygons);
        ctx.Progress(
          ++items, static_cast<double>(lines.Position()) / static_cast<double>(text.size()));
      }
      continue;
    }
    double v[7];
    const size_t n =
      NumberCursor(line.substr(2), false, ctx.File, lines.LineNumber()).ReadAll(v, 7);
    if (n != 3 && n != 4 && n != 6 && n != 7)
    {
      throw ReadError(Cat(At(ctx.File, lines.LineNumber()), ": a 'v' line needs 3 numbers ",
        "(x y z), optionally followed by w or by r g b; found ", n));
    }
    cloud.Points.insert(cloud.Points.end(), v, v + 3);
    ctx.Progress(++items, static_cast<double>(lines.Position()) / static_cast<double>(text.size()));
  }
  vtkSmartPointer<vtkPolyData> pd = ToPolyData(cloud);
  polygons.AddTo(pd);
  return pd;
}

//------------------------------------------------------------------------------------------------
// Binary values and the per-property destinations shared by PLY and PCD.

size_t SizeOfType(int vtkType)
{
  return static_cast<size_t>(vtkAbstractArray::GetDataTypeSize(vtkType));
}

bool IsFloatingType(int vtkType)
{
  return vtkType == VTK_FLOAT || vtkType == VTK_DOUBLE;
}

// An ascii value of an integer property or field must be an integer its type holds: casting
// anything else would wrap around or truncate silently (and is undefined behaviour out of range).
// `what` names the property; `where` the file and line.
void CheckIntegerValue(double v, int vtkType, const std::string& where, const std::string& what)
{
  if (IsFloatingType(vtkType))
  {
    return;
  }
  // Bounds as exact doubles: [low, high] for the narrow types, [low, high) for the 64-bit ones,
  // whose maximum a double cannot hold.
  double low = 0, high = 0;
  bool inclusive = true;
  switch (vtkType)
  {
    case VTK_SIGNED_CHAR:
      low = std::numeric_limits<std::int8_t>::min();
      high = std::numeric_limits<std::int8_t>::max();
      break;
    case VTK_UNSIGNED_CHAR:
      high = std::numeric_limits<std::uint8_t>::max();
      break;
    case VTK_SHORT:
      low = std::numeric_limits<std::int16_t>::min();
      high = std::numeric_limits<std::int16_t>::max();
      break;
    case VTK_UNSIGNED_SHORT:
      high = std::numeric_limits<std::uint16_t>::max();
      break;
    case VTK_INT:
      low = std::numeric_limits<std::int32_t>::min();
      high = std::numeric_limits<std::int32_t>::max();
      break;
    case VTK_UNSIGNED_INT:
      high = std::numeric_limits<std::uint32_t>::max();
      break;
    case VTK_LONG_LONG:
      low = -9223372036854775808.0;
      high = 9223372036854775808.0;
      inclusive = false;
      break;
    default: // VTK_UNSIGNED_LONG_LONG
      high = 18446744073709551616.0;
      inclusive = false;
      break;
  }
  const bool fits = v >= low && (inclusive ? v <= high : v < high) && v == std::floor(v);
  if (!fits)
  {
    throw ReadError(Cat(where, ": ", what, " is ", NumberText(v), ", not an integer in [",
      NumberText(low), ", ", NumberText(inclusive ? high : high - 1), "] as its type requires"));
  }
}

template<typename T>
T Load(const unsigned char* p, bool swap)
{
  unsigned char bytes[sizeof(T)];
  if (swap)
  {
    std::reverse_copy(p, p + sizeof(T), bytes);
  }
  else
  {
    std::memcpy(bytes, p, sizeof(T));
  }
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

double Decode(const unsigned char* p, int vtkType, bool swap)
{
  switch (vtkType)
  {
    case VTK_SIGNED_CHAR:
      return Load<std::int8_t>(p, swap);
    case VTK_UNSIGNED_CHAR:
      return Load<std::uint8_t>(p, swap);
    case VTK_SHORT:
      return Load<std::int16_t>(p, swap);
    case VTK_UNSIGNED_SHORT:
      return Load<std::uint16_t>(p, swap);
    case VTK_INT:
      return Load<std::int32_t>(p, swap);
    case VTK_UNSIGNED_INT:
      return Load<std::uint32_t>(p, swap);
    case VTK_LONG_LONG:
      return static_cast<double>(Load<std::int64_t>(p, swap));
    case VTK_UNSIGNED_LONG_LONG:
      return static_cast<double>(Load<std::uint64_t>(p, swap));
    case VTK_FLOAT:
      return Load<float>(p, swap);
    default:
      return Load<double>(p, swap);
  }
}

enum class Role
{
  Skip,
  Point,
  Normal,
  Colour,       // one of red, green, blue
  PackedColour, // PCD rgb/rgba: 0x??RRGGBB in 4 bytes
  Scalar
};

// Where one property (PLY) or field (PCD) of a point goes.
struct Slot
{
  Role Kind = Role::Skip;
  int Type = VTK_FLOAT;
  int Component = 0;
  vtkDataArray* Array = nullptr;
  bool IsList = false; // PLY list property: skipped, but its length must be read
  int CountType = VTK_UNSIGNED_CHAR;
  int Count = 1; // PCD COUNT: values per field
};

// Colours stored as floats are taken to lie in [0, 1], integers in [0, 255].
unsigned char ToColour(double v, int type)
{
  const double scaled = IsFloatingType(type) ? v * 255.0 : v;
  return scaled > 0 ? static_cast<unsigned char>(std::lround(std::min(scaled, 255.0))) : 0;
}

void Store(const Slot& slot, vtkIdType i, double v)
{
  switch (slot.Kind)
  {
    case Role::Point:
    case Role::Normal:
    case Role::Scalar:
      slot.Array->SetComponent(i, slot.Component, v);
      break;
    case Role::Colour:
      slot.Array->SetComponent(i, slot.Component, ToColour(v, slot.Type));
      break;
    case Role::PackedColour:
    case Role::Skip:
      break;
  }
}

void StorePacked(const Slot& slot, vtkIdType i, std::uint32_t packed)
{
  for (int c = 0; c < 3; ++c)
  {
    slot.Array->SetComponent(i, c, static_cast<double>((packed >> (16 - 8 * c)) & 0xffu));
  }
}

vtkSmartPointer<vtkDataArray> NewArray(int type, int components, vtkIdType n, const char* name)
{
  auto array = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(type));
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(n);
  array->SetName(name);
  return array;
}

// The arrays the slots write into, assembled into the output once every value is read.
struct Columns
{
  vtkSmartPointer<vtkDataArray> Points;
  vtkSmartPointer<vtkDataArray> Normals;
  vtkSmartPointer<vtkDataArray> Colours;
  std::vector<vtkSmartPointer<vtkDataArray>> Scalars;

  vtkSmartPointer<vtkPolyData> ToPolyData() const
  {
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    points->SetData(this->Points);
    pd->SetPoints(points);
    if (this->Normals)
    {
      pd->GetPointData()->SetNormals(this->Normals);
    }
    if (this->Colours)
    {
      pd->GetPointData()->AddArray(this->Colours);
    }
    for (const auto& a : this->Scalars)
    {
      pd->GetPointData()->AddArray(a);
    }
    return pd;
  }
};

// Points are double when a coordinate is double (or a 32-bit integer a float cannot hold).
int PointTypeFor(const int types[3])
{
  for (int c = 0; c < 3; ++c)
  {
    const size_t size = SizeOfType(types[c]);
    if (types[c] == VTK_DOUBLE || (!IsFloatingType(types[c]) && size >= 4))
    {
      return VTK_DOUBLE;
    }
  }
  return VTK_FLOAT;
}

//------------------------------------------------------------------------------------------------
// PLY: the vertex element is read, and with ReadFaces the face element; the others are skipped.

struct PlyProperty
{
  std::string Name;
  int Type = VTK_FLOAT;
  bool IsList = false;
  int CountType = VTK_UNSIGNED_CHAR;
};

struct PlyElement
{
  std::string Name;
  vtkIdType Count = 0;
  size_t Line = 0;
  std::vector<PlyProperty> Properties;
};

enum class PlyEncoding
{
  Ascii,
  BinaryLittleEndian,
  BinaryBigEndian
};

struct PlyHeader
{
  PlyEncoding Encoding = PlyEncoding::Ascii;
  std::vector<PlyElement> Elements;
  size_t DataStart = 0; // byte offset of the first element's data
  size_t Lines = 0;     // lines in the header, end_header included
};

bool PlyTypeFromName(const std::string& name, int& type)
{
  static const std::map<std::string, int> types = { { "char", VTK_SIGNED_CHAR },
    { "int8", VTK_SIGNED_CHAR }, { "uchar", VTK_UNSIGNED_CHAR }, { "uint8", VTK_UNSIGNED_CHAR },
    { "short", VTK_SHORT }, { "int16", VTK_SHORT }, { "ushort", VTK_UNSIGNED_SHORT },
    { "uint16", VTK_UNSIGNED_SHORT }, { "int", VTK_INT }, { "int32", VTK_INT },
    { "uint", VTK_UNSIGNED_INT }, { "uint32", VTK_UNSIGNED_INT }, { "float", VTK_FLOAT },
    { "float32", VTK_FLOAT }, { "double", VTK_DOUBLE }, { "float64", VTK_DOUBLE } };
  const auto it = types.find(name);
  if (it == types.end())
  {
    return false;
  }
  type = it->second;
  return true;
}

PlyHeader ParsePlyHeader(const Context& ctx, std::string_view data)
{
  LineCursor lines(data);
  std::string_view line;
  if (!lines.Next(line) || Trim(line) != "ply")
  {
    throw ReadError(Cat(At(ctx.File, 1), ": not a PLY file (the first line must be 'ply')"));
  }
  PlyHeader header;
  bool hasFormat = false;
  while (lines.Next(line))
  {
    const size_t lineNumber = lines.LineNumber();
    std::istringstream words{ std::string(line) };
    std::string keyword;
    words >> keyword;
    const auto bad = [&](const std::string& what)
    { return ReadError(Cat(At(ctx.File, lineNumber), ": ", what, ": ", Quote(line))); };
    if (keyword == "end_header")
    {
      if (!hasFormat)
      {
        throw bad("the PLY header has no format line");
      }
      header.DataStart = lines.Position();
      header.Lines = lineNumber;
      return header;
    }
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info")
    {
      continue;
    }
    if (keyword == "format")
    {
      std::string encoding;
      words >> encoding;
      if (encoding == "ascii")
      {
        header.Encoding = PlyEncoding::Ascii;
      }
      else if (encoding == "binary_little_endian")
      {
        header.Encoding = PlyEncoding::BinaryLittleEndian;
      }
      else if (encoding == "binary_big_endian")
      {
        header.Encoding = PlyEncoding::BinaryBigEndian;
      }
      else
      {
        throw bad("unknown PLY format");
      }
      hasFormat = true;
    }
    else if (keyword == "element")
    {
      PlyElement element;
      long long count = -1;
      words >> element.Name >> count;
      if (!words || count < 0)
      {
        throw bad("bad element line (expected 'element <name> <count>')");
      }
      element.Count = static_cast<vtkIdType>(count);
      element.Line = lineNumber;
      header.Elements.push_back(element);
    }
    else if (keyword == "property")
    {
      if (header.Elements.empty())
      {
        throw bad("a property before any element");
      }
      PlyProperty property;
      std::string type;
      words >> type;
      if (type == "list")
      {
        std::string countType;
        words >> countType >> type;
        property.IsList = true;
        if (!PlyTypeFromName(countType, property.CountType) || IsFloatingType(property.CountType))
        {
          throw bad("bad list count type");
        }
      }
      words >> property.Name;
      if (!words || !PlyTypeFromName(type, property.Type))
      {
        throw bad("bad property line (unknown type or no name)");
      }
      header.Elements.back().Properties.push_back(property);
    }
    else
    {
      throw bad("unexpected line in the PLY header");
    }
  }
  throw ReadError(Cat(ctx.File, ": the PLY header has no end_header line"));
}

// Maps the vertex properties onto output arrays.
std::vector<Slot> PlanPlyVertex(const Context& ctx, const PlyElement& vertex, Columns& columns)
{
  std::map<std::string, size_t> index;
  for (size_t p = 0; p < vertex.Properties.size(); ++p)
  {
    if (!vertex.Properties[p].IsList)
    {
      index.emplace(vertex.Properties[p].Name, p); // the first of duplicate names wins
    }
  }
  const auto has = [&](const char* name) { return index.count(name) != 0; };
  const char* coordinates[3] = { "x", "y", "z" };
  int types[3];
  for (int c = 0; c < 3; ++c)
  {
    if (!has(coordinates[c]))
    {
      throw ReadError(Cat(At(ctx.File, vertex.Line), ": the vertex element has no scalar '",
        coordinates[c], "' property"));
    }
    types[c] = vertex.Properties[index[coordinates[c]]].Type;
  }
  const vtkIdType n = vertex.Count;
  columns.Points = NewArray(PointTypeFor(types), 3, n, nullptr);
  const bool hasNormals = has("nx") && has("ny") && has("nz");
  if (hasNormals)
  {
    columns.Normals = NewArray(VTK_FLOAT, 3, n, "Normals");
  }
  const bool hasColours = has("red") && has("green") && has("blue");
  if (hasColours)
  {
    columns.Colours = NewArray(VTK_UNSIGNED_CHAR, 3, n, "RGB");
  }

  // A k-component array travels as consecutive scalar properties <name>_0 ... <name>_(k-1) of one
  // type (what vtkPointCloudWriter emits); it comes back as one array. groupStart[p] is the first
  // property of p's array.
  const std::vector<PlyProperty>& props = vertex.Properties;
  std::vector<size_t> groupStart(props.size());
  for (size_t p = 0; p < props.size();)
  {
    groupStart[p] = p;
    const std::string& first = props[p].Name;
    size_t k = 1;
    if (first.size() > 2 && first.compare(first.size() - 2, 2, "_0") == 0 && !props[p].IsList &&
      index[first] == p)
    {
      const std::string base = first.substr(0, first.size() - 1);
      while (p + k < props.size() && !props[p + k].IsList && props[p + k].Type == props[p].Type &&
        props[p + k].Name == base + std::to_string(k) && index[props[p + k].Name] == p + k)
      {
        groupStart[p + k] = p;
        ++k;
      }
    }
    p += k;
  }

  std::vector<Slot> slots(vertex.Properties.size());
  for (size_t p = 0; p < vertex.Properties.size(); ++p)
  {
    const PlyProperty& property = vertex.Properties[p];
    Slot& slot = slots[p];
    slot.Type = property.Type;
    slot.IsList = property.IsList;
    slot.CountType = property.CountType;
    if (property.IsList || index[property.Name] != p)
    {
      continue; // skipped: lists, and repeated names
    }
    static const std::map<std::string, std::pair<Role, int>> known = { { "x", { Role::Point, 0 } },
      { "y", { Role::Point, 1 } }, { "z", { Role::Point, 2 } }, { "nx", { Role::Normal, 0 } },
      { "ny", { Role::Normal, 1 } }, { "nz", { Role::Normal, 2 } }, { "red", { Role::Colour, 0 } },
      { "green", { Role::Colour, 1 } }, { "blue", { Role::Colour, 2 } } };
    const auto it = known.find(property.Name);
    if (it != known.end() &&
      (it->second.first == Role::Point || (it->second.first == Role::Normal && hasNormals) ||
        (it->second.first == Role::Colour && hasColours)))
    {
      slot.Kind = it->second.first;
      slot.Component = it->second.second;
      slot.Array = slot.Kind == Role::Point ? columns.Points
        : slot.Kind == Role::Normal         ? columns.Normals
                                            : columns.Colours;
    }
    else if (groupStart[p] != p)
    {
      // A later component of the array its group's first property created.
      slot.Kind = Role::Scalar;
      slot.Array = slots[groupStart[p]].Array;
      slot.Component = static_cast<int>(p - groupStart[p]);
    }
    else
    {
      const auto components = std::count(groupStart.begin() + p, groupStart.end(), p);
      const std::string name =
        components > 1 ? property.Name.substr(0, property.Name.size() - 2) : property.Name;
      columns.Scalars.push_back(
        NewArray(property.Type, static_cast<int>(components), n, name.c_str()));
      slot.Kind = Role::Scalar;
      slot.Array = columns.Scalars.back();
    }
  }
  return slots;
}

// Walks binary element data with bounds checks, so a truncated file is an error, never a read
// past the end.
class ByteCursor
{
public:
  ByteCursor(std::string_view data, size_t start)
    : Data(reinterpret_cast<const unsigned char*>(data.data()))
    , Pos(start)
    , Size(data.size())
  {
  }

  size_t Remaining() const { return this->Size - this->Pos; }

  // The next `n` bytes, or nullptr when fewer remain.
  const unsigned char* Take(size_t n)
  {
    if (n > this->Remaining())
    {
      return nullptr;
    }
    const unsigned char* p = this->Data + this->Pos;
    this->Pos += n;
    return p;
  }

private:
  const unsigned char* Data;
  size_t Pos;
  size_t Size;
};

// Fixed byte size of one item of `element`, or 0 when it holds a list (variable size).
size_t FixedStride(const PlyElement& element)
{
  size_t stride = 0;
  for (const PlyProperty& p : element.Properties)
  {
    if (p.IsList)
    {
      return 0;
    }
    stride += SizeOfType(p.Type);
  }
  return stride;
}

// What ReadPLY takes from the elements: the vertex properties through their slots and, with
// ReadFaces, the vertex-index list of the face element.
struct PlyPlan
{
  static constexpr size_t None = static_cast<size_t>(-1);

  size_t Vertex = 0;
  std::vector<Slot> Slots; // one per vertex property
  size_t Face = None;      // None: faces are not read
  size_t FaceIndices = 0;  // the property of the face element that holds the vertex indices
  vtkIdType Items = 0;     // vertices and faces to read, for progress

  size_t LastElement() const
  {
    return this->Face == None ? this->Vertex : std::max(this->Vertex, this->Face);
  }
};

// Finds the face element and its vertex-index list; a file without faces leaves plan.Face None.
void PlanPlyFaces(const Context& ctx, const PlyHeader& header, PlyPlan& plan)
{
  for (size_t e = 0; e < header.Elements.size() && plan.Face == PlyPlan::None; ++e)
  {
    if (header.Elements[e].Name == "face")
    {
      plan.Face = e;
    }
  }
  if (plan.Face == PlyPlan::None)
  {
    return;
  }
  const PlyElement& face = header.Elements[plan.Face];
  const auto& props = face.Properties;
  const auto found = std::find_if(props.begin(), props.end(),
    [](const PlyProperty& p)
    { return p.IsList && (p.Name == "vertex_indices" || p.Name == "vertex_index"); });
  if (found == props.end())
  {
    throw ReadError(Cat(At(ctx.File, face.Line),
      ": the face element has no list property 'vertex_indices' or 'vertex_index'"));
  }
  if (IsFloatingType(found->Type))
  {
    throw ReadError(Cat(At(ctx.File, face.Line), ": the face vertex indices '", found->Name,
      "' are floating-point numbers, not integers"));
  }
  plan.FaceIndices = static_cast<size_t>(found - props.begin());
}

void ReadPlyBinary(const Context& ctx, std::string_view data, const PlyHeader& header,
  const PlyPlan& plan, Polygons& polygons)
{
  const bool swap = (header.Encoding == PlyEncoding::BinaryBigEndian) != HostIsBigEndian;
  ByteCursor bytes(data, header.DataStart);
  const auto truncated = [&](const PlyElement& e, vtkIdType i)
  {
    return ReadError(Cat(
      ctx.File, ": truncated binary PLY: the data end inside ", e.Name, " ", i, " of ", e.Count));
  };
  // The length of a list, read from its count value.
  const auto listLength = [&](const PlyElement& e, vtkIdType i, int countType)
  {
    const unsigned char* count = bytes.Take(SizeOfType(countType));
    if (!count)
    {
      throw truncated(e, i);
    }
    return Decode(count, countType, swap);
  };
  // Walks over a property that is not read.
  const auto skip = [&](const PlyElement& e, vtkIdType i, const PlyProperty& p)
  {
    const double length = p.IsList ? listLength(e, i, p.CountType) : 1.0;
    if (!bytes.Take(SizeOfType(p.Type) * static_cast<size_t>(std::max(0.0, length))))
    {
      throw truncated(e, i);
    }
  };
  const PlyElement& vertex = header.Elements[plan.Vertex];
  vtkIdType done = 0; // vertices and faces read, for progress
  // Elements before the last one read are walked through, their lists too, to find the others.
  for (size_t e = 0; e <= plan.LastElement(); ++e)
  {
    const PlyElement& element = header.Elements[e];
    if (e == plan.Face)
    {
      const PlyProperty& indices = element.Properties[plan.FaceIndices];
      const size_t size = SizeOfType(indices.Type);
      for (vtkIdType i = 0; i < element.Count; ++i)
      {
        for (size_t p = 0; p < element.Properties.size(); ++p)
        {
          if (p != plan.FaceIndices)
          {
            skip(element, i, element.Properties[p]);
            continue;
          }
          const auto where = [&]() { return Cat(ctx.File, ": face ", i); };
          const double length = listLength(element, i, indices.CountType);
          CheckFaceSize(length, where);
          const unsigned char* values = bytes.Take(size * static_cast<size_t>(length));
          if (!values)
          {
            throw truncated(element, i);
          }
          for (size_t k = 0; k < static_cast<size_t>(length); ++k)
          {
            polygons.Add(
              CheckedIndex(Decode(values + k * size, indices.Type, swap), vertex.Count, where));
          }
          polygons.Close();
        }
        ctx.Progress(done, static_cast<double>(done) / static_cast<double>(plan.Items));
        ++done;
      }
    }
    else if (e != plan.Vertex)
    {
      for (vtkIdType i = 0; i < element.Count; ++i)
      {
        for (const PlyProperty& p : element.Properties)
        {
          skip(element, i, p);
        }
      }
    }
    else
    {
      const size_t stride = FixedStride(vertex);
      if (stride > 0 && bytes.Remaining() / stride < static_cast<size_t>(vertex.Count))
      {
        throw ReadError(Cat(ctx.File, ": truncated binary PLY: ", vertex.Count, " vertices of ",
          stride, " bytes need ", static_cast<size_t>(vertex.Count) * stride, " bytes but only ",
          bytes.Remaining(), " follow the header"));
      }
      for (vtkIdType i = 0; i < vertex.Count; ++i)
      {
        for (size_t p = 0; p < plan.Slots.size(); ++p)
        {
          const Slot& slot = plan.Slots[p];
          if (slot.Kind == Role::Skip)
          {
            skip(vertex, i, vertex.Properties[p]);
            continue;
          }
          const unsigned char* value = bytes.Take(SizeOfType(slot.Type));
          if (!value)
          {
            throw truncated(vertex, i);
          }
          Store(slot, i, Decode(value, slot.Type, swap));
        }
        ctx.Progress(done, static_cast<double>(done) / static_cast<double>(plan.Items));
        ++done;
      }
    }
  }
}

// The values of one item (one line) of an ascii PLY element, property by property: property p
// holds Values[Start[p]] ... Values[Start[p + 1] - 1] (the length of a list is not among them).
struct PlyAsciiItem
{
  std::vector<double> Values;
  std::vector<size_t> Start;

  size_t Size(size_t p) const { return this->Start[p + 1] - this->Start[p]; }
};

// Reads the line of item `i` of `element`, which must hold exactly the values its properties
// announce.
void ParsePlyAsciiItem(const Context& ctx, std::string_view line, size_t lineNumber,
  const PlyElement& element, vtkIdType i, PlyAsciiItem& item)
{
  item.Values.clear();
  item.Start.clear();
  NumberCursor numbers(line, false, ctx.File, lineNumber);
  const auto fault = [&](const char* what)
  {
    return ReadError(Cat(At(ctx.File, lineNumber), ": ", element.Name, " ", i, " has ", what,
      " values than the ", element.Properties.size(), " properties of the header"));
  };
  double v;
  for (const PlyProperty& property : element.Properties)
  {
    item.Start.push_back(item.Values.size());
    if (!numbers.Next(v))
    {
      throw fault("fewer");
    }
    if (!property.IsList)
    {
      item.Values.push_back(v);
      continue;
    }
    // Each item takes at least two characters, so a longer list cannot be on this line.
    if (!(v >= 0) || v != std::floor(v) || v > static_cast<double>(line.size()))
    {
      throw ReadError(
        Cat(At(ctx.File, lineNumber), ": ", element.Name, " ", i, " has a bad list length ", v));
    }
    for (long long k = 0, n = static_cast<long long>(v); k < n; ++k)
    {
      if (!numbers.Next(v))
      {
        throw fault("fewer");
      }
      item.Values.push_back(v);
    }
  }
  item.Start.push_back(item.Values.size());
  if (numbers.Next(v))
  {
    throw fault("more");
  }
}

void ReadPlyAscii(const Context& ctx, std::string_view data, const PlyHeader& header,
  const PlyPlan& plan, Polygons& polygons)
{
  LineCursor lines(data, header.DataStart, header.Lines + 1);
  std::string_view line;
  const auto clean = [](std::string_view l) { return Trim(l); };
  const auto next = [&](const PlyElement& e, vtkIdType i)
  {
    if (!lines.NextContent(line, clean))
    {
      throw ReadError(Cat(ctx.File, ": the file ends at line ", lines.LineNumber(), " after ", i,
        " of the ", e.Count, " items of element '", e.Name, "'"));
    }
  };
  const PlyElement& vertex = header.Elements[plan.Vertex];
  PlyAsciiItem item;
  vtkIdType done = 0; // vertices and faces read, for progress
  // One line per item: the elements not read are skipped line by line.
  for (size_t e = 0; e <= plan.LastElement(); ++e)
  {
    const PlyElement& element = header.Elements[e];
    for (vtkIdType i = 0; i < element.Count; ++i)
    {
      next(element, i);
      if (e != plan.Vertex && e != plan.Face)
      {
        continue;
      }
      ParsePlyAsciiItem(ctx, line, lines.LineNumber(), element, i, item);
      if (e == plan.Vertex)
      {
        for (size_t p = 0; p < plan.Slots.size(); ++p)
        {
          if (plan.Slots[p].Kind != Role::Skip)
          {
            const double v = item.Values[item.Start[p]];
            CheckIntegerValue(v, plan.Slots[p].Type, At(ctx.File, lines.LineNumber()),
              Cat("vertex ", i, " property '", element.Properties[p].Name, "'"));
            Store(plan.Slots[p], i, v);
          }
        }
      }
      else
      {
        const size_t lineNumber = lines.LineNumber();
        const auto where = [&]() { return Cat(At(ctx.File, lineNumber), ": face ", i); };
        const size_t size = item.Size(plan.FaceIndices);
        CheckFaceSize(static_cast<double>(size), where);
        for (size_t k = 0; k < size; ++k)
        {
          polygons.Add(
            CheckedIndex(item.Values[item.Start[plan.FaceIndices] + k], vertex.Count, where));
        }
        polygons.Close();
      }
      ctx.Progress(done, static_cast<double>(done) / static_cast<double>(plan.Items));
      ++done;
    }
  }
}

vtkSmartPointer<vtkPolyData> ReadPLY(const Context& ctx)
{
  const std::string data = ReadWholeFile(ctx.File);
  const PlyHeader header = ParsePlyHeader(ctx, data);
  PlyPlan plan;
  plan.Vertex = header.Elements.size();
  for (size_t e = 0; e < header.Elements.size() && plan.Vertex == header.Elements.size(); ++e)
  {
    if (header.Elements[e].Name == "vertex")
    {
      plan.Vertex = e;
    }
  }
  if (plan.Vertex == header.Elements.size())
  {
    throw ReadError(Cat(ctx.File, ": the PLY header declares no 'vertex' element"));
  }
  const PlyElement& vertex = header.Elements[plan.Vertex];
  // Every vertex takes at least one byte per property, so a count beyond that is a lie, refused
  // before it becomes a huge allocation (the exact checks come while reading).
  const size_t minimumBytes = std::max<size_t>(1, vertex.Properties.size());
  if (static_cast<size_t>(vertex.Count) > (data.size() - header.DataStart) / minimumBytes)
  {
    throw ReadError(Cat(ctx.File, ": truncated PLY: the header announces ", vertex.Count,
      " vertices but only ", data.size() - header.DataStart, " bytes of data follow it"));
  }
  Columns columns;
  plan.Slots = PlanPlyVertex(ctx, vertex, columns);
  plan.Items = vertex.Count;
  if (ctx.Faces)
  {
    PlanPlyFaces(ctx, header, plan);
    // Likewise every face takes at least one byte.
    const vtkIdType faces = plan.Face == PlyPlan::None ? 0 : header.Elements[plan.Face].Count;
    if (static_cast<size_t>(faces) > data.size() - header.DataStart)
    {
      throw ReadError(Cat(ctx.File, ": truncated PLY: the header announces ", faces,
        " faces but only ", data.size() - header.DataStart, " bytes of data follow it"));
    }
    plan.Items += faces;
  }
  Polygons polygons;
  if (header.Encoding == PlyEncoding::Ascii)
  {
    ReadPlyAscii(ctx, data, header, plan, polygons);
  }
  else
  {
    ReadPlyBinary(ctx, data, header, plan, polygons);
  }
  vtkSmartPointer<vtkPolyData> pd = columns.ToPolyData();
  polygons.AddTo(pd);
  return pd;
}

//------------------------------------------------------------------------------------------------
// PCD (Point Cloud Library), DATA ascii or binary.

struct PcdField
{
  std::string Name;
  size_t Size = 4;
  char Type = 'F';
  int Count = 1;
};

int PcdVTKType(const PcdField& f)
{
  switch (f.Type)
  {
    case 'F':
      return f.Size == 8 ? VTK_DOUBLE : VTK_FLOAT;
    case 'I':
      return f.Size == 1 ? VTK_SIGNED_CHAR
        : f.Size == 2    ? VTK_SHORT
        : f.Size == 4    ? VTK_INT
                         : VTK_LONG_LONG;
    default:
      return f.Size == 1 ? VTK_UNSIGNED_CHAR
        : f.Size == 2    ? VTK_UNSIGNED_SHORT
        : f.Size == 4    ? VTK_UNSIGNED_INT
                         : VTK_UNSIGNED_LONG_LONG;
  }
}

vtkSmartPointer<vtkPolyData> ReadPCD(const Context& ctx)
{
  const std::string data = ReadWholeFile(ctx.File);
  LineCursor lines(data);
  std::vector<PcdField> fields;
  std::vector<std::string> sizes, types, counts;
  size_t fieldsLine = 0;
  long long width = -1, height = -1, points = -1;
  std::string encoding;
  std::string_view line;
  const auto words = [](std::string_view l)
  {
    std::istringstream in{ std::string(l) };
    std::vector<std::string> w;
    for (std::string s; in >> s;)
    {
      w.push_back(s);
    }
    return w;
  };
  while (encoding.empty() && lines.NextContent(line, StripHashComment))
  {
    std::vector<std::string> w = words(line);
    const std::string keyword = w[0];
    w.erase(w.begin());
    const auto bad = [&](const std::string& what)
    { return ReadError(Cat(At(ctx.File, lines.LineNumber()), " (", keyword, "): ", what)); };
    const auto integer = [&]()
    {
      long long v = -1;
      if (w.size() != 1 || !ParseCount(w[0], v))
      {
        throw bad("expected one non-negative integer");
      }
      return v;
    };
    if (keyword == "FIELDS")
    {
      fieldsLine = lines.LineNumber();
      for (const std::string& name : w)
      {
        fields.push_back(PcdField{ name });
      }
    }
    else if (keyword == "SIZE")
    {
      sizes = w;
    }
    else if (keyword == "TYPE")
    {
      types = w;
    }
    else if (keyword == "COUNT")
    {
      counts = w;
    }
    else if (keyword == "WIDTH")
    {
      width = integer();
    }
    else if (keyword == "HEIGHT")
    {
      height = integer();
    }
    else if (keyword == "POINTS")
    {
      points = integer();
    }
    else if (keyword == "DATA")
    {
      encoding = w.empty() ? std::string("(none)") : w[0];
      if (encoding == "binary_compressed")
      {
        throw bad("DATA binary_compressed is not supported; save the cloud as ascii or binary");
      }
      if (encoding != "ascii" && encoding != "binary")
      {
        throw bad("unknown DATA encoding '" + encoding + "'");
      }
    }
    else if (keyword != "VERSION" && keyword != "VIEWPOINT")
    {
      throw bad("not a PCD header line");
    }
  }
  if (encoding.empty())
  {
    throw ReadError(Cat(ctx.File, ": the PCD header has no DATA line"));
  }
  if (fields.empty())
  {
    throw ReadError(Cat(ctx.File, ": the PCD header has no FIELDS line"));
  }
  const auto fieldError = [&](const std::string& what)
  { return ReadError(Cat(At(ctx.File, fieldsLine), " (FIELDS): ", what)); };
  if (sizes.size() != fields.size() || types.size() != fields.size() ||
    (!counts.empty() && counts.size() != fields.size()))
  {
    throw fieldError("SIZE, TYPE and COUNT must give one entry per field");
  }
  for (size_t f = 0; f < fields.size(); ++f)
  {
    PcdField& field = fields[f];
    long long size = 0;
    long long count = 1;
    const bool parsed =
      ParseCount(sizes[f], size) && (counts.empty() || ParseCount(counts[f], count));
    field.Size = static_cast<size_t>(size);
    field.Type = types[f].size() == 1 ? types[f][0] : '?';
    const bool validSize = field.Type == 'F'
      ? (field.Size == 4 || field.Size == 8)
      : ((field.Type == 'I' || field.Type == 'U') &&
          (field.Size == 1 || field.Size == 2 || field.Size == 4 || field.Size == 8));
    // COUNT is capped so that the byte arithmetic below cannot overflow.
    if (!parsed || !validSize || count < 1 || count > (1 << 20))
    {
      throw fieldError(Cat("field '", field.Name, "' has SIZE ", sizes[f], " TYPE ", types[f],
        " COUNT ", counts.empty() ? "1" : counts[f], ", which is not valid"));
    }
    field.Count = static_cast<int>(count);
  }
  if (points < 0 && (width < 0 || height < 0))
  {
    throw ReadError(Cat(ctx.File, ": the PCD header gives neither POINTS nor WIDTH and HEIGHT"));
  }

  // Map the fields.
  const auto find = [&](const char* name)
  {
    for (size_t f = 0; f < fields.size(); ++f)
    {
      if (fields[f].Name == name)
      {
        return static_cast<int>(f);
      }
    }
    return -1;
  };
  const int xyz[3] = { find("x"), find("y"), find("z") };
  if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0)
  {
    throw fieldError("the fields lack x, y or z");
  }
  int types3[3];
  for (int c = 0; c < 3; ++c)
  {
    if (fields[xyz[c]].Count != 1)
    {
      throw fieldError(Cat("field '", fields[xyz[c]].Name, "' must have COUNT 1"));
    }
    types3[c] = PcdVTKType(fields[xyz[c]]);
  }
  const int normal[3] = { find("normal_x"), find("normal_y"), find("normal_z") };
  const bool hasNormals = normal[0] >= 0 && normal[1] >= 0 && normal[2] >= 0 &&
    fields[normal[0]].Count == 1 && fields[normal[1]].Count == 1 && fields[normal[2]].Count == 1;
  int colour = find("rgb");
  colour = colour >= 0 ? colour : find("rgba");
  const bool hasColours = colour >= 0 && fields[colour].Size == 4 && fields[colour].Count == 1;

  // Each point takes at least one byte per value (binary) or two characters per value (ascii):
  // a count beyond that is refused before it becomes an allocation (and before WIDTH x HEIGHT
  // can overflow).
  const bool binary = encoding == "binary";
  size_t stride = 0;
  size_t valuesPerLine = 0;
  for (const PcdField& f : fields)
  {
    stride += f.Size * static_cast<size_t>(f.Count);
    valuesPerLine += static_cast<size_t>(f.Count);
  }
  const size_t remaining = data.size() - lines.Position();
  const size_t capacity = binary ? remaining / stride : remaining / (2 * valuesPerLine) + 1;
  const auto fits = [&](long long v) { return static_cast<unsigned long long>(v) <= capacity; };
  const bool fitsGrid = fits(width) && fits(height) &&
    (width == 0 || static_cast<unsigned long long>(height) <= capacity / width);
  if (points >= 0 ? !fits(points) : !fitsGrid)
  {
    throw ReadError(
      Cat(ctx.File, ": truncated ", binary ? "binary " : "", "PCD: the header announces ",
        points >= 0 ? std::to_string(points) : Cat(width, " x ", height), " points of ",
        binary ? stride : valuesPerLine, binary ? " bytes" : " values", " but only ", remaining,
        " bytes follow it"));
  }
  const vtkIdType n = points >= 0 ? points : width * height;

  Columns columns;
  columns.Points = NewArray(PointTypeFor(types3), 3, n, nullptr);
  std::vector<Slot> slots(fields.size());
  for (size_t f = 0; f < fields.size(); ++f)
  {
    slots[f].Type = PcdVTKType(fields[f]);
    slots[f].Count = fields[f].Count;
  }
  for (int c = 0; c < 3; ++c)
  {
    slots[xyz[c]].Kind = Role::Point;
    slots[xyz[c]].Component = c;
    slots[xyz[c]].Array = columns.Points;
  }
  if (hasNormals)
  {
    columns.Normals = NewArray(VTK_FLOAT, 3, n, "Normals");
    for (int c = 0; c < 3; ++c)
    {
      slots[normal[c]].Kind = Role::Normal;
      slots[normal[c]].Component = c;
      slots[normal[c]].Array = columns.Normals;
    }
  }
  if (hasColours)
  {
    columns.Colours = NewArray(VTK_UNSIGNED_CHAR, 3, n, "RGB");
    slots[colour].Kind = Role::PackedColour;
    slots[colour].Array = columns.Colours;
  }

  if (binary)
  {
    // PCL writes binary data in the byte order of the machine, which is little endian in practice.
    ByteCursor bytes(data, lines.Position());
    for (vtkIdType i = 0; i < n; ++i)
    {
      for (size_t f = 0; f < fields.size(); ++f)
      {
        const Slot& slot = slots[f];
        const unsigned char* p = bytes.Take(fields[f].Size * static_cast<size_t>(slot.Count));
        if (slot.Kind == Role::PackedColour)
        {
          StorePacked(slot, i, Load<std::uint32_t>(p, HostIsBigEndian));
        }
        else if (slot.Kind != Role::Skip)
        {
          Store(slot, i, Decode(p, slot.Type, HostIsBigEndian));
        }
      }
      ctx.Progress(i, static_cast<double>(i) / static_cast<double>(n));
    }
    return columns.ToPolyData();
  }

  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!lines.NextContent(line, StripHashComment))
    {
      throw ReadError(Cat(ctx.File, ": the file ends at line ", lines.LineNumber(), " after ", i,
        " of the ", n, " points its header announces"));
    }
    NumberCursor numbers(line, false, ctx.File, lines.LineNumber());
    size_t found = 0;
    for (size_t f = 0; f < fields.size(); ++f)
    {
      for (int k = 0; k < slots[f].Count; ++k)
      {
        double v;
        if (!numbers.Next(v))
        {
          throw ReadError(Cat(At(ctx.File, lines.LineNumber()), ": expected ", valuesPerLine,
            " values, found ", found));
        }
        ++found;
        const Slot& slot = slots[f];
        if (slot.Kind == Role::PackedColour)
        {
          // PCL prints an rgb field as the integer 0xAARRGGBB even when its TYPE is F; other
          // writers print the float whose bits hold it, which is never an integer (its exponent
          // byte is the alpha byte, 0 or small), so an integer value means the packed integer.
          std::uint32_t packed = 0;
          if (v >= 0 && v < 4294967296.0 && v == std::floor(v))
          {
            packed = static_cast<std::uint32_t>(v);
          }
          else if (slot.Type == VTK_FLOAT)
          {
            const float asFloat = static_cast<float>(v);
            std::memcpy(&packed, &asFloat, 4);
          }
          StorePacked(slot, i, packed);
        }
        else if (slot.Kind != Role::Skip)
        {
          CheckIntegerValue(v, slot.Type, At(ctx.File, lines.LineNumber()),
            Cat("point ", i, " field '", fields[f].Name, "'"));
          Store(slot, i, v);
        }
      }
    }
    double extra;
    if (numbers.Next(extra))
    {
      throw ReadError(
        Cat(At(ctx.File, lines.LineNumber()), ": expected ", valuesPerLine, " values, found more"));
    }
    ctx.Progress(i, static_cast<double>(i) / static_cast<double>(n));
  }
  if (lines.NextContent(line, StripHashComment))
  {
    throw ReadError(
      Cat(At(ctx.File, lines.LineNumber()), ": more points than the ", n, " the header announces"));
  }
  return columns.ToPolyData();
}

//------------------------------------------------------------------------------------------------
// VTK XML files (.vtp, .vtu) through VTK's XML readers, whose errors are caught and reported as
// this reader's own.

// Keeps the first error only: VTK follows it with others that repeat it ("Error parsing input
// file", the executive's "returned failure").
void CollectError(vtkObject*, unsigned long, void* clientData, void* callData)
{
  std::string& error = *static_cast<std::string*>(clientData);
  if (!error.empty())
  {
    return;
  }
  const std::string text = callData ? static_cast<const char*>(callData) : "unknown error";
  // Drop VTK's "ERROR: In file.cxx, line N\nclass (0x...): " preamble: its line number is VTK's.
  const size_t preamble = text.find("): ");
  error = std::string(Trim(preamble == std::string::npos ? text : text.substr(preamble + 3)));
}

// The active normals, whatever their name or type, become float "Normals" (the project's
// spelling); an inactive 3-component "Normals" array becomes active.
void NormalizeNormals(vtkPointData* pd)
{
  vtkDataArray* normals = pd->GetNormals();
  if (!normals)
  {
    normals = pd->GetArray("Normals");
    if (!normals || normals->GetNumberOfComponents() != 3)
    {
      return;
    }
  }
  if (normals->GetDataType() == VTK_FLOAT && normals->GetName() &&
    std::strcmp(normals->GetName(), "Normals") == 0)
  {
    pd->SetNormals(normals);
    return;
  }
  vtkNew<vtkFloatArray> converted;
  converted->DeepCopy(normals);
  converted->SetName("Normals");
  if (normals->GetName())
  {
    pd->RemoveArray(normals->GetName());
  }
  pd->RemoveArray("Normals");
  pd->SetNormals(converted);
}

// The parser of VTK's XML readers, made safe for today's expat and for corrupted files.
//
// 1. Expat's reparse deferral. VTK 9.2's vtkXMLDataParser stops parsing at "<AppendedData": it
//    passes expat the rest of that tag, then a made-up "/>" and "</VTKFile>", and reads on until
//    the AppendedData element's callback has noted where the data start. Since expat 2.6 (on
//    Debian 12 since libexpat1 2.5.0-1+deb12u2, the fix for CVE-2023-52425) expat holds a partial
//    token back until its input has doubled, so that callback has not come when the made-up end is
//    passed: the parser reads on, feeds the raw appended bytes to expat and fails with "not
//    well-formed (invalid token)". As VTK 9.4 does (vtkXMLDataParser::AppendedDataFound), this
//    parser stops reading once it has passed the made-up end; the final call to XML_Parse, which
//    vtkXMLParser::Parse makes after its read loop, then delivers what expat held back.
// 2. Block headers. vtkXMLDataParser allocates and copies whatever the headers of binary data say
//    (block count, block sizes), so a corrupted file can crash it. Once the XML is parsed, the
//    header of every binary array, inline or appended, is read through the parser's own decoding
//    streams (raw or base64) and checked against what the rest of the file can hold.
class SafeXMLDataParser : public vtkXMLDataParser
{
public:
  static SafeXMLDataParser* New();
  vtkTypeMacro(SafeXMLDataParser, vtkXMLDataParser);
  using vtkXMLDataParser::Parse;

  int Parse() override
  {
    this->PassedAppendedData = false;
    if (!this->Superclass::Parse() || !this->Stream)
    {
      return 0;
    }
    std::istream& in = *this->Stream;
    in.clear();
    in.seekg(0, std::ios::end);
    this->FileSize = static_cast<vtkTypeInt64>(in.tellg());
    const bool ok = this->CheckBinaryHeaders(this->RootElement);
    in.clear();
    return ok ? 1 : 0;
  }

protected:
  SafeXMLDataParser() = default;
  ~SafeXMLDataParser() override = default;

  int ParseBuffer(const char* buffer, unsigned int count) override
  {
    const int ok = this->Superclass::ParseBuffer(buffer, count);
    // The superclass has matched the whole of "<AppendedData" once it has made up the end.
    this->PassedAppendedData =
      this->PassedAppendedData || this->AppendedDataMatched == AppendedTagLength;
    return ok;
  }

  int ParsingComplete() override
  {
    return this->PassedAppendedData || this->Superclass::ParsingComplete() ? 1 : 0;
  }

private:
  static constexpr int AppendedTagLength = sizeof("<AppendedData") - 1;
  bool PassedAppendedData = false;
  vtkTypeInt64 FileSize = 0;

  // Checks every array with binary data in `element` and below; reports the first bad one.
  bool CheckBinaryHeaders(vtkXMLDataElement* element)
  {
    const char* format = element->GetAttribute("format");
    if (format && (std::strcmp(format, "binary") == 0 || std::strcmp(format, "appended") == 0))
    {
      const char* problem = this->BinaryHeaderProblem(element, format[0] == 'a');
      if (problem)
      {
        const char* name = element->GetAttribute("Name");
        vtkErrorMacro(<< "corrupted binary data: the array '" << (name ? name : "(unnamed)") << "' "
                      << problem);
        return false;
      }
    }
    for (int i = 0; i < element->GetNumberOfNestedElements(); ++i)
    {
      if (!this->CheckBinaryHeaders(element->GetNestedElement(i)))
      {
        return false;
      }
    }
    return true;
  }

  // What is wrong with the header of `array`'s data; null when nothing is.
  const char* BinaryHeaderProblem(vtkXMLDataElement* array, bool appended)
  {
    if (appended)
    {
      long long offset = 0;
      if (this->AppendedDataPosition == 0 || !array->GetScalarAttribute("offset", offset))
      {
        return nullptr; // vtkXMLDataReader reports these itself
      }
      if (offset < 0 || offset > this->FileSize - this->AppendedDataPosition)
      {
        return "starts outside the file";
      }
      this->DataStream = this->AppendedDataStream;
      this->Stream->clear();
      this->SeekG(this->AppendedDataPosition + offset);
    }
    else
    {
      this->DataStream = this->InlineDataStream;
      this->SeekInlineDataPosition(array);
    }
    const vtkTypeInt64 start = this->TellG();
    // The most bytes the rest of the file can hold once decoded.
    vtkTypeUInt64 left = start < this->FileSize ? this->FileSize - start : 0;
    if (this->DataStream->IsA("vtkBase64InputStream"))
    {
      left = left / 4 * 3;
    }
    const size_t word = this->HeaderType == 64 ? 8 : 4;
    // Reads `count` header words (after a check that the file can hold them).
    std::vector<vtkTypeUInt64> words;
    const auto read = [&](vtkTypeUInt64 count)
    {
      if (count > left / word)
      {
        return false;
      }
      std::vector<unsigned char> bytes(count * word);
      if (this->DataStream->Read(bytes.data(), bytes.size()) < bytes.size())
      {
        return false;
      }
      left -= bytes.size();
      this->PerformByteSwap(bytes.data(), count, word);
      words.resize(count);
      for (size_t i = 0; i < count; ++i)
      {
        std::uint64_t w64 = 0;
        std::uint32_t w32 = 0;
        if (word == 8)
        {
          std::memcpy(&w64, &bytes[i * word], 8);
        }
        else
        {
          std::memcpy(&w32, &bytes[i * word], 4);
        }
        words[i] = word == 8 ? w64 : w32;
      }
      return true;
    };
    // The reader sets the parser's compressor only after the parse: the root element names it.
    const char* compressor = this->RootElement->GetAttribute("compressor");
    const bool compressed = compressor && *compressor;
    this->DataStream->SetStream(this->Stream);
    this->DataStream->StartReading();
    const char* problem = nullptr;
    if (!read(compressed ? 3 : 1))
    {
      problem = "has a header that runs past the end of the file";
    }
    else if (!compressed)
    {
      problem = words[0] > left ? "has more bytes than the rest of the file" : nullptr;
    }
    else
    {
      const vtkTypeUInt64 blocks = words[0];
      const vtkTypeUInt64 blockSize = words[1];
      const vtkTypeUInt64 lastBlockSize = words[2];
      if (lastBlockSize > blockSize || (blocks == 0 && lastBlockSize != 0))
      {
        problem = "has an inconsistent compression header";
      }
      else if (!read(blocks))
      {
        problem = "has more blocks than the rest of the file holds";
      }
      for (size_t b = 0; !problem && b < words.size(); ++b)
      {
        // What is left shrinks by each block, so that the sum cannot overflow.
        problem = words[b] > left ? "has blocks larger than the rest of the file" : nullptr;
        left -= problem ? 0 : words[b];
      }
    }
    this->DataStream->EndReading();
    return problem;
  }
};
vtkStandardNewMacro(SafeXMLDataParser);

// VTK's XML reader `Reader` with the parser above, whose errors become the reader's.
template<class Reader>
class SafeXMLReader : public Reader
{
public:
  static SafeXMLReader* New()
  {
    auto* reader = new SafeXMLReader;
    reader->InitializeObjectBase();
    return reader;
  }

protected:
  void CreateXMLParser() override
  {
    if (this->XMLParser)
    {
      this->DestroyXMLParser();
    }
    this->XMLParser = SafeXMLDataParser::New();
    vtkNew<vtkCallbackCommand> forward;
    forward->SetClientData(this);
    forward->SetCallback([](vtkObject*, unsigned long event, void* reader, void* text)
      { static_cast<vtkObject*>(reader)->InvokeEvent(event, text); });
    this->XMLParser->AddObserver(vtkCommand::ErrorEvent, forward);
  }
};

// Runs the safe XML reader `Reader`, whose output is an `Output`, on the file.
template<class Reader, class Output>
vtkSmartPointer<Output> ReadVTKXML(const Context& ctx, const char* kind)
{
  CheckIsReadableFile(ctx.File);
  vtkNew<SafeXMLReader<Reader>> reader;
  if (!reader->CanReadFile(ctx.File.c_str()))
  {
    throw ReadError(Cat(ctx.File, ": not a ", kind, " file"));
  }
  std::string error;
  vtkNew<vtkCallbackCommand> collect;
  collect->SetCallback(CollectError);
  collect->SetClientData(&error);
  reader->AddObserver(vtkCommand::ErrorEvent, collect);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, collect);
  reader->SetContainerAlgorithm(ctx.Reader);
  reader->SetFileName(ctx.File.c_str());
  reader->Update();
  if (!error.empty() || reader->GetErrorCode() != 0)
  {
    throw ReadError(Cat(ctx.File, ": ", error.empty() ? "the VTK XML reader failed" : error));
  }
  if (reader->GetAbortOutput())
  {
    throw ReadAborted{};
  }
  // A copy: the reader's output is released with the reader.
  auto read = vtkSmartPointer<Output>::New();
  read->ShallowCopy(reader->GetOutput());
  return read;
}

// The points, point data and field data of `read`, with the project's normals.
vtkSmartPointer<vtkPolyData> PointsOf(vtkPointSet* read)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(read->GetPoints());
  pd->GetPointData()->ShallowCopy(read->GetPointData());
  pd->GetFieldData()->ShallowCopy(read->GetFieldData());
  NormalizeNormals(pd->GetPointData());
  return pd;
}

// VTK's XML readers do not check that the cells use existing points.
void CheckPointIds(const Context& ctx, vtkCellArray* cells, vtkIdType points, const char* what)
{
  double range[2] = { 0, 0 };
  if (cells->GetNumberOfConnectivityIds() > 0)
  {
    cells->GetConnectivityArray()->GetRange(range, 0);
  }
  if (range[0] < 0 || range[1] >= static_cast<double>(points))
  {
    throw ReadError(Cat(ctx.File, ": the ", what, " use point ids from ", NumberText(range[0]),
      " to ", NumberText(range[1]), ", outside [0, ", points, ")"));
  }
}

vtkSmartPointer<vtkPolyData> ReadVTP(const Context& ctx)
{
  const vtkSmartPointer<vtkPolyData> read =
    ReadVTKXML<vtkXMLPolyDataReader, vtkPolyData>(ctx, "VTK XML PolyData (.vtp)");
  vtkSmartPointer<vtkPolyData> pd = PointsOf(read);
  if (ctx.Faces)
  {
    CheckPointIds(ctx, read->GetPolys(), pd->GetNumberOfPoints(), "polygons");
    CheckPointIds(ctx, read->GetStrips(), pd->GetNumberOfPoints(), "strips");
    if (read->GetNumberOfPolys() > 0)
    {
      pd->SetPolys(read->GetPolys());
    }
    if (read->GetNumberOfStrips() > 0)
    {
      pd->SetStrips(read->GetStrips());
    }
  }
  return pd;
}

// An unstructured grid's points; with faces, its triangles, quads and polygons become polygons
// (other cells are no surface, as a .vtp's vertices and lines are not).
vtkSmartPointer<vtkPolyData> ReadVTU(const Context& ctx)
{
  const vtkSmartPointer<vtkUnstructuredGrid> read =
    ReadVTKXML<vtkXMLUnstructuredGridReader, vtkUnstructuredGrid>(
      ctx, "VTK XML UnstructuredGrid (.vtu)");
  vtkSmartPointer<vtkPolyData> pd = PointsOf(read);
  if (ctx.Faces && read->GetNumberOfCells() > 0)
  {
    CheckPointIds(ctx, read->GetCells(), pd->GetNumberOfPoints(), "cells");
    vtkNew<vtkCellArray> polys;
    for (vtkIdType c = 0; c < read->GetNumberOfCells(); ++c)
    {
      const int type = read->GetCellType(c);
      if (type == VTK_TRIANGLE || type == VTK_QUAD || type == VTK_POLYGON)
      {
        vtkIdType n = 0;
        const vtkIdType* ids = nullptr;
        read->GetCellPoints(c, n, ids);
        polys->InsertNextCell(n, ids);
      }
    }
    if (polys->GetNumberOfCells() > 0)
    {
      pd->SetPolys(polys);
    }
  }
  return pd;
}

//------------------------------------------------------------------------------------------------

bool IsFinitePoint(vtkPoints* points, vtkIdType i)
{
  double p[3];
  points->GetPoint(i, p);
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

vtkIdType CountNonFinitePoints(vtkPoints* points)
{
  vtkIdType count = 0;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    count += IsFinitePoint(points, i) ? 0 : 1;
  }
  return count;
}

// Removes the points with a NaN or infinite coordinate, and their point-data tuples; returns how
// many it removed.
vtkIdType DropNonFinitePoints(vtkPolyData* pd)
{
  vtkPoints* points = pd->GetPoints();
  const vtkIdType n = points->GetNumberOfPoints();
  vtkNew<vtkIdList> kept;
  kept->Allocate(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (IsFinitePoint(points, i))
    {
      kept->InsertNextId(i);
    }
  }
  const vtkIdType dropped = n - kept->GetNumberOfIds();
  if (dropped == 0)
  {
    return 0;
  }
  vtkNew<vtkPoints> keptPoints;
  keptPoints->SetDataType(points->GetDataType());
  points->GetPoints(kept, keptPoints);
  vtkPointData* from = pd->GetPointData();
  vtkNew<vtkPointData> to;
  for (int a = 0; a < from->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = from->GetAbstractArray(a);
    auto compact = vtkSmartPointer<vtkAbstractArray>::Take(array->NewInstance());
    compact->SetName(array->GetName());
    compact->SetNumberOfComponents(array->GetNumberOfComponents());
    compact->SetNumberOfTuples(kept->GetNumberOfIds());
    array->GetTuples(kept, compact);
    to->AddArray(compact);
  }
  for (int attribute = 0; attribute < vtkDataSetAttributes::NUM_ATTRIBUTES; ++attribute)
  {
    vtkAbstractArray* active = from->GetAbstractAttribute(attribute);
    if (active && active->GetName())
    {
      to->SetActiveAttribute(active->GetName(), attribute);
    }
  }
  pd->SetPoints(keptPoints);
  pd->GetPointData()->ShallowCopy(to);
  return dropped;
}

vtkSmartPointer<vtkPolyData> ReadByFormat(const Context& ctx, Format format)
{
  switch (format)
  {
    case Format::PLY:
      return ReadPLY(ctx);
    case Format::PCD:
      return ReadPCD(ctx);
    case Format::VTP:
      return ReadVTP(ctx);
    case Format::VTU:
      return ReadVTU(ctx);
    case Format::OFF:
      return ReadOFF(ctx);
    case Format::OBJ:
      return ReadOBJ(ctx);
    default:
      return ReadXYZ(ctx, format);
  }
}
} // anonymous namespace

//------------------------------------------------------------------------------------------------
vtkPointCloudReader::vtkPointCloudReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkPointCloudReader::~vtkPointCloudReader()
{
  this->SetFileName(nullptr);
}

int vtkPointCloudReader::CanReadFile(const char* fileName)
{
  return fileName && FormatOf(fileName) != Format::Unknown ? 1 : 0;
}

const char* vtkPointCloudReader::GetSupportedExtensions()
{
  return SupportedExtensions;
}

int vtkPointCloudReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  this->NumberOfDroppedPoints = 0;
  const std::string file = this->FileName ? this->FileName : "";
  try
  {
    if (file.empty())
    {
      throw ReadError("no file name was set");
    }
    const Format format = FormatOf(file);
    if (format == Format::Unknown)
    {
      throw ReadError(
        Cat(file, ": unknown extension '", vtksys::SystemTools::GetFilenameLastExtension(file),
          "' (supported: ", SupportedExtensions, ")"));
    }
    vtkSmartPointer<vtkPolyData> cloud =
      ReadByFormat(Context{ this, file, this->ReadFaces != 0 }, format);
    if (cloud->GetNumberOfPoints() == 0)
    {
      throw ReadError(Cat(file, ": the file holds no points"));
    }
    if (cloud->GetNumberOfPolys() > 0 || cloud->GetNumberOfStrips() > 0)
    {
      // The faces use the points by index: a mesh keeps them all, or is refused.
      const vtkIdType bad = CountNonFinitePoints(cloud->GetPoints());
      if (bad > 0)
      {
        throw ReadError(Cat(file, ": mesh has ", bad, " non-finite vertices (a NaN or infinite ",
          "coordinate); they cannot be dropped without breaking the faces"));
      }
      output->ShallowCopy(cloud);
    }
    else
    {
      const vtkIdType dropped = DropNonFinitePoints(cloud);
      if (cloud->GetNumberOfPoints() == 0)
      {
        throw ReadError(Cat(file, ": all ", dropped, " points have a NaN or infinite coordinate"));
      }
      if (dropped > 0)
      {
        vtkWarningMacro(<< file << ": dropped " << dropped
                        << " points with a NaN or infinite coordinate");
      }
      vtkPointCloudUtilities::GenerateVertexCells(cloud);
      output->ShallowCopy(cloud);
      this->NumberOfDroppedPoints = dropped;
    }
  }
  catch (const ReadError& e)
  {
    vtkErrorMacro(<< e.what());
    output->Initialize();
    return 0;
  }
  catch (const ReadAborted&)
  {
    output->Initialize();
    return 1;
  }
  catch (const std::exception& e)
  {
    // Out of memory, mostly: a header can announce more than this machine holds.
    vtkErrorMacro(<< file << ": cannot be read: " << e.what());
    output->Initialize();
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPointCloudReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ReadFaces: " << (this->ReadFaces ? "On" : "Off") << "\n";
  os << indent << "NumberOfDroppedPoints: " << this->NumberOfDroppedPoints << "\n";
}
