#include "vtkOrientedNormalEstimation.h"

#include "vtkFloatArray.h"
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
#include "vtkStaticPointLocator.h"

#include "Kernels/BucketedPoints.h"
#include "Kernels/NormalOrientation.h"
#include "Kernels/PCANormal.h"
#include "Kernels/Statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkOrientedNormalEstimation);

namespace
{

// Share of the progress taken by the neighbour search and the PCA; the orientation takes the rest.
constexpr double PCAProgress = 0.5;

// Blocks of points between two progress reports of the PCA.
constexpr int ProgressBlocks = 20;

// Nearest neighbours (besides the point) of the near plane of FitSheet: the level of one-sided
// projections and the second start of the two-sided search.
constexpr std::size_t NearNeighbors = 7;

// Per point: the nearest-neighbour row of the graph, the PCA normal, its confidence, whether it
// is valid, and the point projected onto its sheet.
struct EstimateNormals
{
  const std::vector<double>& Points;
  const pcc::BucketedPoints& Grid; // for the k nearest
  vtkStaticPointLocator* Locator;  // for the neighbourhoods of Radius > 0 (else nullptr)
  int K;
  double SearchRadius; // where the k-nearest search starts
  double Radius;       // of the PCA neighbourhood; 0 = the k nearest
  bool Quadric;        // refine one-sided normals to the quadric's gradient
  pcc::NeighborGraph& Graph;
  std::vector<double>& Normals;
  std::vector<float>& Confidence;
  std::vector<unsigned char>& Valid;
  std::vector<unsigned char>& TwoSided;
  std::vector<double>& Projected;
  vtkAlgorithm* Filter;

  EstimateNormals(const std::vector<double>& points, const pcc::BucketedPoints& grid,
    vtkStaticPointLocator* locator, int k, double searchRadius, double radius, bool quadric,
    pcc::NeighborGraph& graph, std::vector<double>& normals, std::vector<float>& confidence,
    std::vector<unsigned char>& valid, std::vector<unsigned char>& twoSided,
    std::vector<double>& projected, vtkAlgorithm* filter)
    : Points(points)
    , Grid(grid)
    , Locator(locator)
    , K(k)
    , SearchRadius(searchRadius)
    , Radius(radius)
    , Quadric(quadric)
    , Graph(graph)
    , Normals(normals)
    , Confidence(confidence)
    , Valid(valid)
    , TwoSided(twoSided)
    , Projected(projected)
    , Filter(filter)
  {
  }

  vtkSMPThreadLocalObject<vtkIdList> Found;
  vtkSMPThreadLocal<std::vector<vtkIdType>> Neighborhood;
  vtkSMPThreadLocal<std::vector<vtkIdType>> Near;
  vtkSMPThreadLocal<std::vector<std::pair<double, std::int64_t>>> Candidates;
  vtkSMPThreadLocal<pcc::SheetScratch> Scratch;

  void operator()(vtkIdType begin, vtkIdType end)
  {
    vtkIdList* found = this->Found.Local();
    std::vector<vtkIdType>& neighborhood = this->Neighborhood.Local();
    std::vector<vtkIdType>& near = this->Near.Local();
    std::vector<std::pair<double, std::int64_t>>& candidates = this->Candidates.Local();
    pcc::SheetScratch& scratch = this->Scratch.Local();
    const double* xyz = this->Points.data();
    const std::size_t k = static_cast<std::size_t>(this->K);
    const bool designated = vtkPointCloudUtilities::IsDesignatedThread();
    for (vtkIdType i = begin; i < end; ++i)
    {
      if (designated)
      {
        this->Filter->CheckAbort();
      }
      if (this->Filter->GetAbortOutput())
      {
        return;
      }
      const double* x = xyz + 3 * i;
      // The exact k nearest other points, ties to the lower id: the k + 1 nearest points hold
      // them (with the point itself, unless more than k + 1 points coincide with it, when the
      // first k are the answer). The bucket walk instead of growing vtkStaticPointLocator radius
      // queries, which read every point through GetTuple: `consolidate normals` on 1M points
      // 7.4 -> 5.4 s at 2 threads (and FindClosestNPoints is ten times slower on scans).
      this->Grid.Nearest(x, k + 1, this->SearchRadius, candidates);
      std::uint32_t* row = this->Graph.Ids.data() + static_cast<std::size_t>(i) * k;
      std::size_t written = 0;
      for (const auto& candidate : candidates)
      {
        if (candidate.second != i && written < k)
        {
          row[written++] = static_cast<std::uint32_t>(candidate.second);
        }
      }
      std::fill(row + written, row + k, pcc::NeighborGraph::NoNeighbor);

      neighborhood.clear();
      if (this->Radius > 0.0)
      {
        this->Locator->FindPointsWithinRadius(this->Radius, x, found);
        neighborhood.assign(found->begin(), found->end());
      }
      else
      {
        neighborhood.push_back(i);
        neighborhood.insert(neighborhood.end(), row, row + written);
      }
      const pcc::PCANormalResult pca =
        pcc::PCANormal(xyz, neighborhood.data(), neighborhood.size());
      double* normal = this->Normals.data() + 3 * i;
      double* projected = this->Projected.data() + 3 * i;
      this->Valid[i] = pca.IsValid() ? 1 : 0;
      this->TwoSided[i] = 0;
      if (pca.IsValid())
      {
        // The point and its nearest neighbours: on its own sheet where the sheets are resolved.
        near.assign(1, i);
        near.insert(near.end(), row, row + std::min<std::size_t>(written, NearNeighbors));
        const pcc::PCANormalResult nearPCA = pcc::PCANormal(xyz, near.data(), near.size());
        const pcc::SheetFitResult sheet =
          pcc::FitSheet(xyz, neighborhood.data(), neighborhood.size(), pca, x, scratch, &nearPCA);
        std::copy_n(sheet.Normal, 3, normal);
        std::copy_n(sheet.Projection, 3, projected);
        // A two-sided neighbourhood has no single height function; its refitted normal stays.
        if (this->Quadric && !sheet.TwoSided)
        {
          pcc::QuadricNormal(xyz, neighborhood.data(), neighborhood.size(), x, normal);
        }
        this->Confidence[i] = static_cast<float>(sheet.Confidence);
        this->TwoSided[i] = sheet.TwoSided ? 1 : 0;
      }
      else
      {
        std::fill_n(normal, 3, 0.0);
        std::copy_n(x, 3, projected);
        this->Confidence[i] = 0.0f;
      }
    }
  }
};

} // namespace

//------------------------------------------------------------------------------
const char* vtkOrientedNormalEstimation::GetFitOrderName(int order)
{
  switch (order)
  {
    case PLANE_FIT:
      return "plane";
    case QUADRIC_FIT:
      return "quadric";
    default:
      return nullptr;
  }
}

//------------------------------------------------------------------------------
bool vtkOrientedNormalEstimation::SetFitOrderByName(const char* name)
{
  if (!name)
  {
    return false;
  }
  for (int order = PLANE_FIT; order <= QUADRIC_FIT; ++order)
  {
    if (std::strcmp(name, GetFitOrderName(order)) == 0)
    {
      this->SetFitOrder(order);
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
const char* vtkOrientedNormalEstimation::GetOrientationModeName(int mode)
{
  switch (mode)
  {
    case MINIMUM_SPANNING_TREE:
      return "mst";
    case VIEWPOINT:
      return "viewpoint";
    case UNORIENTED:
      return "none";
    default:
      return nullptr;
  }
}

//------------------------------------------------------------------------------
bool vtkOrientedNormalEstimation::SetOrientationModeByName(const char* name)
{
  if (!name)
  {
    return false;
  }
  for (int mode = MINIMUM_SPANNING_TREE; mode <= UNORIENTED; ++mode)
  {
    if (std::strcmp(name, GetOrientationModeName(mode)) == 0)
    {
      this->SetOrientationMode(mode);
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
int vtkOrientedNormalEstimation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

//------------------------------------------------------------------------------
int vtkOrientedNormalEstimation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  this->ComputedNumberOfNeighbors = 0;
  this->NumberOfDegeneratePoints = 0;
  this->NumberOfTwoSidedPoints = 0;
  this->NumberOfComponents = 0;
  this->NumberOfOpenComponents = 0;

  // --- Validate the input.
  const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
  if (n < 3)
  {
    vtkErrorMacro("Normal estimation needs at least 3 points (got " << n << ").");
    return 1;
  }
  if (static_cast<std::size_t>(n) > pcc::NeighborGraph::MaximumNumberOfPoints)
  {
    vtkErrorMacro("Too many points (" << n << "): the neighbour graph indexes at most "
                                      << pcc::NeighborGraph::MaximumNumberOfPoints << ".");
    return 1;
  }
  std::string reason;
  if (!vtkPointCloudUtilities::CheckCoordinates(input->GetPoints(), reason))
  {
    vtkErrorMacro("The input points are refused: " << reason);
    return 1;
  }
  // Before any neighbour search: on a single location every query sorts all points.
  if (vtkPointCloudUtilities::GetBoundingBoxDiagonal(input) == 0.0)
  {
    vtkErrorMacro("All input points coincide: they have no normal.");
    return 1;
  }

  std::vector<double> points(3 * static_cast<std::size_t>(n));
  vtkPoints* inputPoints = input->GetPoints();
  vtkPointCloudUtilities::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        inputPoints->GetPoint(i, &points[3 * i]);
      }
    });
  // Rounding of the coordinates would decide the normals across a line (float coordinates of a
  // line leave about 1e-7 of its length off it, more than a neighbourhood's collinear test allows).
  if (pcc::PCANormal(points.data(), points.size() / 3).Status == pcc::PCANormalStatus::Collinear)
  {
    vtkErrorMacro("All input points lie on one line: every direction across it is a normal.");
    return 1;
  }

  // --- Neighbours, PCA normals, projections.
  const int k = static_cast<int>(std::min<vtkIdType>(this->NumberOfNeighbors, n - 1));
  this->ComputedNumberOfNeighbors = k;
  const double searchRadius = vtkPointCloudUtilities::KNearestStartingRadius(
    points, k, vtkPointCloudUtilities::GetBoundingBoxDiagonal(input));
  // Buckets of the starting radius: a k-nearest walk reads about 3 x 3 rows of them.
  const pcc::BucketedPoints grid = vtkPointCloudUtilities::BucketPoints(points, searchRadius);
  vtkSmartPointer<vtkStaticPointLocator> locator;
  if (this->Radius > 0.0)
  {
    locator = vtkSmartPointer<vtkStaticPointLocator>::New();
    locator->SetDataSet(input);
    locator->BuildLocator();
  }

  pcc::NeighborGraph graph;
  graph.NumberOfPoints = static_cast<std::size_t>(n);
  graph.K = k;
  graph.Ids.resize(static_cast<std::size_t>(n) * k);
  std::vector<double> normals(3 * static_cast<std::size_t>(n));
  std::vector<float> confidence(static_cast<std::size_t>(n));
  std::vector<unsigned char> valid(static_cast<std::size_t>(n));
  std::vector<unsigned char> twoSided(static_cast<std::size_t>(n));
  std::vector<double> projected(3 * static_cast<std::size_t>(n));
  this->UpdateProgress(0.0);
  EstimateNormals estimate(points, grid, locator, k, searchRadius, this->Radius,
    this->FitOrder == QUADRIC_FIT, graph, normals, confidence, valid, twoSided, projected, this);
  // In blocks, for the progress; each point is computed on its own, so the blocks change nothing.
  for (int block = 0; block < ProgressBlocks; ++block)
  {
    vtkPointCloudUtilities::For(
      n * block / ProgressBlocks, n * (block + 1) / ProgressBlocks, estimate);
    if (this->CheckAbort())
    {
      return 1;
    }
    this->UpdateProgress(PCAProgress * (block + 1) / ProgressBlocks);
  }
  vtkIdType numberValid = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    numberValid += valid[i];
    this->NumberOfTwoSidedPoints += twoSided[i];
  }
  this->NumberOfDegeneratePoints = n - numberValid;
  if (numberValid == 0)
  {
    vtkErrorMacro("No neighbourhood has a normal: the points are collinear or coincident"
      << (this->Radius > 0.0 ? ", or Radius holds fewer than 3 of them." : "."));
    this->NumberOfTwoSidedPoints = 0;
    return 1;
  }

  // --- Orientation.
  if (this->OrientationMode == MINIMUM_SPANNING_TREE)
  {
    const pcc::OrientationSummary summary = pcc::OrientNormals(
      projected.data(), normals.data(), valid.data(), graph, pcc::OrientationRule::Reflected,
      [this](double fraction)
      {
        this->UpdateProgress(PCAProgress + (0.95 - PCAProgress) * fraction);
        return !this->CheckAbort();
      },
      confidence.data());
    if (!summary.Completed || this->CheckAbort())
    {
      return 1;
    }
    this->NumberOfComponents = static_cast<vtkIdType>(summary.NumberOfComponents);
    this->NumberOfOpenComponents = static_cast<vtkIdType>(summary.NumberOfOpenComponents);
  }
  else if (this->OrientationMode == VIEWPOINT)
  {
    vtkPointCloudUtilities::For(0, n,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          double* normal = &normals[3 * i];
          const double* p = &points[3 * i];
          double facing = 0.0;
          for (int c = 0; c < 3; ++c)
          {
            facing += normal[c] * (this->Viewpoint[c] - p[c]);
          }
          if (facing < 0.0)
          {
            for (int c = 0; c < 3; ++c)
            {
              normal[c] = -normal[c];
            }
          }
        }
      });
  }

  // --- Output: points without a normal of their own take their nearest valid neighbour's. That
  // is usually in their k-nearest row; a point whose whole row is degenerate too (more than k
  // copies of one point, or a collinear cluster apart from the rest) takes the nearest valid point
  // of the whole set, so every point gets a unit normal.
  std::vector<vtkIdType> source(static_cast<std::size_t>(n), -1);
  vtkPointCloudUtilities::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        if (valid[i])
        {
          source[i] = i;
          continue;
        }
        const std::uint32_t* row = graph.Ids.data() + static_cast<std::size_t>(i) * k;
        for (int s = 0; s < k && source[i] < 0; ++s)
        {
          if (row[s] != pcc::NeighborGraph::NoNeighbor && valid[row[s]])
          {
            source[i] = static_cast<vtkIdType>(row[s]);
          }
        }
      }
    });
  std::vector<vtkIdType> orphans;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (source[i] < 0)
    {
      orphans.push_back(i);
    }
  }
  if (!orphans.empty())
  {
    std::vector<double> validXYZ;
    std::vector<vtkIdType> validIds;
    validXYZ.reserve(3 * static_cast<std::size_t>(numberValid));
    validIds.reserve(static_cast<std::size_t>(numberValid));
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (valid[i])
      {
        validXYZ.insert(validXYZ.end(), &points[3 * i], &points[3 * i] + 3);
        validIds.push_back(i);
      }
    }
    auto validSet = vtkPointCloudUtilities::WrapCoordinates(validXYZ);
    vtkNew<vtkStaticPointLocator> validLocator;
    validLocator->SetDataSet(validSet);
    validLocator->BuildLocator();
    vtkPointCloudUtilities::For(0, static_cast<vtkIdType>(orphans.size()),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType o = begin; o < end; ++o)
        {
          const vtkIdType i = orphans[o];
          source[i] = validIds[validLocator->FindClosestPoint(&points[3 * i])];
        }
      });
  }
  vtkNew<vtkFloatArray> normalArray;
  normalArray->SetName("Normals");
  normalArray->SetNumberOfComponents(3);
  normalArray->SetNumberOfTuples(n);
  vtkNew<vtkFloatArray> confidenceArray;
  confidenceArray->SetName("NormalConfidence");
  confidenceArray->SetNumberOfValues(n);
  std::copy(confidence.begin(), confidence.end(), confidenceArray->GetPointer(0));
  const double sign = this->FlipNormals ? -1.0 : 1.0;
  vtkPointCloudUtilities::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      float* out = normalArray->GetPointer(0);
      for (vtkIdType i = begin; i < end; ++i)
      {
        const double* normal = &normals[3 * static_cast<std::size_t>(source[i])];
        for (int c = 0; c < 3; ++c)
        {
          out[3 * i + c] = static_cast<float>(sign * normal[c]);
        }
      }
    });

  if (vtkPolyData* polyData = vtkPolyData::SafeDownCast(input))
  {
    output->ShallowCopy(polyData);
    if (polyData->GetNumberOfCells() == 0)
    {
      vtkPointCloudUtilities::GenerateVertexCells(output);
    }
  }
  else
  {
    output->SetPoints(input->GetPoints());
    output->GetPointData()->PassData(input->GetPointData());
    vtkPointCloudUtilities::GenerateVertexCells(output);
  }
  // AddArray replaces an array of the same name; SetActiveNormals, unlike SetNormals, keeps the
  // array that was active before (under another name) in the point data.
  output->GetPointData()->AddArray(normalArray);
  output->GetPointData()->SetActiveNormals("Normals");
  output->GetPointData()->AddArray(confidenceArray);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkOrientedNormalEstimation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "FitOrder: " << GetFitOrderName(this->FitOrder) << "\n";
  os << indent << "OrientationMode: " << GetOrientationModeName(this->OrientationMode) << "\n";
  os << indent << "Viewpoint: (" << this->Viewpoint[0] << ", " << this->Viewpoint[1] << ", "
     << this->Viewpoint[2] << ")\n";
  os << indent << "FlipNormals: " << (this->FlipNormals ? "On" : "Off") << "\n";
  os << indent << "ComputedNumberOfNeighbors: " << this->ComputedNumberOfNeighbors << "\n";
  os << indent << "NumberOfDegeneratePoints: " << this->NumberOfDegeneratePoints << "\n";
  os << indent << "NumberOfTwoSidedPoints: " << this->NumberOfTwoSidedPoints << "\n";
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "NumberOfOpenComponents: " << this->NumberOfOpenComponents << "\n";
}
