// Consistent orientation of unoriented normals over a k-nearest-neighbour graph (Hoppe et al.
// 1992): a minimum spanning tree of the graph, grown by Prim's algorithm, carries the sign of a
// root normal along its edges; each connected component is then turned outward. No VTK.
//
// The edge rule. Hoppe's weight is 1 - |n_i . n_j| and the sign of n_j follows n_i . n_j > 0. That
// rule is right when the edge runs along the surface; it is wrong across a thin part (a plate, two
// sheets close together), where n_i and n_j are parallel as lines but point in opposite
// directions, and Hoppe's weight is lowest exactly there. The Reflected rule (the default)
// compares n_j with the mirror image of n_i in the plane half-way between the two points,
// m = n_i - 2 (n_i . e) e with e the unit edge: for two points of a circle (or a sphere) m is
// exactly n_j, for an edge along a flat surface m = n_i (Hoppe's rule), and for an edge straight
// across a thin part m = -n_i, which is the true relation there whichever side is solid (a plate
// or the gap between two legs: the surface normals on the two ends of a segment that crosses the
// surface only there point one along and one against it). The weight is 1 - c_i c_j |m . n_j|,
// with c the confidence of each normal (PCA flatness; 1 when none is given), and the sign follows
// m . n_j > 0. Edges at about 45 degrees to the normals, where neither reading holds, get a
// weight near 1 and the tree avoids them. The points given should be free of noise along the
// normal (e.g. each projected onto its local plane): a noisy depth difference between two close
// points would tilt e.
//
// The outward sign of a component. By the divergence theorem the integral over a closed surface
// of n . (p - c) is 3 x the enclosed volume for ANY point c, so the sum over a component of
// n_i . (p_i - c) is positive when its normals point outward. c is the centroid of all the points
// given: for an open piece of one object (a front scan, one sheet of a plate whose rim was not
// scanned) the object's centre is the best guess of where "inside" is. When that sum is below
// OpenComponentTolerance x sum |p_i - c| (an open, nearly flat piece through c, like a single
// plane), the component faces the positive direction of the dominant axis of the sum of its
// normals instead (a plane z = 0 gets +z).
//
// Cost: O(N k log N) time, O(N k) memory (the graph and its transpose, 32-bit ids). Everything is
// sequential in a fixed order, so the result depends only on the input.
#ifndef pcc_NormalOrientation_h
#define pcc_NormalOrientation_h

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace pcc
{

/// A k-nearest-neighbour graph in fixed rows: the neighbours of point i are
/// Ids[i K] ... Ids[i K + K - 1], nearest first; unused slots hold NoNeighbor. Directed (j in the
/// row of i need not mean i in the row of j); the orientation uses both directions.
struct NeighborGraph
{
  static constexpr std::uint32_t NoNeighbor = 0xffffffffu;
  /// Largest number of points a graph can index.
  static constexpr std::size_t MaximumNumberOfPoints = NoNeighbor;

  std::size_t NumberOfPoints = 0;
  int K = 0;
  std::vector<std::uint32_t> Ids;
};

/// How a tree edge carries the sign and what it costs (see the file comment).
enum class OrientationRule
{
  Reflected, ///< mirror n_i in the bisecting plane of the edge (default)
  Hoppe      ///< n_i itself: Hoppe's original rule
};

/// Below this, sum n . (p - c) / sum |p - c| counts as zero: the component is open and flat.
constexpr double OpenComponentTolerance = 1e-3;

/// What OrientNormals() did.
struct OrientationSummary
{
  std::size_t NumberOfComponents = 0;
  /// Components whose outward sign came from the dominant-axis rule (open and flat).
  std::size_t NumberOfOpenComponents = 0;
  /// False when the progress callback asked to stop; the normals are then partly oriented.
  bool Completed = true;
};

/**
 * Orient `normals` (unit xyz triples, flipped in place) consistently over `graph`. `points` are
 * the xyz triples the edges are measured on. Points with valid[i] == 0 (no normal) are left out of
 * the graph and untouched; `valid` may be nullptr (all valid). `progress` (may be empty) is called
 * with the fraction done every so often and stops the work when it returns false. `confidence`
 * (may be nullptr: all 1) in [0, 1] per point scales the agreement of an edge: its weight is
 * 1 - c_i c_j |agreement|.
 */
OrientationSummary OrientNormals(const double* points, double* normals, const unsigned char* valid,
  const NeighborGraph& graph, OrientationRule rule = OrientationRule::Reflected,
  const std::function<bool(double)>& progress = {}, const float* confidence = nullptr);

/**
 * The tree-edge relation between an oriented normal `ni` at `pi` and a normal `nj` at `pj`: the
 * dot product of nj with the normal that `rule` transports from i to j (its sign says whether nj
 * is consistent, 1 - |value| is the edge weight). Symmetric in i and j.
 */
double EdgeAgreement(const double pi[3], const double ni[3], const double pj[3], const double nj[3],
  OrientationRule rule);

} // namespace pcc

#endif
