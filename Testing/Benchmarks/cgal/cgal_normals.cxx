// The normals peer of scripts/bench (issue 4, "Speed"): CGAL's jet_estimate_normals followed by
// mst_orient_normals, both with k neighbours, on the same points as `consolidate normals`, so the
// bench can print the time ratio and how many normals of each agree in sign with the true ones.
// Bench-only; never part of the module, the tests or CI.
//
// usage: cgal_normals IN.xyz OUT.xyz [--k 20] [--threads T]
// Reads ascii XYZ (the first three numbers of each line; `consolidate convert` writes it) and
// writes "x y z nx ny nz" in the input's order (mst_orient_normals moves the points it cannot
// orient to the end of the range; each point carries its input index to undo that). Prints one
// JSON line: the wall seconds of each call and of both ("seconds", no file I/O), the points that
// mst_orient_normals reports unoriented, the CPU seconds of the jet fit (the only parallel part:
// CGAL's MST orientation is sequential) and the peak memory of the process.
#include "PeerSupport.h"

#include <CGAL/jet_estimate_normals.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/property_map.h>
#include <CGAL/version.h>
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
#include <tuple>
#include <vector>

#ifndef CGAL_LINKED_WITH_TBB
#error "CGAL's Parallel_tag needs TBB (CGAL::TBB_support)"
#endif
#ifndef CGAL_EIGEN3_ENABLED
#error "CGAL's jet fitting needs Eigen (CGAL::Eigen3_support)"
#endif

using peer::Point;
using Vector = peer::Kernel::Vector_3;
using Element = std::tuple<Point, Vector, std::size_t>; // point, normal, input index

int main(int argc, char** argv)
{
  try
  {
    if (argc < 3 || argc % 2 == 0)
    {
      throw std::runtime_error("usage: cgal_normals IN.xyz OUT.xyz [--k 20] [--threads T]");
    }
    std::vector<Element> points;
    {
      const std::vector<Point> input = peer::ReadXYZ(argv[1]);
      points.reserve(input.size());
      for (std::size_t i = 0; i < input.size(); ++i)
      {
        points.emplace_back(input[i], Vector(0, 0, 0), i);
      }
    }
    const int k = std::stoi(peer::Option(argc, argv, 3, "k", "20"));
    const int threads = std::stoi(peer::Option(argc, argv, 3, "threads", "1"));
    if (points.size() < 3 || k < 2 || threads < 1)
    {
      throw std::runtime_error("bad input or parameters");
    }

    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const auto params = CGAL::parameters::point_map(CGAL::Nth_of_tuple_property_map<0, Element>())
                          .normal_map(CGAL::Nth_of_tuple_property_map<1, Element>());
    const auto threads0 = peer::ThreadCPUSeconds();
    const std::clock_t cpu0 = std::clock();
    const auto wall0 = std::chrono::steady_clock::now();
    if (threads == 1)
    {
      CGAL::jet_estimate_normals<CGAL::Sequential_tag>(
        points, static_cast<unsigned int>(k), params);
    }
    else
    {
      CGAL::jet_estimate_normals<CGAL::Parallel_tag>(points, static_cast<unsigned int>(k), params);
    }
    const auto wall1 = std::chrono::steady_clock::now();
    const double jetCPUSeconds = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
    std::vector<double> perThread;
    for (const auto& [id, total] : peer::ThreadCPUSeconds())
    {
      const auto before = threads0.find(id);
      perThread.push_back(total - (before == threads0.end() ? 0.0 : before->second));
    }
    std::sort(perThread.rbegin(), perThread.rend());
    const auto firstUnoriented =
      CGAL::mst_orient_normals(points, static_cast<unsigned int>(k), params);
    const auto wall2 = std::chrono::steady_clock::now();
    const std::size_t unoriented =
      static_cast<std::size_t>(std::distance(firstUnoriented, points.end()));

    std::vector<const Element*> byIndex(points.size());
    for (const Element& e : points)
    {
      byIndex[std::get<2>(e)] = &e;
    }
    std::ofstream out(argv[2]);
    out << std::setprecision(17);
    for (const Element* e : byIndex)
    {
      const Point& p = std::get<0>(*e);
      const Vector& n = std::get<1>(*e);
      out << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << n.x() << ' ' << n.y() << ' ' << n.z()
          << '\n';
    }
    if (!out)
    {
      throw std::runtime_error(std::string("cannot write ") + argv[2]);
    }
    const auto seconds = [](auto from, auto to)
    { return std::chrono::duration<double>(to - from).count(); };
    std::cout << std::setprecision(6) << "{\"cgal_version\": \"" << CGAL_VERSION_STR
              << "\", \"points\": " << points.size() << ", \"k\": " << k
              << ", \"threads\": " << threads << ", \"jet_seconds\": " << seconds(wall0, wall1)
              << ", \"mst_seconds\": " << seconds(wall1, wall2)
              << ", \"seconds\": " << seconds(wall0, wall2) << ", \"unoriented\": " << unoriented
              << ", \"jet_cpu_seconds\": " << jetCPUSeconds << ", \"jet_thread_cpu_seconds\": [";
    for (std::size_t i = 0; i < perThread.size(); ++i)
    {
      std::cout << (i ? ", " : "") << perThread[i];
    }
    std::cout << "], \"peak_memory_mib\": " << peer::PeakMemoryMiB() << "}\n";
    return 0;
  }
  catch (const std::exception& e)
  {
    std::cerr << "cgal_normals: " << e.what() << "\n";
    return 1;
  }
}
