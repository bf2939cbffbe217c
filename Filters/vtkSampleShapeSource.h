/**
 * @class   vtkSampleShapeSource
 * @brief   triangle meshes with a known answer, for the demos and the tests
 *
 * vtkSampleShapeSource produces one of a few built-in shapes as a closed, watertight (every edge
 * shared by exactly two triangles; TERRAIN alone is open), consistently outward-oriented triangle
 * mesh with unit point
 * normals (float[3] "Normals", the active normals) and float points. They are the reference
 * surfaces that vtkVirtualScanner scans and vtkPointCloudQuality compares against:
 *
 * - SPHERE: radius 1 at the origin (vtkSphereSource, Resolution x Resolution/2 latitude-longitude
 *   cells, 2 Resolution (Resolution/2 - 2) triangles: 64,512 by default). Vertices lie on the
 *   sphere; the normals are exact.
 * - TORUS: tube radius 0.35 around the circle of radius 1 in the plane z = 0 (Resolution segments
 *   around z, Resolution/2 around the tube: 65,536 triangles by default).
 * - TREFOIL_KNOT: tube radius 0.25 around the curve (sin t + 2 sin 2t, cos t - 2 cos 2t,
 *   -sin 3t), t in [0, 2 pi) (4 Resolution segments along, max(8, Resolution/4) around:
 *   131,072 triangles by default). The tube is a periodic parametric mesh on a
 *   rotation-minimizing frame whose total twist is spread evenly along the loop, so the frame
 *   closes smoothly and the mesh has no seam. The tube nearly touches itself nowhere (closest
 *   approach of far parts of the curve 1.21, smallest radius of curvature 1.29) but hides parts
 *   of itself from every view.
 * - TWO_LEGS: a standing lower body along +z (feet at z = 0, about 0.8 x 0.38 x 1.8): a torso
 *   and a pelvis blended smoothly into two legs of radius 0.14 with a 0.1 gap between them, the
 *   paper's crotch case (the inner sides of the legs face each other and are hidden from, or
 *   grazing for, a front/back scanner).
 *
 * Shapes with thin parts, open rims and undersides that views from above miss, the parts where
 * hole filling is most likely to invent surface:
 * - EARED_HEAD: a head (a sphere of radius 0.42) with two thin flat ears rising outward to
 *   z = 1.58, 0.029 thick (1.5 % of the diagonal) with round rims.
 * - FIN: a thin curved plate with a free rim: the points of the unit sphere within 60 degrees
 *   of +z, 0.03 thick (1.2 % of the diagonal), with a round rim.
 * - HAND: a flat palm (0.175 thick, with a round rim) with four fingers of radius 0.045,
 *   0.03 apart, and a thumb.
 * - FEET: TWO_LEGS on shorter legs standing on two feet, whose soles at z = 0 no view from
 *   above sees.
 * - MUG: an open cup (radius 0.35, 0.8 high, wall and bottom 0.03 thick, a round rim) with a
 *   handle, a tube of radius 0.025: a thin wall whose inside few views see.
 * - CHAIR: a seat 0.45 above the floor on four legs of radius 0.022, and a thin backrest.
 *
 * Shapes for the other ways a scan's surface ends:
 * - TERRAIN: an open height field over the square [-1, 1]^2 (heights from -0.13 to 0.37, slopes up
 *   to 62 degrees), a Resolution x Resolution grid of squares split into two triangles each,
 *   with normals up: a true border, past which nothing was scanned because nothing is there.
 * - PIECES: five separate rounded boxes standing on the floor in a row, 0.03, 0.05, 0.08 and
 *   0.12 apart: the fragments of one object, which must stay apart.
 *
 * The implicit shapes (TWO_LEGS, the thin ones and PIECES) are each the zero set of
 * EvaluateImplicitFunction(): a smooth union (polynomial smooth minimum) of capsules, flat
 * stadiums thickened with a round rim, flattened capsules and rounded boxes, the points within a
 * distance of a profile curve turned about z (FIN, MUG), or the plain union of separate rounded
 * boxes (PIECES). They are sampled on a grid of spacing 2.4 / Resolution (TWO_LEGS, PIECES) or
 * 1.5 / Resolution (the others) and contoured by
 * vtkFlyingEdges3D (93,804 triangles for TWO_LEGS by default); normals are the normalised
 * gradient of the function at each vertex.
 *
 * The sphere, torus, trefoil and terrain vertices lie on the exact surface; at the default
 * Resolution their faceting error (largest distance of a triangle from the surface) is below
 * 0.005 % of the bounding-box diagonal (the terrain's 0.012 %, at the top of its hill). The
 * two-legs contour's is 0.021 % at the arch of the crotch (radius about 0.05) and below 0.012 %
 * on 99.9 % of its triangles; it falls as 1/Resolution^2 (measured in TestSampleShapeSource).
 * That of the shapes with thin parts and of PIECES is below 0.05 %, the largest at the ears'
 * and the fin's rims, in the webs between fingers and palm and at the pieces' corners.
 * Everything is deterministic.
 *
 * @warning The implicit shapes sample their function and contour it with vtkSMPTools; the mesh
 * does not depend on the number of threads.
 *
 * @sa vtkVirtualScanner vtkPointCloudQuality
 */
#ifndef vtkSampleShapeSource_h
#define vtkSampleShapeSource_h

#include "PointCloudConsolidationModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class POINTCLOUDCONSOLIDATION_EXPORT vtkSampleShapeSource : public vtkPolyDataAlgorithm
{
public:
  static vtkSampleShapeSource* New();
  vtkTypeMacro(vtkSampleShapeSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Shapes
  {
    SPHERE = 0,
    TORUS = 1,
    TREFOIL_KNOT = 2,
    TWO_LEGS = 3,
    EARED_HEAD = 4,
    FIN = 5,
    HAND = 6,
    FEET = 7,
    MUG = 8,
    CHAIR = 9,
    TERRAIN = 10,
    PIECES = 11
  };

  ///@{
  /**
   * Which shape to produce. Default SPHERE; one of the Shapes values.
   */
  vtkSetClampMacro(Shape, int, SPHERE, PIECES);
  vtkGetMacro(Shape, int);
  void SetShapeToSphere() { this->SetShape(SPHERE); }
  void SetShapeToTorus() { this->SetShape(TORUS); }
  void SetShapeToTrefoilKnot() { this->SetShape(TREFOIL_KNOT); }
  void SetShapeToTwoLegs() { this->SetShape(TWO_LEGS); }
  void SetShapeToEaredHead() { this->SetShape(EARED_HEAD); }
  void SetShapeToFin() { this->SetShape(FIN); }
  void SetShapeToHand() { this->SetShape(HAND); }
  void SetShapeToFeet() { this->SetShape(FEET); }
  void SetShapeToMug() { this->SetShape(MUG); }
  void SetShapeToChair() { this->SetShape(CHAIR); }
  void SetShapeToTerrain() { this->SetShape(TERRAIN); }
  void SetShapeToPieces() { this->SetShape(PIECES); }
  ///@}

  /**
   * Short name of a shape: "sphere", "torus", "trefoil", "twolegs", "earedhead", "fin", "hand",
   * "feet", "mug", "chair", "terrain", "pieces"; nullptr for any other value.
   */
  static const char* GetShapeName(int shape);

  /**
   * Select the shape by its short name (as GetShapeName() spells it, case-sensitive). Returns
   * false, leaving the shape unchanged, for an unknown or null name.
   */
  bool SetShapeByName(const char* name);

  ///@{
  /**
   * Tessellation density: the number of triangles grows as Resolution^2 (see the class
   * description for each shape's exact count). Default 256, range [16, 1024].
   */
  vtkSetClampMacro(Resolution, int, 16, 1024);
  vtkGetMacro(Resolution, int);
  ///@}

  /**
   * Whether `shape` is the zero set of an implicit function (TWO_LEGS, the shapes with thin
   * parts and PIECES), contoured from a grid.
   */
  static bool IsImplicitShape(int shape);

  /**
   * The implicit function whose zero set is the surface of `shape`: negative inside, positive
   * outside, smooth (C1), with |value| at least about the distance to the surface near it. NaN for
   * a shape that IsImplicitShape() denies.
   */
  static double EvaluateImplicitFunction(int shape, const double x[3]);

protected:
  vtkSampleShapeSource();
  ~vtkSampleShapeSource() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Shape = SPHERE;
  int Resolution = 256;

private:
  vtkSampleShapeSource(const vtkSampleShapeSource&) = delete;
  void operator=(const vtkSampleShapeSource&) = delete;
};

#endif
