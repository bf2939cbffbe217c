#include "vtkAPSSRepulsion.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointCloudUtilities.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"

#include "Kernels/APSS.h"
#include "Kernels/BucketedPoints.h"
#include "Kernels/Repulsion.h"
#include "Kernels/Statistics.h"
#include "Kernels/TargetClones.h"
#include "Kernels/WLOP.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkAPSSRepulsion);

namespace
{

// The surface candidates near a point of a repulsion step: the points gathered around the
// particle while the point stays within the margin of their centre, else a walk of the buckets.
// Both list the points within h in increasing sorted index, so a fit sums them in the same order.
struct SurfaceCandidates
{
  const pcc::GatheredPoints* Gathered; // nullptr: walk
  pcc::BucketedPoints::Candidates Walk;

  template<typename F>
  void operator()(F&& f) const
  {
    if (this->Gathered)
    {
      (*this->Gathered)(f);
    }
    else
    {
      this->Walk(f);
    }
  }
};

using Pairs = std::vector<std::pair<std::int64_t, double>>;

// The densities of the movers [begin, end) (sorted indices `movers`), each keeping its terms in
// `pairs` (by particle id). For the AVX2 clones (Kernels/TargetClones.h), as MoveParticles.
PCC_AVX2_CLONES void MoverDensities(const pcc::BucketedPoints& grid, const vtkIdType* movers,
  double h, vtkIdType begin, vtkIdType end, double* density, Pairs* pairs)
{
  const double cutoff = pcc::WLOPCutoff(h);
  for (vtkIdType v = begin; v < end; ++v)
  {
    const vtkIdType s = movers[v];
    const double* x = &grid.Coordinates[3 * s];
    Pairs& own = pairs[grid.Ids[s]];
    own.clear();
    density[s] = pcc::WLOPDensity(x, s, grid.Near(x, cutoff), h,
      [&](std::int64_t q, double theta) { own.emplace_back(q, theta); });
  }
}

// What the repulsion steps of one iteration read and write (see RequestData).
struct Moves
{
  const pcc::BucketedPoints& Grid;
  const pcc::BucketedPoints& SurfaceGrid;
  const pcc::APSSPoints& SurfacePoints;
  const pcc::RepulsionSettings& Settings;
  const vtkIdType* Movers;
  const double* SortedNormals;
  const double* Density;
  const Pairs* ThetaPairs;
  double Margin;
  double Regather;
  pcc::GatheredPoints* Gathered;
  signed char* Anisotropic;
  double* Next;
  double* NextNormals;
  unsigned char* Moved;
};

// The repulsion steps of the movers [begin, end); the largest move and the count of stuck
// particles folded into `maximumMove` and `stuck`. Stops early when `algorithm` is aborted (the
// designated thread checks). 4-5 % faster as AVX2 clones (Kernels/TargetClones.h).
PCC_AVX2_CLONES void MoveParticles(const Moves& m, vtkAlgorithm* algorithm, bool designated,
  vtkIdType begin, vtkIdType end, double& maximumMove, vtkIdType& stuck)
{
  const double h = m.Settings.SupportRadius;
  const pcc::GatheredPoints* near = nullptr;
  const double* facing = nullptr;
  // Only the points that face the particle's way (pcc::FacingCandidates: the other sheet of a
  // thin part is not its surface).
  const auto surfaceAt = [&](const double* y)
  {
    return pcc::Facing(
      SurfaceCandidates{
        pcc::detail::Distance2(y, near->Center) <= m.Margin * m.Margin ? near : nullptr,
        m.SurfaceGrid.Near(y, h) },
      m.SurfacePoints, facing);
  };
  for (vtkIdType v = begin; v < end; ++v)
  {
    if (designated)
    {
      algorithm->CheckAbort();
    }
    if (algorithm->GetAbortOutput())
    {
      return;
    }
    const vtkIdType s = m.Movers[v];
    const vtkIdType i = m.Grid.Ids[s];
    double* y = &m.Next[3 * i];
    double* normal = &m.NextNormals[3 * i];
    const double* anchor = &m.Grid.Coordinates[3 * s];
    pcc::GatheredPoints& own = m.Gathered[i];
    if (!own.Grid || pcc::detail::Distance2(anchor, own.Center) > m.Regather * m.Regather)
    {
      own.Gather(m.SurfaceGrid, anchor, h + m.Margin);
    }
    near = &own;
    facing = &m.SortedNormals[3 * s];
    const auto walk = [&](auto&& f)
    {
      for (const auto& pair : m.ThetaPairs[i])
      {
        f(pair.first, &m.Grid.Coordinates[3 * pair.first], pair.second);
      }
    };
    const pcc::RepulsionOutcome outcome = pcc::RepulsionStep(s, m.Grid.Coordinates.data(),
      m.SortedNormals, m.Density, pcc::WLOPThetaPairs<decltype(walk)>{ walk }, m.SurfacePoints,
      surfaceAt, m.Settings, y, normal, &m.Anisotropic[i]);
    if (outcome == pcc::RepulsionOutcome::Degenerate)
    {
      ++stuck;
    }
    else if (outcome == pcc::RepulsionOutcome::Moved)
    {
      m.Moved[i] = 1;
    }
    maximumMove = std::max(maximumMove, std::sqrt(pcc::detail::Distance2(anchor, y)));
  }
}

} // namespace

//------------------------------------------------------------------------------
int vtkAPSSRepulsion::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

//------------------------------------------------------------------------------
int vtkAPSSRepulsion::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  this->ComputedSupportRadius = 0.0;
  this->ComputedAverageSpacing = 0.0;
  this->NumberOfIterationsRun = 0;
  this->LargestMove = 0.0;
  this->FinalMaximumMove = 0.0;
  this->NumberOfStuckParticles = 0;

  // --- Validate the particles.
  const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
  if (n < pcc::APSSMinimumPoints)
  {
    vtkErrorMacro(
      "The repulsion needs at least " << pcc::APSSMinimumPoints << " particles (got " << n << ").");
    return 1;
  }
  std::string reason;
  if (!vtkPointCloudUtilities::CheckCoordinates(input->GetPoints(), reason))
  {
    vtkErrorMacro("The particles are refused: " << reason);
    return 1;
  }
  // Before any neighbour search: on a single location every radius query returns all points.
  if (vtkPointCloudUtilities::GetBoundingBoxDiagonal(input) == 0.0)
  {
    vtkErrorMacro("All particles coincide: there is no surface to move along.");
    return 1;
  }
  vtkPointData* inPD = input->GetPointData();
  vtkDataArray* normalArray = inPD->GetNormals() ? inPD->GetNormals() : inPD->GetArray("Normals");
  if (!normalArray)
  {
    vtkErrorMacro("The particles have no normals (active point normals or an array "
                  "\"Normals\"): estimate oriented normals first (vtkOrientedNormalEstimation).");
    return 1;
  }
  if (normalArray->GetNumberOfComponents() != 3 || normalArray->GetNumberOfTuples() != n)
  {
    vtkErrorMacro("The normals must have 3 components and one tuple per particle (got "
      << normalArray->GetNumberOfComponents() << " components, " << normalArray->GetNumberOfTuples()
      << " tuples for " << n << " particles).");
    return 1;
  }
  vtkDataArray* aliveArray = inPD->GetArray("Alive");
  vtkDataArray* frozenArray = inPD->GetArray("Frozen");
  vtkDataArray* confidenceArray = inPD->GetArray("Confidence");
  for (vtkDataArray* mask : { aliveArray, frozenArray, confidenceArray })
  {
    if (mask && mask->GetNumberOfTuples() != n)
    {
      vtkErrorMacro("The array \"" << mask->GetName() << "\" has " << mask->GetNumberOfTuples()
                                   << " tuples for " << n << " particles.");
      return 1;
    }
  }
  if (confidenceArray && confidenceArray->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("The array \"Confidence\" must have 1 component (got "
      << confidenceArray->GetNumberOfComponents() << ").");
    return 1;
  }
  for (vtkIdType i = 0; confidenceArray && i < n; ++i)
  {
    const double value = confidenceArray->GetComponent(i, 0);
    if (!(value > 0.0 && value <= 1.0))
    {
      vtkErrorMacro("The array \"Confidence\" must hold values in (0, 1] (got "
        << value << " at particle " << i << ").");
      return 1;
    }
  }
  std::vector<double> particles = vtkPointCloudUtilities::GetCoordinates(input->GetPoints());
  // The normals, made unit (the fit assumes it); a zero or non-finite one has no direction.
  std::vector<double> normals(3 * static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    double* m = &normals[3 * i];
    normalArray->GetTuple(i, m);
    const double norm = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
    if (!(norm > 0.0) || !std::isfinite(norm))
    {
      vtkErrorMacro("The normal of particle " << i << " is zero or not finite.");
      return 1;
    }
    for (int c = 0; c < 3; ++c)
    {
      m[c] /= norm;
    }
  }
  const std::vector<unsigned char> alive = vtkPointCloudUtilities::GetFlags(aliveArray, n, 1);
  const std::vector<unsigned char> frozen = vtkPointCloudUtilities::GetFlags(frozenArray, n, 0);

  // --- Lavg and the support radius.
  double averageSpacing = this->AverageSpacing;
  if (averageSpacing == 0.0)
  {
    averageSpacing = vtkPointCloudUtilities::ComputeAverageSpacing(
      particles, static_cast<int>(std::min<vtkIdType>(AverageSpacingNeighbors, n - 1)));
    if (!(averageSpacing > 0.0))
    {
      vtkErrorMacro("The particles' average spacing is 0 (each one has only coincident "
                    "neighbours); set AverageSpacing and SupportRadius.");
      return 1;
    }
  }
  const double h =
    this->SupportRadius > 0.0 ? this->SupportRadius : this->SupportRadiusFactor * averageSpacing;
  this->ComputedAverageSpacing = averageSpacing;
  this->ComputedSupportRadius = h;

  pcc::RepulsionSettings settings;
  settings.SupportRadius = h;
  settings.RepulsionMu = this->RepulsionMu;
  settings.AverageSpacing = averageSpacing;
  settings.AngleMode = this->AngleMode == ARC_LENGTH ? pcc::RepulsionAngleMode::ArcLength
                                                     : pcc::RepulsionAngleMode::AsPrinted;
  settings.NumberOfProjections = this->NumberOfProjections;
  settings.ProjectionTolerance = this->ProjectionTolerance * h;
  settings.Surface = this->SurfaceFit == QUADRIC_FIT ? pcc::RepulsionSurface::Quadric
                                                     : pcc::RepulsionSurface::Sphere;

  // --- The iterations: Jacobi, every move from the previous positions and normals. Every
  // neighbour sum walks the buckets of the points sorted by a locator's buckets
  // (Kernels/BucketedPoints.h), in sorted order: the sums do not depend on the threads.
  // The particles that do not move hold their values in both buffers: only the movers are
  // written.
  std::vector<double> next = particles;
  std::vector<double> nextNormals = normals;
  std::vector<unsigned char> moved(static_cast<std::size_t>(n), 0);
  const double cutoff = pcc::WLOPCutoff(h);
  // The surface the particles move along: the APSS of the particles as they come in (see
  // Kernels/Repulsion.h for why it must not follow them), sorted once.
  std::vector<double> surface = particles;
  // Buckets of h / 2: a gather of radius 1.1 h reads at most 6 x 6 rows of them.
  const pcc::BucketedPoints surfaceGrid = vtkPointCloudUtilities::BucketPoints(surface, 0.5 * h);
  std::vector<double> surfaceNormals(normals.size());
  std::vector<double> surfaceConfidence(confidenceArray ? static_cast<std::size_t>(n) : 0);
  for (vtkIdType s = 0; s < n; ++s)
  {
    std::copy_n(&normals[3 * surfaceGrid.Ids[s]], 3, &surfaceNormals[3 * s]);
    if (confidenceArray)
    {
      surfaceConfidence[s] = confidenceArray->GetComponent(surfaceGrid.Ids[s], 0);
    }
  }
  const pcc::APSSPoints surfacePoints(
    surfaceNormals.data(), confidenceArray ? surfaceConfidence.data() : nullptr);
  // Each particle keeps the surface points within h + margin of where they were last gathered
  // around it, and the fits and projections of its steps read them while their query stays
  // within the margin of that centre; a query farther (ARC_LENGTH's larger moves) walks the
  // buckets. A step's queries stay within a move of the AS_PRINTED reading of the particle (at
  // most Lavg / (2 pi) = h / (4 pi) = 0.08 h with the automatic h, before a projection of a small
  // fraction of that), so the points are gathered again once the particle is more than
  // margin - 0.1 h from the centre. Gathered every step (margin 0.1 h), the gathers were 9 % of
  // a consolidation; most particles move far less than h over a call. Margins of 0.2 / 0.3 / 0.5
  // h: repulsion 6.7 / 6.9 / 7.2-7.5 s against 7.3 s at 1 thread (the trefoil bench scan): a
  // larger margin makes every fit visit more points that get no weight.
  const double margin = 0.2 * h;
  const double regather = margin - 0.1 * h;
  vtkIdType movable = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    movable += alive[i] && !frozen[i];
  }
  std::vector<double> density(static_cast<std::size_t>(n));
  std::vector<double> sortedNormals(normals.size());
  // Which particles' densities a step reads: those within the cut-off of a movable one (all of
  // them when every particle moves; in a later pass of the consolidation only a few do).
  std::unique_ptr<std::atomic<unsigned char>[]> needed(
    movable < n ? new std::atomic<unsigned char>[static_cast<std::size_t>(n)] : nullptr);
  // By particle id, written only by that particle's step.
  std::vector<pcc::GatheredPoints> gathered(static_cast<std::size_t>(n));
  // The density terms of each movable particle (neighbour's sorted index, theta), kept for its
  // repulsion term in the same iteration (WLOPThetaPairs): one exp per pair instead of two.
  std::vector<Pairs> pairs(static_cast<std::size_t>(n));
  // Each particle's choice of sphere or quadric, carried from its last step (RepulsionStep):
  // its own state, written only by its own step, so the same for any thread count.
  std::vector<signed char> anisotropic(static_cast<std::size_t>(n), -1);
  std::vector<vtkIdType> movers;
  this->UpdateProgress(0.0);
  for (int iteration = 0; iteration < this->NumberOfIterations; ++iteration)
  {
    const pcc::BucketedPoints grid = vtkPointCloudUtilities::BucketPoints(particles, 0.25 * cutoff);
    // The movable particles in sorted order: the loops over them share the work evenly between
    // the threads (a later pass moves a few clusters of particles around the fronts, and an
    // even split of all the particles gave the threads uneven shares of them: 2-3 % of the
    // repulsion at 2 threads).
    movers.clear();
    for (vtkIdType s = 0; s < n; ++s)
    {
      if (alive[grid.Ids[s]] && !frozen[grid.Ids[s]])
      {
        movers.push_back(s);
      }
    }
    const vtkIdType numberOfMovers = static_cast<vtkIdType>(movers.size());
    // The movers' densities first, keeping their terms; then the other particles' densities,
    // only those that a mover's terms name (a step reads the densities of its terms alone).
    vtkPointCloudUtilities::For(0, numberOfMovers,
      [&](vtkIdType begin, vtkIdType end)
      { MoverDensities(grid, movers.data(), h, begin, end, density.data(), pairs.data()); });
    if (needed)
    {
      vtkPointCloudUtilities::For(0, n,
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType s = begin; s < end; ++s)
          {
            needed[s].store(0, std::memory_order_relaxed);
          }
        });
      vtkPointCloudUtilities::For(0, numberOfMovers,
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType v = begin; v < end; ++v)
          {
            for (const auto& pair : pairs[grid.Ids[movers[v]]])
            {
              needed[pair.first].store(1, std::memory_order_relaxed);
            }
          }
        });
    }
    vtkPointCloudUtilities::For(0, n,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType s = begin; s < end; ++s)
        {
          const vtkIdType i = grid.Ids[s];
          std::copy_n(&normals[3 * i], 3, &sortedNormals[3 * s]);
          const double* x = &grid.Coordinates[3 * s];
          if (!(alive[i] && !frozen[i]) && (!needed || needed[s].load(std::memory_order_relaxed)))
          {
            density[s] = pcc::WLOPDensity(x, s, grid.Near(x, cutoff), h);
          }
        }
      });

    vtkSMPThreadLocal<double> localMaximumMove(0.0);
    vtkSMPThreadLocal<vtkIdType> localStuck(0);
    const Moves moves{ grid, surfaceGrid, surfacePoints, settings, movers.data(),
      sortedNormals.data(), density.data(), pairs.data(), margin, regather, gathered.data(),
      anisotropic.data(), next.data(), nextNormals.data(), moved.data() };
    vtkPointCloudUtilities::For(0, numberOfMovers,
      [&](vtkIdType begin, vtkIdType end)
      {
        MoveParticles(moves, this, vtkPointCloudUtilities::IsDesignatedThread(), begin, end,
          localMaximumMove.Local(), localStuck.Local());
      });
    if (this->CheckAbort())
    {
      return 1;
    }
    // The maximum and the count do not depend on the order the threads' values are combined in.
    double maximumMove = 0.0;
    for (double value : localMaximumMove)
    {
      maximumMove = std::max(maximumMove, value);
    }
    vtkIdType stuck = 0;
    for (vtkIdType value : localStuck)
    {
      stuck += value;
    }
    particles.swap(next);
    normals.swap(nextNormals);
    this->NumberOfIterationsRun = iteration + 1;
    this->FinalMaximumMove = maximumMove;
    this->LargestMove = std::max(this->LargestMove, maximumMove);
    this->NumberOfStuckParticles = stuck;
    this->UpdateProgress(static_cast<double>(iteration + 1) / this->NumberOfIterations);
  }

  // --- Output: the input's point data, with the normals replaced.
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(n);
  std::copy(particles.begin(), particles.end(), coordinates->GetPointer(0));
  vtkNew<vtkPoints> outputPoints;
  outputPoints->SetData(coordinates);
  output->SetPoints(outputPoints);

  vtkNew<vtkFloatArray> outputNormals;
  outputNormals->SetName("Normals");
  outputNormals->SetNumberOfComponents(3);
  outputNormals->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    // A particle that never moved keeps its input normal as given (not re-normalised).
    double value[3];
    if (moved[i])
    {
      std::copy_n(&normals[3 * i], 3, value);
    }
    else
    {
      normalArray->GetTuple(i, value);
    }
    outputNormals->SetTuple(i, value);
  }
  vtkPointData* outPD = output->GetPointData();
  outPD->PassData(inPD);
  for (int a = outPD->GetNumberOfArrays() - 1; a >= 0; --a)
  {
    vtkAbstractArray* array = outPD->GetAbstractArray(a);
    const char* name = array->GetName();
    if (array == normalArray || (name && std::string(name) == "Normals"))
    {
      outPD->RemoveArray(a);
    }
  }
  outPD->SetNormals(outputNormals);
  vtkPointCloudUtilities::GenerateVertexCells(output);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkAPSSRepulsion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RepulsionMu: " << this->RepulsionMu << "\n";
  os << indent << "SupportRadius: " << this->SupportRadius << "\n";
  os << indent << "SupportRadiusFactor: " << this->SupportRadiusFactor << "\n";
  os << indent << "AverageSpacing: " << this->AverageSpacing << "\n";
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "NumberOfProjections: " << this->NumberOfProjections << "\n";
  os << indent << "ProjectionTolerance: " << this->ProjectionTolerance << "\n";
  os << indent << "AngleMode: " << (this->AngleMode == ARC_LENGTH ? "ArcLength" : "AsPrinted")
     << "\n";
  os << indent << "SurfaceFit: " << (this->SurfaceFit == QUADRIC_FIT ? "Quadric" : "Sphere")
     << "\n";
  os << indent << "ComputedSupportRadius: " << this->ComputedSupportRadius << "\n";
  os << indent << "ComputedAverageSpacing: " << this->ComputedAverageSpacing << "\n";
  os << indent << "NumberOfIterationsRun: " << this->NumberOfIterationsRun << "\n";
  os << indent << "LargestMove: " << this->LargestMove << "\n";
  os << indent << "FinalMaximumMove: " << this->FinalMaximumMove << "\n";
  os << indent << "NumberOfStuckParticles: " << this->NumberOfStuckParticles << "\n";
}
