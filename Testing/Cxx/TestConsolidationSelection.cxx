// vtkConsolidationSelection on hand-built sets whose answer is known: which ids RemoveFar keeps
// (automatic and set radius, the boundary case), which samples MergeNew adds and the arrays it
// writes, bad input.
#include "TestHelpers.h"
#include "vtkConsolidationSelection.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <vector>

using pcc::testing::ErrorCounter;

namespace
{

using Vec = std::array<double, 3>;

vtkSmartPointer<vtkPolyData> MakeCloud(const std::vector<Vec>& xyz)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const Vec& x : xyz)
  {
    points->InsertNextPoint(x.data());
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  return cloud;
}

// A point-data array "Tag" = 10, 11, 12, ... to follow the points through the filter.
void AddTags(vtkPolyData* cloud)
{
  vtkNew<vtkIntArray> tags;
  tags->SetName("Tag");
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    tags->InsertNextValue(static_cast<int>(10 + i));
  }
  cloud->GetPointData()->AddArray(tags);
}

std::vector<int> Tags(vtkPolyData* out)
{
  std::vector<int> tags;
  vtkDataArray* a = out->GetPointData()->GetArray("Tag");
  for (vtkIdType i = 0; a && i < out->GetNumberOfPoints(); ++i)
  {
    tags.push_back(static_cast<int>(a->GetComponent(i, 0)));
  }
  return tags;
}

// Samples on the x axis at 0, 1, 2: the nearest other sample is 1 away, so the automatic radius
// is 2.
vtkSmartPointer<vtkPolyData> LineSamples()
{
  return MakeCloud({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 } });
}

// Distances to the nearest sample: 3, 1.5, 3, 2 (exactly the automatic radius), 1.
vtkSmartPointer<vtkPolyData> FarPoints()
{
  auto p = MakeCloud({ { 0, 3, 0 }, { 1, 1.5, 0 }, { 5, 0, 0 }, { 2, 2, 0 }, { -1, 0, 0 } });
  AddTags(p);
  return p;
}

} // namespace

TEST(ConsolidationSelection, RemoveFarAutomaticRadius)
{
  vtkNew<vtkConsolidationSelection> filter;
  filter->SetInputData(0, FarPoints());
  filter->SetInputData(1, LineSamples());
  filter->SetModeToRemoveFar();
  filter->Update();
  EXPECT_DOUBLE_EQ(filter->GetComputedRadius(), 2.0);
  EXPECT_EQ(filter->GetNumberOfRemovedPoints(), 2);
  vtkPolyData* out = filter->GetOutput();
  EXPECT_EQ(Tags(out), (std::vector<int>{ 11, 13, 14 }));
  EXPECT_EQ(out->GetNumberOfVerts(), 3);
  double x[3];
  out->GetPoint(1, x);
  EXPECT_EQ(x[0], 2.0);
  EXPECT_EQ(x[1], 2.0);
}

TEST(ConsolidationSelection, RemoveFarSetRadius)
{
  vtkNew<vtkConsolidationSelection> filter;
  filter->SetInputData(0, FarPoints());
  filter->SetInputData(1, LineSamples());
  filter->SetRadius(1.2);
  filter->Update();
  EXPECT_DOUBLE_EQ(filter->GetComputedRadius(), 1.2);
  EXPECT_EQ(filter->GetNumberOfRemovedPoints(), 4);
  EXPECT_EQ(Tags(filter->GetOutput()), (std::vector<int>{ 14 }));
}

TEST(ConsolidationSelection, MergeNewMinimumMergeDistance)
{
  // P on the x axis at 0..3 (L_pnt = 1); nearest-p distances of Q: 0.2, sqrt(0.5), 2, 0.5.
  auto p = MakeCloud({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 3, 0, 0 } });
  auto q = MakeCloud({ { 0.2, 0, 0 }, { 1.5, 0.5, 0 }, { 5, 0, 0 }, { 3, 0.5, 0 } });
  const auto merged = [&](double factor, double minimum, double& spacing)
  {
    vtkNew<vtkConsolidationSelection> filter;
    filter->SetInputData(0, p);
    filter->SetInputData(1, q);
    filter->SetModeToMergeNew();
    filter->SetFactor(factor);
    filter->SetMinimumMergeDistance(minimum);
    filter->Update();
    spacing = filter->GetComputedSpacing();
    return filter->GetNumberOfMergedPoints();
  };
  double spacing = -1.0;
  // The larger of Factor x L_pnt and the minimum decides: 1.0 leaves the point 2 away only.
  EXPECT_EQ(merged(0.5, 1.0, spacing), 1);
  EXPECT_DOUBLE_EQ(spacing, 1.0);
  // A minimum below L_pnt / 2 changes nothing.
  EXPECT_EQ(merged(0.5, 0.3, spacing), 2);
  // Factor 0: the minimum alone (0.6 lets sqrt(0.5) through), and L_pnt is not measured.
  EXPECT_EQ(merged(0.0, 0.6, spacing), 2);
  EXPECT_EQ(spacing, 0.0);
  EXPECT_EQ(merged(0.0, 0.75, spacing), 1);
}

TEST(ConsolidationSelection, MergeNewWithoutArrays)
{
  // P on the x axis at 0..3: L_pnt = 1, threshold 0.5.
  auto p = MakeCloud({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 3, 0, 0 } });
  AddTags(p);
  // Nearest-p distances: 0.2 (no), sqrt(0.5) (merged), 2 (merged), exactly 0.5 (no).
  auto q = MakeCloud({ { 0.2, 0, 0 }, { 1.5, 0.5, 0 }, { 5, 0, 0 }, { 3, 0.5, 0 } });
  vtkNew<vtkConsolidationSelection> filter;
  filter->SetInputData(0, p);
  filter->SetInputData(1, q);
  filter->SetModeToMergeNew();
  filter->SetIteration(3);
  filter->Update();
  EXPECT_DOUBLE_EQ(filter->GetComputedSpacing(), 1.0);
  EXPECT_EQ(filter->GetNumberOfMergedPoints(), 2);
  vtkPolyData* out = filter->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), 6);
  EXPECT_EQ(out->GetNumberOfVerts(), 6);
  const std::vector<Vec> expected = { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 3, 0, 0 },
    { 1.5, 0.5, 0 }, { 5, 0, 0 } };
  for (vtkIdType i = 0; i < 6; ++i)
  {
    double x[3];
    out->GetPoint(i, x);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_EQ(x[c], expected[i][c]) << "point " << i;
    }
  }
  vtkDataArray* inserted = out->GetPointData()->GetArray("Inserted");
  vtkDataArray* iteration = out->GetPointData()->GetArray("Iteration");
  ASSERT_NE(inserted, nullptr);
  ASSERT_NE(iteration, nullptr);
  EXPECT_EQ(inserted->GetDataType(), VTK_UNSIGNED_CHAR);
  EXPECT_EQ(iteration->GetDataType(), VTK_INT);
  const int insertedExpected[6] = { 0, 0, 0, 0, 1, 1 };
  const int iterationExpected[6] = { -1, -1, -1, -1, 3, 3 };
  for (vtkIdType i = 0; i < 6; ++i)
  {
    EXPECT_EQ(inserted->GetComponent(i, 0), insertedExpected[i]) << "point " << i;
    EXPECT_EQ(iteration->GetComponent(i, 0), iterationExpected[i]) << "point " << i;
  }
  // P's other arrays: copied for P's points, 0 on the merged ones.
  EXPECT_EQ(Tags(out), (std::vector<int>{ 10, 11, 12, 13, 0, 0 }));
}

TEST(ConsolidationSelection, MergeNewKeepsArraysAndTakesNormals)
{
  auto p = MakeCloud({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 3, 0, 0 } });
  vtkNew<vtkUnsignedCharArray> pInserted;
  pInserted->SetName("Inserted");
  vtkNew<vtkIntArray> pIteration;
  pIteration->SetName("Iteration");
  vtkNew<vtkFloatArray> pNormals;
  pNormals->SetName("Normals");
  pNormals->SetNumberOfComponents(3);
  const unsigned char ins[4] = { 1, 0, 1, 0 };
  const int it[4] = { 2, -1, 0, -1 };
  for (int i = 0; i < 4; ++i)
  {
    pInserted->InsertNextValue(ins[i]);
    pIteration->InsertNextValue(it[i]);
    pNormals->InsertNextTuple3(0, 0, 1);
  }
  p->GetPointData()->AddArray(pInserted);
  p->GetPointData()->AddArray(pIteration);
  p->GetPointData()->SetNormals(pNormals);

  auto q = MakeCloud({ { 1.5, 0, 0 }, { 1, 0.1, 0 }, { 0, 2, 0 } });
  vtkNew<vtkFloatArray> qNormals;
  qNormals->SetName("Normals");
  qNormals->SetNumberOfComponents(3);
  qNormals->InsertNextTuple3(1, 0, 0);
  qNormals->InsertNextTuple3(0, 1, 0);
  qNormals->InsertNextTuple3(0, -1, 0);
  q->GetPointData()->SetNormals(qNormals);

  vtkNew<vtkConsolidationSelection> filter;
  filter->SetInputData(0, p);
  filter->SetInputData(1, q);
  filter->SetModeToMergeNew();
  filter->SetIteration(1);
  filter->Update();
  // q0 is 0.5 from P (not merged: not farther than 0.5), q1 0.1 (no), q2 2 (merged).
  EXPECT_EQ(filter->GetNumberOfMergedPoints(), 1);
  vtkPolyData* out = filter->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), 5);
  vtkDataArray* inserted = out->GetPointData()->GetArray("Inserted");
  vtkDataArray* iteration = out->GetPointData()->GetArray("Iteration");
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  const int insertedExpected[5] = { 1, 0, 1, 0, 1 };
  const int iterationExpected[5] = { 2, -1, 0, -1, 1 };
  for (vtkIdType i = 0; i < 5; ++i)
  {
    EXPECT_EQ(inserted->GetComponent(i, 0), insertedExpected[i]) << "point " << i;
    EXPECT_EQ(iteration->GetComponent(i, 0), iterationExpected[i]) << "point " << i;
    const double nz = i < 4 ? 1.0 : 0.0;
    const double ny = i < 4 ? 0.0 : -1.0;
    EXPECT_EQ(normals->GetComponent(i, 1), ny) << "point " << i;
    EXPECT_EQ(normals->GetComponent(i, 2), nz) << "point " << i;
  }
}

TEST(ConsolidationSelection, BadInput)
{
  vtkNew<vtkConsolidationSelection> filter;
  ErrorCounter errors(filter);

  // The automatic radius from a single sample.
  filter->SetInputData(0, FarPoints());
  filter->SetInputData(1, MakeCloud({ { 0, 0, 0 } }));
  filter->Update();
  EXPECT_EQ(errors.Count, 1);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);

  // A NaN sample.
  filter->SetInputData(1, MakeCloud({ { 0, 0, 0 }, { std::nan(""), 0, 0 } }));
  filter->Update();
  EXPECT_EQ(errors.Count, 2);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);

  // An empty P.
  filter->SetInputData(0, MakeCloud({}));
  filter->SetInputData(1, LineSamples());
  filter->Update();
  EXPECT_EQ(errors.Count, 3);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);

  // MergeNew with one point in P: no L_pnt.
  filter->SetModeToMergeNew();
  filter->SetInputData(0, MakeCloud({ { 0, 0, 0 } }));
  filter->Update();
  EXPECT_EQ(errors.Count, 4);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);

  // An empty Q is valid: MergeNew adds nothing.
  filter->SetInputData(0, FarPoints());
  filter->SetInputData(1, MakeCloud({}));
  filter->Update();
  EXPECT_EQ(errors.Count, 4);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 5);
  EXPECT_EQ(filter->GetNumberOfMergedPoints(), 0);
}
