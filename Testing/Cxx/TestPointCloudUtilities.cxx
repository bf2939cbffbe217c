// vtkPointCloudUtilities::BucketPoints: its grid is the one vtkStaticPointLocator builds with the
// same fixed divisions (the bucket walks of Kernels/BucketedPoints.h and the sums' order rest on
// it), on point sets whose bounds are flat, degenerate or far from the origin; the ids are
// sorted within a bucket, the coordinates follow them, and the grid is coarsened beyond 4
// buckets a point. vtkPointCloudUtilities::For: every index once at any thread count and grain,
// really on several threads, nested loops inline, one designated thread, the caller's exception
// passed on after the workers, loops from two threads at once, the Sequential backend, and a
// child process made by fork().
#include "vtkPointCloudUtilities.h"

#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"

#include "Kernels/BucketedPoints.h"
#include "Kernels/Random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace
{

// `n` points uniform in the box [low, high] (a flat axis where low = high), seed `seed`.
std::vector<double> Box(int n, const double low[3], const double high[3], std::uint64_t seed)
{
  std::vector<double> xyz;
  for (int i = 0; i < n; ++i)
  {
    pcc::CounterRandom random(seed, 0, static_cast<std::uint64_t>(i));
    for (int axis = 0; axis < 3; ++axis)
    {
      xyz.push_back(random.Uniform(low[axis], high[axis]));
    }
  }
  return xyz;
}

// Every bucket of `grid` holds, in increasing order, the ids that a vtkStaticPointLocator with
// the grid's divisions puts there, and the grid's origin and spacing are the locator's.
void ExpectLocatorBuckets(const pcc::BucketedPoints& grid, std::vector<double> xyz)
{
  const std::int64_t n = static_cast<std::int64_t>(xyz.size() / 3);
  ASSERT_EQ(grid.Ids.size(), static_cast<std::size_t>(n));
  ASSERT_EQ(grid.Coordinates.size(), xyz.size());
  vtkSmartPointer<vtkPolyData> set = vtkPointCloudUtilities::WrapCoordinates(xyz);
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(set);
  locator->AutomaticOff();
  locator->SetDivisions(grid.Divisions[0], grid.Divisions[1], grid.Divisions[2]);
  locator->BuildLocator();
  int divisions[3];
  locator->GetDivisions(divisions);
  double spacing[3];
  locator->GetSpacing(spacing);
  const double* bounds = locator->GetBounds();
  for (int axis = 0; axis < 3; ++axis)
  {
    ASSERT_EQ(divisions[axis], grid.Divisions[axis]) << "axis " << axis;
    EXPECT_EQ(grid.Origin[axis], bounds[2 * axis]) << "axis " << axis;
    EXPECT_EQ(grid.InverseSpacing[axis], 1.0 / spacing[axis]) << "axis " << axis;
  }
  const std::int64_t buckets =
    static_cast<std::int64_t>(divisions[0]) * divisions[1] * divisions[2];
  ASSERT_EQ(grid.Offsets.size(), static_cast<std::size_t>(buckets) + 1);
  EXPECT_EQ(grid.Offsets.front(), 0);
  EXPECT_EQ(grid.Offsets.back(), n);
  vtkNew<vtkIdList> ids;
  int mismatched = 0;
  for (std::int64_t b = 0; b < buckets; ++b)
  {
    locator->GetBucketIds(b, ids);
    std::vector<std::int64_t> expected(
      ids->GetPointer(0), ids->GetPointer(0) + ids->GetNumberOfIds());
    std::sort(expected.begin(), expected.end());
    const std::vector<std::int64_t> got(
      grid.Ids.begin() + grid.Offsets[b], grid.Ids.begin() + grid.Offsets[b + 1]);
    mismatched += got != expected;
  }
  EXPECT_EQ(mismatched, 0) << "of " << buckets << " buckets";
  for (std::int64_t s = 0; s < n; ++s)
  {
    const std::int64_t i = grid.Ids[s];
    ASSERT_TRUE(std::equal(&xyz[3 * i], &xyz[3 * i] + 3, &grid.Coordinates[3 * s])) << s;
  }
}

} // namespace

TEST(PointCloudUtilities, BucketPointsHasTheLocatorsBuckets)
{
  const double low[3] = { -1.0, 2.0, 0.5 };
  const double high[3] = { 3.0, 2.5, 4.0 };
  const std::vector<double> xyz = Box(5000, low, high, 11);
  const pcc::BucketedPoints grid = vtkPointCloudUtilities::BucketPoints(xyz, 0.1);
  // 40 x 5 x 35 buckets of 0.1: within the cap of 4 per point.
  EXPECT_EQ(grid.Divisions[0], 40);
  EXPECT_EQ(grid.Divisions[1], 5);
  EXPECT_EQ(grid.Divisions[2], 35);
  ExpectLocatorBuckets(grid, xyz);
}

TEST(PointCloudUtilities, BucketPointsIsTheSameAtAnyThreadCount)
{
  // 60k points, every tenth repeated at the end (so buckets hold ids far apart), sorted by
  // ranges of buckets on 1-7 threads.
  const double low[3] = { 0.0, 0.0, 0.0 };
  const double high[3] = { 1.0, 1.0, 0.2 };
  std::vector<double> xyz = Box(60000, low, high, 5);
  for (std::size_t i = 0; i < 60000; i += 10)
  {
    xyz.insert(xyz.end(), xyz.begin() + 3 * i, xyz.begin() + 3 * i + 3);
  }
  for (int threads : { 1, 2, 3, 7 })
  {
    SCOPED_TRACE("threads " + std::to_string(threads));
    vtkSMPTools::Initialize(threads);
    ExpectLocatorBuckets(vtkPointCloudUtilities::BucketPoints(xyz, 0.01), xyz);
  }
  vtkPointCloudUtilities::ConfigureThreads(0);
}

TEST(PointCloudUtilities, BucketPointsOnFlatAndDegenerateSets)
{
  // A plane z = 1 (the locator inflates the flat axis), a line, one point repeated, and survey
  // coordinates near 1e6 with duplicates.
  const double planeLow[3] = { 0.0, 0.0, 1.0 };
  const double planeHigh[3] = { 1.0, 2.0, 1.0 };
  const double lineLow[3] = { 0.0, 5.0, 5.0 };
  const double lineHigh[3] = { 10.0, 5.0, 5.0 };
  const double farLow[3] = { 1e6, 2e6, 10.0 };
  const double farHigh[3] = { 1e6 + 50.0, 2e6 + 30.0, 12.0 };
  std::vector<double> far = Box(3000, farLow, farHigh, 13);
  far.insert(far.end(), far.begin(), far.begin() + 300);
  const std::vector<std::pair<std::string, std::vector<double>>> sets = {
    { "plane", Box(2000, planeLow, planeHigh, 5) },
    { "line", Box(500, lineLow, lineHigh, 7) },
    { "one point", std::vector<double>(30, 0.25) },
    { "far, duplicates", far },
  };
  for (const auto& set : sets)
  {
    SCOPED_TRACE(set.first);
    for (double size : { 0.0, 0.05, 0.5 })
    {
      SCOPED_TRACE(size);
      ExpectLocatorBuckets(vtkPointCloudUtilities::BucketPoints(set.second, size), set.second);
    }
  }
}

// A flat axis far from the origin: the inflation of the bounds is lost to rounding at 5e99, so
// the axis gets one bucket (InverseSpacing 0) instead of a zero spacing and NaN bucket indices.
TEST(PointCloudUtilities, BucketPointsOnAFlatAxisFarFromTheOrigin)
{
  const std::vector<double> xyz = { 5e99, 0.0, 0.0, 5e99, 1.0, 0.0, 5e99, 0.0, 1.0, 5e99, 1.0,
    1.0 };
  const pcc::BucketedPoints grid = vtkPointCloudUtilities::BucketPoints(xyz, 0.5);
  EXPECT_EQ(grid.Divisions[0], 1);
  EXPECT_EQ(grid.InverseSpacing[0], 0.0);
  std::size_t found = 0;
  grid.Near(xyz.data(), 1.5)([&](std::int64_t, const double*) { ++found; });
  EXPECT_EQ(found, 4u);
}

TEST(PointCloudUtilities, BucketPointsCoarsensBeyondFourBucketsAPoint)
{
  const double low[3] = { 0.0, 0.0, 0.0 };
  const double high[3] = { 10.0, 10.0, 10.0 };
  const std::vector<double> xyz = Box(2000, low, high, 17);
  // 0.01 asks for 1e9 buckets; at most 4 x 2000 are made, evenly on every axis.
  const pcc::BucketedPoints grid = vtkPointCloudUtilities::BucketPoints(xyz, 0.01);
  const std::int64_t buckets =
    static_cast<std::int64_t>(grid.Divisions[0]) * grid.Divisions[1] * grid.Divisions[2];
  EXPECT_LE(buckets, 8000);
  EXPECT_GE(buckets, 4000);
  // The box's extents differ a little by axis (random points), so the divisions by one at most.
  for (int axis = 0; axis < 3; ++axis)
  {
    EXPECT_NEAR(grid.Divisions[axis], 20, 1) << "axis " << axis;
  }
  ExpectLocatorBuckets(grid, xyz);
}

TEST(PointCloudUtilities, BucketPointsOfNoPointsIsOneEmptyBucket)
{
  const pcc::BucketedPoints grid = vtkPointCloudUtilities::BucketPoints({}, 0.1);
  EXPECT_EQ(grid.Offsets, (std::vector<std::uint32_t>{ 0, 0 }));
  EXPECT_TRUE(grid.Ids.empty());
  std::int64_t visited = 0;
  const double x[3] = { 0.0, 0.0, 0.0 };
  grid.Near(x, 1.0)([&](std::int64_t, const double*) { ++visited; });
  EXPECT_EQ(visited, 0);
}

// A square lattice of spacing 0.5: every interior point has 4 neighbours at 0.5, 4 at 0.5 sqrt(2)
// and 4 at 1, so the 5th / 9th / 13th nearest (the point itself first) lie at those distances,
// and 1.25 x their median over the sample is the radius (the sample's border points, about 4 %,
// have fewer close neighbours but cannot move a median). All points on one spot: the fallback.
TEST(PointCloudUtilities, KNearestStartingRadiusOnALattice)
{
  std::vector<double> lattice;
  for (int i = 0; i < 100; ++i)
  {
    for (int j = 0; j < 100; ++j)
    {
      lattice.insert(lattice.end(), { 0.5 * i, 0.5 * j, 0.0 });
    }
  }
  EXPECT_DOUBLE_EQ(vtkPointCloudUtilities::KNearestStartingRadius(lattice, 4, 70.0), 1.25 * 0.5);
  EXPECT_DOUBLE_EQ(
    vtkPointCloudUtilities::KNearestStartingRadius(lattice, 8, 70.0), 1.25 * 0.5 * std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(vtkPointCloudUtilities::KNearestStartingRadius(lattice, 12, 70.0), 1.25);
  const std::vector<double> spot(3 * 50, 2.0);
  EXPECT_DOUBLE_EQ(vtkPointCloudUtilities::KNearestStartingRadius(spot, 4, 70.0), 0.07);
}

TEST(PointCloudUtilities, CountNeighborsOnALattice)
{
  // A 10 x 10 x 10 lattice of spacing 1: within 1.5 an inner point has itself, 6 face and 12 edge
  // neighbours (sqrt 2 = 1.41; the corners' sqrt 3 = 1.73 is out), a corner of the cube 1 + 3 + 3.
  std::vector<double> lattice;
  for (int k = 0; k < 10; ++k)
  {
    for (int j = 0; j < 10; ++j)
    {
      for (int i = 0; i < 10; ++i)
      {
        lattice.insert(lattice.end(), { 1.0 * i, 1.0 * j, 1.0 * k });
      }
    }
  }
  const std::vector<int> counts = vtkPointCloudUtilities::CountNeighbors(lattice, 1.5);
  ASSERT_EQ(counts.size(), 1000u);
  EXPECT_EQ(counts[0], 7);
  EXPECT_EQ(counts[5 + 10 * 5 + 100 * 5], 19);
  EXPECT_EQ(counts[999], 7);
  // Capped: no count above the cap, the small ones exact.
  const std::vector<int> capped = vtkPointCloudUtilities::CountNeighbors(lattice, 1.5, 10);
  EXPECT_EQ(capped[0], 7);
  EXPECT_EQ(capped[5 + 10 * 5 + 100 * 5], 10);
  // A radius of 0 counts the point itself only.
  EXPECT_EQ(vtkPointCloudUtilities::CountNeighbors(lattice, 0.0)[555], 1);
}

namespace
{
// How often each index of [first, last) was visited by vtkPointCloudUtilities::For, with the
// longest chunk and the threads that ran chunks; `pause` makes each chunk take that long, so
// that the workers get some of them.
struct Visits
{
  std::vector<std::atomic<int>> Count;
  std::atomic<vtkIdType> LongestChunk{ 0 };
  std::mutex Mutex;
  std::set<std::thread::id> Threads;

  Visits(vtkIdType first, vtkIdType last, vtkIdType grain,
    std::chrono::microseconds pause = std::chrono::microseconds(0))
    : Count(static_cast<std::size_t>(last - first))
  {
    vtkPointCloudUtilities::For(first, last, grain,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          ++this->Count[static_cast<std::size_t>(i - first)];
        }
        vtkIdType longest = this->LongestChunk.load();
        while (
          end - begin > longest && !this->LongestChunk.compare_exchange_weak(longest, end - begin))
        {
        }
        std::this_thread::sleep_for(pause);
        std::lock_guard<std::mutex> lock(this->Mutex);
        this->Threads.insert(std::this_thread::get_id());
      });
  }

  bool EachOnce() const
  {
    return std::all_of(
      this->Count.begin(), this->Count.end(), [](const std::atomic<int>& c) { return c == 1; });
  }
};
} // namespace

TEST(PointCloudUtilities, ForVisitsEveryIndexOnceOnSeveralThreads)
{
  for (int threads : { 1, 2, 3, 7 })
  {
    vtkSMPTools::Initialize(threads);
    for (vtkIdType grain : { 0, 1, 7, 5000 })
    {
      SCOPED_TRACE("threads " + std::to_string(threads) + ", grain " + std::to_string(grain));
      const Visits visits(-3, 997, grain);
      EXPECT_TRUE(visits.EachOnce());
      if (grain > 0)
      {
        EXPECT_LE(visits.LongestChunk, grain);
      }
      EXPECT_TRUE(Visits(5, 6, grain).EachOnce());
      EXPECT_TRUE(Visits(4, 4, grain).EachOnce());
    }
    // 40 chunks of 2 ms: every thread takes some.
    const Visits slow(0, 40, 1, std::chrono::microseconds(2000));
    EXPECT_TRUE(slow.EachOnce());
    // vtkSMPTools caps the count at the hardware's threads.
    EXPECT_EQ(slow.Threads.size(),
      static_cast<std::size_t>(std::min(threads, vtkSMPTools::GetEstimatedNumberOfThreads())));
  }
  vtkPointCloudUtilities::ConfigureThreads(0);
}

TEST(PointCloudUtilities, ForNestedRunsInlineAndOneThreadIsDesignated)
{
  vtkSMPTools::Initialize(2);
  EXPECT_TRUE(vtkPointCloudUtilities::IsDesignatedThread());
  std::mutex mutex;
  std::set<std::thread::id> designated;
  std::set<std::thread::id> others;
  std::vector<std::atomic<int>> count(100 * 50);
  std::atomic<bool> inline_{ true };
  vtkPointCloudUtilities::For(0, 100, 1,
    [&](vtkIdType begin, vtkIdType end)
    {
      const std::thread::id self = std::this_thread::get_id();
      {
        std::lock_guard<std::mutex> lock(mutex);
        (vtkPointCloudUtilities::IsDesignatedThread() ? designated : others).insert(self);
      }
      for (vtkIdType i = begin; i < end; ++i)
      {
        vtkPointCloudUtilities::For(0, 50,
          [&](vtkIdType b, vtkIdType e)
          {
            inline_ = inline_ && std::this_thread::get_id() == self;
            for (vtkIdType j = b; j < e; ++j)
            {
              ++count[static_cast<std::size_t>(i * 50 + j)];
            }
          });
      }
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    });
  EXPECT_TRUE(inline_);
  EXPECT_TRUE(
    std::all_of(count.begin(), count.end(), [](const std::atomic<int>& c) { return c == 1; }));
  // The calling thread is the designated one, and only it.
  EXPECT_EQ(designated, std::set<std::thread::id>{ std::this_thread::get_id() });
  EXPECT_EQ(
    others.size(), static_cast<std::size_t>(vtkSMPTools::GetEstimatedNumberOfThreads() - 1));
  EXPECT_EQ(others.count(std::this_thread::get_id()), 0u);
  vtkPointCloudUtilities::ConfigureThreads(0);
}

TEST(PointCloudUtilities, ForPassesOnTheCallersExceptionOnceTheWorkersAreDone)
{
  vtkSMPTools::Initialize(2);
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<int> running{ 0 };
  std::atomic<int> runningAtCatch{ -1 };
  try
  {
    vtkPointCloudUtilities::For(0, 200, 1,
      [&](vtkIdType, vtkIdType)
      {
        if (std::this_thread::get_id() == caller)
        {
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
          throw std::runtime_error("caller's chunk");
        }
        ++running;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        --running;
      });
    ADD_FAILURE() << "no exception";
  }
  catch (const std::runtime_error&)
  {
    runningAtCatch = running.load();
  }
  EXPECT_EQ(runningAtCatch, 0);
  // The pool still runs loops.
  EXPECT_TRUE(Visits(0, 1000, 0).EachOnce());
  vtkPointCloudUtilities::ConfigureThreads(0);
}

TEST(PointCloudUtilities, ForFromTwoThreadsAtOnce)
{
  vtkSMPTools::Initialize(2);
  std::atomic<int> good{ 0 };
  const auto loops = [&]
  {
    for (int k = 0; k < 200; ++k)
    {
      good += Visits(0, 1000 + k, 0).EachOnce();
    }
  };
  std::thread a(loops);
  std::thread b(loops);
  a.join();
  b.join();
  EXPECT_EQ(good, 400);
  vtkPointCloudUtilities::ConfigureThreads(0);
}

TEST(PointCloudUtilities, ForOnTheSequentialBackend)
{
  const std::string backend = vtkSMPTools::GetBackend();
  vtkSMPTools::SetBackend("Sequential");
  const Visits visits(0, 1000, 10);
  EXPECT_TRUE(visits.EachOnce());
  EXPECT_EQ(visits.Threads, std::set<std::thread::id>{ std::this_thread::get_id() });
  vtkSMPTools::SetBackend(backend.c_str());
}

TEST(PointCloudUtilities, ForInAChildMadeByFork)
{
  // The parent's kept threads do not exist in a child: its loops must not wait for them.
  vtkSMPTools::Initialize(2);
  ASSERT_TRUE(Visits(0, 1000, 0).EachOnce());
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0)
  {
    const Visits visits(0, 40, 1, std::chrono::microseconds(1000));
    _exit(visits.EachOnce() && visits.Threads.size() == 2 ? 0 : 1);
  }
  int status = -1;
  pid_t done = 0;
  for (int wait = 0; wait < 1000 && done == 0; ++wait)
  {
    done = waitpid(child, &status, WNOHANG);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (done == 0)
  {
    kill(child, SIGKILL);
    waitpid(child, &status, 0);
    FAIL() << "the child's loop hung";
  }
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  vtkPointCloudUtilities::ConfigureThreads(0);
}
