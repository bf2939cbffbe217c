#include "vtkPointCloudQuality.h"

#include "vtkBoundingBox.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointCloudUtilities.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"
#include "vtkStaticPointLocator.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTriangleFilter.h"

#include "Kernels/BucketedPoints.h"
#include "Kernels/PointTriangleDistance.h"
#include "Kernels/Random.h"
#include "Kernels/Statistics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkPointCloudQuality);

namespace
{

constexpr double CompletenessRadii[vtkPointCloudQuality::NumberOfCompletenessRadii] = { 0.005, 0.01,
  0.02 };

// The surface samples draw from their own CounterRandom stream so that another use of the same
// seed elsewhere never reproduces them.
constexpr std::uint64_t SurfaceSampleStream = 0x5155414c53555246ULL;

// Pieces of input 0: points within PieceLink x the median nearest-neighbour distance are joined,
// and a piece counts when it holds at least PieceFraction of the points (a few stray outliers are
// no piece). 3 spacings join a uniform cloud's neighbours with a wide margin, and leave two
// pieces apart wherever their gap exceeds 3 spacings.
constexpr double PieceLink = 3.0;
constexpr double PieceFraction = 0.001;

// What a surface sample found about the raw scan (input 2).
enum HoleState : unsigned char
{
  NotAHole = 0,
  HoleUnfilled = 1,
  HoleFilled = 2
};

double Distance(const double a[3], const double b[3])
{
  return std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
}

/**
 * Run body(begin, end) over [0, n) with vtkPointCloudUtilities::For, in a few sequential blocks:
 * between blocks the calling thread reports progress from `from` to `to` and checks for an abort,
 * so no SMP thread touches the algorithm. Returns false when the filter was aborted.
 */
template<typename Body>
bool ForWithProgress(vtkAlgorithm* self, vtkIdType n, double from, double to, Body& body)
{
  constexpr vtkIdType numberOfBlocks = 20;
  const vtkIdType blockSize = std::max<vtkIdType>(1, (n + numberOfBlocks - 1) / numberOfBlocks);
  for (vtkIdType begin = 0; begin < n; begin += blockSize)
  {
    if (self->CheckAbort())
    {
      return false;
    }
    const vtkIdType end = std::min(n, begin + blockSize);
    vtkPointCloudUtilities::For(begin, end, body);
    self->UpdateProgress(from + (to - from) * static_cast<double>(end) / static_cast<double>(n));
  }
  return true;
}

// The reference as triangles: corner ids into its points, the running sum of their areas (the
// table that area-uniform sampling searches) and the bounding box of their corners.
struct TriangleTable
{
  std::vector<std::array<vtkIdType, 3>> Corners;
  std::vector<double> CumulativeArea;
  vtkBoundingBox Bounds;
  double TotalArea() const
  {
    return this->CumulativeArea.empty() ? 0.0 : this->CumulativeArea.back();
  }
};

TriangleTable BuildTriangleTable(vtkPolyData* surface)
{
  TriangleTable table;
  vtkPoints* points = surface->GetPoints();
  auto iter = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  double sum = 0.0;
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* pts;
    iter->GetCurrentCell(npts, pts);
    if (npts != 3)
    {
      continue; // vtkTriangleFilter leaves only triangles; this guards the sampling all the same
    }
    double a[3], b[3], c[3], ab[3], ac[3], n[3];
    points->GetPoint(pts[0], a);
    points->GetPoint(pts[1], b);
    points->GetPoint(pts[2], c);
    table.Bounds.AddPoint(a);
    table.Bounds.AddPoint(b);
    table.Bounds.AddPoint(c);
    for (int k = 0; k < 3; ++k)
    {
      ab[k] = b[k] - a[k];
      ac[k] = c[k] - a[k];
    }
    vtkMath::Cross(ab, ac, n);
    sum += 0.5 * vtkMath::Norm(n);
    table.Corners.push_back({ pts[0], pts[1], pts[2] });
    table.CumulativeArea.push_back(sum);
  }
  return table;
}

// Disjoint sets of ids 0..n-1, by union by smallest root: the roots, and so the counts, do not
// depend on the order of the unions.
struct DisjointSets
{
  explicit DisjointSets(std::size_t n)
    : Parent(n)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      this->Parent[i] = i;
    }
  }
  std::size_t Find(std::size_t i)
  {
    while (this->Parent[i] != i)
    {
      this->Parent[i] = this->Parent[this->Parent[i]];
      i = this->Parent[i];
    }
    return i;
  }
  void Unite(std::size_t a, std::size_t b)
  {
    a = this->Find(a);
    b = this->Find(b);
    this->Parent[std::max(a, b)] = std::min(a, b);
  }
  std::vector<std::size_t> Parent;
};

// Points matched by position: each id maps to the smallest id with the same coordinates (the
// reference's corners, so that a triangle soup, as an STL file repeats every shared corner, is
// stitched; input 0's duplicates, for its pieces).
std::vector<vtkIdType> MatchPositions(vtkPoints* points)
{
  const vtkIdType n = points->GetNumberOfPoints();
  std::vector<std::pair<std::array<double, 3>, vtkIdType>> sorted(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->GetPoint(i, sorted[i].first.data());
    sorted[i].second = i;
  }
  std::sort(sorted.begin(), sorted.end());
  std::vector<vtkIdType> canonical(static_cast<std::size_t>(n));
  for (std::size_t k = 0; k < sorted.size(); ++k)
  {
    const bool same = k > 0 && sorted[k].first == sorted[k - 1].first;
    canonical[sorted[k].second] = same ? canonical[sorted[k - 1].second] : sorted[k].second;
  }
  return canonical;
}

// The reference's topology: its border (the edges that one triangle alone has, as pairs of
// matched corners) and its number of pieces (triangles joined by shared corners).
struct ReferenceTopology
{
  std::vector<std::array<vtkIdType, 2>> Border;
  vtkIdType Pieces = 0;
};

ReferenceTopology FindTopology(const TriangleTable& triangles, vtkPoints* points)
{
  const std::vector<vtkIdType> canonical = MatchPositions(points);
  std::vector<std::array<vtkIdType, 2>> edges;
  edges.reserve(3 * triangles.Corners.size());
  DisjointSets sets(canonical.size());
  for (const auto& t : triangles.Corners)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = canonical[t[k]], b = canonical[t[(k + 1) % 3]];
      edges.push_back({ std::min(a, b), std::max(a, b) });
      sets.Unite(static_cast<std::size_t>(a), static_cast<std::size_t>(b));
    }
  }
  std::sort(edges.begin(), edges.end());
  ReferenceTopology topology;
  for (std::size_t k = 0; k < edges.size();)
  {
    std::size_t end = k + 1;
    while (end < edges.size() && edges[end] == edges[k])
    {
      ++end;
    }
    if (end == k + 1 && edges[k][0] != edges[k][1])
    {
      topology.Border.push_back(edges[k]);
    }
    k = end;
  }
  std::vector<unsigned char> root(canonical.size(), 0);
  for (const auto& t : triangles.Corners)
  {
    const std::size_t r = sets.Find(static_cast<std::size_t>(canonical[t[0]]));
    topology.Pieces += !root[r];
    root[r] = 1;
  }
  return topology;
}

// Sample `index` of the area-uniform set: a triangle chosen with probability proportional to its
// area, then a uniform point in it (the square-root map of two uniforms to barycentrics).
void SurfaceSample(
  const TriangleTable& table, vtkPoints* points, std::uint64_t seed, vtkIdType index, double x[3])
{
  pcc::CounterRandom rng(seed, SurfaceSampleStream, static_cast<std::uint64_t>(index));
  const double u = rng.Uniform() * table.TotalArea();
  const auto found = std::upper_bound(table.CumulativeArea.begin(), table.CumulativeArea.end(), u);
  // u * total can round up to total itself: that sample belongs to the last triangle.
  const std::size_t t = std::min(
    static_cast<std::size_t>(found - table.CumulativeArea.begin()), table.Corners.size() - 1);
  const double s = std::sqrt(rng.Uniform());
  const double r = rng.Uniform();
  const double wa = 1.0 - s, wb = s * (1.0 - r), wc = s * r;
  double a[3], b[3], c[3];
  points->GetPoint(table.Corners[t][0], a);
  points->GetPoint(table.Corners[t][1], b);
  points->GetPoint(table.Corners[t][2], c);
  for (int k = 0; k < 3; ++k)
  {
    x[k] = wa * a[k] + wb * b[k] + wc * c[k];
  }
}

// Triangles whose longest edge exceeds this many times the median longest edge are "large" (see
// SurfaceDistance): none in an evenly meshed surface, where the longest edge stays within about
// 1.3 times the median.
constexpr double LargeTriangleRatio = 4.0;

/**
 * Exact distance from any point to the union of the reference triangles. The triangles whose
 * longest edge is at most LargeTriangleRatio times the median longest edge, the "small" ones, are
 * reached through a point locator over their corners and each corner's fan of small triangles.
 * The others, the "large" ones (a few big facets of a mesh otherwise fine, say), have a
 * vtkStaticCellLocator of their own: in the fans they would widen every corner search below.
 *
 * Why it is exact: let c be the closest surface point of a query q, on triangle T, and u any upper
 * bound of |q - c|. If T is large, the cell locator returns it (or another as close). If T is
 * small: every point of a triangle lies within (its longest edge a) / sqrt(3) of one of its
 * corners (the point of T farthest from all three is its circumcentre, at a / (2 sin A) <=
 * a / sqrt(3) for its largest angle A >= 60 degrees, when that lies in T; otherwise a point of
 * its boundary, within a / 2 of a corner). So with L the longest edge of the small triangles,
 * some corner w of T has |q - w| <= |q - c| + L / sqrt(3) <= u + L / sqrt(3), and T is in the fan
 * of a corner that a radius search of that size returns. The bound u is the distance to the
 * closest large triangle or to the fan of the nearest small-triangle corner, whichever is
 * smaller; the search and its result do not depend on the thread.
 */
class SurfaceDistance
{
public:
  SurfaceDistance(const TriangleTable& table, vtkPolyData* surface)
  {
    vtkPoints* points = surface->GetPoints();
    const std::size_t numberOfTriangles = table.Corners.size();
    this->Coordinates.resize(9 * numberOfTriangles);
    std::vector<double> longest2(numberOfTriangles, 0.0);
    for (std::size_t t = 0; t < numberOfTriangles; ++t)
    {
      double* x = &this->Coordinates[9 * t];
      for (int k = 0; k < 3; ++k)
      {
        points->GetPoint(table.Corners[t][k], x + 3 * k);
      }
      for (int k = 0; k < 3; ++k)
      {
        longest2[t] =
          std::max(longest2[t], vtkMath::Distance2BetweenPoints(x + 3 * k, x + 3 * ((k + 1) % 3)));
      }
    }
    std::vector<double> sorted(longest2);
    const auto middle = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
    std::nth_element(sorted.begin(), middle, sorted.end());
    const double large2 = LargeTriangleRatio * LargeTriangleRatio * *middle;

    // Corners of small triangles only: a point of no triangle (unused, or a dropped vertex
    // cell's) is no surface, and as the nearest corner it would have an empty fan, hence no
    // bound, and send the search over the whole mesh.
    std::vector<vtkIdType> compact(points->GetNumberOfPoints(), -1);
    vtkNew<vtkPoints> used;
    used->SetDataTypeToDouble();
    std::vector<vtkIdType> fanSize;
    vtkNew<vtkCellArray> large;
    double reach2 = 0.0;
    for (std::size_t t = 0; t < numberOfTriangles; ++t)
    {
      if (longest2[t] > large2)
      {
        large->InsertNextCell(3, table.Corners[t].data());
        this->LargeTriangleIds.push_back(static_cast<vtkIdType>(t));
        continue;
      }
      reach2 = std::max(reach2, longest2[t]);
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType id = table.Corners[t][k];
        if (compact[id] < 0)
        {
          compact[id] = used->InsertNextPoint(&this->Coordinates[9 * t + 3 * k]);
          fanSize.push_back(0);
        }
        ++fanSize[compact[id]];
      }
    }
    // The fans as one compressed list: the triangles of corner v are
    // Fans[FanStart[v] .. FanStart[v + 1]).
    this->FanStart.assign(fanSize.size() + 1, 0);
    for (std::size_t v = 0; v < fanSize.size(); ++v)
    {
      this->FanStart[v + 1] = this->FanStart[v] + fanSize[v];
    }
    this->Fans.resize(this->FanStart.back());
    std::vector<vtkIdType> fill(this->FanStart.begin(), this->FanStart.end() - 1);
    for (std::size_t t = 0; t < numberOfTriangles; ++t)
    {
      if (longest2[t] <= large2)
      {
        for (int k = 0; k < 3; ++k)
        {
          this->Fans[fill[compact[table.Corners[t][k]]]++] = static_cast<vtkIdType>(t);
        }
      }
    }
    // The relative margin covers the rounding of the distances, of L and of the locator's own
    // radius test; it costs nothing measurable.
    this->Reach = std::sqrt(reach2 / 3.0) * (1.0 + 1e-9);
    this->NumberOfTriangles = static_cast<vtkIdType>(numberOfTriangles);
    this->Corners->SetPoints(used);
    this->CornerLocator = vtkPointCloudUtilities::NewLocator(this->Corners);
    if (!this->LargeTriangleIds.empty())
    {
      this->LargeTriangles->SetPoints(points);
      this->LargeTriangles->SetPolys(large);
      // The threads call GetCell, which builds the cell map on first use: build it here, once.
      this->LargeTriangles->BuildCells();
      this->LargeLocator->SetDataSet(this->LargeTriangles);
      this->LargeLocator->BuildLocator();
    }
  }

  /**
   * Per-thread scratch of Distance(), made on first use: the radius search's ids, the cell
   * locator's cell, and per triangle the last query that measured it (so that a triangle in the
   * fans of several found corners is measured once).
   */
  struct Scratch
  {
    vtkSmartPointer<vtkIdList> Ids;
    vtkSmartPointer<vtkGenericCell> Cell;
    std::vector<vtkIdType> LastQuery;
  };

  /// Distance from x to the surface; `query` must differ between the calls that share `scratch`.
  double Distance(const double x[3], vtkIdType query, Scratch& scratch) const
  {
    if (!scratch.Ids)
    {
      scratch.Ids = vtkSmartPointer<vtkIdList>::New();
      scratch.Cell = vtkSmartPointer<vtkGenericCell>::New();
      scratch.LastQuery.assign(this->NumberOfTriangles, -1);
    }
    double best2 = std::numeric_limits<double>::infinity();
    auto measure = [&](vtkIdType t)
    {
      const double* c = &this->Coordinates[9 * t];
      best2 = std::min(best2, pcc::SquaredDistanceToTriangle(x, c, c + 3, c + 6));
    };
    if (!this->LargeTriangleIds.empty())
    {
      // The located triangle is measured by the same kernel as the others.
      double closest[3], dist2;
      vtkIdType cellId = -1;
      int subId;
      this->LargeLocator->FindClosestPoint(x, closest, scratch.Cell, cellId, subId, dist2);
      if (cellId >= 0)
      {
        measure(this->LargeTriangleIds[cellId]);
      }
    }
    auto measureFan = [&](vtkIdType corner)
    {
      for (vtkIdType f = this->FanStart[corner]; f < this->FanStart[corner + 1]; ++f)
      {
        const vtkIdType t = this->Fans[f];
        if (scratch.LastQuery[t] != query)
        {
          scratch.LastQuery[t] = query;
          measure(t);
        }
      }
    };
    measureFan(this->CornerLocator->FindClosestPoint(x));
    this->CornerLocator->FindPointsWithinRadius(std::sqrt(best2) + this->Reach, x, scratch.Ids);
    const vtkIdType found = scratch.Ids->GetNumberOfIds();
    for (vtkIdType k = 0; k < found; ++k)
    {
      measureFan(scratch.Ids->GetId(k));
    }
    return std::sqrt(best2);
  }

private:
  std::vector<double> Coordinates; // 9 per triangle: its corners
  std::vector<vtkIdType> FanStart;
  std::vector<vtkIdType> Fans;
  std::vector<vtkIdType> LargeTriangleIds; // triangle of each cell of LargeTriangles
  vtkIdType NumberOfTriangles = 0;
  double Reach = 0.0; // L / sqrt(3), with a margin
  vtkNew<vtkPolyData> Corners;
  vtkSmartPointer<vtkStaticPointLocator> CornerLocator;
  vtkNew<vtkPolyData> LargeTriangles;
  vtkNew<vtkStaticCellLocator> LargeLocator;
};

// The pieces of `points` (see PieceLink). Coincident points count as one place (with their
// multiplicity in the piece sizes): the link is 3 x the median distance from a place to the
// nearest other, so duplicates do not make it 0.
vtkIdType CountPieces(vtkPointSet* points)
{
  const vtkIdType n = points->GetNumberOfPoints();
  const std::vector<vtkIdType> canonical = MatchPositions(points->GetPoints());
  std::vector<double> places;
  std::vector<std::size_t> multiplicity;
  std::vector<std::size_t> place(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (canonical[i] == i)
    {
      double x[3];
      points->GetPoint(i, x);
      places.insert(places.end(), x, x + 3);
      multiplicity.push_back(0);
    }
    place[i] = canonical[i] == i ? multiplicity.size() - 1 : place[canonical[i]];
    ++multiplicity[place[i]];
  }
  const std::size_t m = multiplicity.size();
  if (m < 2)
  {
    return m;
  }
  const double start = vtkPointCloudUtilities::KNearestStartingRadius(
    places, 1, vtkPointCloudUtilities::GetBoundingBoxDiagonal(points));
  const pcc::BucketedPoints grid = vtkPointCloudUtilities::BucketPoints(places, start);
  std::vector<double> nearest(m);
  vtkPointCloudUtilities::For(0, static_cast<vtkIdType>(m),
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<std::pair<double, std::int64_t>> two;
      for (vtkIdType s = begin; s < end; ++s)
      {
        grid.NearestSorted(&grid.Coordinates[3 * s], 2, start, two);
        nearest[s] = std::sqrt(two[1].first);
      }
    });
  const double link = PieceLink * pcc::Summarize(nearest).Median;
  DisjointSets sets(m);
  for (std::size_t s = 0; s < m; ++s)
  {
    const double* x = &grid.Coordinates[3 * s];
    grid.Near(x, link)(
      [&](std::int64_t t, const double* p)
      {
        if (static_cast<std::size_t>(t) > s && Distance(x, p) <= link)
        {
          sets.Unite(s, static_cast<std::size_t>(t));
        }
      });
  }
  std::vector<std::size_t> sizes(m, 0);
  for (std::size_t s = 0; s < m; ++s)
  {
    sizes[sets.Find(s)] += multiplicity[grid.Ids[s]];
  }
  const double smallest = std::max(1.0, std::ceil(PieceFraction * static_cast<double>(n)));
  return static_cast<vtkIdType>(std::count_if(sizes.begin(), sizes.end(),
    [smallest](std::size_t size) { return static_cast<double>(size) >= smallest; }));
}

// Distance from x to the nearest point known to `locator`'s data set (thread-safe query).
double DistanceToNearest(vtkStaticPointLocator* locator, vtkPointSet* points, const double x[3])
{
  double p[3];
  points->GetPoint(locator->FindClosestPoint(x), p);
  return Distance(x, p);
}

} // anonymous namespace

vtkPointCloudQuality::vtkPointCloudQuality()
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(2);
}

void vtkPointCloudQuality::SetReferenceConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkPointCloudQuality::SetReferenceData(vtkDataObject* input)
{
  this->SetInputData(1, input);
}

void vtkPointCloudQuality::SetRawInputConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(2, output);
}

void vtkPointCloudQuality::SetRawInputData(vtkDataObject* input)
{
  this->SetInputData(2, input);
}

vtkTable* vtkPointCloudQuality::GetFiguresOutput()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

double vtkPointCloudQuality::GetCompleteness(int i) const
{
  return (i >= 0 && i < NumberOfCompletenessRadii) ? this->Completeness[i]
                                                   : std::numeric_limits<double>::quiet_NaN();
}

double vtkPointCloudQuality::GetCompletenessRadius(int i)
{
  return (i >= 0 && i < NumberOfCompletenessRadii) ? CompletenessRadii[i]
                                                   : std::numeric_limits<double>::quiet_NaN();
}

void vtkPointCloudQuality::ResetFigures()
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  this->NumberOfPoints = 0;
  this->AccuracyMean = this->AccuracyMedian = this->AccuracyP95 = this->AccuracyMax = nan;
  this->OutlierResidue = nan;
  std::fill(this->Completeness, this->Completeness + NumberOfCompletenessRadii, nan);
  this->HoleFill = nan;
  this->NumberOfHoleSamples = 0;
  this->UniformityCV = this->UniformityP95OverMedian = nan;
  this->Chamfer = nan;
  this->BorderGrowth = nan;
  this->NumberOfPieces = this->NumberOfReferencePieces = 0;
  this->Diagonal = nan;
}

int vtkPointCloudQuality::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  }
  // The reference is required too, but checked in RequestData so that a missing one gets this
  // filter's own message rather than the executive's generic one.
  if (port != 0)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkPointCloudQuality::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 1 ? "vtkTable" : "vtkPolyData");
  return 1;
}

int vtkPointCloudQuality::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0]);
  vtkPolyData* reference = vtkPolyData::GetData(inputVector[1]);
  vtkPointSet* raw = vtkPointSet::GetData(inputVector[2]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  this->ResetFigures();
  output->Initialize();
  table->Initialize();

  const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
  if (n == 0)
  {
    vtkErrorMacro("Input 0 has no points: nothing to measure.");
    return 1;
  }
  if (!reference)
  {
    vtkErrorMacro("No reference surface: connect a vtkPolyData to input port 1.");
    return 1;
  }
  // The checks come before anything reads the reference's cells: vtkTriangleFilter and the
  // triangle table index its points without checking the ids.
  const std::pair<vtkPointSet*, const char*> checked[] = { { input, "Input 0" },
    { reference, "The reference surface" }, { raw, "The raw input (port 2)" } };
  for (const auto& data : checked)
  {
    std::string reason;
    if (data.first && !vtkPointCloudUtilities::CheckCoordinates(data.first->GetPoints(), reason))
    {
      vtkErrorMacro(<< data.second << " is refused: " << reason);
      return 1;
    }
  }
  std::string reason;
  if (!vtkPointCloudUtilities::CheckCellIds(reference, reason))
  {
    vtkErrorMacro("The reference surface is refused: " << reason);
    return 1;
  }

  // Triangles only: vertices and lines of the reference are not surface, and the locator must
  // measure distances to triangles alone.
  vtkNew<vtkPolyData> referenceCopy;
  referenceCopy->ShallowCopy(reference);
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetContainerAlgorithm(this);
  triangulate->SetInputData(referenceCopy);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  if (this->CheckAbort())
  {
    return 1; // the triangulation saw the abort too: its empty output is no input error
  }
  vtkPolyData* surface = triangulate->GetOutput();
  const TriangleTable triangles = BuildTriangleTable(surface);
  if (triangles.Corners.empty() || !(triangles.TotalArea() > 0.0))
  {
    vtkErrorMacro("The reference surface has no triangles of non-zero area (it needs polygons "
                  "or triangle strips).");
    return 1;
  }
  // D from the triangles alone: the bounds of the polydata would count unused points and the
  // dropped vertices and lines.
  const double diagonal = triangles.Bounds.GetDiagonalLength();

  const SurfaceDistance surfaceDistance(triangles, surface);
  vtkPoints* surfacePoints = surface->GetPoints();
  const vtkSmartPointer<vtkStaticPointLocator> pointLocator =
    vtkPointCloudUtilities::NewLocator(input);
  const bool haveRaw = raw != nullptr;
  const bool rawHasPoints = haveRaw && raw->GetNumberOfPoints() > 0;
  vtkSmartPointer<vtkStaticPointLocator> rawLocator;
  if (rawHasPoints)
  {
    rawLocator = vtkPointCloudUtilities::NewLocator(raw);
  }
  this->UpdateProgress(0.05);

  // Point -> surface: exact point-triangle distances.
  std::vector<double> toSurface(n);
  vtkSMPThreadLocal<SurfaceDistance::Scratch> scratches;
  auto pointToSurface = [&](vtkIdType begin, vtkIdType end)
  {
    SurfaceDistance::Scratch& scratch = scratches.Local();
    double x[3];
    for (vtkIdType i = begin; i < end; ++i)
    {
      input->GetPoint(i, x);
      toSurface[i] = surfaceDistance.Distance(x, i, scratch);
    }
  };
  if (!ForWithProgress(this, n, 0.05, 0.35, pointToSurface))
  {
    return 1;
  }

  // Border growth: the points whose nearest reference point lies on the reference's border
  // (within rounding, their distance to a border edge is their distance to the surface).
  const ReferenceTopology topology = FindTopology(triangles, surface->GetPoints());
  std::vector<unsigned char> pastBorder(n, 0);
  if (!topology.Border.empty())
  {
    std::vector<double> midpoints;
    double longest = 0.0;
    for (const auto& edge : topology.Border)
    {
      double a[3], b[3];
      surfacePoints->GetPoint(edge[0], a);
      surfacePoints->GetPoint(edge[1], b);
      midpoints.insert(
        midpoints.end(), { 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]) });
      longest = std::max(longest, Distance(a, b));
    }
    const pcc::BucketedPoints grid =
      vtkPointCloudUtilities::BucketPoints(midpoints, std::max(longest, 1e-6 * diagonal));
    const double tolerance = 1e-9 * diagonal;
    vtkPointCloudUtilities::For(0, n,
      [&](vtkIdType begin, vtkIdType end)
      {
        double x[3], a[3], b[3], closest[3];
        for (vtkIdType i = begin; i < end; ++i)
        {
          input->GetPoint(i, x);
          const double within = toSurface[i] * (1.0 + 1e-9) + tolerance;
          grid.Near(x, within + 0.5 * longest)(
            [&](std::int64_t s, const double*)
            {
              const auto& edge = topology.Border[grid.Ids[s]];
              surfacePoints->GetPoint(edge[0], a);
              surfacePoints->GetPoint(edge[1], b);
              pastBorder[i] =
                pastBorder[i] || pcc::ClosestPointOnSegment(x, a, b, closest) <= within * within;
            });
        }
      });
  }

  // Surface -> points: each sample's distance to input 0, and what it says about holes.
  const vtkIdType numberOfSamples = this->NumberOfSurfaceSamples;
  const std::uint64_t seed = static_cast<std::uint64_t>(this->RandomSeed);
  const double holeRadius = this->HoleDistance * diagonal;
  std::vector<double> toPoints(numberOfSamples);
  std::vector<unsigned char> holeState(haveRaw ? numberOfSamples : 0, NotAHole);
  auto surfaceToPoints = [&](vtkIdType begin, vtkIdType end)
  {
    double x[3];
    for (vtkIdType j = begin; j < end; ++j)
    {
      SurfaceSample(triangles, surfacePoints, seed, j, x);
      toPoints[j] = DistanceToNearest(pointLocator, input, x);
      if (haveRaw)
      {
        // With an empty raw scan every sample is farther than the radius from every raw point.
        const bool hole = !rawHasPoints || DistanceToNearest(rawLocator, raw, x) > holeRadius;
        holeState[j] = !hole ? NotAHole : (toPoints[j] <= holeRadius ? HoleFilled : HoleUnfilled);
      }
    }
  };
  if (!ForWithProgress(this, numberOfSamples, 0.35, 0.8, surfaceToPoints))
  {
    return 1;
  }

  // Uniformity: distance of each point to its nearest other point.
  std::vector<double> spacing(n > 1 ? n : 0);
  vtkSMPThreadLocalObject<vtkIdList> idLists;
  auto nearestOther = [&](vtkIdType begin, vtkIdType end)
  {
    vtkPointCloudUtilities::ComputeNearestOtherDistances(
      input, pointLocator, idLists.Local(), begin, end, spacing.data());
  };
  if (n > 1 && !ForWithProgress(this, n, 0.8, 1.0, nearestOther))
  {
    return 1;
  }

  // The figures.
  this->Diagonal = diagonal;
  this->NumberOfPoints = n;
  const pcc::Summary accuracy = pcc::Summarize(toSurface);
  this->AccuracyMean = accuracy.Mean / diagonal;
  this->AccuracyMedian = accuracy.Median / diagonal;
  this->AccuracyP95 = accuracy.P95 / diagonal;
  this->AccuracyMax = accuracy.Max / diagonal;
  this->OutlierResidue = 1.0 - pcc::FractionAtMost(toSurface, this->OutlierDistance * diagonal);
  for (int i = 0; i < NumberOfCompletenessRadii; ++i)
  {
    this->Completeness[i] = pcc::FractionAtMost(toPoints, CompletenessRadii[i] * diagonal);
  }
  if (haveRaw)
  {
    const auto holes = std::count_if(
      holeState.begin(), holeState.end(), [](unsigned char s) { return s != NotAHole; });
    const auto filled = std::count(holeState.begin(), holeState.end(), HoleFilled);
    this->NumberOfHoleSamples = static_cast<vtkIdType>(holes);
    if (holes > 0)
    {
      this->HoleFill = static_cast<double>(filled) / static_cast<double>(holes);
    }
  }
  if (n > 1)
  {
    const pcc::Summary uniformity = pcc::Summarize(spacing);
    this->UniformityCV = uniformity.CoefficientOfVariation;
    if (uniformity.Median > 0.0)
    {
      this->UniformityP95OverMedian = uniformity.P95 / uniformity.Median;
    }
  }
  this->Chamfer = 0.5 * (accuracy.Mean + pcc::Mean(toPoints)) / diagonal;
  if (!topology.Border.empty())
  {
    double growth = 0.0;
    for (vtkIdType i = 0; i < n; ++i)
    {
      growth = pastBorder[i] ? std::max(growth, toSurface[i]) : growth;
    }
    this->BorderGrowth = growth / diagonal;
  }
  this->NumberOfReferencePieces = topology.Pieces;
  this->NumberOfPieces = CountPieces(input);

  // Output 0: input 0 with its distances and the figures.
  if (auto polyInput = vtkPolyData::SafeDownCast(input))
  {
    output->ShallowCopy(polyInput);
  }
  else
  {
    output->SetPoints(input->GetPoints());
    output->GetPointData()->PassData(input->GetPointData());
  }
  if (output->GetNumberOfCells() == 0)
  {
    vtkPointCloudUtilities::GenerateVertexCells(output);
  }
  vtkNew<vtkDoubleArray> distances;
  distances->SetName("DistanceToSurface");
  distances->SetNumberOfValues(n);
  std::copy(toSurface.begin(), toSurface.end(), distances->GetPointer(0));
  output->GetPointData()->AddArray(distances);

  const std::pair<const char*, double> figures[] = { { "Points", static_cast<double>(n) },
    { "AccuracyMean", this->AccuracyMean }, { "AccuracyMedian", this->AccuracyMedian },
    { "AccuracyP95", this->AccuracyP95 }, { "AccuracyMax", this->AccuracyMax },
    { "OutlierResidue", this->OutlierResidue }, { "Completeness005", this->Completeness[0] },
    { "Completeness01", this->Completeness[1] }, { "Completeness02", this->Completeness[2] },
    { "HoleFill", this->HoleFill },
    { "HoleSamples", static_cast<double>(this->NumberOfHoleSamples) },
    { "UniformityCV", this->UniformityCV },
    { "UniformityP95OverMedian", this->UniformityP95OverMedian }, { "Chamfer", this->Chamfer },
    { "BorderGrowth", this->BorderGrowth }, { "Pieces", static_cast<double>(this->NumberOfPieces) },
    { "ReferencePieces", static_cast<double>(this->NumberOfReferencePieces) },
    { "Diagonal", this->Diagonal } };

  // A new field data object: the shallow copy may share the input's, which must stay untouched.
  vtkNew<vtkFieldData> fieldData;
  fieldData->ShallowCopy(input->GetFieldData());
  vtkNew<vtkStringArray> names;
  names->SetName("Figure");
  vtkNew<vtkDoubleArray> values;
  values->SetName("Value");
  for (const auto& figure : figures)
  {
    vtkNew<vtkDoubleArray> array;
    array->SetName(figure.first);
    array->InsertNextValue(figure.second);
    fieldData->AddArray(array);
    names->InsertNextValue(figure.first);
    values->InsertNextValue(figure.second);
  }
  output->SetFieldData(fieldData);
  table->AddColumn(names);
  table->AddColumn(values);
  return 1;
}

void vtkPointCloudQuality::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSurfaceSamples: " << this->NumberOfSurfaceSamples << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "OutlierDistance: " << this->OutlierDistance << "\n";
  os << indent << "HoleDistance: " << this->HoleDistance << "\n";
  os << indent << "NumberOfPoints: " << this->NumberOfPoints << "\n";
  os << indent << "AccuracyMean: " << this->AccuracyMean << "\n";
  os << indent << "AccuracyMedian: " << this->AccuracyMedian << "\n";
  os << indent << "AccuracyP95: " << this->AccuracyP95 << "\n";
  os << indent << "AccuracyMax: " << this->AccuracyMax << "\n";
  os << indent << "OutlierResidue: " << this->OutlierResidue << "\n";
  for (int i = 0; i < NumberOfCompletenessRadii; ++i)
  {
    os << indent << "Completeness(" << CompletenessRadii[i] << "): " << this->Completeness[i]
       << "\n";
  }
  os << indent << "HoleFill: " << this->HoleFill << "\n";
  os << indent << "NumberOfHoleSamples: " << this->NumberOfHoleSamples << "\n";
  os << indent << "UniformityCV: " << this->UniformityCV << "\n";
  os << indent << "UniformityP95OverMedian: " << this->UniformityP95OverMedian << "\n";
  os << indent << "Chamfer: " << this->Chamfer << "\n";
  os << indent << "BorderGrowth: " << this->BorderGrowth << "\n";
  os << indent << "NumberOfPieces: " << this->NumberOfPieces << "\n";
  os << indent << "NumberOfReferencePieces: " << this->NumberOfReferencePieces << "\n";
  os << indent << "Diagonal: " << this->Diagonal << "\n";
}
