#include "split/recursive_split.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <memory>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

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
// left, except that loops for which set_aside(walk) is true go to
// on_task(Pending&&) instead, in the order they are met.
template <class SetAside, class OnTask, class Between>
void split_loops(std::vector<Pending>& stack, WorkMesh& work, const MeshOptions& options, double diagonal,
                 SplitStats& stats, SetAside set_aside, OnTask on_task, Between between) {
  for (;;) {
    between(std::as_const(stack));
    if (stack.empty()) break;
    Pending item = std::move(stack.back());
    stack.pop_back();
    const Walk& walk = item.walk;
    const int n = static_cast<int>(walk.size());
    if (set_aside(walk)) {
      on_task(std::move(item));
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
    split_loops(stack, r.local, options, diagonal, r.stats, [](const Walk&) { return false; }, [](Pending&&) {},
                [](const std::vector<Pending>&) {});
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

// After the first task, the whole mesh is expected to need what it made
// times the tasks' sum of squared loop sizes over its own (quads grow
// with the area), with a margin (at most 16 times the first task per task). Reserved at
// once, the arrays are not copied again and again as they grow; untouched
// reserved memory costs no physical memory. (Capacity only: never the mesh.)
struct Expectation {
  double task_square_sum = 0.0, first_square = 1.0, tasks = 0.0;
  std::size_t nodes = 0, quads = 0;
  template <class Tasks>
  explicit Expectation(const Tasks& walks) {
    for (const auto& t : walks) task_square_sum += static_cast<double>(t.walk.size()) * static_cast<double>(t.walk.size());
    if (!walks.empty())
      first_square = static_cast<double>(walks.front().walk.size()) * static_cast<double>(walks.front().walk.size());
    tasks = static_cast<double>(walks.size());
  }
  void after_first(std::size_t base, const WorkMesh& work) {
    const double scale = std::min(16.0 * tasks, 1.1 * task_square_sum / first_square);
    nodes = base + static_cast<std::size_t>(scale * static_cast<double>(work.size() - base));
    quads = static_cast<std::size_t>(scale * static_cast<double>(work.quads.size()));
  }
};

// The nodes of `work` (no quads): the base a task set aside now starts from.
std::shared_ptr<const WorkMesh> node_snapshot(const WorkMesh& work) {
  auto m = std::make_shared<WorkMesh>();
  m->pts = work.pts;
  m->spacing = work.spacing;
  m->fixed = work.fixed;
  m->ideal_valence = work.ideal_valence;
  m->valence = work.valence;
  m->clearance = work.clearance;
  m->size_sources = work.size_sources;
  return m;
}

// True if a task of `walk` run from `early` meshes as it would from `late`
// (the same mesh after more splits, which only append nodes and add
// valence): a task reads of the nodes before its own only its walk's, and
// of them only what the splits may change is their valence (their points
// are compared too, to be safe). Its new nodes are numbered after the base,
// whatever its size, in the same order.
bool same_walk_state(const Walk& walk, const WorkMesh& early, const WorkMesh& late) {
  for (NodeId v : walk)
    if (early.valence[v] != late.valence[v] || early.pts[v].x != late.pts[v].x || early.pts[v].y != late.pts[v].y)
      return false;
  return true;
}

int thread_count(int requested, std::size_t tasks) {
  unsigned t = requested > 0 ? static_cast<unsigned>(requested) : std::max(1u, std::thread::hardware_concurrency());
  return static_cast<int>(std::min<std::size_t>(t, std::max<std::size_t>(tasks, 1)));
}

// split_all with threads: a task starts on a worker while the top-level
// splits go on, as soon as no loop still to split shares a node with its
// walk (only those splits change its nodes: a line ending on one adds to
// its valence), from the nodes made so far. It then meshes as it would from
// the final base (the serial order), only its new nodes are numbered from
// a lower base; they are merged in task order, renumbered.
template <class SetAside>
SplitStats split_all_parallel(std::vector<Pending>& stack, WorkMesh& work, const MeshOptions& options,
                              double diagonal, SetAside set_aside, int threads) {
  struct Job {
    Pending item;
    Walk walk;  // a copy, to check the walk's state at the end
    std::shared_ptr<const WorkMesh> base;
    std::optional<TaskResult> result;
  };
  SplitStats stats;
  std::deque<Job> jobs;            // in task order (stable addresses as it grows)
  std::vector<std::size_t> queue;  // jobs that may start, in the order they may
  std::vector<std::size_t> waiting;  // jobs set aside whose walk may still change
  std::mutex mutex;
  std::condition_variable ready;
  std::size_t taken = 0;  // queue entries a worker has taken (under mutex)
  bool closed = false, stop = false;
  MeshPool meshes;
  auto worker = [&] {
    for (;;) {
      Job* job = nullptr;
      Pending item;
      {
        std::unique_lock<std::mutex> lock(mutex);
        ready.wait(lock, [&] { return stop || taken < queue.size() || closed; });
        if (stop || taken >= queue.size()) return;
        job = &jobs[queue[taken++]];
        item = std::move(job->item);
      }
      TaskResult r = run_task(std::move(item), *job->base, options, diagonal, meshes);
      {
        std::lock_guard<std::mutex> lock(mutex);
        job->result = std::move(r);
      }
      ready.notify_all();
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(threads));
  auto finish = [&](bool abort) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      closed = true;
      stop = stop || abort;
    }
    ready.notify_all();
    for (std::thread& t : pool) t.join();
    pool.clear();
  };
  std::vector<std::uint32_t> on_stack;  // == epoch: the node is on a loop still to split
  std::uint32_t epoch = 0;
  auto release = [&](const std::vector<Pending>& left) {
    if (waiting.empty()) return;
    ++epoch;
    on_stack.resize(work.size(), 0);
    for (const Pending& p : left)
      for (NodeId v : p.walk) on_stack[v] = epoch;
    std::shared_ptr<const WorkMesh> base;
    std::size_t kept = 0;
    for (std::size_t j : waiting) {
      bool settled = true;
      for (NodeId v : jobs[j].walk)
        if (on_stack[v] == epoch) {
          settled = false;
          break;
        }
      if (!settled) {
        waiting[kept++] = j;
        continue;
      }
      if (!base) base = node_snapshot(work);
      std::lock_guard<std::mutex> lock(mutex);
      jobs[j].base = base;
      queue.push_back(j);
    }
    if (kept != waiting.size()) ready.notify_all();
    waiting.resize(kept);
  };
  std::exception_ptr error;
  try {
    // This thread splits the top level meanwhile: one worker fewer until then.
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    split_loops(
        stack, work, options, diagonal, stats, set_aside,
        [&](Pending&& t) {
          std::lock_guard<std::mutex> lock(mutex);
          waiting.push_back(jobs.size());
          Walk copy = t.walk;
          jobs.push_back({std::move(t), std::move(copy), nullptr, std::nullopt});
        },
        release);
    if (jobs.empty()) {
      finish(false);
      return stats;
    }
    {
      std::lock_guard<std::mutex> lock(mutex);
      closed = true;
    }
    pool.emplace_back(worker);
    // Merge in task order as each is done. (The check is a safety net: a
    // task whose walk did change after all is run again from the final base.)
    const WorkMesh frozen = work;
    Expectation expect(jobs);
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      TaskResult r;
      {
        std::unique_lock<std::mutex> lock(mutex);
        ready.wait(lock, [&] { return jobs[i].result.has_value(); });
        r = std::move(*jobs[i].result);
        jobs[i].result.reset();
      }
      const WorkMesh* base = jobs[i].base.get();
      if (!same_walk_state(jobs[i].walk, *base, frozen)) {
        if (!r.error) meshes.give(std::move(r.local));
        r = run_task(Pending{jobs[i].walk, jobs[i].item.depth}, frozen, options, diagonal, meshes);
        base = &frozen;
      }
      merge(r, *base, work, stats, meshes, expect.nodes, expect.quads);
      if (i == 0) expect.after_first(base->size(), work);
      jobs[i].base.reset();
    }
  } catch (...) {
    error = std::current_exception();
  }
  finish(error != nullptr);
  if (error) std::rethrow_exception(error);
  return stats;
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
  const auto set_aside = [&](const Walk& w) { return w.size() <= task_nodes; };
  std::vector<Pending> stack, tasks;
  for (auto it = loops.rbegin(); it != loops.rend(); ++it) stack.push_back({std::move(*it), 0});
  const int threads = thread_count(options.threads, std::size_t{1} << 20);
  if (threads > 1) return split_all_parallel(stack, work, options, diagonal, set_aside, threads);
  split_loops(stack, work, options, diagonal, stats, set_aside, [&](Pending&& t) { tasks.push_back(std::move(t)); },
              [](const std::vector<Pending>&) {});
  if (tasks.empty()) return stats;

  // Every task sees the same base (the nodes so far) and nothing of the
  // others; their results are appended in task order.
  const WorkMesh frozen = work;  // small: the input nodes and the first lines' nodes
  MeshPool meshes;
  Expectation expect(tasks);
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    TaskResult r = run_task(std::move(tasks[i]), frozen, options, diagonal, meshes);
    merge(r, frozen, work, stats, meshes, expect.nodes, expect.quads);
    if (i == 0) expect.after_first(frozen.size(), work);
  }
  return stats;
}

}  // namespace quadsplit::detail
