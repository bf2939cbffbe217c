// The whole-pipeline peer of scripts/bench (issue 5, "Speed"): CGAL's usual consolidation chain
// on the same scan as `consolidate run`, with the same particle count, support radius and
// neighbour count, up-sampled to about as many points as ours, so that the bench can print the
// seconds of each stage, the peak memory and the quality of both outputs. Bench-only; never part
// of the module, the tests or CI.
//
// usage: cgal_pipeline IN.xyz OUT.xyz --particles N --radius H --output-points M [--k 20]
//                      [--iterations 20] [--threads T]
// Stages (seconds of each, no file I/O):
//   outliers  compute_average_spacing + remove_outliers on the scan: k neighbours, every point
//             whose neighbours lie farther than 2 x the average spacing on average (CGAL's own
//             example: threshold_percent 100, threshold_distance 2 x spacing);
//   wlop      wlop_simplify_and_regularize_point_set: N particles (select_percentage of the cleaned
//             points), neighbor_radius H, the iterations given;
//   normals   jet_estimate_normals, k neighbours;
//   orient    mst_orient_normals, k neighbours (sequential in CGAL);
//   upsample  edge_aware_upsample_point_set to M points in all (particles included),
//             neighbor_radius H, sharpness_angle 25 and edge_sensitivity 0 (CGAL's example for a
//             smooth surface: no priority for sharp edges, which our shapes do not have); CGAL's
//             up-sampling is sequential apart from one average-spacing call.
// Parallel stages use Parallel_tag + TBB at more than one thread. Writes the particles and the
// inserted points as "x y z nx ny nz" and prints one JSON line with the counts, the wall and CPU
// seconds of each stage, the points mst_orient_normals left unoriented and the peak memory.
#include "PeerSupport.h"

#include <CGAL/compute_average_spacing.h>
#include <CGAL/edge_aware_upsample_point_set.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/property_map.h>
#include <CGAL/remove_outliers.h>
#include <CGAL/version.h>
#include <CGAL/wlop_simplify_and_regularize_point_set.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#ifndef CGAL_LINKED_WITH_TBB
#error "CGAL's Parallel_tag needs TBB (CGAL::TBB_support)"
#endif
#ifndef CGAL_EIGEN3_ENABLED
#error "CGAL's jet fitting needs Eigen (CGAL::Eigen3_support)"
#endif

using peer::Point;
using Vector = peer::Kernel::Vector_3;
using PointNormal = std::pair<Point, Vector>;

namespace
{
// Wall and CPU seconds of one stage.
struct StageTime
{
  const char* Name;
  double Seconds;
  double CPUSeconds;
};

template<typename Function>
StageTime Time(const char* name, Function&& f)
{
  const std::clock_t cpu0 = std::clock();
  const auto wall0 = std::chrono::steady_clock::now();
  f();
  return { name, std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(),
    static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC };
}

// The stages, with the concurrency tag chosen once by the thread count.
template<typename Tag>
std::vector<StageTime> Run(std::vector<Point>& points, std::vector<PointNormal>& output,
  double particles, double radius, std::size_t outputPoints, unsigned int k,
  unsigned int iterations, std::size_t& outliers, std::size_t& relaxedCount,
  std::size_t& unoriented)
{
  std::vector<StageTime> stages;
  stages.push_back(Time("outliers",
    [&]
    {
      const double spacing = CGAL::compute_average_spacing<Tag>(points, k);
      const auto first = CGAL::remove_outliers<Tag>(
        points, k, CGAL::parameters::threshold_percent(100.0).threshold_distance(2.0 * spacing));
      outliers = static_cast<std::size_t>(std::distance(first, points.end()));
      points.erase(first, points.end());
    }));
  if (particles > static_cast<double>(points.size()))
  {
    throw std::runtime_error("fewer points left after the outlier removal than particles");
  }
  std::vector<Point> relaxed;
  stages.push_back(Time("wlop",
    [&]
    {
      // CGAL keeps floor(size * percentage / 100) samples: half a particle above the count so that
      // rounding cannot drop one.
      const double percentage = 100.0 * (particles + 0.5) / static_cast<double>(points.size());
      CGAL::wlop_simplify_and_regularize_point_set<Tag>(points, std::back_inserter(relaxed),
        CGAL::parameters::select_percentage(std::min(100.0, percentage))
          .neighbor_radius(radius)
          .number_of_iterations(iterations)
          .require_uniform_sampling(false));
    }));
  relaxedCount = relaxed.size();
  std::vector<PointNormal> particleSet;
  particleSet.reserve(relaxed.size());
  for (const Point& p : relaxed)
  {
    particleSet.emplace_back(p, Vector(0, 0, 0));
  }
  const auto maps = CGAL::parameters::point_map(CGAL::First_of_pair_property_map<PointNormal>())
                      .normal_map(CGAL::Second_of_pair_property_map<PointNormal>());
  stages.push_back(Time("normals", [&] { CGAL::jet_estimate_normals<Tag>(particleSet, k, maps); }));
  stages.push_back(Time("orient",
    [&]
    {
      const auto first = CGAL::mst_orient_normals(particleSet, k, maps);
      unoriented = static_cast<std::size_t>(std::distance(first, particleSet.end()));
    }));
  output = particleSet;
  stages.push_back(Time("upsample",
    [&]
    {
      if (outputPoints > particleSet.size())
      {
        CGAL::edge_aware_upsample_point_set<Tag>(particleSet, std::back_inserter(output),
          maps.sharpness_angle(25.0)
            .edge_sensitivity(0.0)
            .neighbor_radius(radius)
            .number_of_output_points(outputPoints));
      }
    }));
  return stages;
}
} // namespace

int main(int argc, char** argv)
{
  try
  {
    if (argc < 3 || argc % 2 == 0)
    {
      throw std::runtime_error("usage: cgal_pipeline IN.xyz OUT.xyz --particles N --radius H "
                               "--output-points M [--k 20] [--iterations 20] [--threads T]");
    }
    std::vector<Point> points = peer::ReadXYZ(argv[1]);
    const std::size_t pointsIn = points.size();
    const double particles = std::stod(peer::Option(argc, argv, 3, "particles", ""));
    const double radius = std::stod(peer::Option(argc, argv, 3, "radius", ""));
    const long long outputPoints = std::stoll(peer::Option(argc, argv, 3, "output-points", ""));
    const int k = std::stoi(peer::Option(argc, argv, 3, "k", "20"));
    const int iterations = std::stoi(peer::Option(argc, argv, 3, "iterations", "20"));
    const int threads = std::stoi(peer::Option(argc, argv, 3, "threads", "1"));
    if (points.size() <= static_cast<std::size_t>(k) || particles < 1 ||
      particles > points.size() || !(radius > 0) || outputPoints < 1 || k < 2 || iterations < 1 ||
      threads < 1)
    {
      throw std::runtime_error("bad input or parameters");
    }

    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    std::vector<PointNormal> output;
    std::size_t outliers = 0;
    std::size_t relaxed = 0;
    std::size_t unoriented = 0;
    const auto run = [&](auto tag)
    {
      return Run<decltype(tag)>(points, output, particles, radius,
        static_cast<std::size_t>(outputPoints), static_cast<unsigned int>(k),
        static_cast<unsigned int>(iterations), outliers, relaxed, unoriented);
    };
    const std::vector<StageTime> stages =
      threads == 1 ? run(CGAL::Sequential_tag()) : run(CGAL::Parallel_tag());

    std::ofstream out(argv[2]);
    out << std::setprecision(17);
    for (const auto& [p, n] : output)
    {
      out << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << n.x() << ' ' << n.y() << ' ' << n.z()
          << '\n';
    }
    if (!out)
    {
      throw std::runtime_error(std::string("cannot write ") + argv[2]);
    }
    double seconds = 0;
    double cpuSeconds = 0;
    for (const StageTime& s : stages)
    {
      seconds += s.Seconds;
      cpuSeconds += s.CPUSeconds;
    }
    std::cout << std::setprecision(6) << "{\"cgal_version\": \"" << CGAL_VERSION_STR
              << "\", \"points_in\": " << pointsIn << ", \"outliers_removed\": " << outliers
              << ", \"particles\": " << relaxed << ", \"unoriented\": " << unoriented
              << ", \"points_out\": " << output.size() << ", \"threads\": " << threads
              << ", \"seconds\": " << seconds << ", \"cpu_seconds\": " << cpuSeconds;
    for (const StageTime& s : stages)
    {
      std::cout << ", \"" << s.Name << "_seconds\": " << s.Seconds << ", \"" << s.Name
                << "_cpu_seconds\": " << s.CPUSeconds;
    }
    std::cout << ", \"peak_memory_mib\": " << peer::PeakMemoryMiB() << "}\n";
    return 0;
  }
  catch (const std::exception& e)
  {
    std::cerr << "cgal_pipeline: " << e.what() << "\n";
    return 1;
  }
}
