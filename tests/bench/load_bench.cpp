// Load time and peak memory of the synthetic engine as OBJ (issue 2, SPEC §7 scales).
//   load_bench [--runs N] [PARTS:TRIANGLES ...]      default: 512:537385 10000:0 10000:10000000
//   load_bench [--runs N] --files FILE ...           given files: loadAssembly vs loadAssemblyCrashProof
//   load_bench --write PARTS:TRIANGLES FILE          writes the synthetic engine as FILE (.iv .obj .glb ...)
// TRIANGLES 0 means the coarsest tessellation. For each row a child process generates the engine
// and writes it to a temporary .obj; then N fresh child processes each time one loadAssembly()
// and report their peak resident memory (VmHWM), so no row's numbers include another's
// allocations. Prints a markdown table (median load time, min..max, peak RSS of the loader).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/io/child_reader.h"
#include "engine/io/load.h"
#include "engine/io/obj_writer.h"
#include "engine/io/save.h"
#include "samples/builders/samples.h"

namespace fs = std::filesystem;
using namespace dismantle;

namespace {

long vmHwmKb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

// Runs fn in a child process; returns what it wrote to the pipe (empty on failure).
template <class F>
std::string inChild(F fn) {
  int fd[2];
  if (pipe(fd) != 0) return {};
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    std::string out;
    int rc = 0;
    try {
      out = fn();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "load_bench: %s\n", e.what());
      rc = 1;
    }
    if (write(fd[1], out.data(), out.size()) < 0) rc = 1;
    close(fd[1]);
    _exit(rc);
  }
  close(fd[1]);
  std::string result;
  char buf[512];
  for (ssize_t n; (n = read(fd[0], buf, sizeof buf)) > 0;) result.append(buf, static_cast<std::size_t>(n));
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? result : std::string();
}

struct Row {
  int parts;
  long triangles;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Seconds one load takes in a fresh process (so no run finds another's caches or Coin/OCCT state
// warm); the loader's part and triangle counts are checked against the first run's.
template <class Load>
std::vector<double> timeLoads(const std::string& file, int runs, Load load, std::string& counts) {
  std::vector<double> seconds;
  for (int r = 0; r < runs; ++r) {
    const std::string rep = inChild([&] {
      const auto t0 = std::chrono::steady_clock::now();
      const Assembly as = load(file);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return std::to_string(s) + " " + std::to_string(as.parts.size()) + " parts, " + std::to_string(as.triangleCount()) +
             " triangles";
    });
    const std::size_t space = rep.find(' ');
    if (space == std::string::npos || (!counts.empty() && rep.substr(space + 1) != counts)) return {};
    counts = rep.substr(space + 1);
    seconds.push_back(std::stod(rep.substr(0, space)));
  }
  return seconds;
}

// Open time of real files: in process (loadAssembly) and crash-proof (the workbench's and the
// CLI's path: Coin / Open CASCADE formats read in dismantle-read), median of N fresh processes.
int benchFiles(const std::vector<std::string>& files, int runs) {
  std::printf("| file | size (KB) | model | loadAssembly median (s) | loadAssemblyCrashProof median (s) | min .. max (s) |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const std::string& file : files) {
    std::string counts;
    const std::vector<double> inProcess = timeLoads(file, runs, [](const std::string& f) { return loadAssembly(f); }, counts);
    const std::vector<double> crashProof =
        timeLoads(file, runs, [](const std::string& f) { return loadAssemblyCrashProof(f); }, counts);
    if (inProcess.empty() || crashProof.empty()) {
      std::fprintf(stderr, "load_bench: loading %s failed, or the two loads differ\n", file.c_str());
      return 1;
    }
    std::printf("| %s | %.0f | %s | %.3f | %.3f | %.3f .. %.3f |\n", fs::path(file).filename().string().c_str(),
                static_cast<double>(fs::file_size(file)) / 1024.0, counts.c_str(), median(inProcess), median(crashProof),
                *std::min_element(crashProof.begin(), crashProof.end()),
                *std::max_element(crashProof.begin(), crashProof.end()));
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 3;
  std::vector<Row> rows;
  std::vector<std::string> files;
  bool fileMode = false;
  if (argc == 4 && std::string(argv[1]) == "--write") {  // a large model for --files (an .iv for Coin)
    const std::string row = argv[2];
    const std::size_t colon = row.find(':');
    if (colon == std::string::npos) return 2;
    const auto params = samples::syntheticEngineParamsFor(std::atoi(row.substr(0, colon).c_str()),
                                                         static_cast<std::size_t>(std::atol(row.substr(colon + 1).c_str())));
    saveAssembly(buildAssembly(samples::syntheticEngineParts(params), argv[3], "memory"), argv[3]);
    return 0;
  }
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) {
      runs = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--files") {
      fileMode = true;
    } else if (fileMode) {
      files.push_back(a);
    } else if (auto colon = a.find(':'); colon != std::string::npos) {
      rows.push_back({std::atoi(a.substr(0, colon).c_str()), std::atol(a.substr(colon + 1).c_str())});
    } else {
      std::fprintf(stderr, "usage: load_bench [--runs N] [PARTS:TRIANGLES ...] | [--runs N] --files FILE ...\n");
      return 2;
    }
  }
  if (fileMode) return files.empty() ? 2 : benchFiles(files, runs);
  if (rows.empty()) rows = {{512, 537'385}, {10'000, 0}, {10'000, 10'000'000}};
  const fs::path dir = fs::temp_directory_path() / ("dismantle_load_bench_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::printf("| parts | triangles | groups | meshes | segments / piston levels | OBJ size (MB) | loadAssembly median (s) | min .. max (s) | peak RSS of loader (MB) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& row : rows) {
    const samples::SyntheticEngineParams params =
        row.triangles > 0 ? samples::syntheticEngineParamsFor(row.parts, static_cast<std::size_t>(row.triangles))
                          : samples::SyntheticEngineParams{row.parts, 24, 1};
    const fs::path file = dir / ("engine_" + std::to_string(row.parts) + "_" + std::to_string(row.triangles) + ".obj");
    const std::string made = inChild([&] {
      const Assembly as = buildAssembly(samples::syntheticEngineParts(params), file.string(), "memory");
      std::ofstream out(file, std::ios::binary);
      writeObj(out, as);
      return std::string(out ? "ok" : "");
    });
    if (made != "ok") {
      std::fprintf(stderr, "load_bench: could not write %s\n", file.string().c_str());
      return 1;
    }
    std::vector<double> seconds;
    long peakKb = 0;
    std::size_t groups = 0, meshes = 0, triangles = 0;
    for (int r = 0; r < runs; ++r) {
      const std::string rep = inChild([&] {
        const auto t0 = std::chrono::steady_clock::now();
        const Assembly as = loadAssembly(file.string());
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::ostringstream o;
        o.precision(17);
        o << s << ' ' << vmHwmKb() << ' ' << as.groups.size() << ' ' << as.meshes.size() << ' ' << as.triangleCount() << ' '
          << as.parts.size();
        return o.str();
      });
      std::istringstream in(rep);
      double s = 0;
      long kb = 0;
      std::size_t parts = 0;
      if (!(in >> s >> kb >> groups >> meshes >> triangles >> parts) || static_cast<int>(parts) != row.parts) {
        std::fprintf(stderr, "load_bench: loading %s failed\n", file.string().c_str());
        return 1;
      }
      seconds.push_back(s);
      peakKb = std::max(peakKb, kb);
    }
    std::sort(seconds.begin(), seconds.end());
    const double mb = static_cast<double>(fs::file_size(file)) / (1024.0 * 1024.0);
    std::printf("| %d | %zu | %zu | %zu | %d / %d | %.1f | %.3f | %.3f .. %.3f | %.0f |\n", row.parts, triangles, groups, meshes,
                params.segments, params.pistonLevels, mb, seconds[seconds.size() / 2], seconds.front(), seconds.back(),
                static_cast<double>(peakKb) / 1024.0);
    std::fflush(stdout);
    fs::remove(file);
  }
  fs::remove_all(dir);
  return 0;
}
