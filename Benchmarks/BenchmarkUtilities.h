// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// What the filter benchmarks share: figures that hold on another machine.
//
// - Every measured case runs in a fresh process of its own (the benchmark runs itself again
//   with `--cold <case> <threads> <runs>`; the child builds its input untimed, then times
//   the case's runs back to back): its first run is cold, the others warm. Each case runs
//   in 3 such processes, the cases taken in turn, and its figures are the best of them.
//   Cold runs pay for faulting in fresh memory, whose cost differs several
//   times between virtual machines of the same kind. Before the warm runs, malloc is told
//   (glibc's mallopt) to keep and reuse what the process frees, large blocks included, so
//   that warm runs show the work itself without page faults, for VTK's filters as for ours,
//   as in a long-running process whose heap already holds the memory. No case's figure
//   depends on what another case left in the heap.
// - Every figure is also a ratio against anchors measured in the same run, and memory-bound
//   kernels a fraction of a STREAM triad measured in the same run.
// - The load average is printed before and after, so that a reader sees whether the
//   machine was quiet.
#ifndef BenchmarkUtilities_h
#define BenchmarkUtilities_h

#include "vtkSMPTools.h"

#include <time.h>
#if defined(__GLIBC__)
#include <malloc.h> // For mallopt
#endif
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace dmbench
{
// The 1, 5 and 15 minute load averages, as /proc/loadavg has them.
inline std::string LoadAverage()
{
  std::ifstream file("/proc/loadavg");
  std::string one, five, fifteen;
  if (!(file >> one >> five >> fifteen))
  {
    return "unknown";
  }
  return one + " " + five + " " + fifteen;
}

inline double WallSeconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Processor time of all the process's threads.
inline double CpuSeconds()
{
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// A case's figures: the cold runs (one per fresh process) and the warm ones (of all of them).
struct Timing
{
  double Cold = 0.0; // the best cold run
  std::vector<double> Warm;
  double Cpu = 1e30; // the best processor seconds of a warm run

  double Best() const
  {
    return this->Warm.empty() ? 0.0 : *std::min_element(this->Warm.begin(), this->Warm.end());
  }
  double Median() const
  {
    std::vector<double> sorted = this->Warm;
    std::sort(sorted.begin(), sorted.end());
    return sorted.empty() ? 0.0 : sorted[sorted.size() / 2];
  }
};

// A measured case: its name (one word, for --cold) and its run, which does the whole job
// once (new filters, a fresh output). Setup, if any, builds what the run reads; it is not
// timed.
struct Case
{
  std::string Name;
  std::function<void()> Run;
};

// STREAM triad a = b + s c over doubles, on the threads vtkSMPTools now uses, on arrays
// faulted in beforehand: the bytes moved per second (24 an element, as STREAM counts them),
// the best of 10.
inline double TriadBytesPerSecond()
{
  const vtkIdType n = 20 * 1000 * 1000; // 160 MB an array, well beyond the caches
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  double best = 1e30;
  for (int r = 0; r < 10; ++r)
  {
    const double start = WallSeconds();
    vtkSMPTools::For(0, n,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          a[i] = b[i] + 3.0 * c[i];
        }
      });
    best = std::min(best, WallSeconds() - start);
  }
  return 24.0 * n / best;
}

// From now on, glibc keeps what the process frees, large blocks included, for reuse (for the
// warm runs, which then do their work without page faults).
inline void KeepFreedMemory()
{
#if defined(__GLIBC__)
  mallopt(M_MMAP_MAX, 0);                                     // large blocks from the heap too, ...
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max()); // ... which keeps them
#endif
}

// In a child run (`<program> --cold <case> <threads> [runs]`): runs the case named so once,
// or `runs` times (the cold run, then the warm ones with freed memory kept for reuse; or for
// a profiler), on that many threads, after `setup`, and prints the wall-clock and processor
// seconds of each run. True if this is a child run (the program then exits); false for the
// parent.
inline bool RunColdChild(int argc, char* argv[], const std::function<void()>& setup,
  const std::function<std::vector<Case>()>& cases, int& status)
{
  if ((argc != 4 && argc != 5) || std::strcmp(argv[1], "--cold") != 0)
  {
    return false;
  }
  const int runs = argc == 5 ? std::max(1, std::atoi(argv[4])) : 1;
  vtkSMPTools::Initialize(std::atoi(argv[3]));
  setup();
  status = EXIT_FAILURE;
  for (const Case& c : cases())
  {
    if (c.Name == argv[2])
    {
      for (int r = 0; r < runs; ++r)
      {
        const double start = WallSeconds(), cpu = CpuSeconds();
        c.Run();
        std::printf("%.6f %.6f\n", WallSeconds() - start, CpuSeconds() - cpu);
        std::fflush(stdout);
        if (r == 0)
        {
          KeepFreedMemory();
        }
      }
      status = EXIT_SUCCESS;
    }
  }
  return true;
}

// This program's file.
inline std::string SelfPath(const char* argv0)
{
  char path[4096];
  const ssize_t length = readlink("/proc/self/exe", path, sizeof path - 1);
  return length > 0 ? std::string(path, length) : std::string(argv0);
}

// The case's figures from `1 + warm` runs in a fresh process: the first is the cold one,
// the others the warm ones (all 0 if the child failed).
inline Timing ChildTimes(const std::string& program, const std::string& name, int threads, int warm)
{
  const std::string command = "'" + program + "' --cold " + name + " " + std::to_string(threads) +
    " " + std::to_string(1 + warm) + " 2>/dev/null";
  Timing timing;
  FILE* child = popen(command.c_str(), "r");
  if (!child)
  {
    return timing;
  }
  char line[256] = { 0 };
  std::vector<std::pair<double, double>> runs; // wall and processor seconds
  while (std::fgets(line, sizeof line, child))
  {
    double wall, cpu;
    if (std::sscanf(line, "%lf %lf", &wall, &cpu) == 2)
    {
      runs.emplace_back(wall, cpu); // the case may print warnings between them
    }
  }
  if (pclose(child) != 0 || runs.size() != static_cast<size_t>(1 + warm))
  {
    return timing;
  }
  timing.Cold = runs[0].first;
  for (size_t r = 1; r < runs.size(); ++r)
  {
    timing.Warm.push_back(runs[r].first);
    timing.Cpu = std::min(timing.Cpu, runs[r].second);
  }
  return timing;
}

// What the parent run (the benchmark itself) keeps: its program, to run again for the cold
// runs, and the load average when it began.
struct Parent
{
  std::string Program;
  std::string LoadBefore;

  void PrintLoad() const
  {
    std::printf(
      "\nload average before %s, after %s\n", this->LoadBefore.c_str(), LoadAverage().c_str());
  }
};

// The start of every benchmark's main: a child run runs its case and gives true (return
// `status` then); the parent gets false and `parent` filled in.
inline bool Begin(int argc, char* argv[], const std::function<void()>& setup,
  const std::function<std::vector<Case>()>& cases, int& status, Parent& parent)
{
  status = EXIT_SUCCESS;
  if (RunColdChild(argc, argv, setup, cases, status))
  {
    return true;
  }
  parent.Program = SelfPath(argv[0]);
  parent.LoadBefore = LoadAverage();
  return false;
}

// Fresh processes per case in TimeCases.
constexpr int Passes = 3;

// The legend of TimeCases' figures, `rounds` warm runs a process (and the processor time
// where `cpu`).
inline void PrintTimingLegend(int rounds, bool cpu)
{
  std::printf("cold: the best first run of %d fresh processes; warm: best (median) of the %d "
              "runs after it in each%s\n",
    Passes, rounds, cpu ? "; cpu: best processor time of a warm run, all threads" : "");
}

// Times every case in Passes fresh processes of its own, each one cold run and then `rounds`
// warm ones. The passes take the cases in turn (A B C, A B C, ...), so that a drift of the
// machine's speed (up to 1.4x from one minute to the next on these virtual machines) reaches
// every case alike, and each figure is the best of its runs. A case whose child failed once
// has no figures (all 0).
inline std::vector<Timing> TimeCases(
  const std::string& program, const std::vector<Case>& cases, int threads, int rounds)
{
  std::vector<Timing> timings(cases.size());
  std::vector<bool> failed(cases.size(), false);
  for (int pass = 0; pass < Passes; ++pass)
  {
    for (size_t c = 0; c < cases.size(); ++c)
    {
      const Timing t = ChildTimes(program, cases[c].Name, threads, rounds);
      failed[c] = failed[c] || t.Warm.empty();
      Timing& all = timings[c];
      all.Cold = pass == 0 ? t.Cold : std::min(all.Cold, t.Cold);
      all.Warm.insert(all.Warm.end(), t.Warm.begin(), t.Warm.end());
      all.Cpu = std::min(all.Cpu, t.Cpu);
    }
  }
  for (size_t c = 0; c < cases.size(); ++c)
  {
    if (failed[c])
    {
      timings[c] = Timing();
    }
  }
  return timings;
}

// A field of /proc/self/status in MiB ("VmHWM": the peak resident size, "VmRSS": the current
// one); 0 where the file has none.
inline double StatusMiB(const std::string& field)
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.compare(0, field.size() + 1, field + ":") == 0)
    {
      return std::atof(line.c_str() + field.size() + 1) / 1024.0; // kB
    }
  }
  return 0.0;
}

// The resident size now, after resetting the peak to it (Linux 4.0 and later: writing 5 to
// /proc/self/clear_refs), so that PeakMiB() then measures what runs next, not what ran before.
inline double ResetPeakMiB()
{
  std::ofstream("/proc/self/clear_refs") << "5";
  return StatusMiB("VmRSS");
}

// The peak resident size since the process started or ResetPeakMiB() was called.
inline double PeakMiB()
{
  return StatusMiB("VmHWM");
}
}

#endif
