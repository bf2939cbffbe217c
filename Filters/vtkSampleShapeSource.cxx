#include "vtkSampleShapeSource.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointCloudUtilities.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkSampleShapeSource);

namespace
{

const char* const ShapeNames[] = { "sphere", "torus", "trefoil", "twolegs", "earedhead", "fin",
  "hand", "feet", "mug", "chair", "terrain", "pieces" };

// A closed curve: point and derivative at parameter t in [0, 2 pi).
using ClosedCurve = std::function<void(double t, double point[3], double derivative[3])>;

/**
 * A tube of constant radius around a closed curve as a periodic quad grid (`along` x `around`
 * vertices, indices wrapped in both directions, so no seam and no duplicate points). The frame
 * is rotation-minimizing (double reflection), then the twist it accumulates over the loop is
 * undone gradually so that the last frame meets the first one.
 */
void BuildTube(const ClosedCurve& curve, double radius, int along, int around, vtkPolyData* output)
{
  std::vector<double> x(3 * along), tangent(3 * along), frame(3 * along);
  for (int i = 0; i < along; ++i)
  {
    curve(2.0 * M_PI * i / along, &x[3 * i], &tangent[3 * i]);
    vtkMath::Normalize(&tangent[3 * i]);
  }
  // First normal: the coordinate axis least aligned with the tangent, made orthogonal to it.
  {
    const double* t0 = &tangent[0];
    int axis = 0;
    for (int c = 1; c < 3; ++c)
    {
      if (std::abs(t0[c]) < std::abs(t0[axis]))
      {
        axis = c;
      }
    }
    double r[3] = { 0.0, 0.0, 0.0 };
    r[axis] = 1.0;
    const double d = vtkMath::Dot(r, t0);
    for (int c = 0; c < 3; ++c)
    {
      frame[c] = r[c] - d * t0[c];
    }
    vtkMath::Normalize(&frame[0]);
  }
  // Double reflection, once around the loop (index `along` is index 0 again).
  double closing[3] = { 0.0, 0.0, 0.0 };
  for (int i = 0; i < along; ++i)
  {
    const int j = (i + 1) % along;
    const double* xi = &x[3 * i];
    const double* xj = &x[3 * j];
    const double* ti = &tangent[3 * i];
    const double* tj = &tangent[3 * j];
    const double* ri = &frame[3 * i];
    const double v1[3] = { xj[0] - xi[0], xj[1] - xi[1], xj[2] - xi[2] };
    const double c1 = vtkMath::Dot(v1, v1);
    double rL[3], tL[3];
    for (int c = 0; c < 3; ++c)
    {
      rL[c] = ri[c] - (2.0 / c1) * vtkMath::Dot(v1, ri) * v1[c];
      tL[c] = ti[c] - (2.0 / c1) * vtkMath::Dot(v1, ti) * v1[c];
    }
    const double v2[3] = { tj[0] - tL[0], tj[1] - tL[1], tj[2] - tL[2] };
    const double c2 = vtkMath::Dot(v2, v2);
    double rj[3];
    for (int c = 0; c < 3; ++c)
    {
      rj[c] = c2 > 0.0 ? rL[c] - (2.0 / c2) * vtkMath::Dot(v2, rL) * v2[c] : rL[c];
    }
    // Remove the rounding drift off the normal plane.
    const double d = vtkMath::Dot(rj, tj);
    for (int c = 0; c < 3; ++c)
    {
      rj[c] -= d * tj[c];
    }
    vtkMath::Normalize(rj);
    if (j == 0)
    {
      std::copy(rj, rj + 3, closing);
    }
    else
    {
      std::copy(rj, rj + 3, &frame[3 * j]);
    }
  }
  // Twist from the first frame to the transported one about the first tangent.
  double rc[3];
  vtkMath::Cross(&frame[0], closing, rc);
  const double twist = std::atan2(vtkMath::Dot(rc, &tangent[0]), vtkMath::Dot(&frame[0], closing));

  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(along) * around);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(static_cast<vtkIdType>(along) * around);
  for (int i = 0; i < along; ++i)
  {
    const double* t = &tangent[3 * i];
    const double* r = &frame[3 * i];
    const double angle = -twist * i / along;
    double tr[3];
    vtkMath::Cross(t, r, tr);
    double n[3], b[3];
    for (int c = 0; c < 3; ++c)
    {
      n[c] = r[c] * std::cos(angle) + tr[c] * std::sin(angle);
    }
    vtkMath::Cross(t, n, b);
    for (int j = 0; j < around; ++j)
    {
      const double theta = 2.0 * M_PI * j / around;
      double dir[3], p[3];
      for (int c = 0; c < 3; ++c)
      {
        dir[c] = std::cos(theta) * n[c] + std::sin(theta) * b[c];
        p[c] = x[3 * i + c] + radius * dir[c];
      }
      const vtkIdType id = static_cast<vtkIdType>(i) * around + j;
      points->SetPoint(id, p);
      normals->SetTuple(id, dir);
    }
  }

  // Quads (i, j) -> (i, j+1) -> (i+1, j+1) -> (i+1, j): the first edge runs around the tube,
  // the second along the curve, so the right-hand normal points away from the curve.
  const vtkIdType numberOfTriangles = 2 * static_cast<vtkIdType>(along) * around;
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(numberOfTriangles + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(3 * numberOfTriangles);
  vtkIdType* conn = connectivity->GetPointer(0);
  for (int i = 0; i < along; ++i)
  {
    const vtkIdType i0 = static_cast<vtkIdType>(i) * around;
    const vtkIdType i1 = static_cast<vtkIdType>((i + 1) % along) * around;
    for (int j = 0; j < around; ++j)
    {
      const vtkIdType j1 = (j + 1) % around;
      const vtkIdType a = i0 + j, b = i0 + j1, c = i1 + j1, d = i1 + j;
      const vtkIdType quad[6] = { a, b, c, a, c, d };
      std::copy(quad, quad + 6, conn);
      conn += 6;
    }
  }
  for (vtkIdType k = 0; k <= numberOfTriangles; ++k)
  {
    offsets->SetValue(k, 3 * k);
  }
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetPointData()->SetNormals(normals);
}

double Capsule(const double p[3], const double a[3], const double b[3], double radius)
{
  const double ba[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double pa[3] = { p[0] - a[0], p[1] - a[1], p[2] - a[2] };
  const double h = std::min(1.0, std::max(0.0, vtkMath::Dot(pa, ba) / vtkMath::Dot(ba, ba)));
  const double d[3] = { pa[0] - h * ba[0], pa[1] - h * ba[1], pa[2] - h * ba[2] };
  return std::sqrt(vtkMath::Dot(d, d)) - radius;
}

// Polynomial smooth minimum: equals min(a, b) where they differ by more than k, C1 everywhere.
double SmoothMin(double a, double b, double k)
{
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - 0.25 * k * h * h;
}

// A capsule evaluated at p with each coordinate divided by `scale` (1 keeps it round, below 1
// flattens it along that axis; a and b are in the scaled coordinates): |value| stays at least
// about the distance to its surface.
double ScaledCapsule(
  const double p[3], const double scale[3], const double a[3], const double b[3], double radius)
{
  const double q[3] = { p[0] / scale[0], p[1] / scale[1], p[2] / scale[2] };
  return Capsule(q, a, b, radius);
}

// The legs of TWO_LEGS and FEET: upright capsules of radius 0.14 at x = +-0.19 (a 0.1 gap)
// from z = `bottom` to 1. Their smooth minimum only changes the field where the two distances
// differ by less than 0.08, i.e. away from both leg surfaces, so the gap stays open; a plain
// minimum would leave a crease in the field that becomes a sharp ridge at the crotch.
double Legs(const double x[3], double bottom)
{
  const double legL0[3] = { -0.19, 0.0, bottom }, legL1[3] = { -0.19, 0.0, 1.0 };
  const double legR0[3] = { 0.19, 0.0, bottom }, legR1[3] = { 0.19, 0.0, 1.0 };
  return SmoothMin(Capsule(x, legL0, legL1, 0.14), Capsule(x, legR0, legR1, 0.14), 0.08);
}

// The pelvis (horizontal) and torso (upright) of TWO_LEGS and FEET, with elliptic
// cross-sections.
double PelvisAndTorso(const double x[3])
{
  const double pelvisScale[3] = { 1.0, 0.8, 1.0 };
  const double pelvis0[3] = { -0.17, 0.0, 1.0 }, pelvis1[3] = { 0.17, 0.0, 1.0 };
  const double torsoScale[3] = { 1.0, 0.75, 1.0 };
  const double torso0[3] = { 0.0, 0.0, 1.0 }, torso1[3] = { 0.0, 0.0, 1.55 };
  return SmoothMin(ScaledCapsule(x, pelvisScale, pelvis0, pelvis1, 0.23),
    ScaledCapsule(x, torsoScale, torso0, torso1, 0.25), 0.1);
}

// A flat stadium in the plane y = 0 (the points of that plane within `radius` of the segment
// from a to b, both with y = 0), thickened to 2 `halfThickness` with a round rim: the distance to
// the stadium less the half thickness.
double ThickStadium(
  const double x[3], const double a[3], const double b[3], double radius, double halfThickness)
{
  const double inPlane[3] = { x[0], 0.0, x[2] };
  const double outside = std::max(Capsule(inPlane, a, b, radius), 0.0);
  return std::hypot(outside, x[1]) - halfThickness;
}

// A box of half sizes `half` about `centre` with its edges and corners rounded by `radius`
// (beyond the half sizes): the exact distance outside, and a lower bound inside.
double RoundedBox(const double p[3], const double centre[3], const double half[3], double radius)
{
  double outside = 0.0, inside = -std::numeric_limits<double>::infinity();
  for (int c = 0; c < 3; ++c)
  {
    const double q = std::abs(p[c] - centre[c]) - half[c];
    outside += q > 0.0 ? q * q : 0.0;
    inside = std::max(inside, q);
  }
  return std::sqrt(outside) + std::min(inside, 0.0) - radius;
}

// Distance in a plane from (u, v) to the segment from (u0, v0) to (u1, v1).
double SegmentDistance(double u, double v, double u0, double v0, double u1, double v1)
{
  const double a[3] = { u0, v0, 0.0 }, b[3] = { u1, v1, 0.0 }, p[3] = { u, v, 0.0 };
  return Capsule(p, a, b, 0.0);
}

// TERRAIN's height over (x, y), with its gradient: a broad wave, a steep hill and a ripple.
double TerrainHeight(double x, double y, double gradient[2])
{
  const double wave = 0.12 * std::sin(1.8 * x + 0.4) * std::cos(1.4 * y - 0.2);
  const double dx = x - 0.35, dy = y + 0.25;
  const double hill = 0.25 * std::exp(-(dx * dx + dy * dy) / 0.02);
  const double ripple = 0.04 * std::sin(4.3 * x + 2.7 * y);
  gradient[0] = 0.216 * std::cos(1.8 * x + 0.4) * std::cos(1.4 * y - 0.2) - hill * dx / 0.01 +
    0.172 * std::cos(4.3 * x + 2.7 * y);
  gradient[1] = -0.168 * std::sin(1.8 * x + 0.4) * std::sin(1.4 * y - 0.2) - hill * dy / 0.01 +
    0.108 * std::cos(4.3 * x + 2.7 * y);
  return wave + hill + ripple;
}

// TERRAIN: the height field on a (res + 1) x (res + 1) vertex grid over [-1, 1]^2, each square
// split along its diagonal into two triangles wound counter-clockwise seen from above.
void BuildTerrain(int res, vtkPolyData* output)
{
  const vtkIdType side = res + 1;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(side * side);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(side * side);
  for (vtkIdType j = 0; j < side; ++j)
  {
    for (vtkIdType i = 0; i < side; ++i)
    {
      const double x = -1.0 + 2.0 * i / res, y = -1.0 + 2.0 * j / res;
      double g[2];
      const double z = TerrainHeight(x, y, g);
      double n[3] = { -g[0], -g[1], 1.0 };
      vtkMath::Normalize(n);
      points->SetPoint(j * side + i, x, y, z);
      normals->SetTuple(j * side + i, n);
    }
  }
  vtkNew<vtkCellArray> triangles;
  triangles->AllocateExact(2 * res * res, 6 * res * res);
  for (vtkIdType j = 0; j < res; ++j)
  {
    for (vtkIdType i = 0; i < res; ++i)
    {
      const vtkIdType a = j * side + i, b = a + 1, c = a + side, d = c + 1;
      const vtkIdType first[3] = { a, b, d }, second[3] = { a, d, c };
      triangles->InsertNextCell(3, first);
      triangles->InsertNextCell(3, second);
    }
  }
  output->SetPoints(points);
  output->SetPolys(triangles);
  output->GetPointData()->SetNormals(normals);
}

// An implicit shape: its function, the box that holds its surface and the grid spacing of its
// contour times Resolution (finer for thin parts: a few cells across their thickness).
struct ImplicitShape
{
  double Box[6];
  double SpacingTimesResolution;
};

ImplicitShape ImplicitShapeOf(int shape)
{
  switch (shape)
  {
    case vtkSampleShapeSource::TWO_LEGS:
      return { { -0.42, 0.42, -0.21, 0.21, -0.02, 1.82 }, 2.4 };
    case vtkSampleShapeSource::EARED_HEAD:
      return { { -0.51, 0.51, -0.42, 0.42, 0.06, 1.6 }, 1.5 };
    case vtkSampleShapeSource::FIN:
      return { { -0.9, 0.9, -0.9, 0.9, 0.47, 1.04 }, 1.5 };
    case vtkSampleShapeSource::HAND:
      return { { -0.35, 0.35, -0.1, 0.1, -0.27, 1.2 }, 1.5 };
    case vtkSampleShapeSource::FEET:
      return { { -0.42, 0.42, -0.21, 0.37, -0.02, 1.82 }, 1.5 };
    case vtkSampleShapeSource::MUG:
      return { { -0.37, 0.69, -0.37, 0.37, -0.02, 0.82 }, 1.5 };
    case vtkSampleShapeSource::CHAIR:
      return { { -0.27, 0.27, -0.27, 0.27, -0.03, 1.02 }, 1.5 };
    case vtkSampleShapeSource::PIECES:
      return { { -1.1, 1.18, -0.3, 0.3, 0.0, 0.4 }, 2.4 };
    default:
      return { { 0, 0, 0, 0, 0, 0 }, 0.0 };
  }
}

} // namespace

vtkSampleShapeSource::vtkSampleShapeSource()
{
  this->SetNumberOfInputPorts(0);
}

const char* vtkSampleShapeSource::GetShapeName(int shape)
{
  return shape >= SPHERE && shape <= PIECES ? ShapeNames[shape] : nullptr;
}

bool vtkSampleShapeSource::SetShapeByName(const char* name)
{
  if (!name)
  {
    return false;
  }
  for (int s = SPHERE; s <= PIECES; ++s)
  {
    if (std::strcmp(name, ShapeNames[s]) == 0)
    {
      this->SetShape(s);
      return true;
    }
  }
  return false;
}

bool vtkSampleShapeSource::IsImplicitShape(int shape)
{
  return ImplicitShapeOf(shape).SpacingTimesResolution > 0.0;
}

double vtkSampleShapeSource::EvaluateImplicitFunction(int shape, const double x[3])
{
  switch (shape)
  {
    case TWO_LEGS:
      // The legs reach down to the floor: their capsules end at z = 0.14 - 0.14.
      return SmoothMin(PelvisAndTorso(x), Legs(x, 0.14), 0.08);
    case EARED_HEAD:
    {
      // A head (a sphere of radius 0.42 at z = 0.48) with two ears rising outward from inside
      // it: stadiums of radius 0.12 thickened to 0.029 (1.5 % of the diagonal).
      const double head0[3] = { 0.0, 0.0, 0.48 };
      const double head = Capsule(x, head0, head0, 0.42);
      double ears = std::numeric_limits<double>::infinity();
      for (const double side : { -1.0, 1.0 })
      {
        const double ear0[3] = { 0.12 * side, 0.0, 0.75 }, ear1[3] = { 0.33 * side, 0.0, 1.45 };
        ears = std::min(ears, ThickStadium(x, ear0, ear1, 0.12, 0.0145));
      }
      return SmoothMin(head, ears, 0.04);
    }
    case FIN:
    {
      // A spherical cap shell: the unit sphere's points within 60 degrees of +z, 0.03 thick,
      // with a round free rim. In the (rho, z) half-plane it is the set within 0.015 of an arc
      // of the unit circle; beyond the arc's end the distance is to the rim circle.
      const double rho = std::hypot(x[0], x[1]);
      const double rimRho = std::sin(M_PI / 3.0), rimZ = std::cos(M_PI / 3.0);
      const bool onArc = rho * rimZ <= x[2] * rimRho; // polar angle at most 60 degrees
      const double d =
        onArc ? std::abs(std::hypot(rho, x[2]) - 1.0) : std::hypot(rho - rimRho, x[2] - rimZ);
      return d - 0.015;
    }
    case HAND:
    {
      // A palm 0.175 thick (a thickened stadium) with four fingers of radius 0.045, 0.03
      // apart, and a thumb of radius 0.05 to the side.
      const double palm0[3] = { -0.08, 0.0, 0.0 }, palm1[3] = { -0.08, 0.0, 0.4 };
      double hand = ThickStadium(x, palm0, palm1, 0.1625, 0.0875);
      const double fingerX[4] = { -0.26, -0.14, -0.02, 0.1 };
      const double fingerTop[4] = { 0.95, 1.1, 1.15, 1.02 };
      for (int f = 0; f < 4; ++f)
      {
        const double base[3] = { fingerX[f], 0.0, 0.45 },
                     tip[3] = { fingerX[f], 0.0, fingerTop[f] };
        hand = SmoothMin(hand, Capsule(x, base, tip, 0.045), 0.03);
      }
      const double thumb0[3] = { 0.1, 0.0, 0.05 }, thumb1[3] = { 0.28, 0.0, 0.45 };
      return SmoothMin(hand, Capsule(x, thumb0, thumb1, 0.05), 0.05);
    }
    case FEET:
    {
      // TWO_LEGS on shorter legs, standing on two feet: capsules of radius 0.08 along y,
      // flattened along z to 0.6 (0.096 high; the segment is given in the scaled coordinates,
      // at z = 0.048), with flat-ish soles at z = 0 that no view from above sees.
      const double flat[3] = { 1.0, 1.0, 0.6 };
      const double footL0[3] = { -0.19, -0.05, 0.08 }, footL1[3] = { -0.19, 0.28, 0.08 };
      const double footR0[3] = { 0.19, -0.05, 0.08 }, footR1[3] = { 0.19, 0.28, 0.08 };
      const double feet = std::min(
        ScaledCapsule(x, flat, footL0, footL1, 0.08), ScaledCapsule(x, flat, footR0, footR1, 0.08));
      const double legs = SmoothMin(Legs(x, 0.2), feet, 0.05);
      return SmoothMin(PelvisAndTorso(x), legs, 0.08);
    }
    case MUG:
    {
      // An open cup 0.8 high: the points within 0.015 of its profile (the bottom out to
      // radius 0.3, a quarter circle of radius 0.05, the wall at radius 0.35 up to its round
      // rim), turned about z, with a handle: a tube of radius 0.025 bent on a circle of radius
      // 0.15 in the plane y = 0, its inner side flush with the inside of the wall.
      const double rho = std::hypot(x[0], x[1]);
      const double z = x[2];
      double profile = std::min(SegmentDistance(rho, z, 0.0, 0.0, 0.3, 0.0),
        SegmentDistance(rho, z, 0.35, 0.05, 0.35, 0.8));
      if (rho >= 0.3 && z <= 0.05)
      {
        profile = std::min(profile, std::abs(std::hypot(rho - 0.3, z - 0.05) - 0.05));
      }
      const double cup = profile - 0.015;
      const double handleX = x[0] - 0.515, handleZ = x[2] - 0.42;
      const double handle = std::hypot(std::hypot(handleX, handleZ) - 0.15, x[1]) - 0.025;
      return SmoothMin(cup, handle, 0.04);
    }
    case CHAIR:
    {
      // A seat (0.5 x 0.5 x 0.05) 0.45 above the floor on four legs of radius 0.022, and a
      // backrest 0.04 thick, all with rounded edges.
      const double seatCentre[3] = { 0.0, 0.0, 0.455 }, seatHalf[3] = { 0.23, 0.23, 0.005 };
      double chair = RoundedBox(x, seatCentre, seatHalf, 0.02);
      const double backCentre[3] = { 0.0, -0.23, 0.72 }, backHalf[3] = { 0.23, 0.0, 0.27 };
      chair = SmoothMin(chair, RoundedBox(x, backCentre, backHalf, 0.02), 0.04);
      for (const double lx : { -0.21, 0.21 })
      {
        for (const double ly : { -0.21, 0.21 })
        {
          const double foot[3] = { lx, ly, 0.022 }, top[3] = { lx, ly, 0.45 };
          chair = SmoothMin(chair, Capsule(x, foot, top, 0.022), 0.04);
        }
      }
      return chair;
    }
    case PIECES:
    {
      // Five rounded boxes (edges rounded by 0.04) in a row along x, each x in [x0, x0 + 0.4],
      // on the floor; the plain minimum keeps the gaps between them exact.
      const double pieces[5][3] = { // x0, half depth in y, height
        { -1.1, 0.25, 0.3 }, { -0.67, 0.2, 0.4 }, { -0.22, 0.3, 0.25 }, { 0.26, 0.22, 0.35 },
        { 0.78, 0.25, 0.3 }
      };
      const double round = 0.04;
      double union_ = std::numeric_limits<double>::infinity();
      for (const auto& piece : pieces)
      {
        const double centre[3] = { piece[0] + 0.2, 0.0, 0.5 * piece[2] };
        const double half[3] = { 0.2 - round, piece[1] - round, 0.5 * piece[2] - round };
        union_ = std::min(union_, RoundedBox(x, centre, half, round));
      }
      return union_;
    }
    default:
      return std::numeric_limits<double>::quiet_NaN();
  }
}

int vtkSampleShapeSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkNew<vtkPolyData> mesh;
  const int res = this->Resolution;
  this->UpdateProgress(0.0);
  switch (this->Shape)
  {
    case SPHERE:
    {
      vtkNew<vtkSphereSource> sphere;
      sphere->SetContainerAlgorithm(this);
      sphere->SetRadius(1.0);
      sphere->SetCenter(0.0, 0.0, 0.0);
      sphere->SetThetaResolution(res);
      sphere->SetPhiResolution(res / 2);
      sphere->SetOutputPointsPrecision(vtkAlgorithm::SINGLE_PRECISION);
      sphere->GenerateNormalsOn();
      sphere->Update();
      mesh->ShallowCopy(sphere->GetOutput());
      break;
    }
    case TORUS:
      BuildTube(
        [](double t, double p[3], double d[3])
        {
          p[0] = std::cos(t);
          p[1] = std::sin(t);
          p[2] = 0.0;
          d[0] = -std::sin(t);
          d[1] = std::cos(t);
          d[2] = 0.0;
        },
        0.35, res, res / 2, mesh);
      break;
    case TREFOIL_KNOT:
      BuildTube(
        [](double t, double p[3], double d[3])
        {
          p[0] = std::sin(t) + 2.0 * std::sin(2.0 * t);
          p[1] = std::cos(t) - 2.0 * std::cos(2.0 * t);
          p[2] = -std::sin(3.0 * t);
          d[0] = std::cos(t) + 4.0 * std::cos(2.0 * t);
          d[1] = -std::sin(t) + 4.0 * std::sin(2.0 * t);
          d[2] = -3.0 * std::cos(3.0 * t);
        },
        0.25, 4 * res, std::max(8, res / 4), mesh);
      break;
    case TERRAIN:
      BuildTerrain(res, mesh);
      break;
    case TWO_LEGS:
    case EARED_HEAD:
    case FIN:
    case HAND:
    case FEET:
    case MUG:
    case CHAIR:
    case PIECES:
    {
      // Sample on a grid with a margin of three cells beyond the shape's box, so the contour
      // closes inside the grid.
      const int shape = this->Shape;
      const ImplicitShape implicit = ImplicitShapeOf(shape);
      const double h = implicit.SpacingTimesResolution / res;
      const double lo[3] = { implicit.Box[0] - 3 * h, implicit.Box[2] - 3 * h,
        implicit.Box[4] - 3 * h };
      const double hi[3] = { implicit.Box[1] + 3 * h, implicit.Box[3] + 3 * h,
        implicit.Box[5] + 3 * h };
      int dims[3];
      for (int c = 0; c < 3; ++c)
      {
        dims[c] = static_cast<int>(std::ceil((hi[c] - lo[c]) / h)) + 1;
      }
      vtkNew<vtkImageData> image;
      image->SetDimensions(dims);
      image->SetOrigin(lo[0], lo[1], lo[2]);
      image->SetSpacing(h, h, h);
      vtkNew<vtkFloatArray> values;
      values->SetName("ImplicitFunction");
      values->SetNumberOfTuples(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);
      float* v = values->GetPointer(0);
      vtkPointCloudUtilities::For(0, dims[2],
        [&](vtkIdType k0, vtkIdType k1)
        {
          for (vtkIdType k = k0; k < k1; ++k)
          {
            for (int j = 0; j < dims[1]; ++j)
            {
              for (int i = 0; i < dims[0]; ++i)
              {
                const double p[3] = { lo[0] + i * h, lo[1] + j * h, lo[2] + k * h };
                v[(k * dims[1] + j) * dims[0] + i] =
                  static_cast<float>(EvaluateImplicitFunction(shape, p));
              }
            }
          }
        });
      image->GetPointData()->SetScalars(values);
      this->UpdateProgress(0.4);

      vtkNew<vtkFlyingEdges3D> contour;
      contour->SetContainerAlgorithm(this);
      contour->SetInputData(image);
      contour->SetValue(0, 0.0);
      contour->ComputeNormalsOff();
      contour->ComputeGradientsOff();
      contour->ComputeScalarsOff();
      contour->Update();
      if (this->CheckAbort())
      {
        return 1;
      }
      mesh->SetPoints(contour->GetOutput()->GetPoints());
      mesh->SetPolys(contour->GetOutput()->GetPolys());
      this->UpdateProgress(0.8);

      // Normals: the normalised gradient of the function (central differences), exact up to
      // the contour's placement error, unlike the grid gradient FlyingEdges would give.
      vtkPoints* points = mesh->GetPoints();
      const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
      vtkNew<vtkFloatArray> normals;
      normals->SetName("Normals");
      normals->SetNumberOfComponents(3);
      normals->SetNumberOfTuples(n);
      vtkPointCloudUtilities::For(0, n,
        [&](vtkIdType b, vtkIdType e)
        {
          const double step = 1e-6;
          for (vtkIdType id = b; id < e; ++id)
          {
            double p[3];
            points->GetPoint(id, p);
            double g[3];
            for (int c = 0; c < 3; ++c)
            {
              double q[3] = { p[0], p[1], p[2] };
              q[c] = p[c] + step;
              const double fp = EvaluateImplicitFunction(shape, q);
              q[c] = p[c] - step;
              g[c] = fp - EvaluateImplicitFunction(shape, q);
            }
            vtkMath::Normalize(g);
            normals->SetTypedTuple(id,
              std::array<float, 3>{
                static_cast<float>(g[0]), static_cast<float>(g[1]), static_cast<float>(g[2]) }
                .data());
          }
        });
      mesh->GetPointData()->SetNormals(normals);

      // Orient the triangles outward (the contour's winding convention is not documented): a
      // negative enclosed volume means they all face inward.
      vtkCellArray* polys = mesh->GetPolys();
      double volume = 0.0;
      {
        vtkIdType npts;
        const vtkIdType* pts;
        for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
        {
          double a[3], b[3], c[3], bc[3];
          points->GetPoint(pts[0], a);
          points->GetPoint(pts[1], b);
          points->GetPoint(pts[2], c);
          vtkMath::Cross(b, c, bc);
          volume += vtkMath::Dot(a, bc) / 6.0;
        }
      }
      if (volume < 0.0)
      {
        for (vtkIdType id = 0; id < polys->GetNumberOfCells(); ++id)
        {
          polys->ReverseCellAtId(id);
        }
      }
      break;
    }
    default:
      break;
  }
  output->ShallowCopy(mesh);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSampleShapeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* name = GetShapeName(this->Shape);
  os << indent << "Shape: " << this->Shape << " (" << (name ? name : "invalid") << ")\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
}
