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
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/version.h>
#include <CGAL/wlop_simplify_and_regularize_point_set.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

#ifndef CGAL_LINKED_WITH_TBB
#error "CGAL's Parallel_tag needs TBB (CGAL::TBB_support)"
#endif

using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;

namespace
{
std::vector<Point> ReadXYZ(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw std::runtime_error("cannot read " + path);
  }
  std::vector<Point> points;
  std::string line;
  while (std::getline(in, line))
  {
    std::istringstream fields(line);
    double x, y, z;
    // Comment or header lines do not parse as three numbers and are skipped.
    if (fields >> x >> y >> z)
    {
      points.emplace_back(x, y, z);
    }
  }
  return points;
}

// CPU seconds of each thread of this process so far, by thread id (Linux /proc).
std::map<std::string, double> ThreadCPUSeconds()
{
  std::map<std::string, double> seconds;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task"))
  {
    std::ifstream in(task.path() / "stat");
    std::string stat;
    std::getline(in, stat);
    // After the ")" closing the thread name: state is field 3, utime 14 and stime 15.
    std::istringstream fields(stat.substr(stat.rfind(')') + 1));
    std::string field;
    double ticks = 0;
    for (int i = 3; i <= 15 && fields >> field; ++i)
    {
      ticks += i >= 14 ? std::stod(field) : 0.0;
    }
    seconds[task.path().filename().string()] = ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
  }
  return seconds;
}

std::string Option(int argc, char** argv, const std::string& name, const std::string& fallback)
{
  for (int i = 3; i + 1 < argc; i += 2)
  {
    if (argv[i] == "--" + name)
    {
      return argv[i + 1];
    }
  }
  if (fallback.empty())
  {
    throw std::runtime_error("missing --" + name);
  }
  return fallback;
}
} // namespace

int main(int argc, char** argv)
{
  try
  {
    if (argc < 3 || argc % 2 == 0)
    {
      throw std::runtime_error("usage: cgal_wlop IN.xyz OUT.xyz --particles N --radius H "
                               "[--iterations 20] [--threads T]");
    }
    std::vector<Point> points = ReadXYZ(argv[1]);
    const double particles = std::stod(Option(argc, argv, "particles", ""));
    const double radius = std::stod(Option(argc, argv, "radius", ""));
    const int iterations = std::stoi(Option(argc, argv, "iterations", "20"));
    const int threads = std::stoi(Option(argc, argv, "threads", "1"));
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
    const std::map<std::string, double> threads0 = ThreadCPUSeconds();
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
    for (const auto& [id, total] : ThreadCPUSeconds())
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
