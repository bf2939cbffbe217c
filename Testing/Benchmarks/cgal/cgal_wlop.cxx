// The peer of scripts/bench (issue 3, "Speed"): CGAL's wlop_simplify_and_regularize_point_set on
// the same scan, particle count, iteration count and support radius as `consolidate wlop`, so
// the bench can print the time ratio and the quality of both outputs. Bench-only; never part of
// the module, the tests or CI.
//
// usage: cgal_wlop IN.xyz OUT.xyz --particles N --radius H [--iterations 20] [--threads T]
// Reads ascii XYZ (the first three numbers of each line; `consolidate convert` writes it), writes
// the particles as ascii XYZ and prints one JSON line. "seconds" is the wall time of the WLOP call
// alone (CGAL builds its kd-trees inside it); "cpu_seconds" is the process CPU time over the same
// call, so cpu_seconds / seconds shows how many cores it had; "thread_cpu_seconds" splits that
// CPU time by thread (busiest first), which shows whether TBB's workers really shared the work
// even when other jobs take the cores.
#include "PeerSupport.h"

#include <CGAL/version.h>
#include <CGAL/wlop_simplify_and_regularize_point_set.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef CGAL_LINKED_WITH_TBB
#error "CGAL's Parallel_tag needs TBB (CGAL::TBB_support)"
#endif

using peer::Point;

int main(int argc, char** argv)
{
  try
  {
    if (argc < 3 || argc % 2 == 0)
    {
      throw std::runtime_error("usage: cgal_wlop IN.xyz OUT.xyz --particles N --radius H "
                               "[--iterations 20] [--threads T]");
    }
    std::vector<Point> points = peer::ReadXYZ(argv[1]);
    const double particles = std::stod(peer::Option(argc, argv, 3, "particles", ""));
    const double radius = std::stod(peer::Option(argc, argv, 3, "radius", ""));
    const int iterations = std::stoi(peer::Option(argc, argv, 3, "iterations", "20"));
    const int threads = std::stoi(peer::Option(argc, argv, 3, "threads", "1"));
    if (points.empty() || particles < 1 || particles > points.size() || !(radius > 0) ||
      iterations < 1 || threads < 1)
    {
      throw std::runtime_error("bad input or parameters");
    }
    // CGAL keeps floor(size * percentage / 100) samples: aim half a particle above the count so
    // that rounding cannot drop one and both tools relax exactly as many particles.
    const double percentage =
      std::min(100.0, 100.0 * (particles + 0.5) / static_cast<double>(points.size()));

    std::vector<Point> output;
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const auto params = CGAL::parameters::select_percentage(percentage)
                          .neighbor_radius(radius)
                          .number_of_iterations(static_cast<unsigned int>(iterations))
                          .require_uniform_sampling(false);
    const std::map<std::string, double> threads0 = peer::ThreadCPUSeconds();
    const std::clock_t cpu0 = std::clock();
    const auto wall0 = std::chrono::steady_clock::now();
    if (threads == 1)
    {
      CGAL::wlop_simplify_and_regularize_point_set<CGAL::Sequential_tag>(
        points, std::back_inserter(output), params);
    }
    else
    {
      CGAL::wlop_simplify_and_regularize_point_set<CGAL::Parallel_tag>(
        points, std::back_inserter(output), params);
    }
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double cpuSeconds = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
    std::vector<double> perThread;
    for (const auto& [id, total] : peer::ThreadCPUSeconds())
    {
      const auto before = threads0.find(id);
      perThread.push_back(total - (before == threads0.end() ? 0.0 : before->second));
    }
    std::sort(perThread.rbegin(), perThread.rend());

    std::ofstream out(argv[2]);
    out << std::setprecision(17);
    for (const Point& p : output)
    {
      out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
    if (!out)
    {
      throw std::runtime_error(std::string("cannot write ") + argv[2]);
    }
    std::cout << std::setprecision(6) << "{\"cgal_version\": \"" << CGAL_VERSION_STR
              << "\", \"points_in\": " << points.size() << ", \"particles\": " << output.size()
              << ", \"select_percentage\": " << percentage << ", \"neighbor_radius\": " << radius
              << ", \"iterations\": " << iterations << ", \"threads\": " << threads
              << ", \"seconds\": " << seconds << ", \"cpu_seconds\": " << cpuSeconds
              << ", \"thread_cpu_seconds\": [";
    for (std::size_t i = 0; i < perThread.size(); ++i)
    {
      std::cout << (i ? ", " : "") << perThread[i];
    }
    std::cout << "]}\n";
    return 0;
  }
  catch (const std::exception& e)
  {
    std::cerr << "cgal_wlop: " << e.what() << "\n";
    return 1;
  }
}
