// What the bench-only CGAL peers (cgal_wlop, cgal_normals) share: reading ascii XYZ, their
// "--name value" options, and the CPU time of each thread and the peak memory of the process
// (Linux), which show how many cores a run really had and what it cost.
#ifndef PCCBenchPeerSupport_h
#define PCCBenchPeerSupport_h

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/resource.h>
#include <unistd.h>
#include <vector>

namespace peer
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

// The first three numbers of each line (`consolidate convert` writes "x y z" or "x y z nx ny nz").
inline std::vector<Point> ReadXYZ(const std::string& path)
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

// CPU seconds of each thread of this process so far, by thread id (/proc/self/task).
inline std::map<std::string, double> ThreadCPUSeconds()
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

// Peak resident memory of this process so far, in MiB.
inline double PeakMemoryMiB()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0; // ru_maxrss is in KiB on Linux
}

// The value after "--name" among argv[first...] (pairs), else fallback; no fallback: required.
inline std::string Option(
  int argc, char** argv, int first, const std::string& name, const std::string& fallback)
{
  for (int i = first; i + 1 < argc; i += 2)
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
} // namespace peer

#endif
