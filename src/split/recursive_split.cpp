#include "split/recursive_split.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "domain/planar_graph.hpp"
#include "geometry/convex_quad.hpp"
#include "core/line_nodes.hpp"
#include "quadsplit/errors.hpp"
#include "split/mapped_patch.hpp"
#include "split/six_node.hpp"
#include "split/split_search.hpp"
#include "split/triangle_fallback.hpp"

namespace quadsplit::detail {
namespace {

constexpr int kMaxDepth = 4000;
// Loops of at most max(kMinTaskNodes, total / kTaskFraction) nodes (total:
// the input's walk nodes) are meshed as independent tasks; larger ones are
// split first, in order. The rule depends on the input only, so the tasks,
// and hence the mesh, are the same for every thread count.
constexpr std::size_t kMinTaskNodes = 256;
constexpr std::size_t kTaskFraction = 8;

struct Pending {
  Walk walk;
  int depth;
};

// Nodes of the line from a to b, in order from a.
std::vector<NodeId> place_line_nodes(WorkMesh& work, NodeId a, NodeId b, int m) {
  const Point pa = work.pts[a], pb = work.pts[b];
  static thread_local std::vector<double> fractions, sizes;  // reused: one line at a time per thread
  line_node_fractions(work, a, b, m + 1, fractions, sizes);
  std::vector<NodeId> line;
  line.reserve(m);
  for (int t = 0; t < m; ++t) {
    const double s = fractions[t];
    const NodeId v = work.add_node({pa.x + (pb.x - pa.x) * s, pa.y + (pb.y - pa.y) * s}, sizes[t], false, 4);
    work.valence[v] = 2;
    line.push_back(v);
  }
  ++work.valence[a];
  ++work.valence[b];
  return line;
}

bool resolve_six(const Walk& walk, WorkMesh& work) {
  std::array<Point, 6> p;
  for (int i = 0; i < 6; ++i) p[i] = work.pts[walk[i]];
  const std::optional<SixNodePatch>& simple = resolve_six_node_loop_cached(p, work.clearance);
  if (!simple) return false;
  const std::optional<SixNodePatch> ring =
      six_node_ring_enabled() ? six_node_ring_patch(p, work.clearance, *simple) : std::nullopt;
  const SixNodePatch* patch = ring ? &*ring : &*simple;
  std::array<NodeId, 6 + 6> local{};  // the walk's nodes, then the patch's new ones
  for (int i = 0; i < 6; ++i) local[i] = walk[i];
  double h = 0;
  for (NodeId v : walk) h += work.spacing[v] / 6;
  int k = 6;
  for (const Point& q : patch->new_points) local[k++] = work.add_node(q, h, false, 4);
  for (const auto& q : patch->quads) work.quads.push_back({local[q[0]], local[q[1]], local[q[2]], local[q[3]]});
  return true;
}

void fallback(const Walk& walk, WorkMesh& work, SplitStats& stats) {
  ++stats.fallbacks;
  if (!quadrangulate_by_triangles(walk, work))
    throw MeshingError("could not quadrangulate a loop of " + std::to_string(walk.size()) + " nodes",
                       "near " + describe(work.pts[walk[0]]));
}


// Splits loops from `stack` (last first) into `work` until only quads are
// left, except that loops for which set_aside(walk) is true go to `tasks`
// instead, in the order they are met.
template <class SetAside>
void split_loops(std::vector<Pending>& stack, WorkMesh& work, const MeshOptions& options, double diagonal,
                 SplitStats& stats, SetAside set_aside, std::vector<Pending>* tasks) {
  while (!stack.empty()) {
    Pending item = std::move(stack.back());
    stack.pop_back();
    const Walk& walk = item.walk;
    const int n = static_cast<int>(walk.size());
    if (tasks && set_aside(walk)) {
      tasks->push_back(std::move(item));
      continue;
    }
    if (n == 4) {
      if (work.good_quad(walk[0], walk[1], walk[2], walk[3]))
        work.quads.push_back({walk[0], walk[1], walk[2], walk[3]});
      else
        fallback(walk, work, stats);
      continue;
    }
    if (n == 6 && resolve_six(walk, work)) {
      ++stats.six_node;
      continue;
    }
    if (options.mapped_patches && n >= kMinMappedNodes && fill_mapped_patch(walk, work, options.threads)) {
      ++stats.mapped;  // a logical rectangle: its structured grid, without split searches
      continue;
    }
    std::optional<SplitChoice> split;
    if (item.depth < kMaxDepth) split = find_split(walk, work, options.weights, diagonal);
    if (!split) {
      fallback(walk, work, stats);
      continue;
    }
    ++stats.splits;
    auto [first, second] = split_walk(walk, *split, work);
    stack.push_back({std::move(second), item.depth + 1});
    stack.push_back({std::move(first), item.depth + 1});
  }
}

// What one task made: the nodes after the base's `base` nodes, its quads
// (node ids >= base are its own), and the valence it gave base nodes.
struct TaskResult {
  WorkMesh local;
  SplitStats stats;
  std::exception_ptr error;
};

// Task meshes whose results have been merged, kept with their capacity:
// without it every task allocates (and the kernel zeroes) its arrays anew.
class MeshPool {
 public:
  WorkMesh take() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (free_.empty()) return WorkMesh{};
    WorkMesh m = std::move(free_.back());
    free_.pop_back();
    return m;
  }
  void give(WorkMesh&& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    free_.push_back(std::move(m));
  }

 private:
  std::mutex mutex_;
  std::vector<WorkMesh> free_;
};

template <class T>
void copy_into(std::vector<T>& dst, const std::vector<T>& src) {
  dst.assign(src.begin(), src.end());  // keeps dst's capacity
}

TaskResult run_task(Pending item, const WorkMesh& base, const MeshOptions& options, double diagonal, MeshPool& pool) {
  TaskResult r;
  try {
    r.local = pool.take();
    copy_into(r.local.pts, base.pts);
    copy_into(r.local.spacing, base.spacing);
    copy_into(r.local.fixed, base.fixed);
    copy_into(r.local.ideal_valence, base.ideal_valence);
    copy_into(r.local.valence, base.valence);
    r.local.quads.clear();
    r.local.clearance = base.clearance;
    r.local.size_sources = base.size_sources;
    std::vector<Pending> stack;
    stack.push_back(std::move(item));
    split_loops(stack, r.local, options, diagonal, r.stats, [](const Walk&) { return false; }, nullptr);
  } catch (...) {
    r.error = std::current_exception();
  }
  return r;
}

// Makes room for `needed` items: at least twice the capacity, or `expect`.
template <class T>
void reserve_more(std::vector<T>& v, std::size_t needed, std::size_t expect) {
  if (v.capacity() >= needed) return;
  v.reserve(std::max({needed, expect, 2 * v.capacity()}));
  hint_huge_pages(v);
}

// Appends a task's nodes and quads to `work` (whose first `base` nodes are
// the task's base), then returns its mesh to the pool. `expect_nodes` and
// `expect_quads` are what the whole mesh will probably need: reserved at
// once, the arrays are not copied (and their pages not faulted in) again
// and again as they grow.
void merge(TaskResult& r, const WorkMesh& base_mesh, WorkMesh& work, SplitStats& stats, MeshPool& pool,
           std::size_t expect_nodes, std::size_t expect_quads) {
  if (r.error) std::rethrow_exception(r.error);
  WorkMesh& l = r.local;
  const std::size_t base = base_mesh.size();
  const std::size_t nodes = work.size() + (l.size() - base);
  reserve_more(work.pts, nodes, expect_nodes);
  reserve_more(work.spacing, nodes, expect_nodes);
  reserve_more(work.fixed, nodes, expect_nodes);
  reserve_more(work.ideal_valence, nodes, expect_nodes);
  reserve_more(work.valence, nodes, expect_nodes);
  reserve_more(work.quads, work.quads.size() + l.quads.size(), expect_quads);
  const NodeId offset = static_cast<NodeId>(work.size()) - static_cast<NodeId>(base);
  const NodeId nbase = static_cast<NodeId>(base);
  for (std::size_t v = 0; v < base; ++v) work.valence[v] += l.valence[v] - base_mesh.valence[v];
  work.pts.insert(work.pts.end(), l.pts.begin() + base, l.pts.end());
  work.spacing.insert(work.spacing.end(), l.spacing.begin() + base, l.spacing.end());
  work.fixed.insert(work.fixed.end(), l.fixed.begin() + base, l.fixed.end());
  work.ideal_valence.insert(work.ideal_valence.end(), l.ideal_valence.begin() + base, l.ideal_valence.end());
  work.valence.insert(work.valence.end(), l.valence.begin() + base, l.valence.end());
  for (Quad q : l.quads) {
    for (NodeId& v : q)
      if (v >= nbase) v += offset;
    work.quads.push_back(q);
  }
  stats.splits += r.stats.splits;
  stats.six_node += r.stats.six_node;
  stats.fallbacks += r.stats.fallbacks;
  stats.mapped += r.stats.mapped;
  pool.give(std::move(r.local));
  r = TaskResult{};
}

int thread_count(int requested, std::size_t tasks) {
  unsigned t = requested > 0 ? static_cast<unsigned>(requested) : std::max(1u, std::thread::hardware_concurrency());
  return static_cast<int>(std::min<std::size_t>(t, std::max<std::size_t>(tasks, 1)));
}

}  // namespace

std::pair<Walk, Walk> split_walk(const Walk& walk, const SplitChoice& split, WorkMesh& work) {
  const int a = split.a, b = split.b;
  const std::vector<NodeId> line = place_line_nodes(work, walk[a], walk[b], split.m);
  Walk first;
  first.reserve(static_cast<std::size_t>(b - a + 1) + line.size());
  first.insert(first.end(), walk.begin() + a, walk.begin() + b + 1);
  first.insert(first.end(), line.rbegin(), line.rend());
  Walk second;
  second.reserve(walk.size() - static_cast<std::size_t>(b - a) + 1 + line.size());
  second.insert(second.end(), walk.begin() + b, walk.end());
  second.insert(second.end(), walk.begin(), walk.begin() + a + 1);
  second.insert(second.end(), line.begin(), line.end());
  return {std::move(first), std::move(second)};
}

SplitStats split_all(std::vector<Walk> loops, WorkMesh& work, const MeshOptions& options, double diagonal) {
  SplitStats stats;
  std::size_t total = 0;
  for (const Walk& w : loops) total += w.size();
  const std::size_t task_nodes = std::max(kMinTaskNodes, total / kTaskFraction);
  std::vector<Pending> stack, tasks;
  for (auto it = loops.rbegin(); it != loops.rend(); ++it) stack.push_back({std::move(*it), 0});
  split_loops(stack, work, options, diagonal, stats, [&](const Walk& w) { return w.size() <= task_nodes; }, &tasks);
  if (tasks.empty()) return stats;

  // Every task sees the same base (the nodes so far) and nothing of the
  // others; their results are appended in task order.
  const WorkMesh frozen = work;  // small: the input nodes and the first lines' nodes
  const int threads = thread_count(options.threads, tasks.size());
  MeshPool meshes;
  // After the first task, the whole mesh is expected to need what it made
  // times the tasks' sum of squared loop sizes over its own (quads grow
  // with the area), with a margin (at most 16 times the first task per task). Reserved at
  // once, the arrays are not copied again and again as they grow; untouched
  // reserved memory costs no physical memory.
  double task_square_sum = 0.0;
  for (const Pending& t : tasks) task_square_sum += static_cast<double>(t.walk.size()) * static_cast<double>(t.walk.size());
  const double first_square = static_cast<double>(tasks.front().walk.size()) * static_cast<double>(tasks.front().walk.size());
  std::size_t expect_nodes = 0, expect_quads = 0;
  auto merge_next = [&](TaskResult& r, std::size_t i) {
    merge(r, frozen, work, stats, meshes, expect_nodes, expect_quads);
    if (i == 0) {
      const double scale = std::min(16.0 * static_cast<double>(tasks.size()), 1.1 * task_square_sum / first_square);
      expect_nodes = frozen.size() + static_cast<std::size_t>(scale * static_cast<double>(work.size() - frozen.size()));
      expect_quads = static_cast<std::size_t>(scale * static_cast<double>(work.quads.size()));
    }
  };
  if (threads <= 1) {
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      TaskResult r = run_task(std::move(tasks[i]), frozen, options, diagonal, meshes);
      merge_next(r, i);
    }
    return stats;
  }
  // Workers take tasks in order; this thread merges each into `work` as
  // soon as it and all before it are done (tasks read only `frozen`).
  std::vector<std::optional<TaskResult>> results(tasks.size());
  std::mutex mutex;
  std::condition_variable ready;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= tasks.size() || stop.load()) return;
      TaskResult r = run_task(std::move(tasks[i]), frozen, options, diagonal, meshes);
      {
        std::lock_guard<std::mutex> lock(mutex);
        results[i] = std::move(r);
      }
      ready.notify_all();
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(threads));
  std::exception_ptr error;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (std::size_t i = 0; i < tasks.size() && !error; ++i) {
    TaskResult r;
    {
      std::unique_lock<std::mutex> lock(mutex);
      ready.wait(lock, [&] { return results[i].has_value(); });
      r = std::move(*results[i]);
      results[i].reset();
    }
    try {
      merge_next(r, i);
    } catch (...) {
      error = std::current_exception();
      stop.store(true);
    }
  }
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return stats;
}

}  // namespace quadsplit::detail
