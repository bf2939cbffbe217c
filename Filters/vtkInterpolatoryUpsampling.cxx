#include "vtkInterpolatoryUpsampling.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointCloudUtilities.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkUnsignedCharArray.h"

#include "Kernels/BucketedPoints.h"
#include "Kernels/OneRing.h"
#include "Kernels/PNTriangle.h"
#include "Kernels/Statistics.h"
#include "Kernels/TargetClones.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkInterpolatoryUpsampling);

namespace
{

// One-ring neighbours within this fraction of the minimum spacing of the centre or of a nearer
// neighbour are near-duplicates: they would only span slivers.
constexpr double DuplicateFraction = 0.1;

// Neighbours whose normal makes more than 60 degrees with the centre's are not interpolated
// across (the other side of a thin part, or a crease too sharp for one PN triangle), nor ones
// more than 45 degrees above or below the tangent plane.
constexpr double MinimumNormalCosine = 0.5;
constexpr double MaximumSlope = 1.0;

// Centres whose proposals are computed together: bounds the proposal buffer (NumberOfNeighbors
// slots per centre) however many centres a round has: 2.8 MB at 12 slots (16384 centres were
// 11 MB at the peak of a consolidation, the final refinement's largest round).
constexpr vtkIdType BlockSize = 4096;

// The first neighbour search radius of a new centre: this many times its distance to the nearest
// point when it was proposed (about the spacing after its round), which usually holds its
// NumberOfNeighbors nearest points.
constexpr double SearchRadiusFactor = 2.5;

// A proposed point: position, interpolated normal, and its distance to the nearest existing
// point (the acceptance order, farthest first).
struct Proposal
{
  double X[3];
  double N[3];
  double Nearest;
};

double Distance2(const double* a, const double* b)
{
  const double dx = a[0] - b[0];
  const double dy = a[1] - b[1];
  const double dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

Eigen::Vector3d Vector(const double* x)
{
  return Eigen::Vector3d(x[0], x[1], x[2]);
}

// What the proposals of one round read (see RequestData): every point so far in `Grid`'s bucket
// order with its normals in that order, the points by id, and the round's centres.
struct ProposalRound
{
  const pcc::BucketedPoints& Grid;
  const double* SortedNormals;
  const double* Xyz;
  const double* Normals;
  const vtkIdType* Centres;
  const double* SearchRadii;
  const pcc::OneRingOptions& Ring;
  int Slots;
  double Target;
  double MinimumSpacing2;
};

// Per thread: the proposals' working lists.
struct ProposalScratch
{
  pcc::OneRingWorkspace<vtkIdType> Ring;
  std::vector<std::pair<vtkIdType, vtkIdType>> Triangles;
  std::vector<std::pair<double, std::int64_t>> Nearest;
  std::vector<vtkIdType> Ids;
};

// The proposals of centres [begin, end) into their slots of `block` (Slots per centre; the
// block's first centre is `first`); a slot without a proposal gets Nearest = -1. Stops early
// when `algorithm` is aborted (the designated thread checks). For the AVX2 clones
// (Kernels/TargetClones.h), as the WLOP and repulsion loops.
PCC_AVX2_CLONES void ProposeBlock(const ProposalRound& r, vtkIdType first, vtkIdType begin,
  vtkIdType end, ProposalScratch& scratch, Proposal* block, vtkAlgorithm* algorithm,
  bool designated)
{
  for (vtkIdType i = begin; i < end; ++i)
  {
    if (designated)
    {
      algorithm->CheckAbort();
    }
    if (algorithm->GetAbortOutput())
    {
      return;
    }
    Proposal* slot = block + (i - first) * r.Slots;
    for (int s = 0; s < r.Slots; ++s)
    {
      slot[s].Nearest = -1.0;
    }
    const vtkIdType c = r.Centres[i];
    const double* x = r.Xyz + 3 * c;
    const double* n = r.Normals + 3 * c;
    // Sorted indices from here on.
    r.Grid.NearestSorted(
      x, static_cast<std::size_t>(r.Slots + 1), r.SearchRadii[i], scratch.Nearest);
    scratch.Ids.clear();
    for (const auto& q : scratch.Nearest)
    {
      scratch.Ids.push_back(q.second);
    }
    // Every point not in the list is at least `reach` from the centre.
    const double reach = static_cast<int>(scratch.Nearest.size()) > r.Slots
      ? std::sqrt(scratch.Nearest.back().first)
      : std::numeric_limits<double>::infinity();
    scratch.Triangles.clear();
    pcc::OneRing(x, n, r.Grid.Coordinates.data(), r.SortedNormals, scratch.Ids.data(),
      scratch.Ids.size(), r.Ring, scratch.Ring, scratch.Triangles);
    // At most one triangle per ring neighbour, and the centre is not in its own ring.
    const std::size_t count = std::min(scratch.Triangles.size(), static_cast<std::size_t>(r.Slots));
    for (std::size_t t = 0; t < count; ++t)
    {
      const double* a = &r.Grid.Coordinates[3 * scratch.Triangles[t].first];
      const double* b = &r.Grid.Coordinates[3 * scratch.Triangles[t].second];
      if (r.Target > 0.0 &&
        std::sqrt(Distance2(x, a)) + std::sqrt(Distance2(a, b)) + std::sqrt(Distance2(b, x)) <=
          3.0 * r.Target)
      {
        continue;
      }
      const pcc::PNTriangle patch(Vector(x), Vector(a), Vector(b), Vector(n),
        Vector(&r.SortedNormals[3 * scratch.Triangles[t].first]),
        Vector(&r.SortedNormals[3 * scratch.Triangles[t].second]));
      Eigen::Vector3d normal;
      if (!patch.Normal(1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0, normal))
      {
        continue;
      }
      const Eigen::Vector3d centre = patch.Centre();
      Proposal& p = slot[t];
      for (int k = 0; k < 3; ++k)
      {
        p.X[k] = centre[k];
        p.N[k] = normal[k];
      }
      // The nearest existing point: from the centre's list when no point outside it can
      // be nearer (outside points are at least reach - |p - c| away), else a search.
      double d2 = std::numeric_limits<double>::infinity();
      for (vtkIdType q : scratch.Ids)
      {
        d2 = std::min(d2, Distance2(p.X, &r.Grid.Coordinates[3 * q]));
      }
      if (std::sqrt(d2) > reach - std::sqrt(Distance2(p.X, x)))
      {
        // Any nearer point lies in the ball of the distance found so far.
        r.Grid.Near(p.X, std::sqrt(d2))(
          [&](std::int64_t, const double* q) { d2 = std::min(d2, Distance2(p.X, q)); });
      }
      if (d2 >= r.MinimumSpacing2)
      {
        p.Nearest = std::sqrt(d2);
      }
    }
  }
}

// std::sort of `v`, its chunks sorted in parallel and then merged pairwise: with the STDThread
// backend vtkSMPTools::Sort is std::sort on one thread, and the two sorts of a round ran on one
// thread while the other waited. The elements here are unique, so the result is std::sort's, for
// any thread count.
template<typename T>
void SortInParallel(std::vector<T>& v)
{
  const std::size_t n = v.size();
  const std::size_t chunks = n < 65536
    ? 1
    : static_cast<std::size_t>(
        std::min(8, std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads())));
  const auto bound = [&](std::size_t c)
  { return v.begin() + static_cast<std::ptrdiff_t>(c * n / chunks); };
  vtkPointCloudUtilities::For(0, static_cast<vtkIdType>(chunks), 1,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType c = begin; c < end; ++c)
      {
        std::sort(bound(c), bound(c + 1));
      }
    });
  for (std::size_t width = 1; width < chunks; width *= 2)
  {
    vtkPointCloudUtilities::For(0, static_cast<vtkIdType>((chunks + 2 * width - 1) / (2 * width)),
      1,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType pair = begin; pair < end; ++pair)
        {
          const std::size_t c = static_cast<std::size_t>(pair) * 2 * width;
          if (c + width < chunks)
          {
            std::inplace_merge(bound(c), bound(c + width), bound(std::min(c + 2 * width, chunks)));
          }
        }
      });
  }
}

} // namespace

//------------------------------------------------------------------------------
int vtkInterpolatoryUpsampling::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

//------------------------------------------------------------------------------
int vtkInterpolatoryUpsampling::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  this->ComputedSupportRadius = 0.0;
  this->ComputedMinimumSpacing = 0.0;
  this->NumberOfRoundsRun = 0;
  this->NumberOfInsertedPoints = 0;

  // --- Validate the particles and their normals.
  const vtkIdType numberOfParticles = input ? input->GetNumberOfPoints() : 0;
  if (numberOfParticles < 3)
  {
    vtkErrorMacro("Up-sampling needs at least 3 particles (got " << numberOfParticles << ").");
    return 1;
  }
  std::string reason;
  if (!vtkPointCloudUtilities::CheckCoordinates(input->GetPoints(), reason))
  {
    vtkErrorMacro("The particles are refused: " << reason);
    return 1;
  }
  // Before any neighbour search: on a single location every query returns all points.
  if (vtkPointCloudUtilities::GetBoundingBoxDiagonal(input) == 0.0)
  {
    vtkErrorMacro("All particles coincide: there is no surface to refine.");
    return 1;
  }
  vtkDataArray* normalArray = input->GetPointData()->GetNormals();
  if (!normalArray)
  {
    normalArray = input->GetPointData()->GetArray("Normals");
  }
  if (!normalArray)
  {
    vtkErrorMacro("The particles have no normals (active normals or an array named \"Normals\"): "
                  "run vtkOrientedNormalEstimation first.");
    return 1;
  }
  if (normalArray->GetNumberOfComponents() != 3 ||
    normalArray->GetNumberOfTuples() != numberOfParticles)
  {
    vtkErrorMacro("The normals array \"" << (normalArray->GetName() ? normalArray->GetName() : "")
                                         << "\" has " << normalArray->GetNumberOfComponents()
                                         << " components and " << normalArray->GetNumberOfTuples()
                                         << " tuples; 3 components per particle are needed.");
    return 1;
  }

  // Every point of the refinement, particles first, then the new points as they are accepted;
  // unit normals alongside.
  std::vector<double> xyz(3 * static_cast<std::size_t>(numberOfParticles));
  std::vector<double> normals(xyz.size());
  for (vtkIdType i = 0; i < numberOfParticles; ++i)
  {
    input->GetPoint(i, &xyz[3 * i]);
    double* n = &normals[3 * i];
    normalArray->GetTuple(i, n);
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(length > 0.0) || !std::isfinite(length))
    {
      vtkErrorMacro("The normal of particle " << i << " is zero or not finite.");
      return 1;
    }
    for (int c = 0; c < 3; ++c)
    {
      n[c] /= length;
    }
  }

  // --- Lengths.
  double h = this->SupportRadius;
  if (h == 0.0)
  {
    const int k =
      static_cast<int>(std::min<vtkIdType>(AverageSpacingNeighbors, numberOfParticles - 1));
    h = 2.0 * vtkPointCloudUtilities::ComputeAverageSpacing(xyz, k);
    if (!(h > 0.0))
    {
      vtkErrorMacro("The particles' average spacing, and so the support radius, is 0.");
      return 1;
    }
  }
  double minimumSpacing = this->MinimumSpacing;
  if (minimumSpacing == 0.0)
  {
    minimumSpacing =
      this->TargetSpacing > 0.0 ? std::min(h / 3.0, this->TargetSpacing / 2.0) : h / 3.0;
  }
  this->ComputedSupportRadius = h;
  this->ComputedMinimumSpacing = minimumSpacing;
  const double minimumSpacing2 = minimumSpacing * minimumSpacing;

  // Room for every point the refinement can make, reserved once: no two points end closer than
  // the minimum spacing, so a surface of area A holds at most A / (sqrt(3) / 2 s^2) of them
  // (discs of diameter s packed hexagonally), and the particles cover about (h / 2)^2 each; with
  // a margin of 1.5. Pages of the reservation are only resident once written; growing by the
  // exact size of each round instead copied the points at every round, and held the old and
  // the new copy at the last (7 MB more at the peak and 3 % of the final refinement of a
  // 200k-point consolidation). Below the estimate a round still reserves what it needs.
  {
    const double packing = 0.5 * std::sqrt(3.0) * minimumSpacing2;
    const double estimate = 1.5 * static_cast<double>(numberOfParticles) * 0.25 * h * h / packing;
    // At most 10 million new points (the default cap) are reserved: without a cap a tiny spacing
    // would ask for more than any memory holds (1e15 points in a test), and beyond it the rounds
    // grow the arrays as they go.
    const double capacity = std::min(estimate,
      static_cast<double>(numberOfParticles) +
        std::min(static_cast<double>(this->MaximumNumberOfInsertedPoints), 1e7));
    xyz.reserve(3 * static_cast<std::size_t>(capacity));
    normals.reserve(3 * static_cast<std::size_t>(capacity));
  }

  pcc::OneRingOptions ringOptions;
  ringOptions.MaximumDistance = h;
  ringOptions.DuplicateDistance = DuplicateFraction * minimumSpacing;
  ringOptions.MinimumNormalCosine = MinimumNormalCosine;
  ringOptions.MaximumSlope = MaximumSlope;
  ringOptions.MaximumGapAngle = MaximumGapAngle;

  // --- The first centres, with a search radius sampled from them.
  std::vector<vtkIdType> centres;
  std::vector<double> searchRadii;
  vtkDataArray* aliveArray = input->GetPointData()->GetArray("Alive");
  for (vtkIdType i = 0; i < numberOfParticles; ++i)
  {
    if (this->CentersMode == ALL || !aliveArray || aliveArray->GetComponent(i, 0) != 0.0)
    {
      centres.push_back(i);
    }
  }
  {
    vtkSmartPointer<vtkPolyData> set = vtkPointCloudUtilities::WrapCoordinates(xyz);
    vtkSmartPointer<vtkStaticPointLocator> locator = vtkPointCloudUtilities::NewLocator(set);
    vtkNew<vtkIdList> ids;
    searchRadii.assign(centres.size(),
      vtkPointCloudUtilities::SampleSearchRadius(
        locator, xyz, centres, this->NumberOfNeighbors + 1, ids));
  }

  // --- Rounds.
  const int slots = this->NumberOfNeighbors;
  const double target = this->TargetSpacing;
  vtkSMPThreadLocal<ProposalScratch> localScratch;
  vtkSMPThreadLocal<std::vector<std::pair<vtkIdType, vtkIdType>>> localConflicts;
  std::vector<Proposal> block;
  std::vector<Proposal> proposals;
  bool capped = false;
  this->UpdateProgress(0.0);
  for (int round = 0; round < this->MaximumNumberOfRounds && !centres.empty() && !capped; ++round)
  {
    // Every point so far sorted by buckets of the centres' median search radius (about 2.5 x
    // the spacing of the last round): a neighbour search walks about 3 x 3 rows of them. (Half
    // that size walks 1.4 x fewer candidates but holds 8 x more buckets, 18 MB more in the
    // final refinement of a 200k-point scan.)
    std::vector<double> radii = searchRadii;
    std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
    pcc::BucketedPoints grid = vtkPointCloudUtilities::BucketPoints(xyz, radii[radii.size() / 2]);
    // The proposals read their neighbours' coordinates and normals in the grid's bucket order,
    // where neighbours lie together: at their ids, scattered over every point so far, the loads
    // were a third of the proposals' time in the final refinement.
    std::vector<double> sortedNormals(normals.size());
    vtkPointCloudUtilities::For(0, static_cast<vtkIdType>(grid.Ids.size()),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType s = begin; s < end; ++s)
        {
          std::copy_n(&normals[3 * grid.Ids[s]], 3, &sortedNormals[3 * s]);
        }
      });

    // Proposals of every centre, from the points of the previous rounds only, in slots
    // (centre, triangle) so that their order does not depend on the threads.
    proposals.clear();
    const vtkIdType numberOfCentres = static_cast<vtkIdType>(centres.size());
    const ProposalRound proposing{ grid, sortedNormals.data(), xyz.data(), normals.data(),
      centres.data(), searchRadii.data(), ringOptions, slots, target, minimumSpacing2 };
    block.resize(static_cast<std::size_t>(std::min(BlockSize, numberOfCentres) * slots));
    for (vtkIdType first = 0; first < numberOfCentres; first += BlockSize)
    {
      const vtkIdType last = std::min(first + BlockSize, numberOfCentres);
      vtkPointCloudUtilities::For(first, last,
        [&](vtkIdType begin, vtkIdType end)
        {
          ProposeBlock(proposing, first, begin, end, localScratch.Local(), block.data(), this,
            vtkPointCloudUtilities::IsDesignatedThread());
        });
      if (this->CheckAbort())
      {
        return 1;
      }
      for (std::size_t s = 0; s < static_cast<std::size_t>((last - first) * slots); ++s)
      {
        if (block[s].Nearest >= 0.0)
        {
          proposals.push_back(block[s]);
        }
      }
    }
    // Released before the ranking and its grid: with the coordinates of every point and the
    // proposals, the two grids would be the peak of the memory use.
    grid = pcc::BucketedPoints();
    std::vector<double>().swap(sortedNormals);
    std::vector<Proposal>().swap(block);
    if (proposals.empty())
    {
      break;
    }

    // Acceptance order: farthest from the existing points first, ties by slot. A total order,
    // so the sorted sequence is unique.
    const vtkIdType numberOfProposals = static_cast<vtkIdType>(proposals.size());
    // The loops over the proposals here and below are threaded: on one thread they were 5 % of
    // the final refinement at 2 threads.
    std::vector<std::pair<double, vtkIdType>> keys(proposals.size());
    vtkPointCloudUtilities::For(0, numberOfProposals,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType r = begin; r < end; ++r)
        {
          keys[r] = { -proposals[r].Nearest, r };
        }
      });
    SortInParallel(keys);
    std::vector<vtkIdType> order(proposals.size());
    std::vector<double> ranked(3 * proposals.size());
    vtkPointCloudUtilities::For(0, numberOfProposals,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType r = begin; r < end; ++r)
        {
          order[r] = keys[r].second;
          std::copy_n(proposals[order[r]].X, 3, &ranked[3 * r]);
        }
      });
    std::vector<std::pair<double, vtkIdType>>().swap(keys);

    // Conflicts: pairs (r, e) of proposals closer than the minimum spacing with e ranked before
    // r. Found in parallel, then sorted, so their order is unique too. Buckets of twice the
    // spacing: 8 x fewer than at the spacing (the buckets of a surface's bounding box are mostly
    // empty, and their offsets were 30 MB in the final refinement of a 200k-point scan).
    // The grid holds its own copy of the coordinates (in bucket order): the ranked copy goes.
    const pcc::BucketedPoints rankedGrid =
      vtkPointCloudUtilities::BucketPoints(ranked, 2.0 * minimumSpacing);
    std::vector<double>().swap(ranked);
    vtkPointCloudUtilities::For(0, numberOfProposals,
      [&](vtkIdType begin, vtkIdType end)
      {
        auto& conflicts = localConflicts.Local();
        for (vtkIdType sorted = begin; sorted < end; ++sorted)
        {
          const vtkIdType r = rankedGrid.Ids[sorted];
          const double* x = &rankedGrid.Coordinates[3 * sorted];
          rankedGrid.Near(x, minimumSpacing)(
            [&](std::int64_t s, const double* q)
            {
              const vtkIdType e = rankedGrid.Ids[s];
              if (e < r && Distance2(x, q) < minimumSpacing2)
              {
                conflicts.emplace_back(r, e);
              }
            });
        }
      });
    std::vector<std::pair<vtkIdType, vtkIdType>> conflicts;
    for (auto& local : localConflicts)
    {
      conflicts.insert(conflicts.end(), local.begin(), local.end());
      std::vector<std::pair<vtkIdType, vtkIdType>>().swap(local);
    }
    SortInParallel(conflicts);

    // Greedy acceptance in rank order: a proposal is kept unless one ranked before it and
    // closer than the minimum spacing was kept.
    const vtkIdType room = this->MaximumNumberOfInsertedPoints - this->NumberOfInsertedPoints;
    std::vector<unsigned char> accepted(proposals.size(), 0);
    // The ranks of the accepted proposals, in rank order: the order of the new points.
    std::vector<vtkIdType> kept;
    std::size_t conflict = 0;
    for (vtkIdType r = 0; r < numberOfProposals; ++r)
    {
      bool isFree = true;
      for (; conflict < conflicts.size() && conflicts[conflict].first == r; ++conflict)
      {
        isFree = isFree && !accepted[conflicts[conflict].second];
      }
      if (!isFree)
      {
        continue;
      }
      if (static_cast<vtkIdType>(kept.size()) == room)
      {
        capped = true;
        break;
      }
      accepted[r] = 1;
      kept.push_back(r);
    }
    if (kept.empty())
    {
      break;
    }
    // Beyond the reservation, grown to the exact new size: growing by doubling would hold up to
    // three copies of the coordinates at a reallocation in the last round.
    const std::size_t start = xyz.size() / 3;
    const vtkIdType added = static_cast<vtkIdType>(kept.size());
    xyz.resize(3 * (start + kept.size()));
    normals.resize(xyz.size());
    std::vector<vtkIdType> next(kept.size());
    std::vector<double> nextRadii(kept.size());
    vtkPointCloudUtilities::For(0, added,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType k = begin; k < end; ++k)
        {
          const Proposal& p = proposals[order[kept[k]]];
          const std::size_t id = start + static_cast<std::size_t>(k);
          next[k] = static_cast<vtkIdType>(id);
          nextRadii[k] = SearchRadiusFactor * p.Nearest;
          std::copy_n(p.X, 3, &xyz[3 * id]);
          std::copy_n(p.N, 3, &normals[3 * id]);
        }
      });
    this->NumberOfInsertedPoints += static_cast<vtkIdType>(next.size());
    this->NumberOfRoundsRun = round + 1;
    centres.swap(next);
    searchRadii.swap(nextRadii);
    this->UpdateProgress(static_cast<double>(round + 1) / this->MaximumNumberOfRounds);
    if (this->CheckAbort())
    {
      return 1;
    }
  }
  if (capped)
  {
    vtkWarningMacro("Stopped at MaximumNumberOfInsertedPoints = "
      << this->MaximumNumberOfInsertedPoints << " before the refinement was complete.");
  }

  // --- Output.
  const vtkIdType total = static_cast<vtkIdType>(xyz.size() / 3);
  const vtkIdType first = this->OutputUnion ? 0 : numberOfParticles;
  const vtkIdType count = total - first;
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(count);
  vtkNew<vtkFloatArray> normalsOut;
  normalsOut->SetName("Normals");
  normalsOut->SetNumberOfComponents(3);
  normalsOut->SetNumberOfTuples(count);
  vtkNew<vtkUnsignedCharArray> inserted;
  inserted->SetName("Inserted");
  inserted->SetNumberOfValues(count);
  vtkNew<vtkIntArray> iteration;
  iteration->SetName("Iteration");
  iteration->SetNumberOfValues(count);
  // Threaded: on one thread the copies (and the first writes to the new pages) of the final
  // refinement's half a million points were 3 % of a consolidation at 2 threads.
  double* xyzOut = coordinates->GetPointer(0);
  float* normalOut = normalsOut->GetPointer(0);
  unsigned char* insertedOut = inserted->GetPointer(0);
  int* iterationOut = iteration->GetPointer(0);
  vtkPointCloudUtilities::For(0, count,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::copy(
        xyz.begin() + 3 * (first + begin), xyz.begin() + 3 * (first + end), xyzOut + 3 * begin);
      for (vtkIdType i = begin; i < end; ++i)
      {
        const vtkIdType id = first + i;
        for (int k = 0; k < 3; ++k)
        {
          normalOut[3 * i + k] = static_cast<float>(normals[3 * id + k]);
        }
        const bool isNew = id >= numberOfParticles;
        insertedOut[i] = isNew ? 1 : 0;
        iterationOut[i] = isNew ? this->Iteration : -1;
      }
    });
  // Released as soon as copied: the output is the peak of the memory use.
  std::vector<double>().swap(xyz);
  std::vector<Proposal>().swap(block);
  std::vector<Proposal>().swap(proposals);
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  output->SetPoints(points);
  std::vector<double>().swap(normals);
  output->GetPointData()->SetNormals(normalsOut);
  output->GetPointData()->AddArray(inserted);
  output->GetPointData()->AddArray(iteration);
  vtkPointCloudUtilities::GenerateVertexCells(output);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkInterpolatoryUpsampling::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CentersMode: " << (this->CentersMode == ALL ? "All" : "AliveOnly") << "\n";
  os << indent << "SupportRadius: " << this->SupportRadius << "\n";
  os << indent << "MinimumSpacing: " << this->MinimumSpacing << "\n";
  os << indent << "TargetSpacing: " << this->TargetSpacing << "\n";
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n";
  os << indent << "MaximumNumberOfRounds: " << this->MaximumNumberOfRounds << "\n";
  os << indent << "MaximumNumberOfInsertedPoints: " << this->MaximumNumberOfInsertedPoints << "\n";
  os << indent << "OutputUnion: " << (this->OutputUnion ? "On" : "Off") << "\n";
  os << indent << "Iteration: " << this->Iteration << "\n";
  os << indent << "ComputedSupportRadius: " << this->ComputedSupportRadius << "\n";
  os << indent << "ComputedMinimumSpacing: " << this->ComputedMinimumSpacing << "\n";
  os << indent << "NumberOfRoundsRun: " << this->NumberOfRoundsRun << "\n";
  os << indent << "NumberOfInsertedPoints: " << this->NumberOfInsertedPoints << "\n";
}
