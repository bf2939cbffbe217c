// The curved PN triangle of Vlachos, Peters, Boyd & Mitchell ("Curved PN Triangles", I3D 2001):
// from three points and their unit normals, a cubic Bezier patch for the position and an
// independent quadratic patch for the normal. The up-sampling of the paper's Section IV-D inserts
// a new point at the centre of the PN triangle of a centre and two of its one-ring neighbours,
// with the interpolated normal. Header-only, no VTK.
//
// Barycentric coordinates (b1, b2, b3), b1 + b2 + b3 = 1, weight the corners P1, P2, P3.
// - Position: the cubic Bezier triangle with control points
//     b300 = P1, b030 = P2, b003 = P3,
//     b_ij (the edge point next to Pi on the edge to Pj) = (2 Pi + Pj - w_ij Ni) / 3,
//       w_ij = (Pj - Pi) . Ni  (the point at 1/3 of the edge, projected onto Pi's tangent plane),
//     b111 = E + (E - V) / 2, E = the mean of the six edge points, V = (P1 + P2 + P3) / 3.
// - Normal: n = N1 b1^2 + N2 b2^2 + N3 b3^2 + 2 (n12 b1 b2 + n23 b2 b3 + n31 b3 b1), normalised,
//     n_ij = normalise(Ni + Nj - v_ij (Pj - Pi)), v_ij = 2 (Pj - Pi) . (Ni + Nj) / |Pj - Pi|^2
//   (the average normal reflected across the plane perpendicular to the edge).
//   Vlachos et al. print the mixed terms with weight 1 (and most implementations copy that); we
//   use the quadratic Bernstein weight 2. On a sphere, weight 1 is wrong at first order away from
//   the centre and the edge midpoints (measured: 0.03-0.05 x edge/radius radians at (0.2, 0.3,
//   0.5) and (0.8, 0.1, 0.1)), weight 2 only at third order (1e-4 x edge/radius at 0.1). At the
//   centre, the one point the up-sampling uses, both are within 3e-5 x edge/radius radians of
//   the sphere's normal at edge/radius 0.1.
// A flat triangle (all normals perpendicular to its plane) is the flat triangle itself, exactly
// parametrised: every w_ij is 0, so each edge point is at 1/3 of its edge and b111 = V.
// At the centre (1/3, 1/3, 1/3) the cubic reduces to E = V + (1/6) sum_i ((Pi - V) . Ni) Ni,
// which is what Centre() evaluates.
#ifndef pcc_PNTriangle_h
#define pcc_PNTriangle_h

#include <Eigen/Core>

namespace pcc
{

class PNTriangle
{
public:
  /// The patch of the corners p1, p2, p3 with unit normals n1, n2, n3 (not checked).
  PNTriangle(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& p3,
    const Eigen::Vector3d& n1, const Eigen::Vector3d& n2, const Eigen::Vector3d& n3)
    : P{ p1, p2, p3 }
    , N{ n1, n2, n3 }
  {
    for (int i = 0; i < 3; ++i)
    {
      const int j = (i + 1) % 3;
      this->EdgePoint[i][0] = EdgeControlPoint(i, j);
      this->EdgePoint[i][1] = EdgeControlPoint(j, i);
      this->EdgeNormal[i] = MidEdgeNormal(i, j);
    }
    const Eigen::Vector3d e = this->EdgePointMean();
    const Eigen::Vector3d v = (p1 + p2 + p3) / 3.0;
    this->B111 = e + 0.5 * (e - v);
  }

  /// The point of the cubic patch at barycentric coordinates (b1, b2, b3).
  Eigen::Vector3d Position(double b1, double b2, double b3) const
  {
    const double b[3] = { b1, b2, b3 };
    Eigen::Vector3d x = 6.0 * b1 * b2 * b3 * this->B111;
    for (int i = 0; i < 3; ++i)
    {
      const int j = (i + 1) % 3;
      x += b[i] * b[i] * b[i] * this->P[i];
      x += 3.0 * b[i] * b[i] * b[j] * this->EdgePoint[i][0];
      x += 3.0 * b[j] * b[j] * b[i] * this->EdgePoint[i][1];
    }
    return x;
  }

  /**
   * The normal of the quadratic normal patch at (b1, b2, b3), normalised. Returns false (and
   * leaves `normal` unchanged) when the blend vanishes, which needs corner normals that cancel,
   * e.g. two opposite ones.
   */
  bool Normal(double b1, double b2, double b3, Eigen::Vector3d& normal) const
  {
    const double b[3] = { b1, b2, b3 };
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i)
    {
      const int j = (i + 1) % 3;
      n += b[i] * b[i] * this->N[i] + 2.0 * b[i] * b[j] * this->EdgeNormal[i];
    }
    const double length = n.norm();
    if (!(length > 0.0))
    {
      return false;
    }
    normal = n / length;
    return true;
  }

  /// The centre Position(1/3, 1/3, 1/3), in the reduced form E (see the file comment).
  Eigen::Vector3d Centre() const { return this->EdgePointMean(); }

  /// The control point b111.
  const Eigen::Vector3d& GetCentreControlPoint() const { return this->B111; }

private:
  // b_ij = (2 Pi + Pj - ((Pj - Pi) . Ni) Ni) / 3.
  Eigen::Vector3d EdgeControlPoint(int i, int j) const
  {
    const double w = (this->P[j] - this->P[i]).dot(this->N[i]);
    return (2.0 * this->P[i] + this->P[j] - w * this->N[i]) / 3.0;
  }

  // n_ij; coincident corners give v_ij = 0, and a vanishing vector is kept as zero so that it
  // adds nothing to the blend.
  Eigen::Vector3d MidEdgeNormal(int i, int j) const
  {
    const Eigen::Vector3d edge = this->P[j] - this->P[i];
    const double length2 = edge.squaredNorm();
    const Eigen::Vector3d sum = this->N[i] + this->N[j];
    const double v = length2 > 0.0 ? 2.0 * edge.dot(sum) / length2 : 0.0;
    const Eigen::Vector3d h = sum - v * edge;
    const double length = h.norm();
    return length > 0.0 ? Eigen::Vector3d(h / length) : Eigen::Vector3d::Zero();
  }

  Eigen::Vector3d EdgePointMean() const
  {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i)
    {
      sum += this->EdgePoint[i][0] + this->EdgePoint[i][1];
    }
    return sum / 6.0;
  }

  Eigen::Vector3d P[3];
  Eigen::Vector3d N[3];
  // EdgePoint[i] = { b_ij, b_ji } for the edge from corner i to corner j = i + 1 (mod 3).
  Eigen::Vector3d EdgePoint[3][2];
  // EdgeNormal[i] = n_ij for the same edge.
  Eigen::Vector3d EdgeNormal[3];
  Eigen::Vector3d B111;
};

} // namespace pcc

#endif
