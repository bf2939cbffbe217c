"""The C++ example Examples/Cxx/Consolidate, built against the INSTALLED module, on a small scan.

1. installs this build tree into a fresh temporary prefix (cmake --install); the installed
   `consolidate` must run;
2. configures and builds the example as a project of its own, finding the module only through
   find_package(PointCloudConsolidation) with CMAKE_PREFIX_PATH = that prefix;
3. runs it on a 6000-point XYZ scan of the two-legged shape (made by the build tree's
   `consolidate scan`) and checks the result with `consolidate evaluate`: more uniform and more
   complete than the scan, holes filled, with normals; a missing input file must give exit status 1
   and bad usage 2.

Run by ctest as: python3 TestConsolidateFileInstalled.py <cmake> <build dir> <example source dir>
                 <consolidate> <work dir> [<extra example flags>]
The extra flags (the sanitizer build's -fsanitize=...) go to the example's compile and link: an
executable without the ASan runtime cannot load an instrumented library.
"""
import json
import os
import shutil
import subprocess
import sys

cmake, build_dir, source, consolidate, work = sys.argv[1:6]
flags = sys.argv[6] if len(sys.argv) > 6 else ""
if os.path.exists(work):
    shutil.rmtree(work)
prefix, example_build = os.path.join(work, "prefix"), os.path.join(work, "build")
os.makedirs(work)


def run(*command, expect=0):
    result = subprocess.run(command, capture_output=True, text=True, timeout=600)
    print("$", " ".join(command), "->", result.returncode)
    print(result.stdout[-3000:], result.stderr[-3000:])
    assert result.returncode == expect, "%s: exit %d, expected %d" % (
        command[0], result.returncode, expect)
    return result.stdout


run(cmake, "--install", build_dir, "--prefix", prefix)
# The installed tool finds the module's library (installed next to the plugin) by itself.
run(os.path.join(prefix, "bin", "consolidate"), "scan", "--help")
config = [os.path.join(d, f) for d, _, files in os.walk(prefix) for f in files
          if f == "PointCloudConsolidationConfig.cmake"]
assert len(config) == 1, config
# Only the prefix: a stale build tree or /usr/local must not be what the example finds.
out = run(cmake, "-S", source, "-B", example_build, "-DCMAKE_BUILD_TYPE=Release",
          "-DCMAKE_PREFIX_PATH=" + prefix, "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF",
          "-DCMAKE_CXX_FLAGS=" + flags, "-DCMAKE_EXE_LINKER_FLAGS=" + flags)
library_dir = out.split("library and plugin in ")[1].split()[0]
assert os.path.isfile(os.path.join(library_dir, "libPointCloudConsolidation.so")), library_dir
with open(os.path.join(example_build, "CMakeCache.txt")) as f:
    found = [line.strip() for line in f if line.startswith("PointCloudConsolidation_DIR")]
assert found and found[0].endswith(os.path.dirname(config[0])), (found, config)
run(cmake, "--build", example_build)
example = os.path.join(example_build, "ConsolidateFile")

scan, result = os.path.join(work, "scan.xyz"), os.path.join(work, "consolidated.ply")
run(consolidate, "scan", "twolegs", "-o", scan, "--views", "2", "--points", "6000",
    "--noise", "0.002", "--seed", "3")
out = run(example, scan, result, "--threads", "2")
assert "passes" in out and "points merged" in out, out


def figures(points):
    path = points + ".json"
    run(consolidate, "evaluate", points, "--reference", "twolegs", "--input", scan,
        "--json", path)
    with open(path) as f:
        return json.load(f)


raw, cons = figures(scan), figures(result)
print("raw %s\nconsolidated %s" % (raw, cons))
assert cons["points"] > 0.5 * raw["points"], (cons["points"], raw["points"])
# Measured: NN CV 0.42 -> 0.16, completeness at 1 % 0.73 -> 0.95, hole fill 0.82 (this small scan
# is not denoised: the median distance stays 0.11 % of D, and 5.6 % of the points are extrapolated
# beyond 1 % of D; quality on larger scans is TestIterativeConsolidation's business).
assert cons["uniformity"]["nn_cv"] < 0.5 * raw["uniformity"]["nn_cv"], (raw, cons)
assert cons["completeness"]["0.01"] > raw["completeness"]["0.01"] + 0.1, (raw, cons)
assert cons["hole_fill"] > 0.5, cons
with open(result, "rb") as f:
    header = f.read(600).split(b"end_header")[0]
assert b"property float nx" in header, header

run(example, os.path.join(work, "missing.xyz"), result, expect=1)
run(example, scan, expect=2)
print("installed example OK")
