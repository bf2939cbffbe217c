#include "vtkPointCloudUtilities.h"

#include "vtkBoundingBox.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkStaticPointLocator.h"

#include "Kernels/BucketedPoints.h"
#include "Kernels/Statistics.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <mutex>
#include <numeric>
#include <sstream>
#include <thread>
#include <utility>

#include <unistd.h> // getpid

vtkStandardNewMacro(vtkPointCloudUtilities);

namespace
{
// True on a thread while it runs chunks of a LoopPool loop (a loop started there runs inline),
// and on the pool's own threads (never the designated thread of a loop).
thread_local bool InsideLoop = false;
thread_local bool IsPoolWorker = false;

// The kept threads of vtkPointCloudUtilities::For. One loop at a time: the calling thread
// publishes it (a new generation, with the number of workers it asks for), takes chunks itself,
// and waits until every worker it asked for has finished its chunks; workers beyond that number
// sit the loop out. Between loops a worker spins a little before it sleeps, and so does the
// caller before it sleeps on the workers: a consolidation's loops follow each other within tens
// of microseconds, about what a sleeping thread takes to wake on this project's VM.
class LoopPool
{
public:
  // The pool of this process: a child made by fork() has none of its parent's threads, so it
  // starts its own. Never destroyed: at exit the workers may still wait for a loop.
  static LoopPool& Get()
  {
    static LoopPool* pool = nullptr;
    static pid_t owner = 0;
    static std::mutex creating;
    std::lock_guard<std::mutex> lock(creating);
    if (!pool || owner != getpid())
    {
      pool = new LoopPool;
      owner = getpid();
    }
    return *pool;
  }

  // False when another thread's loop holds the pool: that caller runs its loop elsewhere.
  bool Run(vtkIdType first, vtkIdType last, vtkIdType grain, vtkIdType divisor, int threads,
    void (*body)(void*, vtkIdType, vtkIdType), void* functor)
  {
    std::unique_lock<std::mutex> running(this->Running, std::try_to_lock);
    if (!running.owns_lock())
    {
      return false;
    }
    const std::uint64_t helpers =
      std::min<std::uint64_t>(static_cast<std::uint64_t>(threads - 1), WantedMask);
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      const std::uint64_t generation = this->State.load(std::memory_order_relaxed) >> WantedBits;
      while (this->Workers.size() < helpers)
      {
        const std::uint64_t index = this->Workers.size();
        this->Workers.emplace_back([this, index, generation] { this->Work(index, generation); });
        this->Workers.back().detach();
      }
      this->Body = body;
      this->Functor = functor;
      this->Last = last;
      this->Grain = grain;
      this->Divisor = divisor;
      this->Next.store(first, std::memory_order_relaxed);
      this->Busy.store(static_cast<int>(helpers), std::memory_order_relaxed);
      this->State.store(((generation + 1) << WantedBits) | helpers, std::memory_order_release);
    }
    this->Wake.notify_all();
    // An exception from the caller's chunks (std::bad_alloc) leaves once the workers are done
    // with the functor; the chunks not handed out yet are dropped. (One in a worker ends the
    // program, as in vtkSMPTools' STDThread backend.)
    std::exception_ptr error;
    InsideLoop = true;
    try
    {
      this->TakeChunks();
    }
    catch (...)
    {
      error = std::current_exception();
      this->Next.store(last, std::memory_order_relaxed);
    }
    InsideLoop = false;
    if (!Spin([this] { return this->Busy.load(std::memory_order_acquire) == 0; }))
    {
      std::unique_lock<std::mutex> lock(this->Mutex);
      this->Done.wait(lock, [this] { return this->Busy.load(std::memory_order_acquire) == 0; });
    }
    if (error)
    {
      std::rethrow_exception(error);
    }
    return true;
  }

private:
  static constexpr int WantedBits = 16;
  static constexpr std::uint64_t WantedMask = (std::uint64_t(1) << WantedBits) - 1;

  // Polls `ready` for up to about 50 us; true once it holds.
  template<typename Ready>
  static bool Spin(Ready&& ready)
  {
    const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(50);
    do
    {
      for (int k = 0; k < 64; ++k)
      {
        if (ready())
        {
          return true;
        }
#if defined(__x86_64__) || defined(__i386__)
        __builtin_ia32_pause();
#endif
      }
    } while (std::chrono::steady_clock::now() < until);
    return false;
  }

  // Chunks of Grain indices; or, with a Divisor, guided: a 1 / Divisor share of what is left,
  // at least Grain (large chunks first, small ones to even out the threads' ends).
  void TakeChunks()
  {
    vtkIdType from = this->Next.load(std::memory_order_relaxed);
    while (from < this->Last)
    {
      const vtkIdType size = this->Divisor > 0
        ? std::max(this->Grain, (this->Last - from) / this->Divisor)
        : this->Grain;
      if (this->Next.compare_exchange_weak(from, from + size, std::memory_order_relaxed))
      {
        this->Body(this->Functor, from, std::min(from + size, this->Last));
        from = this->Next.load(std::memory_order_relaxed);
      }
    }
  }

  void Work(std::uint64_t index, std::uint64_t seen)
  {
    InsideLoop = true;
    IsPoolWorker = true;
    for (;;)
    {
      std::uint64_t state = 0;
      const auto published = [&]
      {
        state = this->State.load(std::memory_order_acquire);
        return (state >> WantedBits) != seen;
      };
      if (!Spin(published))
      {
        std::unique_lock<std::mutex> lock(this->Mutex);
        this->Wake.wait(lock, published);
      }
      seen = state >> WantedBits;
      if (index >= (state & WantedMask))
      {
        continue;
      }
      this->TakeChunks();
      if (this->Busy.fetch_sub(1, std::memory_order_acq_rel) == 1)
      {
        std::lock_guard<std::mutex> lock(this->Mutex);
        this->Done.notify_one();
      }
    }
  }

  LoopPool() = default;

  std::mutex Running; // held by the thread whose loop runs
  std::mutex Mutex;   // orders the sleeps and wake-ups
  std::condition_variable Wake;
  std::condition_variable Done;
  std::vector<std::thread> Workers;
  // The loop's generation and the number of workers it asks for, in one word so that a worker
  // reads both of the same loop.
  std::atomic<std::uint64_t> State{ 0 };
  std::atomic<int> Busy{ 0 };
  void (*Body)(void*, vtkIdType, vtkIdType) = nullptr;
  void* Functor = nullptr;
  vtkIdType Last = 0;
  vtkIdType Grain = 1;
  vtkIdType Divisor = 0;
  std::atomic<vtkIdType> Next{ 0 };
};

// vtkPointCloudUtilities::NewLocator's locator: the first BuildLocator() builds, later ones
// return at once.
class BuildOnceLocator : public vtkStaticPointLocator
{
public:
  static BuildOnceLocator* New();
  vtkTypeMacro(BuildOnceLocator, vtkStaticPointLocator);

  void BuildLocator() override
  {
    if (!this->Built)
    {
      this->Superclass::BuildLocator();
      this->Built = true;
    }
  }

private:
  bool Built = false;
};
vtkStandardNewMacro(BuildOnceLocator);
} // namespace

vtkSmartPointer<vtkStaticPointLocator> vtkPointCloudUtilities::NewLocator(vtkDataSet* set)
{
  vtkNew<BuildOnceLocator> locator;
  locator->SetDataSet(set);
  locator->BuildLocator();
  return vtkSmartPointer<vtkStaticPointLocator>(locator.GetPointer());
}

void vtkPointCloudUtilities::GenerateVertexCells(vtkPolyData* pd)
{
  const vtkIdType n = pd->GetNumberOfPoints();
  // Built from offset/connectivity arrays directly: InsertNextCell per point costs ~10x more.
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(n + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(n);
  vtkIdType* off = offsets->GetPointer(0);
  vtkIdType* conn = connectivity->GetPointer(0);
  // Threaded for the first writes to the new pages (16 bytes a point).
  For(0, n + 1,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::iota(off + begin, off + end, begin);
      std::iota(conn + begin, conn + std::min(end, n), begin);
    });
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);
  pd->SetVerts(verts);
  pd->SetLines(nullptr);
  pd->SetPolys(nullptr);
  pd->SetStrips(nullptr);
}

double vtkPointCloudUtilities::GetBoundingBoxDiagonal(vtkDataSet* ds)
{
  if (!ds || ds->GetNumberOfPoints() == 0)
  {
    return 0.0;
  }
  double b[6];
  ds->GetBounds(b);
  return std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
}

bool vtkPointCloudUtilities::CheckCellIds(vtkPolyData* pd, std::string& reason)
{
  const vtkIdType numberOfPoints = pd->GetNumberOfPoints();
  const std::pair<vtkCellArray*, const char*> kinds[] = { { pd->GetPolys(), "polygon" },
    { pd->GetStrips(), "triangle strip" } };
  for (const auto& kind : kinds)
  {
    if (!kind.first)
    {
      continue;
    }
    auto iter = vtk::TakeSmartPointer(kind.first->NewIterator());
    for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
    {
      vtkIdType npts;
      const vtkIdType* pts;
      iter->GetCurrentCell(npts, pts);
      std::ostringstream message;
      if (npts < 3)
      {
        message << kind.second << " " << iter->GetCurrentCellId() << " has " << npts
                << " point ids (at least 3 needed).";
        reason = message.str();
        return false;
      }
      for (vtkIdType k = 0; k < npts; ++k)
      {
        if (pts[k] < 0 || pts[k] >= numberOfPoints)
        {
          message << kind.second << " " << iter->GetCurrentCellId() << " uses point id " << pts[k]
                  << ", outside [0, " << numberOfPoints << ").";
          reason = message.str();
          return false;
        }
      }
    }
  }
  return true;
}

bool vtkPointCloudUtilities::CheckCoordinates(vtkPoints* points, std::string& reason)
{
  const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
  if (n > MaximumNumberOfPoints)
  {
    reason = std::to_string(n) + " points, more than " + std::to_string(MaximumNumberOfPoints) +
      " (the bucket grids index them in 32 bits).";
    return false;
  }
  double x[3];
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->GetPoint(i, x);
    for (int c = 0; c < 3; ++c)
    {
      if (!std::isfinite(x[c]))
      {
        reason = "point " + std::to_string(i) + " has a NaN or infinite coordinate.";
        return false;
      }
      if (std::abs(x[c]) > MaximumCoordinate)
      {
        std::ostringstream message;
        message << "point " << i << " has a coordinate of magnitude " << std::abs(x[c])
                << ", more than " << MaximumCoordinate << ".";
        reason = message.str();
        return false;
      }
    }
  }
  return true;
}

int vtkPointCloudUtilities::ConfigureThreads(int numberOfThreads)
{
  // An explicit VTK_SMP_BACKEND_IN_USE wins, so a user can still force Sequential or TBB.
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE"))
  {
    vtkSMPTools::SetBackend("STDThread");
  }
  vtkSMPTools::Initialize(numberOfThreads > 0 ? numberOfThreads : 0);
  return vtkSMPTools::GetEstimatedNumberOfThreads();
}

void vtkPointCloudUtilities::ComputeNearestOtherDistances(vtkPointSet* points,
  vtkStaticPointLocator* locator, vtkIdList* scratch, vtkIdType begin, vtkIdType end,
  double* distances)
{
  double x[3];
  double y[3];
  for (vtkIdType i = begin; i < end; ++i)
  {
    points->GetPoint(i, x);
    locator->FindClosestNPoints(2, x, scratch);
    // With coincident points neither of the two found may be i itself; both are then at
    // distance 0, which is the right answer.
    double best2 = VTK_DOUBLE_MAX;
    for (vtkIdType k = 0; k < scratch->GetNumberOfIds(); ++k)
    {
      if (scratch->GetId(k) != i)
      {
        points->GetPoint(scratch->GetId(k), y);
        best2 = std::min(best2, vtkMath::Distance2BetweenPoints(x, y));
      }
    }
    distances[i] = std::sqrt(best2);
  }
}

std::vector<double> vtkPointCloudUtilities::GetCoordinates(vtkPoints* points)
{
  const vtkIdType n = points->GetNumberOfPoints();
  std::vector<double> xyz(3 * static_cast<std::size_t>(n));
  For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        points->GetPoint(i, &xyz[3 * i]);
      }
    });
  return xyz;
}

vtkSmartPointer<vtkPoints> vtkPointCloudUtilities::CopyAsDouble(vtkPoints* points)
{
  const vtkIdType n = points->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> array;
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(n);
  double* xyz = array->GetPointer(0);
  For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        points->GetPoint(i, xyz + 3 * i);
      }
    });
  auto copy = vtkSmartPointer<vtkPoints>::New();
  copy->SetData(array);
  return copy;
}

vtkSmartPointer<vtkPolyData> vtkPointCloudUtilities::WrapCoordinates(std::vector<double>& xyz)
{
  vtkNew<vtkDoubleArray> array;
  array->SetNumberOfComponents(3);
  array->SetArray(xyz.data(), static_cast<vtkIdType>(xyz.size()), 1);
  vtkNew<vtkPoints> points;
  points->SetData(array);
  auto set = vtkSmartPointer<vtkPolyData>::New();
  set->SetPoints(points);
  return set;
}

std::vector<unsigned char> vtkPointCloudUtilities::GetFlags(
  vtkDataArray* array, vtkIdType n, unsigned char missing)
{
  std::vector<unsigned char> flags(static_cast<std::size_t>(n), missing);
  if (array)
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      flags[i] = array->GetComponent(i, 0) != 0.0 ? 1 : 0;
    }
  }
  return flags;
}

namespace
{
double Distance2(const double* a, const double* b)
{
  const double dx = a[0] - b[0];
  const double dy = a[1] - b[1];
  const double dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}
} // namespace

void vtkPointCloudUtilities::FindNearestPoints(vtkStaticPointLocator* locator,
  const std::vector<double>& xyz, const double* x, int count, double radius, vtkIdList* ids,
  std::vector<std::pair<double, vtkIdType>>& nearest)
{
  bool found = false;
  for (int attempt = 0; attempt < 5 && radius > 0.0 && !found; ++attempt, radius *= 2.0)
  {
    locator->FindPointsWithinRadius(radius, x, ids);
    found = ids->GetNumberOfIds() >= count;
  }
  if (!found)
  {
    locator->FindClosestNPoints(count, x, ids);
  }
  const vtkIdType size = ids->GetNumberOfIds();
  nearest.resize(static_cast<std::size_t>(size));
  for (vtkIdType m = 0; m < size; ++m)
  {
    const vtkIdType q = ids->GetId(m);
    nearest[m] = { Distance2(x, &xyz[3 * q]), q };
  }
  const auto last = nearest.begin() + std::min<vtkIdType>(count, size);
  std::partial_sort(nearest.begin(), last, nearest.end());
  nearest.erase(last, nearest.end());
}

double vtkPointCloudUtilities::SampleSearchRadius(vtkStaticPointLocator* locator,
  const std::vector<double>& xyz, const std::vector<vtkIdType>& points, int count, vtkIdList* ids)
{
  if (points.empty())
  {
    return 0.0;
  }
  const std::size_t step = std::max<std::size_t>(1, points.size() / 64);
  std::vector<double> radii;
  for (std::size_t i = 0; i < points.size(); i += step)
  {
    const double* x = &xyz[3 * points[i]];
    locator->FindClosestNPoints(count, x, ids);
    double r2 = 0.0;
    for (vtkIdType m = 0; m < ids->GetNumberOfIds(); ++m)
    {
      r2 = std::max(r2, Distance2(x, &xyz[3 * ids->GetId(m)]));
    }
    radii.push_back(std::sqrt(r2));
  }
  return 1.25 * pcc::Median(radii);
}

double vtkPointCloudUtilities::ComputeAverageSpacing(std::vector<double>& xyz, int k)
{
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  vtkSmartPointer<vtkPolyData> set = WrapCoordinates(xyz);
  const vtkSmartPointer<vtkStaticPointLocator> locator = NewLocator(set);
  std::vector<vtkIdType> all(static_cast<std::size_t>(n));
  std::iota(all.begin(), all.end(), vtkIdType(0));
  vtkNew<vtkIdList> sampleIds;
  const double radius = SampleSearchRadius(locator, xyz, all, k + 1, sampleIds);
  std::vector<double> spacing(static_cast<std::size_t>(n));
  vtkSMPThreadLocalObject<vtkIdList> localIds;
  vtkSMPThreadLocal<std::vector<std::pair<double, vtkIdType>>> localNearest;
  For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkIdList* ids = localIds.Local();
      auto& nearest = localNearest.Local();
      for (vtkIdType i = begin; i < end; ++i)
      {
        FindNearestPoints(locator, xyz, &xyz[3 * i], k + 1, radius, ids, nearest);
        // The point itself is among them unless k + 1 duplicates are.
        double sum = 0.0;
        int used = 0;
        for (std::size_t m = 0; m < nearest.size() && used < k; ++m)
        {
          if (nearest[m].second != i)
          {
            sum += std::sqrt(nearest[m].first);
            ++used;
          }
        }
        spacing[i] = used > 0 ? sum / used : 0.0;
      }
    });
  return pcc::Mean(spacing);
}

double vtkPointCloudUtilities::KNearestStartingRadius(
  const std::vector<double>& xyz, int k, double diagonal)
{
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  const vtkIdType samples = std::min<vtkIdType>(n, 1000);
  const pcc::BucketedPoints coarse =
    BucketPoints(xyz, diagonal / std::cbrt(static_cast<double>(std::max<vtkIdType>(n, 1))));
  std::vector<double> distances(static_cast<std::size_t>(samples));
  vtkSMPThreadLocal<std::vector<std::pair<double, std::int64_t>>> localNearest;
  For(0, samples,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<std::pair<double, std::int64_t>>& nearest = localNearest.Local();
      for (vtkIdType s = begin; s < end; ++s)
      {
        coarse.Nearest(&xyz[3 * (s * n / samples)], static_cast<std::size_t>(k + 1), 0.0, nearest);
        distances[s] = nearest.empty() ? 0.0 : std::sqrt(nearest.back().first);
      }
    });
  const double median = distances.empty() ? 0.0 : pcc::Median(distances);
  return median > 0.0 ? 1.25 * median : 1e-3 * diagonal;
}

std::vector<int> vtkPointCloudUtilities::CountNeighbors(
  const std::vector<double>& xyz, double radius, int cap)
{
  std::vector<int> counts(xyz.size() / 3, 1);
  if (!(radius > 0.0))
  {
    return counts;
  }
  const pcc::BucketedPoints grid = BucketPoints(xyz, 0.5 * radius);
  const double r2 = radius * radius;
  For(0, static_cast<vtkIdType>(counts.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType s = begin; s < end; ++s)
      {
        const double* p = &grid.Coordinates[3 * s];
        int near = 0;
        grid.Near(p, radius).Runs(
          [&](std::int64_t first, std::int64_t last, const double* q)
          {
            for (std::int64_t t = first; t < last && near < cap; ++t, q += 3)
            {
              const double dx = p[0] - q[0];
              const double dy = p[1] - q[1];
              const double dz = p[2] - q[2];
              near += dx * dx + dy * dy + dz * dz < r2;
            }
          });
        counts[grid.Ids[s]] = near;
      }
    });
  return counts;
}

pcc::BucketedPoints vtkPointCloudUtilities::BucketPoints(
  const std::vector<double>& xyz, double size)
{
  pcc::BucketedPoints grid;
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  if (n == 0)
  {
    return grid;
  }
  double bounds[6] = { xyz[0], xyz[0], xyz[1], xyz[1], xyz[2], xyz[2] };
  for (vtkIdType i = 1; i < n; ++i)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      bounds[2 * axis] = std::min(bounds[2 * axis], xyz[3 * i + axis]);
      bounds[2 * axis + 1] = std::max(bounds[2 * axis + 1], xyz[3 * i + axis]);
    }
  }
  double divisions[3];
  double total = 1.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    const double extent = bounds[2 * axis + 1] - bounds[2 * axis];
    divisions[axis] = size > 0.0 && extent > 0.0 ? std::max(1.0, std::ceil(extent / size)) : 1.0;
    total *= divisions[axis];
  }
  // At most 2^32 - 1 entries of 32-bit offsets.
  const double cap = std::min(4.0 * std::max<double>(static_cast<double>(n), 1000.0), 4294967294.0);
  const double shrink = total > cap ? std::cbrt(cap / total) : 1.0;
  // vtkStaticPointLocator's grid with fixed divisions (the rule the kernels' walks assume, and
  // the one the filters used when this copied a locator's buckets out, 8 % of a consolidation's
  // time in 320 rebuilds of the repulsion's grid): the bounds inflated to a nonzero volume
  // (vtkBoundingBox::Inflate), buckets of bounds / divisions, bucket = int((x - low) / spacing)
  // clamped per axis.
  vtkBoundingBox box(bounds);
  box.Inflate();
  box.GetBounds(bounds);
  for (int axis = 0; axis < 3; ++axis)
  {
    grid.Divisions[axis] = static_cast<int>(std::max(1.0, std::floor(divisions[axis] * shrink)));
    const double spacing = (bounds[2 * axis + 1] - bounds[2 * axis]) / grid.Divisions[axis];
    grid.Origin[axis] = bounds[2 * axis];
    // Inflate() adds too little to lift a flat axis far from the origin (points at 5e99 that
    // share x): one bucket across it, which every coordinate falls in.
    grid.InverseSpacing[axis] = spacing > 0.0 ? 1.0 / spacing : 0.0;
  }
  const std::int64_t row = grid.Divisions[0];
  const std::int64_t slab = row * grid.Divisions[1];
  std::vector<std::uint32_t> bucket(static_cast<std::size_t>(n));
  For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        std::int64_t index[3];
        for (int axis = 0; axis < 3; ++axis)
        {
          const int cell =
            static_cast<int>((xyz[3 * i + axis] - grid.Origin[axis]) * grid.InverseSpacing[axis]);
          index[axis] = std::min(std::max(cell, 0), grid.Divisions[axis] - 1);
        }
        bucket[i] = static_cast<std::uint32_t>(index[0] + index[1] * row + index[2] * slab);
      }
    });
  // A counting sort: the points of a bucket in increasing id, so the sorted index of a point is a
  // function of the data only, for any thread count, and a walk visits the points within a ball
  // in increasing sorted index. Threaded by ranges of buckets, each task reading every point's
  // bucket and taking those in its range (on one thread the sort was a third of the grid's
  // time, and the grid is built 240 times in a consolidation's repulsion). Offsets[b] first
  // counts bucket b, then (a running sum) ends it; the points, taken from the last id down,
  // count it back to its start.
  const std::int64_t buckets = slab * grid.Divisions[2];
  grid.Offsets.assign(static_cast<std::size_t>(buckets) + 1, 0);
  grid.Ids.resize(static_cast<std::size_t>(n));
  grid.Coordinates.resize(3 * static_cast<std::size_t>(n));
  const int ranges = n < 4096 ? 1 : std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  const auto low = [&](int r) { return static_cast<std::uint32_t>(buckets * r / ranges); };
  std::vector<std::uint32_t> totals(static_cast<std::size_t>(ranges) + 1, 0);
  For(0, ranges, 1,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType r = begin; r < end; ++r)
      {
        const std::uint32_t first = low(static_cast<int>(r));
        const std::uint32_t last = low(static_cast<int>(r) + 1);
        for (vtkIdType i = 0; i < n; ++i)
        {
          // Only the range's own counters are touched: another task writes the others.
          if (bucket[i] >= first && bucket[i] < last)
          {
            ++grid.Offsets[bucket[i]];
          }
        }
        std::partial_sum(
          grid.Offsets.begin() + first, grid.Offsets.begin() + last, grid.Offsets.begin() + first);
        totals[r + 1] = first < last ? grid.Offsets[last - 1] : 0;
      }
    });
  std::partial_sum(totals.begin(), totals.end(), totals.begin());
  For(0, ranges, 1,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType r = begin; r < end; ++r)
      {
        const std::uint32_t first = low(static_cast<int>(r));
        const std::uint32_t last = low(static_cast<int>(r) + 1);
        for (std::uint32_t b = first; b < last; ++b)
        {
          grid.Offsets[b] += totals[r];
        }
        for (vtkIdType i = n - 1; i >= 0; --i)
        {
          if (bucket[i] >= first && bucket[i] < last)
          {
            const std::uint32_t s = --grid.Offsets[bucket[i]];
            grid.Ids[s] = i;
            std::copy_n(&xyz[3 * i], 3, &grid.Coordinates[3 * s]);
          }
        }
      }
    });
  grid.Offsets[static_cast<std::size_t>(buckets)] = static_cast<std::uint32_t>(n);
  return grid;
}

bool vtkPointCloudUtilities::IsDesignatedThread()
{
  // The thread that starts a LoopPool loop takes chunks outside any vtkSMPTools scope.
  return !IsPoolWorker && (!vtkSMPTools::IsParallelScope() || vtkSMPTools::GetSingleThread());
}

void vtkPointCloudUtilities::RunLoop(
  vtkIdType first, vtkIdType last, vtkIdType grain, LoopBody body, void* functor)
{
  if (last <= first)
  {
    return;
  }
  const vtkIdType n = last - first;
  const int threads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  // The automatic grain: VTK's (a quarter of the range per thread) for vtkSMPTools; on the kept
  // threads guided chunks of at least 1/64 of the range per thread (bench scan at 2 threads:
  // 2 % faster than VTK's, mostly in the repulsion, whose steps differ in cost).
  const bool automatic = grain <= 0;
  if (automatic)
  {
    grain = std::max<vtkIdType>(1, n / (4 * threads));
  }
  const bool kept = std::strcmp(vtkSMPTools::GetBackend(), "STDThread") == 0;
  if (kept && (threads == 1 || grain >= n || InsideLoop || vtkSMPTools::IsParallelScope()))
  {
    for (vtkIdType from = first; from < last; from += grain)
    {
      body(functor, from, std::min(from + grain, last));
    }
    return;
  }
  if (kept &&
    LoopPool::Get().Run(first, last, automatic ? std::max<vtkIdType>(1, n / (64 * threads)) : grain,
      automatic ? 2 * threads : 0, threads, body, functor))
  {
    return;
  }
  // Other backends, and a loop while another thread's loop holds the pool.
  vtkSMPTools::For(
    first, last, grain, [&](vtkIdType begin, vtkIdType end) { body(functor, begin, end); });
}

void vtkPointCloudUtilities::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
