// The stress campaign: meshes many adversarial domains (support/adversarial_domains.hpp)
// in-process and checks each outcome.
//
//   quadsplit_stress [--count N] [--seconds S] [--threads T] [--scale X] [--first I] [--out DIR]
//   quadsplit_stress --kind NAME --seed K [--scale X] [--out DIR]     (one domain, written as .poly)
//   quadsplit_stress --kind NAME [--count N] ...                      (that kind only, seeds 0, 1, ...)
//   --skip NAME (repeatable) leaves a kind out.
//
// Domain i is of kind i % kinds with seed i / kinds. A domain passes if it
// meshes to a mesh that passes check_mesh(mesh, domain) within a time bound
// proportional to its size (CPU time of the thread), or, when it was broken on purpose, if mesh()
// throws InputError. Anything else (MeshingError, another exception, a wrong
// mesh, a slow mesh) is a failure: the domain is written to DIR as
// <kind>_<seed>.poly with the problem in <kind>_<seed>.txt. A crash prints the
// domains in progress; a domain that runs for over 5 minutes (wall time) aborts the run.
// Exit code 0 if every domain passed, 1 otherwise, 2 on bad arguments.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <ctime>
#include <unistd.h>
#include <vector>

#include "quadsplit/quadsplit.hpp"
#include "support/adversarial_domains.hpp"
#include "support/domain_generator.hpp"

namespace {

using quadsplit::testing::StressKind;
using Clock = std::chrono::steady_clock;
constexpr int kKinds = static_cast<int>(StressKind::Count);
constexpr double kHardLimitSeconds = 300.0;  // wall time: the machine may be shared

struct Args {
  long long count = 100000;
  double seconds = 1e9;
  int threads = 2;
  double scale = 1.0;
  long long first = 0;
  std::string out = "stress-failures";
  int kind = -1;           // with seed: one domain only
  std::vector<int> skip;   // kinds left out (--skip NAME, repeatable)
  long long seed = -1;
};

struct KindStats {
  long long domains = 0, meshed = 0, rejected = 0, failed = 0;
  long long quads = 0, max_quads = 0, input_nodes = 0;
  double seconds = 0, max_seconds = 0;
};

struct Outcome {
  bool ok = false;
  bool meshed = false;
  std::string problem;
  std::size_t quads = 0;
  double seconds = 0;
};

std::size_t input_nodes(const quadsplit::Domain& d) {
  std::size_t n = 0;
  for (const auto& l : d.loops) n += l.nodes.size();
  for (const auto& l : d.leaders) n += l.nodes.size();
  return n;
}

/// Multiplies every time bound: sanitizer builds run several times slower (--time-scale).
double g_time_scale = 1.0;

/// Generous per-domain bound in CPU seconds: 0.5 s plus 200 microseconds per input node and per quad.
double time_bound(std::size_t nodes, std::size_t quads) {
  return g_time_scale * (0.5 + 2e-4 * static_cast<double>(nodes + quads));
}

/// CPU seconds of the calling thread (the machine may be shared: wall time is not the mesher's).
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

Outcome run_one(const quadsplit::testing::StressCase& c) {
  Outcome o;
  quadsplit::MeshOptions options;
  options.threads = 1;
  const double t0 = thread_cpu_seconds();
  try {
    const quadsplit::QuadMesh m = quadsplit::mesh(c.domain, options);
    o.seconds = thread_cpu_seconds() - t0;
    o.meshed = true;
    o.quads = m.quads.size();
    const quadsplit::CheckReport report = quadsplit::check_mesh(m, c.domain);
    if (!c.expect_valid)
      o.problem = "an invalid domain (" + c.note + ") was meshed";
    else if (!report.ok())
      o.problem = "check_mesh: " + report.problems.front();
    else if (m.quads.empty())
      o.problem = "no quads";
    else if (o.seconds > time_bound(input_nodes(c.domain), o.quads))
      o.problem = "slow: " + std::to_string(o.seconds) + " CPU s for " + std::to_string(o.quads) + " quads";
  } catch (const quadsplit::InputError& e) {
    o.seconds = thread_cpu_seconds() - t0;
    if (c.expect_valid) o.problem = std::string("InputError on a valid domain: ") + e.what();
  } catch (const std::exception& e) {
    o.seconds = thread_cpu_seconds() - t0;
    o.problem = std::string("exception: ") + e.what();
  }
  o.ok = o.problem.empty();
  return o;
}

// What each worker is meshing, for the crash and hang reports.
constexpr int kMaxThreads = 64;
std::atomic<long long> g_current[kMaxThreads];
std::atomic<double> g_started[kMaxThreads];
int g_threads = 0;
int g_only_kind = -1;

void print_current(const char* why) {
  char line[160];
  for (int t = 0; t < g_threads; ++t) {
    const long long i = g_current[t].load();
    if (i < 0) continue;
    const int kind = g_only_kind >= 0 ? g_only_kind : static_cast<int>(i % kKinds);
    const long long seed = g_only_kind >= 0 ? i : i / kKinds;
    const int n = std::snprintf(line, sizeof line, "quadsplit_stress: %s while meshing --kind %s --seed %lld\n", why,
                                quadsplit::testing::stress_kind_name(static_cast<StressKind>(kind)), seed);
    if (n > 0 && write(2, line, static_cast<std::size_t>(n)) < 0) return;
  }
}

void on_fatal_signal(int sig) {
  print_current(sig == SIGSEGV ? "SIGSEGV" : sig == SIGABRT ? "SIGABRT" : "fatal signal");
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

double now_s() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

void save_failure(const Args& a, StressKind kind, long long seed, const quadsplit::testing::StressCase& c,
                  const std::string& problem) {
  std::filesystem::create_directories(a.out);
  const std::string base = a.out + "/" + quadsplit::testing::stress_kind_name(kind) + "_" + std::to_string(seed);
  quadsplit::testing::write_poly(c.domain, base + ".poly");
  std::ofstream(base + ".txt") << problem << "\n" << c.note << "\n";
}

int parse(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (i + 1 >= argc) return 2;
    const std::string v = argv[++i];
    if (k == "--count") a.count = std::stoll(v);
    else if (k == "--seconds") a.seconds = std::stod(v);
    else if (k == "--threads") a.threads = std::stoi(v);
    else if (k == "--scale") a.scale = std::stod(v);
    else if (k == "--first") a.first = std::stoll(v);
    else if (k == "--out") a.out = v;
    else if (k == "--seed") a.seed = std::stoll(v);
    else if (k == "--time-scale") g_time_scale = std::stod(v);
    else if (k == "--skip") {
      int found = -1;
      for (int j = 0; j < kKinds; ++j)
        if (v == quadsplit::testing::stress_kind_name(static_cast<StressKind>(j))) found = j;
      if (found < 0) return 2;
      a.skip.push_back(found);
    }
    else if (k == "--kind") {
      for (int j = 0; j < kKinds; ++j)
        if (v == quadsplit::testing::stress_kind_name(static_cast<StressKind>(j))) a.kind = j;
      if (a.kind < 0) return 2;
    } else return 2;
  }
  if (a.threads < 1 || a.threads > kMaxThreads || a.count < 0 || !(a.scale > 0) || !(g_time_scale > 0)) return 2;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  try {
    if (parse(argc, argv, a) != 0) {
      std::cerr << "usage: quadsplit_stress [--count N] [--seconds S] [--threads T] [--scale X] [--first I] "
                   "[--out DIR] [--time-scale F] | --kind NAME --seed K [--scale X] [--out DIR]\n";
      return 2;
    }
  } catch (const std::exception&) {
    std::cerr << "quadsplit_stress: bad number in the arguments\n";
    return 2;
  }
  if (a.kind >= 0 && a.seed >= 0) {  // reproduce one domain
    const auto kind = static_cast<StressKind>(a.kind);
    const auto c = quadsplit::testing::adversarial_domain(kind, static_cast<std::uint64_t>(a.seed), a.scale);
    std::filesystem::create_directories(a.out);
    const std::string path = a.out + "/" + quadsplit::testing::stress_kind_name(kind) + "_" + std::to_string(a.seed) + ".poly";
    quadsplit::testing::write_poly(c.domain, path);
    const Outcome o = run_one(c);
    std::cout << path << ": " << (o.ok ? "ok" : o.problem) << " (" << o.quads << " quads, " << o.seconds << " s; "
              << c.note << ")\n";
    return o.ok ? 0 : 1;
  }

  g_threads = a.threads;
  g_only_kind = a.kind;
  for (auto& c : g_current) c = -1;
  std::signal(SIGSEGV, on_fatal_signal);
  std::signal(SIGABRT, on_fatal_signal);
  std::signal(SIGFPE, on_fatal_signal);

  std::vector<KindStats> stats(kKinds);
  std::mutex mutex;
  std::atomic<long long> next{a.first};
  std::atomic<bool> stop{false};
  const auto start = Clock::now();
  const long long end = a.first + a.count;
  auto worker = [&](int t) {
    std::vector<KindStats> local(kKinds);
    for (;;) {
      if (stop || std::chrono::duration<double>(Clock::now() - start).count() > a.seconds) break;
      const long long i = next++;
      if (i >= end) break;
      const auto kind = static_cast<StressKind>(a.kind >= 0 ? a.kind : i % kKinds);
      const long long seed = a.kind >= 0 ? i : i / kKinds;
      if (std::find(a.skip.begin(), a.skip.end(), static_cast<int>(kind)) != a.skip.end()) continue;
      if (i > a.first && (i - a.first) % 10000 == 0) {
        std::lock_guard<std::mutex> lock(mutex);
        std::cout << "progress: " << i - a.first << " domains, "
                  << std::chrono::duration<double>(Clock::now() - start).count() << " s" << std::endl;
      }
      g_started[t] = now_s();
      g_current[t] = i;
      const auto c = quadsplit::testing::adversarial_domain(kind, static_cast<std::uint64_t>(seed), a.scale);
      const Outcome o = run_one(c);
      g_current[t] = -1;
      KindStats& s = local[static_cast<std::size_t>(kind)];
      ++s.domains;
      s.meshed += o.meshed;
      s.rejected += !o.meshed && o.ok;
      s.failed += !o.ok;
      s.quads += static_cast<long long>(o.quads);
      s.max_quads = std::max(s.max_quads, static_cast<long long>(o.quads));
      s.input_nodes += static_cast<long long>(input_nodes(c.domain));
      s.seconds += o.seconds;
      s.max_seconds = std::max(s.max_seconds, o.seconds);
      if (!o.ok) {
        std::lock_guard<std::mutex> lock(mutex);
        std::cout << "FAIL " << quadsplit::testing::stress_kind_name(kind) << " seed " << seed << ": " << o.problem
                  << " (" << c.note << ")" << std::endl;
        save_failure(a, kind, seed, c, o.problem);
      }
    }
    std::lock_guard<std::mutex> lock(mutex);
    for (int k = 0; k < kKinds; ++k) {
      KindStats& s = stats[static_cast<std::size_t>(k)];
      const KindStats& l = local[static_cast<std::size_t>(k)];
      s.domains += l.domains, s.meshed += l.meshed, s.rejected += l.rejected, s.failed += l.failed;
      s.quads += l.quads, s.max_quads = std::max(s.max_quads, l.max_quads), s.input_nodes += l.input_nodes;
      s.seconds += l.seconds, s.max_seconds = std::max(s.max_seconds, l.max_seconds);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < a.threads; ++t) pool.emplace_back(worker, t);
  // Watchdog: a domain that runs far beyond any time bound is a hang.
  std::thread watchdog([&] {
    while (!stop) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      for (int t = 0; t < a.threads; ++t)
        if (g_current[t] >= 0 && now_s() - g_started[t] > kHardLimitSeconds) {
          print_current("hang (over 5 minutes)");
          std::_Exit(3);
        }
    }
  });
  for (auto& th : pool) th.join();
  stop = true;
  watchdog.join();
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();

  KindStats total;
  std::printf("%-15s %8s %8s %8s %6s %10s %9s %9s %9s\n", "kind", "domains", "meshed", "rejected", "failed",
              "quads", "max quads", "cpu s", "max cpu s");
  for (int k = 0; k < kKinds; ++k) {
    const KindStats& s = stats[static_cast<std::size_t>(k)];
    std::printf("%-15s %8lld %8lld %8lld %6lld %10lld %9lld %9.2f %9.3f\n",
                quadsplit::testing::stress_kind_name(static_cast<StressKind>(k)), s.domains, s.meshed, s.rejected,
                s.failed, s.quads, s.max_quads, s.seconds, s.max_seconds);
    total.domains += s.domains, total.meshed += s.meshed, total.rejected += s.rejected, total.failed += s.failed;
    total.quads += s.quads, total.max_quads = std::max(total.max_quads, s.max_quads);
    total.seconds += s.seconds, total.max_seconds = std::max(total.max_seconds, s.max_seconds);
  }
  std::printf("%-15s %8lld %8lld %8lld %6lld %10lld %9lld %9.2f %9.3f\n", "total", total.domains, total.meshed,
              total.rejected, total.failed, total.quads, total.max_quads, total.seconds, total.max_seconds);
  std::printf("wall %.1f s with %d threads\n", wall, a.threads);
  return total.failed == 0 ? 0 : 1;
}
