// consolidate: the command-line front end of PointCloudConsolidation. One program, several
// subcommands, each a thin wrapper around the module's filters (no algorithm lives here).
#include "CommandLine.h"
#include "Render.h"

#include "vtkAPSSRepulsion.h"
#include "vtkIterativeConsolidation.h"
#include "vtkMeanShiftOutlierRemoval.h"
#include "vtkOrientedNormalEstimation.h"
#include "vtkPointCloudQuality.h"
#include "vtkPointCloudReader.h"
#include "vtkPointCloudUtilities.h"
#include "vtkPointCloudWriter.h"
#include "vtkSampleShapeSource.h"
#include "vtkVirtualScanner.h"
#include "vtkWLOPFilter.h"

#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

using namespace pcc::cli;

namespace
{

const char* const Usage = R"(usage: consolidate <command> [options]

commands:
  scan MESH -o OUT       scan a mesh (a file or a built-in shape) with a virtual scanner
  evaluate POINTS --reference MESH [--input RAW]
                         quality figures of a point set against its true surface
  convert IN -o OUT      convert between point-cloud formats
  outliers IN -o OUT     mean-shift outlier removal (paper IV-B)
  wlop IN -o OUT         WLOP particles: a denoised, uniform down-sampling (paper Appendix I)
  normals IN -o OUT      oriented normals (PCA + minimum spanning tree orientation)
  repulse IN -o OUT      move particles along their APSS into holes (paper IV-C)
  run IN -o OUT          the whole iterative consolidation (denoise, remove outliers, fill holes)
  demo                   scan a built-in shape, consolidate it, evaluate both, write PLY files
                         and a PNG

MESH is a triangle mesh file (.ply .obj .off .stl .vtp .vtu) or a built-in shape: sphere,
torus, trefoil, twolegs, with thin parts earedhead, fin, hand, feet, mug, chair, the open
height field terrain, and pieces (five separate boxes).
Point clouds: read .ply .xyz .txt .pts .csv .pcd .vtp .vtu .off .obj, written as .ply (binary)
.xyz .vtp.

options of every command:
  --threads N   worker threads (default: all cores)
  --quiet       no progress bar (also off when stderr is not a terminal)
  --json FILE   machine-readable figures ("-" = stdout)
  --help        this text, or `consolidate <command> --help`

exit codes: 0 ok, 1 bad input, 2 bad usage
)";

const char* const ScanUsage = R"(usage: consolidate scan MESH -o OUT [options]
  --views N          views on a ring around the z axis (default 2: front and back)
  --elevation DEG    tilt of the ring of views (default 0)
  --points N         target number of surface points over all views (default 200000)
  --noise F          depth noise sigma, fraction of the bounding-box diagonal (default 0.002)
  --outliers F       uniform outliers in the bounding box, fraction of the point count (default 0)
  --near-outliers F  outliers scattered near the surface, fraction of the point count (default 0)
  --near-range F     how far near outliers reach, fraction of the diagonal (default 0.02)
  --seed S           random seed (default 1)
  --no-true-normals  leave out the ground-truth array TrueNormals (true surface normals)
)";

const char* const EvaluateUsage = R"(usage: consolidate evaluate POINTS --reference MESH [options]
  --reference MESH   the true surface (file or built-in shape name)
  --input RAW        the raw scan the points came from: enables the hole-fill figure
  --samples N        surface samples for completeness and hole fill (default 100000)
  --seed S           random seed of the surface samples (default 1)
Distances are fractions of the reference bounding-box diagonal.
)";

const char* const ConvertUsage = R"(usage: consolidate convert IN -o OUT
Reads any supported point-cloud format and writes .ply (binary), .xyz or .vtp.
)";

const char* const OutliersUsage = R"(usage: consolidate outliers IN -o OUT [options]
  --k K              neighbours of each mean shift (default 20)
  --shifts B         mean-shift steps (default 3)
  --threshold S      outlier when the shift exceeds S times the local spacing (default 3)
  --outliers-out F   also write the removed points to F
)";

const char* const WlopUsage = R"(usage: consolidate wlop IN -o OUT [options]
  --fraction F       particles as a fraction of the input points (default 0.05)
  --particles N      number of particles (overrides --fraction)
  --mu M             repulsion weight in [0, 0.5) (default 0.45)
  --radius H         support radius in world units (default: 2 x the mean particle spacing)
  --iterations N     maximum number of iterations (default 20)
  --seed S           random seed of the initial particles (default 1)
  --even-start       draw the particles inversely to the input density (clean scans of uneven
                     density; outliers are sparse too and would be drawn more often)
  --no-projection    skip the final attraction-only step (keeps the last repulsion's offsets)
)";

const char* const NormalsUsage = R"(usage: consolidate normals IN -o OUT [options]
  --k K              neighbours of the PCA fit (default 20)
  --fit F            plane (default: the PCA normal) or quadric (refined to the slope of a
                     height quadric at the point: right at the open edge of a curved patch,
                     noisier elsewhere; what the consolidation uses on its particles)
  --orientation O    mst (default: consistent over a minimum spanning tree, outward), viewpoint
                     (towards --viewpoint) or none (as computed)
  --viewpoint X,Y,Z  the point normals face with --orientation viewpoint (default 0,0,0)
  --flip             reverse every normal
)";

const char* const RepulseUsage = R"(usage: consolidate repulse IN -o OUT [options]
  IN needs normals; without them they are computed (as `consolidate normals` does).
  --iterations N     repulsion iterations (default 40)
  --mu M             repulsion weight in [0, 0.5) (default 0.45)
  --radius H         support radius in world units (default: 2 x the mean particle spacing)
  --arc-length       angle of eq. (5) without its 2 pi (faster, oscillates; docs/ALGORITHM.md)
)";

const char* const RunUsage = R"(usage: consolidate run IN -o OUT [options]
  --reference MESH   also print the quality figures of the result against the true surface
  --mode M           consolidated (default: the final particles refined to --spacing, with
                     normals) or augmented (the input inliers untouched plus inserted points)
  --spacing S        spacing of the consolidated output (default: where the particles' surface
                     holds as many points as the cleaned input; 1-3x as many come out)
  --fraction F       initial particles as a fraction of the input (default: 5 %, 20 % if small)
  --mu M             repulsion weight in [0, 0.5) (default 0.45)
  --radius H         support radius in world units (default: 2.25 x the mean spacing of
                     the drawn particles, after the isolated points are removed)
  --wlop-iterations N       WLOP iterations of the first pass (default 20)
  --repulsion-iterations N  repulsion iterations per pass (default 40)
  --passes N         maximum number of passes (default 10)
  --stop F           stop when a pass merges fewer than F x the particles (default 0.005)
  --wake F           later passes also move the particles within F x h of the points merged
                     in the pass before (default 2; 0: only the particles drawn from them)
  --reach F          particles and merged points stay within F x h of a scanned point: fills
                     holes up to about 2 F h wide (default 1.5; 0: no bound)
  --all-fills        keep the fills that cannot close within the reach too (by default they
                     are taken back: the surface past rounded edges onto faces no view saw,
                     and the partial fills of bands wider than the reach closes)
  --frozen NAME      input array whose nonzero points never move (thin features)
  --no-outliers      skip the outlier removal
  --no-repulsion     skip the repulsion (no hole filling: the paper's Fig. 2 top row)
  --seed S           random seed of the initial particles (default 1)
  --particles-out F  also write the final particles (with normals)
)";

const char* const DemoUsage = R"(usage: consolidate demo [options]
  --shape NAME       built-in shape to scan: sphere, torus, trefoil, twolegs, earedhead, fin,
                     hand, feet, mug, chair, terrain, pieces (default twolegs)
  --points N         target number of scan points (default 200000)
  --out DIR          output folder (default demo-output)
  --seed S           random seed (default 1)
  --samples N        surface samples of the evaluation (default 100000)
Scans the shape from two views with depth noise and 2 % outliers, consolidates the scan, evaluates
both against the true surface and writes DIR/raw.ply, DIR/consolidated.ply, DIR/reference.vtp,
DIR/figures.json and (with a display) DIR/demo.png.
)";

const std::set<std::string> CommonValued = { "threads", "json" };
const std::set<std::string> CommonFlags = { "quiet", "help" };

std::set<std::string> With(std::set<std::string> extra, const std::set<std::string>& common)
{
  extra.insert(common.begin(), common.end());
  return extra;
}

/// A triangle mesh from a file or a built-in shape name.
vtkSmartPointer<vtkPolyData> LoadMesh(const std::string& spec)
{
  vtkSmartPointer<vtkAlgorithm> source;
  vtkNew<vtkSampleShapeSource> shape;
  if (shape->SetShapeByName(spec.c_str()))
  {
    source = shape;
  }
  else
  {
    if (!std::filesystem::exists(spec))
    {
      throw InputError(spec +
        ": no such file, and not a built-in shape (sphere, torus, trefoil, "
        "twolegs, earedhead, fin, hand, feet, mug, chair, terrain, pieces)");
    }
    std::string ext = std::filesystem::path(spec).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (ext == ".stl")
    {
      auto stl = vtkSmartPointer<vtkSTLReader>::New();
      stl->SetFileName(spec.c_str());
      source = stl;
    }
    else if (ext == ".ply" || ext == ".obj" || ext == ".off" || ext == ".vtp" || ext == ".vtu")
    {
      // Our reader, not vtkPLYReader: that one aborts the process on a truncated ascii PLY.
      auto reader = vtkSmartPointer<vtkPointCloudReader>::New();
      reader->SetFileName(spec.c_str());
      reader->ReadFacesOn();
      source = reader;
    }
    else
    {
      throw InputError(
        spec + ": unknown mesh format '" + ext + "' (use .ply .obj .off .stl .vtp .vtu)");
    }
  }
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(source->GetOutputPort());
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  Run(triangles, spec);
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(triangles->GetOutput());
  if (mesh->GetNumberOfPolys() == 0)
  {
    throw InputError(spec + ": the mesh has no triangles");
  }
  return mesh;
}

vtkSmartPointer<vtkPolyData> LoadPoints(const std::string& path)
{
  vtkNew<vtkPointCloudReader> reader;
  reader->SetFileName(path.c_str());
  Progress::Attach(reader, "read");
  Run(reader, path);
  auto points = vtkSmartPointer<vtkPolyData>::New();
  points->ShallowCopy(reader->GetOutput());
  return points;
}

void SavePoints(vtkPolyData* points, const std::string& path)
{
  vtkNew<vtkPointCloudWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(points);
  const int ok = writer->Write();
  MessageCapture::ThrowIfErrors(path);
  if (!ok)
  {
    throw InputError(path + ": could not write");
  }
}

std::string RequireOutput(const Arguments& args)
{
  if (!args.Has("output"))
  {
    throw UsageError("missing -o OUT");
  }
  return args.String("output", "");
}

/// The figures of `evaluate`, with exactly the keys the documentation promises.
Json FiguresJson(vtkPointCloudQuality* q)
{
  Json accuracy;
  accuracy.Number("mean", q->GetAccuracyMean())
    .Number("median", q->GetAccuracyMedian())
    .Number("p95", q->GetAccuracyP95())
    .Number("max", q->GetAccuracyMax());
  Json completeness;
  completeness.Number("0.005", q->GetCompleteness(0))
    .Number("0.01", q->GetCompleteness(1))
    .Number("0.02", q->GetCompleteness(2));
  Json uniformity;
  uniformity.Number("nn_cv", q->GetUniformityCV())
    .Number("p95_over_median", q->GetUniformityP95OverMedian());
  Json figures;
  figures.Integer("points", q->GetNumberOfPoints())
    .Object("accuracy", accuracy)
    .Number("outlier_residue", q->GetOutlierResidue())
    .Object("completeness", completeness)
    .Number("hole_fill", q->GetHoleFill())
    .Object("uniformity", uniformity)
    .Number("chamfer", q->GetChamfer())
    .Number("border_growth", q->GetBorderGrowth())
    .Integer("pieces", q->GetNumberOfPieces())
    .Integer("reference_pieces", q->GetNumberOfReferencePieces());
  return figures;
}

void PrintFigures(vtkPointCloudQuality* q, std::ostream& os)
{
  auto pct = [](double v)
  {
    std::ostringstream s;
    if (std::isfinite(v))
    {
      s << std::fixed << std::setprecision(3) << 100.0 * v << " %";
    }
    else
    {
      s << "n/a";
    }
    return s.str();
  };
  auto num = [](double v)
  {
    std::ostringstream s;
    s << std::setprecision(4) << v;
    return s.str();
  };
  os << "  points                 " << q->GetNumberOfPoints() << "\n"
     << "  accuracy (of diagonal) mean " << pct(q->GetAccuracyMean()) << ", median "
     << pct(q->GetAccuracyMedian()) << ", p95 " << pct(q->GetAccuracyP95()) << ", max "
     << pct(q->GetAccuracyMax()) << "\n"
     << "  outlier residue        " << pct(q->GetOutlierResidue()) << " of points beyond 1 %\n"
     << "  completeness           " << pct(q->GetCompleteness(0)) << " within 0.5 %, "
     << pct(q->GetCompleteness(1)) << " within 1 %, " << pct(q->GetCompleteness(2))
     << " within 2 %\n"
     << "  hole fill              ";
  if (q->GetNumberOfInputConnections(2) == 0)
  {
    os << "n/a (needs the raw scan: --input)\n";
  }
  else
  {
    os << pct(q->GetHoleFill()) << " of the " << q->GetNumberOfHoleSamples()
       << " surface samples the raw scan missed ("
       << pct(static_cast<double>(q->GetNumberOfHoleSamples()) / q->GetNumberOfSurfaceSamples())
       << " of the surface)\n";
  }
  os << "  uniformity             NN CV " << num(q->GetUniformityCV()) << ", p95/median "
     << num(q->GetUniformityP95OverMedian()) << "\n"
     << "  chamfer                " << pct(q->GetChamfer()) << "\n"
     << "  border growth          ";
  if (std::isnan(q->GetBorderGrowth()))
  {
    os << "n/a (the reference has no border)\n";
  }
  else
  {
    os << pct(q->GetBorderGrowth()) << " past the reference's border\n";
  }
  os << "  pieces                 " << q->GetNumberOfPieces() << " (the reference has "
     << q->GetNumberOfReferencePieces() << ")\n";
}

vtkSmartPointer<vtkPointCloudQuality> Evaluate(
  vtkPolyData* points, vtkPolyData* reference, vtkPolyData* raw, const Arguments& args)
{
  auto quality = vtkSmartPointer<vtkPointCloudQuality>::New();
  quality->SetInputData(0, points);
  quality->SetReferenceData(reference);
  if (raw)
  {
    quality->SetRawInputData(raw);
  }
  quality->SetNumberOfSurfaceSamples(static_cast<int>(
    args.Integer("samples", quality->GetNumberOfSurfaceSamples(), 1000, 10000000)));
  quality->SetRandomSeed(static_cast<int>(args.Integer("seed", 1, 0, 2147483647)));
  Progress::Attach(quality, "evaluate");
  Run(quality, "evaluate");
  return quality;
}

vtkSmartPointer<vtkVirtualScanner> MakeScanner(const Arguments& args)
{
  auto scanner = vtkSmartPointer<vtkVirtualScanner>::New();
  scanner->SetNumberOfViews(static_cast<int>(args.Integer("views", 2, 1, 64)));
  scanner->SetElevation(args.Double("elevation", 0.0, -89.0, 89.0));
  scanner->SetTargetNumberOfPoints(args.Integer("points", 200000, 1, 10000000));
  scanner->SetDepthNoise(args.Double("noise", 0.002, 0.0, 0.1));
  scanner->SetOutlierFraction(args.Double("outliers", 0.0, 0.0, 1.0));
  scanner->SetNearOutlierFraction(args.Double("near-outliers", 0.0, 0.0, 1.0));
  scanner->SetNearOutlierRange(args.Double("near-range", 0.02, 0.0, 0.5));
  scanner->SetRandomSeed(static_cast<int>(args.Integer("seed", 1, 0, 2147483647)));
  scanner->SetGenerateTrueNormals(!args.Flag("no-true-normals"));
  return scanner;
}

Json ScanJson(vtkVirtualScanner* scanner, double seconds)
{
  Json j;
  j.Integer("points", scanner->GetOutput()->GetNumberOfPoints())
    .Integer("surface_points", scanner->GetNumberOfSurfacePoints())
    .Integer("outliers", scanner->GetNumberOfOutliers())
    .Integer("near_outliers", scanner->GetNumberOfNearOutliers())
    .Number("seconds", seconds);
  return j;
}

int Scan(const Arguments& args)
{
  const auto mesh = LoadMesh(args.OnlyPositional("MESH"));
  const std::string out = RequireOutput(args);
  auto scanner = MakeScanner(args);
  scanner->SetInputData(mesh);
  Progress::Attach(scanner, "scan");
  const Stopwatch clock;
  Run(scanner, "scan");
  const double seconds = clock.Seconds();
  SavePoints(scanner->GetOutput(), out);
  std::cout << "scan: " << scanner->GetOutput()->GetNumberOfPoints() << " points ("
            << scanner->GetNumberOfSurfacePoints() << " on the surface, "
            << scanner->GetNumberOfOutliers() << " outliers, " << scanner->GetNumberOfNearOutliers()
            << " near outliers) in " << std::setprecision(3) << seconds << " s -> " << out << "\n";
  if (args.Has("json"))
  {
    ScanJson(scanner, seconds).Save(args.String("json", ""));
  }
  return 0;
}

int EvaluateCommand(const Arguments& args)
{
  const std::string pointsPath = args.OnlyPositional("POINTS");
  if (!args.Has("reference"))
  {
    throw UsageError("missing --reference MESH");
  }
  const auto points = LoadPoints(pointsPath);
  const auto reference = LoadMesh(args.String("reference", ""));
  vtkSmartPointer<vtkPolyData> raw;
  if (args.Has("input"))
  {
    raw = LoadPoints(args.String("input", ""));
  }
  const auto quality = Evaluate(points, reference, raw, args);
  std::cout << pointsPath << ":\n";
  PrintFigures(quality, std::cout);
  if (args.Has("json"))
  {
    FiguresJson(quality).Save(args.String("json", ""));
  }
  return 0;
}

int Convert(const Arguments& args)
{
  const std::string in = args.OnlyPositional("IN");
  const std::string out = RequireOutput(args);
  const auto points = LoadPoints(in);
  SavePoints(points, out);
  std::cout << "convert: " << points->GetNumberOfPoints() << " points " << in << " -> " << out
            << "\n";
  return 0;
}

int Outliers(const Arguments& args)
{
  const std::string in = args.OnlyPositional("IN");
  const std::string out = RequireOutput(args);
  const auto points = LoadPoints(in);
  vtkNew<vtkMeanShiftOutlierRemoval> removal;
  removal->SetInputData(points);
  removal->SetNumberOfNeighbors(static_cast<int>(args.Integer("k", 20, 1, 256)));
  removal->SetNumberOfShifts(static_cast<int>(args.Integer("shifts", 3, 1, 100)));
  removal->SetThresholdFactor(args.Double("threshold", 3.0, 1e-6, 100.0));
  removal->SetGenerateOutliers(args.Has("outliers-out"));
  Progress::Attach(removal, "outliers");
  const Stopwatch clock;
  Run(removal, "outliers");
  const double seconds = clock.Seconds();
  SavePoints(removal->GetOutput(), out);
  if (args.Has("outliers-out"))
  {
    SavePoints(removal->GetOutput(1), args.String("outliers-out", ""));
  }
  std::cout << "outliers: removed " << removal->GetNumberOfRemovedPoints() << " of "
            << points->GetNumberOfPoints() << " points in " << std::setprecision(3) << seconds
            << " s -> " << out << "\n";
  if (args.Has("json"))
  {
    Json j;
    j.Integer("points_in", points->GetNumberOfPoints())
      .Integer("removed", removal->GetNumberOfRemovedPoints())
      .Integer("points_out", removal->GetOutput()->GetNumberOfPoints())
      .Number("seconds", seconds);
    j.Save(args.String("json", ""));
  }
  return 0;
}

int Wlop(const Arguments& args)
{
  const std::string in = args.OnlyPositional("IN");
  const std::string out = RequireOutput(args);
  const auto points = LoadPoints(in);
  vtkNew<vtkWLOPFilter> wlop;
  wlop->SetInputData(points);
  wlop->SetParticleFraction(args.Double("fraction", 0.05, 1e-6, 1.0));
  wlop->SetNumberOfParticles(args.Integer("particles", 0, 0, 100000000));
  wlop->SetRepulsionMu(args.Double("mu", 0.45, 0.0, 0.4999));
  wlop->SetSupportRadius(args.Double("radius", 0.0, 0.0, 1e300));
  wlop->SetNumberOfIterations(static_cast<int>(args.Integer("iterations", 20, 1, 10000)));
  wlop->SetRandomSeed(static_cast<int>(args.Integer("seed", 1, 0, 2147483647)));
  wlop->SetCompensateDrawDensity(args.Flag("even-start"));
  wlop->SetFinalProjection(!args.Flag("no-projection"));
  Progress::Attach(wlop, "wlop");
  const Stopwatch clock;
  Run(wlop, "wlop");
  const double seconds = clock.Seconds();
  SavePoints(wlop->GetOutput(), out);
  std::cout << "wlop: " << wlop->GetOutput()->GetNumberOfPoints() << " particles from "
            << points->GetNumberOfPoints() << " points, h = " << wlop->GetComputedSupportRadius()
            << " (Lavg " << wlop->GetComputedAverageSpacing() << "), "
            << wlop->GetNumberOfIterationsRun() << " iterations, last move "
            << wlop->GetFinalMaximumMove() << ", " << std::setprecision(3) << seconds << " s -> "
            << out << "\n";
  if (args.Has("json"))
  {
    Json j;
    j.Integer("points_in", points->GetNumberOfPoints())
      .Integer("particles", wlop->GetOutput()->GetNumberOfPoints())
      .Number("support_radius", wlop->GetComputedSupportRadius())
      .Number("average_spacing", wlop->GetComputedAverageSpacing())
      .Integer("iterations", wlop->GetNumberOfIterationsRun())
      .Number("final_max_move", wlop->GetFinalMaximumMove())
      .Number("seconds", seconds);
    j.Save(args.String("json", ""));
  }
  return 0;
}

// The normals filter configured from the command line (normals, and repulse without normals).
vtkSmartPointer<vtkOrientedNormalEstimation> MakeNormals(const Arguments& args)
{
  auto normals = vtkSmartPointer<vtkOrientedNormalEstimation>::New();
  normals->SetNumberOfNeighbors(static_cast<int>(args.Integer("k", 20, 2, 256)));
  const std::string fit = args.String("fit", "plane");
  if (!normals->SetFitOrderByName(fit.c_str()))
  {
    throw UsageError("--fit: unknown fit '" + fit + "'");
  }
  const std::string orientation = args.String("orientation", "mst");
  if (!normals->SetOrientationModeByName(orientation.c_str()))
  {
    throw UsageError("--orientation: unknown mode '" + orientation + "'");
  }
  if (args.Has("viewpoint"))
  {
    double v[3];
    char tail = 0;
    if (std::sscanf(
          args.String("viewpoint", "").c_str(), "%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &tail) != 3)
    {
      throw UsageError("--viewpoint: expected X,Y,Z");
    }
    normals->SetViewpoint(v);
  }
  normals->SetFlipNormals(args.Flag("flip"));
  return normals;
}

int NormalsCommand(const Arguments& args)
{
  const std::string in = args.OnlyPositional("IN");
  const std::string out = RequireOutput(args);
  const auto points = LoadPoints(in);
  auto normals = MakeNormals(args);
  normals->SetInputData(points);
  Progress::Attach(normals, "normals");
  const Stopwatch clock;
  Run(normals, "normals");
  const double seconds = clock.Seconds();
  SavePoints(normals->GetOutput(), out);
  std::cout << "normals: " << points->GetNumberOfPoints()
            << " points, k = " << normals->GetComputedNumberOfNeighbors() << ", "
            << normals->GetNumberOfComponents() << " components, "
            << normals->GetNumberOfDegeneratePoints() << " degenerate, " << std::setprecision(3)
            << seconds << " s -> " << out << "\n";
  if (args.Has("json"))
  {
    Json j;
    j.Integer("points", points->GetNumberOfPoints())
      .Integer("neighbors", normals->GetComputedNumberOfNeighbors())
      .Integer("components", normals->GetNumberOfComponents())
      .Integer("degenerate", normals->GetNumberOfDegeneratePoints())
      .Number("seconds", seconds);
    j.Save(args.String("json", ""));
  }
  return 0;
}

int Repulse(const Arguments& args)
{
  const std::string in = args.OnlyPositional("IN");
  const std::string out = RequireOutput(args);
  vtkSmartPointer<vtkPolyData> particles = LoadPoints(in);
  double normalSeconds = 0.0;
  if (!particles->GetPointData()->GetNormals() && !particles->GetPointData()->GetArray("Normals"))
  {
    auto normals = MakeNormals(args);
    normals->SetInputData(particles);
    Progress::Attach(normals, "normals");
    const Stopwatch clock;
    Run(normals, "normals");
    normalSeconds = clock.Seconds();
    particles = vtkSmartPointer<vtkPolyData>::New();
    particles->ShallowCopy(normals->GetOutput());
  }
  vtkNew<vtkAPSSRepulsion> repulsion;
  repulsion->SetInputData(particles);
  repulsion->SetNumberOfIterations(static_cast<int>(args.Integer("iterations", 40, 0, 10000)));
  repulsion->SetRepulsionMu(args.Double("mu", 0.45, 0.0, 0.4999));
  repulsion->SetSupportRadius(args.Double("radius", 0.0, 0.0, 1e300));
  if (args.Flag("arc-length"))
  {
    repulsion->SetAngleModeToArcLength();
  }
  Progress::Attach(repulsion, "repulse");
  const Stopwatch clock;
  Run(repulsion, "repulse");
  const double seconds = clock.Seconds();
  SavePoints(repulsion->GetOutput(), out);
  std::cout << "repulse: " << particles->GetNumberOfPoints()
            << " particles, h = " << repulsion->GetComputedSupportRadius() << ", "
            << repulsion->GetNumberOfIterationsRun() << " iterations, largest move "
            << repulsion->GetLargestMove() << ", " << repulsion->GetNumberOfStuckParticles()
            << " stuck, " << std::setprecision(3) << seconds << " s -> " << out << "\n";
  if (args.Has("json"))
  {
    Json j;
    j.Integer("particles", particles->GetNumberOfPoints())
      .Number("support_radius", repulsion->GetComputedSupportRadius())
      .Integer("iterations", repulsion->GetNumberOfIterationsRun())
      .Number("largest_move", repulsion->GetLargestMove())
      .Integer("stuck", repulsion->GetNumberOfStuckParticles())
      .Number("normal_seconds", normalSeconds)
      .Number("seconds", seconds);
    j.Save(args.String("json", ""));
  }
  return 0;
}

int RunCommand(const Arguments& args)
{
  const std::string in = args.OnlyPositional("IN");
  const std::string out = RequireOutput(args);
  const auto points = LoadPoints(in);
  vtkSmartPointer<vtkPolyData> reference;
  if (args.Has("reference"))
  {
    reference = LoadMesh(args.String("reference", ""));
  }
  vtkNew<vtkIterativeConsolidation> consolidation;
  consolidation->SetInputData(points);
  const std::string mode = args.String("mode", "consolidated");
  if (mode != "consolidated" && mode != "augmented")
  {
    throw UsageError("--mode: '" + mode + "' is neither consolidated nor augmented");
  }
  consolidation->SetOutputMode(mode == "consolidated" ? vtkIterativeConsolidation::CONSOLIDATED
                                                      : vtkIterativeConsolidation::AUGMENTED);
  consolidation->SetTargetSpacing(args.Double("spacing", 0.0, 0.0, 1e300));
  consolidation->SetParticleFraction(args.Double("fraction", 0.0, 0.0, 1.0));
  consolidation->SetRepulsionMu(args.Double("mu", 0.45, 0.0, 0.4999));
  consolidation->SetSupportRadius(args.Double("radius", 0.0, 0.0, 1e300));
  consolidation->SetWLOPIterations(static_cast<int>(args.Integer("wlop-iterations", 20, 1, 1000)));
  consolidation->SetRepulsionIterations(
    static_cast<int>(args.Integer("repulsion-iterations", 40, 0, 10000)));
  consolidation->SetMaximumNumberOfIterations(static_cast<int>(args.Integer("passes", 10, 1, 100)));
  consolidation->SetStopFraction(args.Double("stop", 0.005, 0.0, 1.0));
  consolidation->SetWakeFactor(args.Double("wake", 2.0, 0.0, 10.0));
  consolidation->SetReachFactor(args.Double("reach", consolidation->GetReachFactor(), 0.0, 100.0));
  if (args.Has("frozen"))
  {
    consolidation->SetFrozenArrayName(args.String("frozen", "").c_str());
  }
  consolidation->SetEnableOutlierRemoval(!args.Flag("no-outliers"));
  consolidation->SetEnableRepulsion(!args.Flag("no-repulsion"));
  consolidation->SetOnlyClosingFills(!args.Flag("all-fills"));
  consolidation->SetRandomSeed(static_cast<int>(args.Integer("seed", 1, 0, 2147483647)));
  Progress::Attach(consolidation, "consolidate");
  const Stopwatch clock;
  Run(consolidation, "consolidate");
  const double seconds = clock.Seconds();
  vtkPolyData* result = consolidation->GetOutput();
  SavePoints(result, out);
  if (args.Has("particles-out"))
  {
    SavePoints(consolidation->GetOutput(1), args.String("particles-out", ""));
  }

  vtkFieldData* fd = result->GetFieldData();
  const auto column = [fd](const char* name, vtkIdType pass)
  { return static_cast<long long>(fd->GetArray(name)->GetComponent(pass, 0)); };
  std::cout << "run: " << points->GetNumberOfPoints() << " points in, "
            << result->GetNumberOfPoints() << " out (" << mode
            << "), h = " << consolidation->GetComputedSupportRadius() << ", "
            << consolidation->GetNumberOfIterationsRun() << " passes, " << std::setprecision(3)
            << seconds << " s -> " << out << "\n";
  std::cout << "  pass  particles  alive  outlier particles  outlier points  up-sampled  merged"
               "  seconds\n";
  for (vtkIdType pass = 0; pass < consolidation->GetNumberOfIterationsRun(); ++pass)
  {
    std::cout << std::setw(6) << pass << std::setw(11) << column("PassParticles", pass)
              << std::setw(7) << column("PassAlive", pass) << std::setw(19)
              << column("PassOutliersRemoved", pass) << std::setw(16)
              << column("PassPointsRemoved", pass) << std::setw(12) << column("PassInserted", pass)
              << std::setw(8) << column("PassMerged", pass) << std::setw(9) << std::fixed
              << std::setprecision(2) << fd->GetArray("PassSeconds")->GetComponent(pass, 0)
              << std::defaultfloat << "\n";
  }
  std::cout << "  far particles projected onto the wide quadric: "
            << consolidation->GetNumberOfProjectedParticles() << "\n"
            << "  particles on no surface (curves, scattered volumes): " << std::fixed
            << std::setprecision(1) << 100.0 * consolidation->GetNonSurfaceFraction() << " %\n"
            << std::defaultfloat << "  sensor positions that keep the fills off what they saw: "
            << consolidation->GetNumberOfSensors() << "\n";
  if (consolidation->GetOnlyClosingFills())
  {
    std::cout << "  particles taken back from fills that cannot close: "
              << consolidation->GetNumberOfOpenFrontParticles() << "\n";
  }
  std::cout << "  rim particles moved back to the data's edge: "
            << consolidation->GetNumberOfRimParticles() << "\n";
  vtkSmartPointer<vtkPointCloudQuality> quality;
  if (reference)
  {
    quality = Evaluate(result, reference, points, args);
    std::cout << "quality against the reference:\n";
    PrintFigures(quality, std::cout);
  }
  if (args.Has("json"))
  {
    Json j;
    j.Integer("points_in", points->GetNumberOfPoints())
      .Integer("points_out", result->GetNumberOfPoints())
      .Text("mode", mode)
      .Number("support_radius", consolidation->GetComputedSupportRadius())
      .Number("average_spacing", consolidation->GetComputedAverageSpacing())
      .Number("particle_fraction", consolidation->GetComputedParticleFraction())
      .Number("target_spacing", consolidation->GetComputedTargetSpacing())
      .Integer("passes", consolidation->GetNumberOfIterationsRun())
      .Integer("outlier_particles", consolidation->GetNumberOfOutlierParticles())
      .Integer("outlier_points", consolidation->GetNumberOfOutlierPoints())
      .Integer("merged_points", consolidation->GetNumberOfMergedPoints())
      .Integer("projected_particles", consolidation->GetNumberOfProjectedParticles())
      .Number("non_surface_fraction", consolidation->GetNonSurfaceFraction())
      .Integer("sensors", consolidation->GetNumberOfSensors())
      .Integer("open_front_particles", consolidation->GetNumberOfOpenFrontParticles())
      .Integer("rim_particles", consolidation->GetNumberOfRimParticles())
      .Number("seconds", seconds);
    if (quality)
    {
      j.Object("quality", FiguresJson(quality));
    }
    j.Save(args.String("json", ""));
  }
  return 0;
}

int Demo(const Arguments& args)
{
  if (!args.Positional().empty())
  {
    throw UsageError("demo takes no positional argument");
  }
  const std::string shapeName = args.String("shape", "twolegs");
  const std::filesystem::path dir = args.String("out", "demo-output");
  std::filesystem::create_directories(dir);

  vtkNew<vtkSampleShapeSource> shape;
  if (!shape->SetShapeByName(shapeName.c_str()))
  {
    throw UsageError("--shape: unknown shape '" + shapeName + "'");
  }
  Run(shape, "shape");
  vtkNew<vtkPolyData> reference;
  reference->ShallowCopy(shape->GetOutput());

  auto scanner = MakeScanner(args);
  scanner->SetOutlierFraction(0.02); // the demo shows a realistic dirty scan
  scanner->SetInputData(reference);
  Progress::Attach(scanner, "scan");
  const Stopwatch scanClock;
  Run(scanner, "scan");
  const double scanSeconds = scanClock.Seconds();
  vtkPolyData* raw = scanner->GetOutput();

  const std::string rawPath = (dir / "raw.ply").string();
  SavePoints(raw, rawPath);
  vtkNew<vtkXMLPolyDataWriter> meshWriter;
  meshWriter->SetFileName((dir / "reference.vtp").string().c_str());
  meshWriter->SetInputData(reference);
  // Inline data, as vtkPointCloudWriter writes: VTK 9.2 reads appended data with no expat of today.
  meshWriter->SetDataModeToBinary();
  meshWriter->Write();
  MessageCapture::ThrowIfErrors("writing the reference mesh");

  std::cout << "demo: scanned the built-in '" << shapeName << "' from "
            << scanner->GetNumberOfViews() << " views: " << raw->GetNumberOfPoints() << " points ("
            << scanner->GetNumberOfOutliers() << " outliers) in " << std::setprecision(3)
            << scanSeconds << " s\n";
  const Stopwatch evalClock;
  const auto quality = Evaluate(raw, reference, raw, args);
  std::cout << "raw scan vs the true surface (" << std::setprecision(3) << evalClock.Seconds()
            << " s):\n";
  PrintFigures(quality, std::cout);

  vtkNew<vtkIterativeConsolidation> consolidation;
  consolidation->SetInputData(raw);
  Progress::Attach(consolidation, "consolidate");
  const Stopwatch runClock;
  Run(consolidation, "consolidate");
  const double runSeconds = runClock.Seconds();
  vtkPolyData* result = consolidation->GetOutput();
  const std::string resultPath = (dir / "consolidated.ply").string();
  SavePoints(result, resultPath);
  std::cout << "consolidated in " << consolidation->GetNumberOfIterationsRun() << " passes, "
            << std::setprecision(3) << runSeconds << " s: " << result->GetNumberOfPoints()
            << " points with normals\n";
  const auto consolidated = Evaluate(result, reference, raw, args);
  std::cout << "consolidated vs the true surface:\n";
  PrintFigures(consolidated, std::cout);

  Json j;
  j.Text("shape", shapeName)
    .Object("scan", ScanJson(scanner, scanSeconds))
    .Object("raw", FiguresJson(quality))
    .Object("consolidated", FiguresJson(consolidated))
    .Object("consolidation",
      Json()
        .Integer("passes", consolidation->GetNumberOfIterationsRun())
        .Number("support_radius", consolidation->GetComputedSupportRadius())
        .Integer("outlier_particles", consolidation->GetNumberOfOutlierParticles())
        .Integer("outlier_points", consolidation->GetNumberOfOutlierPoints())
        .Integer("merged_points", consolidation->GetNumberOfMergedPoints())
        .Integer("projected_particles", consolidation->GetNumberOfProjectedParticles())
        .Number("seconds", runSeconds));
  const std::string jsonPath = args.String("json", (dir / "figures.json").string());
  j.Save(jsonPath);
  std::cout << "wrote " << rawPath << ", " << resultPath << ", " << (dir / "reference.vtp").string()
            << ", " << jsonPath;
  if (CanRender())
  {
    const std::string png = (dir / "demo.png").string();
    // The true surface (its mesh vertices), the scan and the result: what the scanner missed and
    // what the consolidation filled.
    RenderPanels(
      { { reference, "true surface" },
        { raw, "raw scan: " + std::to_string(raw->GetNumberOfPoints()) + " points" },
        { result, "consolidated: " + std::to_string(result->GetNumberOfPoints()) + " points" } },
      png);
    std::cout << ", " << png;
  }
  else
  {
    std::cout << " (no display: PNG skipped; run under xvfb-run -a -s -noreset for one)";
  }
  std::cout << "\n";
  return 0;
}

struct Command
{
  std::function<int(const Arguments&)> Run;
  std::set<std::string> Valued;
  std::set<std::string> Flags;
  const char* Help;
};

} // namespace

int main(int argc, char** argv)
{
  const std::map<std::string, Command> commands = {
    { "scan",
      { Scan,
        { "output", "views", "elevation", "points", "noise", "outliers", "near-outliers",
          "near-range", "seed" },
        { "no-true-normals" }, ScanUsage } },
    { "evaluate",
      { EvaluateCommand, { "reference", "input", "samples", "seed" }, {}, EvaluateUsage } },
    { "convert", { Convert, { "output" }, {}, ConvertUsage } },
    { "outliers",
      { Outliers, { "output", "k", "shifts", "threshold", "outliers-out" }, {}, OutliersUsage } },
    { "wlop",
      { Wlop, { "output", "fraction", "particles", "mu", "radius", "iterations", "seed" },
        { "even-start", "no-projection" }, WlopUsage } },
    { "normals",
      { NormalsCommand, { "output", "k", "fit", "orientation", "viewpoint" }, { "flip" },
        NormalsUsage } },
    { "repulse",
      { Repulse, { "output", "iterations", "mu", "radius", "k", "fit", "orientation", "viewpoint" },
        { "arc-length", "flip" }, RepulseUsage } },
    { "run",
      { RunCommand,
        { "output", "reference", "mode", "spacing", "fraction", "mu", "radius", "wlop-iterations",
          "repulsion-iterations", "passes", "stop", "wake", "reach", "frozen", "seed",
          "particles-out", "samples" },
        { "no-outliers", "no-repulsion", "all-fills" }, RunUsage } },
    { "demo", { Demo, { "shape", "points", "out", "seed", "samples" }, {}, DemoUsage } },
  };
#if defined(__GLIBC__)
  // glibc raises its mmap threshold to the size of every large block freed (up to 32 MiB), so
  // after the first stage the filters' arrays of 1-30 MB come from the heap, which keeps their
  // pages when they are freed. A fixed threshold maps the largest and gives them back. Not
  // lower: a mapped block is zeroed page by page at its first touch, and two threads faulting
  // pages in wait on each other. `consolidate run` on 200k points, peak resident memory and
  // seconds at 2 threads: glibc's default 185-195 MiB, 9.5 s; 16 MiB 182-185 MiB, 9.5 s; 4
  // MiB 171 MiB, 10.3 s.
  mallopt(M_MMAP_THRESHOLD, 16 << 20);
  // A fixed mmap threshold also fixes the trim threshold at its default, 128 KiB: every array
  // freed at the top of the heap gave its pages back, and the next stage faulted them in again
  // (80-100k page faults a run). Never trimmed: 34-36k, 0.4-0.7 s less at 2 threads (three
  // alternating runs: 7.2-8.3 s against 7.7-8.9 s). The heap keeps what a stage freed, so the
  // peak rose 5-10 MiB (198-208 against 190-199 MiB), until the grids' 32-bit offsets took it
  // back to 188-196 MiB (Kernels/BucketedPoints.h).
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
  MessageCapture::Install();
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" ||
    std::string(argv[1]) == "help")
  {
    std::cout << Usage;
    return argc < 2 ? 2 : 0;
  }
  const auto it = commands.find(argv[1]);
  if (it == commands.end())
  {
    std::cerr << "consolidate: unknown command '" << argv[1] << "'\n\n" << Usage;
    return 2;
  }
  const Command& command = it->second;
  try
  {
    const Arguments args(std::vector<std::string>(argv + 2, argv + argc),
      With(command.Valued, CommonValued), With(command.Flags, CommonFlags));
    if (args.Flag("help"))
    {
      std::cout << command.Help;
      return 0;
    }
    Progress::SetEnabled(!args.Flag("quiet"));
    vtkPointCloudUtilities::ConfigureThreads(static_cast<int>(args.Integer("threads", 0, 0, 1024)));
    return command.Run(args);
  }
  catch (const UsageError& e)
  {
    std::cerr << "consolidate " << argv[1] << ": " << e.what() << "\n\n" << command.Help;
    return 2;
  }
  catch (const InputError& e)
  {
    std::cerr << "consolidate " << argv[1] << ": error: " << e.what() << "\n";
    return 1;
  }
  catch (const std::exception& e) // e.g. std::filesystem: an output folder that cannot be made
  {
    std::cerr << "consolidate " << argv[1] << ": error: " << e.what() << "\n";
    return 1;
  }
}
