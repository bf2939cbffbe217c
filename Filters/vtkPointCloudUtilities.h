/**
 * @class   vtkPointCloudUtilities
 * @brief   small helpers shared by the point-cloud filters, readers and front ends
 *
 * Static functions only: the vertex cells every point-cloud output carries (ParaView renders
 * nothing for a vtkPolyData without cells), the bounding-box diagonal that relative lengths are
 * measured against, the checks every filter runs on a mesh before it touches its cells or
 * coordinates, and the switch to a threaded SMP backend (ParaView's VTK defaults to the
 * Sequential backend, which runs every vtkSMPTools loop on one thread).
 */
#ifndef vtkPointCloudUtilities_h
#define vtkPointCloudUtilities_h

#include "PointCloudConsolidationModule.h" // For export macro
#include "vtkObject.h"

#include "vtkSmartPointer.h" // For the wrapped coordinates

#include <limits>      // For CountNeighbors' default cap
#include <string>      // For std::string
#include <type_traits> // For For's functor checks
#include <utility>     // For std::pair
#include <vector>      // For coordinate arrays

class vtkDataArray;
class vtkDataSet;
class vtkIdList;
class vtkPointSet;
class vtkStaticPointLocator;
class vtkPoints;
class vtkPolyData;
#ifndef __VTK_WRAP__
namespace pcc
{
struct BucketedPoints;
}
#endif

class POINTCLOUDCONSOLIDATION_EXPORT vtkPointCloudUtilities : public vtkObject
{
public:
  static vtkPointCloudUtilities* New();
  vtkTypeMacro(vtkPointCloudUtilities, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Replace the cells of `pd` by one vertex cell per point (ids in order). Lines, polygons and
   * strips are removed.
   */
  static void GenerateVertexCells(vtkPolyData* pd);

  /**
   * Length of the bounding-box diagonal of the points of `ds` (0 for an empty set).
   */
  static double GetBoundingBoxDiagonal(vtkDataSet* ds);

  /**
   * Check every polygon and triangle strip of `pd`: at least 3 point ids, each in
   * [0, number of points). Returns false, with a sentence saying which cell is wrong in
   * `reason`, at the first bad cell. Run it before vtkTriangleFilter or any other code reads the
   * cells: those index the points without checking and crash on a bad id.
   */
  static bool CheckCellIds(vtkPolyData* pd, std::string& reason);

  /**
   * Largest magnitude of a coordinate that the filters accept (1e100): beyond it, squared
   * distances and cross products overflow or lose all precision (VTK's own cell code aborts the
   * process on such triangles).
   */
  static constexpr double MaximumCoordinate = 1e100;

  /// The most points a filter takes: the bucket grids (BucketPoints) index them in 32 bits.
  static constexpr vtkIdType MaximumNumberOfPoints = 4294967295;

  /**
   * Check the coordinates of `points` (nullptr counts as no points): at most
   * MaximumNumberOfPoints of them, every one finite and at most MaximumCoordinate in magnitude,
   * which also keeps the bounding-box diagonal finite (at most 2 sqrt(3) MaximumCoordinate).
   * Returns false with the reason in `reason` otherwise.
   */
  static bool CheckCoordinates(vtkPoints* points, std::string& reason);

  /**
   * For the points [begin, end) of `points`, the distance to the nearest OTHER point of the same
   * set, written to distances[begin, end). `locator` is built on `points` (at least 2 of them);
   * `scratch` is the caller's (thread-local) id list. A coincident duplicate counts, at
   * distance 0. A range function, so callers can run it in their own threaded loops.
   */
  static void ComputeNearestOtherDistances(vtkPointSet* points, vtkStaticPointLocator* locator,
    vtkIdList* scratch, vtkIdType begin, vtkIdType end, double* distances);

#ifndef __VTK_WRAP__
  /**
   * A vtkStaticPointLocator built on `set`, which never rebuilds: `set` must not change while the
   * locator is used. Why: in VTK 9.2 every query (FindClosestPoint, FindPointsWithinRadius, ...)
   * and per-bucket accessor first calls BuildLocator(), whose up-to-date check asks the data set
   * for its modification time, a walk of all its arrays; in a consolidation's millions of queries
   * that check alone was 5 % of the time. Not wrapped: a Python caller uses the stock locator.
   */
  static vtkSmartPointer<vtkStaticPointLocator> NewLocator(vtkDataSet* set);

  ///@{
  /**
   * The filters' shared glue between VTK data and the kernels' plain arrays:
   * GetCoordinates copies the points as xyz triples in double (threaded); CopyAsDouble copies
   * them into new double vtkPoints (threaded: vtkPoints::DeepCopy of float points into double
   * ones converts one value at a time on one thread, 50 ms for a 200k-point scan); WrapCoordinates
   * makes a point set over `xyz` (shared, not copied: keep `xyz` alive and unchanged while it is
   * used) for a locator; GetFlags reads the nonzero entries of a one-component array as 0/1
   * (`missing` for every point when there is no array).
   */
  static std::vector<double> GetCoordinates(vtkPoints* points);
  static vtkSmartPointer<vtkPoints> CopyAsDouble(vtkPoints* points);
  static vtkSmartPointer<vtkPolyData> WrapCoordinates(std::vector<double>& xyz);
  static std::vector<unsigned char> GetFlags(
    vtkDataArray* array, vtkIdType n, unsigned char missing);
  ///@}

  /**
   * The `count` nearest points of `x` among the xyz triples `xyz` (which `locator` is built on),
   * as (squared distance, id) sorted by that pair (ties go to the smaller id, so the set is
   * unique), in `nearest`. vtkStaticPointLocator::FindClosestNPoints is several times slower
   * than a radius query (34.5 us against 3.3 us per query measured on our scans), so a ball of
   * `radius` is tried first, doubled up to 4 times while it holds fewer than `count` points, and
   * FindClosestNPoints only when that fails (or radius is 0). The path taken depends only on x and
   * radius, never on threads. `ids` is the caller's (thread-local) scratch list.
   */
  static void FindNearestPoints(vtkStaticPointLocator* locator, const std::vector<double>& xyz,
    const double* x, int count, double radius, vtkIdList* ids,
    std::vector<std::pair<double, vtkIdType>>& nearest);

  /**
   * A first search radius for FindNearestPoints: 1.25 x the median, over at most 64 of `points`
   * (ids into `xyz`) evenly spread in id order, of the distance to their count-th nearest point.
   * 0 when `points` is empty.
   */
  static double SampleSearchRadius(vtkStaticPointLocator* locator, const std::vector<double>& xyz,
    const std::vector<vtkIdType>& points, int count, vtkIdList* ids);

  /**
   * Lavg: the mean over the points `xyz` (at least 2) of their mean distance to their k nearest
   * other points (the paper's average spacing, k = 20). Threaded, the same for any thread count.
   */
  static double ComputeAverageSpacing(std::vector<double>& xyz, int k);

  /**
   * The points `xyz` (xyz triples) sorted by the buckets of a uniform grid, for the kernels'
   * bucket walks (Kernels/BucketedPoints.h). The grid is the one vtkStaticPointLocator builds
   * with fixed divisions: buckets of about `size` per axis (one on a flat axis or when size <= 0),
   * at most 4 per point (per 1000 points for small sets) and fewer than 2^32 in all (the grid
   * is coarsened evenly beyond), over the points' bounds inflated to a nonzero volume. Ids are
   * sorted within each bucket: the sorted index of a point is a function of the data only, for any
   * thread count, and a walk visits the points within a ball in increasing sorted index. No points:
   * one empty bucket.
   */
  static pcc::BucketedPoints BucketPoints(const std::vector<double>& xyz, double size);

  /**
   * Where k-nearest searches of the points `xyz` (at least k + 1) start
   * (BucketedPoints::Nearest; a grid for them has buckets of this size): 1.25 x the median, over
   * 1000 points evenly spread in id order (all of them if fewer), of the distance to their
   * (k + 1)-th nearest point, the point itself included; `diagonal` / 1000 when that is 0 (the
   * sample sits on duplicates). A pure function of the points. Threaded: the sample's searches
   * walk a grid of about one point per bucket of the bounding box (the k nearest do not depend
   * on the grid); vtkStaticPointLocator's FindClosestNPoints on one thread was half of the
   * normals' time in a consolidation.
   */
  static double KNearestStartingRadius(const std::vector<double>& xyz, int k, double diagonal);

  /**
   * The number of points of `xyz` closer than `radius` to each point, the point itself included,
   * by input id, counted up to `cap` (a walk stops there: a test of "at least cap" need not count
   * a dense neighbourhood). Threaded: a walk of a grid of buckets of radius / 2.
   */
  static std::vector<int> CountNeighbors(
    const std::vector<double>& xyz, double radius, int cap = std::numeric_limits<int>::max());
#endif

  /**
   * Select the STDThread SMP backend (unless VTK_SMP_BACKEND_IN_USE names another one) and use
   * `numberOfThreads` threads (0 = all hardware threads). Returns the number of threads that
   * vtkSMPTools will use.
   */
  static int ConfigureThreads(int numberOfThreads = 0);

  /**
   * True on the one thread of a loop that should call CheckAbort() and report progress (for
   * For's loops the thread that started the loop; for a vtkSMPTools loop VTK's single thread),
   * and true outside any parallel scope. Use it instead of
   * vtkSMPTools::GetSingleThread(), which in VTK 9.2 crashes with the STDThread backend when a
   * loop runs inline on the calling thread (a range no longer than the grain). Ask once per
   * range of a loop, not per element: the answer holds for the whole range, and the lookup was
   * 1 % of a consolidation when asked per particle.
   */
  static bool IsDesignatedThread();

#ifndef __VTK_WRAP__
  /**
   * vtkSMPTools::For(first, last, grain, functor) for the filters' loops: functor(begin, end)
   * over chunks of [first, last) of `grain` indices (0: automatic, chunks that shrink as the
   * range runs out), with vtkSMPTools' backend and thread count. With the STDThread backend the
   * chunks run on threads that are kept from one loop to the next (the calling thread takes
   * chunks too): VTK 9.2's STDThread backend starts and joins new threads in every loop, about
   * 100 us a loop on this project's 2-core VM, and a consolidation of 200k points runs 2,000
   * loops (40 repulsion iterations of 5 loops, every pass). Other backends, one thread, and a
   * loop inside another loop run as vtkSMPTools runs them. Functors with Initialize() or
   * Reduce() are for vtkSMPTools::For itself (their per-thread setup is not done here).
   */
  template<typename Functor>
  static void For(vtkIdType first, vtkIdType last, vtkIdType grain, Functor&& functor)
  {
    using F = typename std::remove_reference<Functor>::type;
    static_assert(!HasInitialize<F>::value, "use vtkSMPTools::For for a functor with Initialize");
    RunLoop(
      first, last, grain,
      [](void* f, vtkIdType begin, vtkIdType end) { (*static_cast<F*>(f))(begin, end); },
      const_cast<void*>(static_cast<const void*>(&functor)));
  }
  template<typename Functor>
  static void For(vtkIdType first, vtkIdType last, Functor&& functor)
  {
    For(first, last, 0, std::forward<Functor>(functor));
  }
#endif

protected:
  vtkPointCloudUtilities() = default;
  ~vtkPointCloudUtilities() override = default;

private:
#ifndef __VTK_WRAP__
  template<typename F, typename = void>
  struct HasInitialize : std::false_type
  {
  };
  template<typename F>
  struct HasInitialize<F, decltype(std::declval<F&>().Initialize(), void())> : std::true_type
  {
  };
  using LoopBody = void (*)(void* functor, vtkIdType begin, vtkIdType end);
  static void RunLoop(
    vtkIdType first, vtkIdType last, vtkIdType grain, LoopBody body, void* functor);
#endif

  vtkPointCloudUtilities(const vtkPointCloudUtilities&) = delete;
  void operator=(const vtkPointCloudUtilities&) = delete;
};

#endif
