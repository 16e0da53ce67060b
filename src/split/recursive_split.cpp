#include "split/recursive_split.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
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
#include "split/channel_ladder.hpp"
#include "split/direct_quadrangulation.hpp"
#include "split/loop_clearance.hpp"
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
std::vector<NodeId> place_line_nodes(WorkMesh& work, const Walk& walk, NodeId a, NodeId b, int m) {
  const Point pa = work.pts[a], pb = work.pts[b];
  static thread_local std::vector<double> fractions, sizes;  // reused: one line at a time per thread
  graded_line_fractions(work, walk, a, b, m + 1, fractions, sizes);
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
  std::array<bool, 6> fixed{};
  for (int i = 0; i < 6; ++i) fixed[i] = work.fixed[walk[i]] != 0;
  const std::optional<SixNodePatch>& simple = resolve_six_node_loop_cached(p, work.clearance, fixed);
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

// Twice the independent checker's hanging-node tolerance (1e-9 of the
// bounding-box diagonal): in a quad thinner than this, every point is within
// the tolerance of one of its long sides.
constexpr double kThinQuad = 2e-9;

// A 4-node loop across a channel narrower than kThinQuad x the diagonal
// (holes 1e-9 of the box apart, nodes facing each other): it is kept as the
// one quad it is, wall to wall, if it is strictly convex exactly and in
// rounded arithmetic (naive corner cross products and shoelace area, as
// float64 checkers compute them). The fallback would refine it with free
// nodes that all lie within the checker's tolerance of a wall ("hanging").
bool thin_channel_quad(const Walk& walk, const WorkMesh& work, double diagonal) {
  std::array<Point, 4> p;
  for (int k = 0; k < 4; ++k) p[k] = work.pts[walk[k]];
  if (!strictly_convex(p[0], p[1], p[2], p[3])) return false;
  double shoelace = 0.0;
  for (int k = 0; k < 4; ++k) {
    const Point &u = p[(k + 3) % 4], &v = p[k], &w = p[(k + 1) % 4];
    if (!((v.x - u.x) * (w.y - v.y) - (v.y - u.y) * (w.x - v.x) > 0.0)) return false;
    shoelace += v.x * w.y - w.x * v.y;
  }
  if (!(shoelace > 0.0)) return false;
  // Thickness: for each pair of opposite sides, how far the ends of one lie
  // from the other's line; the thinner pair decides.
  auto off_line = [&](int side, int other) {
    const Point &a = p[side], &b = p[(side + 1) % 4];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    double far = 0.0;
    for (const Point& q : {p[other], p[(other + 1) % 4]})
      far = std::max(far, std::fabs((b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x)) / len);
    return far;
  };
  const double thickness = std::min(std::max(off_line(0, 2), off_line(2, 0)), std::max(off_line(1, 3), off_line(3, 1)));
  return thickness < kThinQuad * diagonal;
}

// A bare edge (no node on it) across a channel narrower than kThinQuad x the
// diagonal that cuts one thin_channel_quad cell (4 consecutive walk nodes)
// off the walk, its two ends that close, joined inside the walk. Such cuts
// mesh a channel wall to wall (a ladder of cells where the walls' nodes face
// each other); the split search refuses lines that short (under its sliver
// clearance), and the fallback alone put free nodes into the gap, all within
// the checker's tolerance of a wall. Loops of up to 64 nodes.
std::optional<std::pair<int, int>> thin_gap_cut(const Walk& walk, const WorkMesh& work, double diagonal) {
  const int n = static_cast<int>(walk.size());
  if (n <= 4 || n > 64) return std::nullopt;
  const double gap = kThinQuad * diagonal;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 3) % n;  // the cut off piece i, i+1, i+2, i+3 is one cell
    const Point &a = work.pts[walk[i]], &b = work.pts[walk[j]];
    if (walk[i] == walk[j] || std::fabs(a.x - b.x) >= gap || std::fabs(a.y - b.y) >= gap) continue;
    if (!(std::hypot(a.x - b.x, a.y - b.y) < gap)) continue;
    const Walk cell{walk[i], walk[(i + 1) % n], walk[(i + 2) % n], walk[j]};
    if (!thin_channel_quad(cell, work, diagonal) || !walk_diagonal_valid(walk, work, std::min(i, j), std::max(i, j)))
      continue;
    return std::pair{i, j};
  }
  return std::nullopt;
}

// Cuts thin_gap_cut cells off the walk while there are any, then does the
// rest by the triangle fallback; false (nothing appended) if that fails.
bool fallback_after_thin_cells(const Walk& walk, WorkMesh& work, double diagonal) {
  const std::size_t nodes = work.size(), quads = work.quads.size();
  Walk rest = walk, cut_ends;
  while (const auto cut = thin_gap_cut(rest, work, diagonal)) {
    const auto [i, j] = *cut;
    const int n = static_cast<int>(rest.size());
    work.quads.push_back({rest[i], rest[(i + 1) % n], rest[(i + 2) % n], rest[j]});
    for (const NodeId v : {rest[i], rest[j]}) {
      ++work.valence[v];
      cut_ends.push_back(v);
    }
    Walk shorter;
    for (int k = j; k != (i + 1) % n; k = (k + 1) % n) shorter.push_back(rest[k]);
    rest = std::move(shorter);
  }
  if (cut_ends.empty()) return false;
  if ((rest.size() == 4 && (work.good_quad(rest[0], rest[1], rest[2], rest[3]) || thin_channel_quad(rest, work, diagonal)) &&
       (work.quads.push_back({rest[0], rest[1], rest[2], rest[3]}), true)) ||
      (rest.size() > 4 && quadrangulate_by_triangles(rest, work)))
    return true;
  work.roll_back(nodes, quads);
  for (const NodeId v : cut_ends) --work.valence[v];
  return false;
}

void fallback(const Walk& walk, WorkMesh& work, SplitStats& stats, double diagonal) {
  ++stats.fallbacks;
  // Channels under the checker's tolerance wall to wall first, if the rest then works.
  if (fallback_after_thin_cells(walk, work, diagonal)) return;
  // A channel a few ulps wide between walls of different node counts: a
  // ladder across it (channel_ladder.hpp), where all else failed.
  if (!quadrangulate_by_triangles(walk, work) && !channel_ladder(walk, work))
    throw MeshingError("could not quadrangulate a loop of " + std::to_string(walk.size()) + " nodes",
                       "near " + describe(work.pts[walk[0]]));
}


// Splits loops from `stack` (last first) into `work` until only quads are
// left, except that loops for which set_aside(walk) is true go to
// on_task(Pending&&) instead, in the order they are met. A large loop's
// split search scores its candidates on `search_threads` threads.
template <class SetAside, class OnTask, class Between>
void split_loops(std::vector<Pending>& stack, WorkMesh& work, const MeshOptions& options, double diagonal,
                 SplitStats& stats, int search_threads, SetAside set_aside, OnTask on_task, Between between) {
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
    const ScopedLoopClearance clearance(walk, work, diagonal);  // lower beside an edge shorter than it
    if (n == 4) {
      if (work.good_quad(walk[0], walk[1], walk[2], walk[3]) || thin_channel_quad(walk, work, diagonal))
        work.quads.push_back({walk[0], walk[1], walk[2], walk[3]});
      else
        fallback(walk, work, stats, diagonal);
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
    if (item.depth < kMaxDepth)
      split = find_split(walk, work, options.weights, diagonal, SplitSearchMode::Fast, search_threads);
    if (!split) {
      fallback(walk, work, stats, diagonal);
      continue;
    }
    ++stats.splits;
    auto [first, second] = split_walk(walk, *split, work);
    stack.push_back({std::move(second), item.depth + 1});
    stack.push_back({std::move(first), item.depth + 1});
  }
}

// What a task starts from: the distinct nodes of its walk (ids of the mesh,
// ascending) with their state when it was set aside, and its walk in local
// ids (node j of the task's mesh is ids[j]). A task reads of the nodes
// before its own only its walk's, so it needs no copy of the whole mesh
// (at the top level of a large domain, half its nodes); and as the local
// ids keep the order of the mesh's, and its new nodes are numbered after
// them in the same order as after the mesh's, it meshes the same.
struct TaskStart {
  std::vector<NodeId> ids;
  WorkMesh nodes;  // node j: ids[j]'s point, spacing, flags and valence
  Walk walk;       // local ids
  int depth = 0;
};

TaskStart task_start(const Walk& walk, int depth, const WorkMesh& work) {
  TaskStart s;
  s.ids = walk;
  std::sort(s.ids.begin(), s.ids.end());
  s.ids.erase(std::unique(s.ids.begin(), s.ids.end()), s.ids.end());
  const std::size_t k = s.ids.size();
  s.nodes.pts.reserve(k);
  s.nodes.spacing.reserve(k);
  s.nodes.fixed.reserve(k);
  s.nodes.ideal_valence.reserve(k);
  s.nodes.valence.reserve(k);
  for (NodeId v : s.ids) {
    const auto u = static_cast<std::size_t>(v);
    s.nodes.pts.push_back(work.pts[u]);
    s.nodes.spacing.push_back(work.spacing[u]);
    s.nodes.fixed.push_back(work.fixed[u]);
    s.nodes.ideal_valence.push_back(work.ideal_valence[u]);
    s.nodes.valence.push_back(work.valence[u]);
  }
  s.nodes.clearance = work.clearance;
  s.nodes.size_sources = work.size_sources;
  s.walk.reserve(walk.size());
  for (NodeId v : walk)
    s.walk.push_back(static_cast<NodeId>(std::lower_bound(s.ids.begin(), s.ids.end(), v) - s.ids.begin()));
  s.depth = depth;
  return s;
}

// True if the task meshes from `work` as it did from its start: of its
// walk's nodes only the valence may change by more splits (a line ending
// on one), the points are compared too, to be safe.
bool same_start(const TaskStart& s, const WorkMesh& work) {
  for (std::size_t j = 0; j < s.ids.size(); ++j) {
    const auto u = static_cast<std::size_t>(s.ids[j]);
    if (s.nodes.valence[j] != work.valence[u] || s.nodes.pts[j].x != work.pts[u].x || s.nodes.pts[j].y != work.pts[u].y)
      return false;
  }
  return true;
}

// What one task made: its mesh in local ids (the start's nodes, then its
// own, then its quads).
struct TaskResult {
  WorkMesh local;
  bool pooled = false;  // local came from the pool (goes back to it after the merge)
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

TaskResult run_task(const TaskStart& start, const MeshOptions& options, double diagonal, MeshPool& pool) {
  TaskResult r;
  try {
    r.local = pool.take();
    r.pooled = true;
    copy_into(r.local.pts, start.nodes.pts);
    copy_into(r.local.spacing, start.nodes.spacing);
    copy_into(r.local.fixed, start.nodes.fixed);
    copy_into(r.local.ideal_valence, start.nodes.ideal_valence);
    copy_into(r.local.valence, start.nodes.valence);
    r.local.quads.clear();
    r.local.clearance = start.nodes.clearance;
    r.local.size_sources = start.nodes.size_sources;
    std::vector<Pending> stack;
    stack.push_back({start.walk, start.depth});
    split_loops(stack, r.local, options, diagonal, r.stats, 1, [](const Walk&) { return false; }, [](Pending&&) {},
                [](const std::vector<Pending>&) {});
  } catch (...) {
    r.error = std::current_exception();
  }
  return r;
}

// Keeps of a task's result only exact-size copies of its arrays and
// returns its mesh to the pool: a result done long before it can be
// merged (tasks merge in task order, after the top-level splits) then
// holds no spare capacity, and the next task reuses the mesh.
void compact(TaskResult& r, MeshPool& pool) {
  if (r.error || !r.pooled) return;
  const WorkMesh& l = r.local;
  WorkMesh own;
  own.pts.assign(l.pts.begin(), l.pts.end());
  own.spacing.assign(l.spacing.begin(), l.spacing.end());
  own.fixed.assign(l.fixed.begin(), l.fixed.end());
  own.ideal_valence.assign(l.ideal_valence.begin(), l.ideal_valence.end());
  own.valence.assign(l.valence.begin(), l.valence.end());
  own.quads.assign(l.quads.begin(), l.quads.end());
  pool.give(std::move(r.local));
  r.local = std::move(own);
  r.pooled = false;
}

// Makes room for `needed` items: at least twice the capacity, or `expect`.
template <class T>
void reserve_more(std::vector<T>& v, std::size_t needed, std::size_t expect) {
  if (v.capacity() >= needed) return;
  v.reserve(std::max({needed, expect, 2 * v.capacity()}));
  hint_huge_pages(v);
}

// Appends a task's own nodes and its quads to `work`, adds the valence it
// gave its walk's nodes, then returns its mesh to the pool (or frees a
// compacted one). `expect_nodes` and `expect_quads` are what the whole
// mesh will probably need: reserved at once, the arrays are not copied
// (and their pages not faulted in) again and again as they grow.
void merge(TaskResult& r, const TaskStart& start, WorkMesh& work, SplitStats& stats, MeshPool& pool,
           std::size_t expect_nodes, std::size_t expect_quads) {
  if (r.error) std::rethrow_exception(r.error);
  WorkMesh& l = r.local;
  const std::size_t k = start.ids.size();
  const auto from = static_cast<std::ptrdiff_t>(k);
  const std::size_t nodes = work.size() + (l.size() - k);
  reserve_more(work.pts, nodes, expect_nodes);
  reserve_more(work.spacing, nodes, expect_nodes);
  reserve_more(work.fixed, nodes, expect_nodes);
  reserve_more(work.ideal_valence, nodes, expect_nodes);
  reserve_more(work.valence, nodes, expect_nodes);
  reserve_more(work.quads, work.quads.size() + l.quads.size(), expect_quads);
  const NodeId offset = static_cast<NodeId>(work.size()) - static_cast<NodeId>(k);
  const NodeId nk = static_cast<NodeId>(k);
  for (std::size_t j = 0; j < k; ++j)
    work.valence[static_cast<std::size_t>(start.ids[j])] += l.valence[j] - start.nodes.valence[j];
  work.pts.insert(work.pts.end(), l.pts.begin() + from, l.pts.end());
  work.spacing.insert(work.spacing.end(), l.spacing.begin() + from, l.spacing.end());
  work.fixed.insert(work.fixed.end(), l.fixed.begin() + from, l.fixed.end());
  work.ideal_valence.insert(work.ideal_valence.end(), l.ideal_valence.begin() + from, l.ideal_valence.end());
  work.valence.insert(work.valence.end(), l.valence.begin() + from, l.valence.end());
  const NodeId* ids = start.ids.data();
  for (Quad q : l.quads) {
    for (NodeId& v : q) v = v >= nk ? v + offset : ids[v];
    work.quads.push_back(q);
  }
  stats.splits += r.stats.splits;
  stats.six_node += r.stats.six_node;
  stats.fallbacks += r.stats.fallbacks;
  stats.mapped += r.stats.mapped;
  if (r.pooled) pool.give(std::move(r.local));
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
  template <class Tasks, class WalkOf>
  Expectation(const Tasks& items, WalkOf walk_of) {
    for (const auto& t : items) {
      const auto n = static_cast<double>(walk_of(t).size());
      task_square_sum += n * n;
    }
    if (!items.empty()) {
      const auto n = static_cast<double>(walk_of(items.front()).size());
      first_square = n * n;
    }
    tasks = static_cast<double>(items.size());
  }
  void after_first(std::size_t base, const WorkMesh& work) {
    const double scale = std::min(16.0 * tasks, 1.1 * task_square_sum / first_square);
    nodes = base + static_cast<std::size_t>(scale * static_cast<double>(work.size() - base));
    quads = static_cast<std::size_t>(scale * static_cast<double>(work.quads.size()));
  }
};

int thread_count(int requested, std::size_t tasks) {
  unsigned t = requested > 0 ? static_cast<unsigned>(requested) : std::max(1u, std::thread::hardware_concurrency());
  return static_cast<int>(std::min<std::size_t>(t, std::max<std::size_t>(tasks, 1)));
}

// split_all with threads: a task starts on a worker while the top-level
// splits go on, as soon as no loop still to split shares a node with its
// walk (only those splits change its nodes: a line ending on one adds to
// its valence), from its walk's nodes as they are then. It meshes as it
// would from the final state (the serial order); the results are merged in
// task order, renumbered. While a worker has nothing to do, the first task
// not yet settled starts early, from its nodes as they are: when it settles,
// its run is kept if its nodes are still the same, else it runs again.
template <class SetAside>
SplitStats split_all_parallel(std::vector<Pending>& stack, WorkMesh& work, const MeshOptions& options,
                              double diagonal, SetAside set_aside, int threads) {
  // A run of a task from a start; a task may have two (early, then again).
  struct Run {
    TaskStart start;
    std::optional<TaskResult> result;
  };
  static constexpr std::size_t kNoRun = ~std::size_t{0};
  struct Job {
    Pending item;
    std::size_t run = kNoRun;        // the run whose result it merges (this thread only)
    std::size_t discarded = kNoRun;  // an early run from a start that changed after all
  };
  SplitStats stats;
  std::deque<Job> jobs;            // in task order (stable addresses as it grows)
  std::deque<Run> runs;            // in the order they are queued
  std::vector<std::size_t> queue;  // runs that may start, in the order they may
  std::vector<std::size_t> waiting;  // jobs set aside whose walk may still change
  std::mutex mutex;
  std::condition_variable ready;
  std::size_t taken = 0;  // queue entries a worker has taken (under mutex)
  bool closed = false, stop = false;
  MeshPool meshes;
  auto worker = [&] {
    for (;;) {
      Run* run = nullptr;
      {
        std::unique_lock<std::mutex> lock(mutex);
        ready.wait(lock, [&] { return stop || taken < queue.size() || closed; });
        if (stop || taken >= queue.size()) return;
        run = &runs[queue[taken++]];
      }
      TaskResult r = run_task(run->start, options, diagonal, meshes);
      compact(r, meshes);
      {
        std::lock_guard<std::mutex> lock(mutex);
        run->result = std::move(r);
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
  // A loop left on the stack that will be set aside changes no node (it is
  // only moved to the tasks when its turn comes): only the others hold a
  // task back, so most tasks start long before the top level ends.
  auto queue_run = [&](Job& job) {  // from its walk's nodes as they are now
    TaskStart start = task_start(job.item.walk, job.item.depth, work);
    std::lock_guard<std::mutex> lock(mutex);
    job.run = runs.size();
    runs.push_back({std::move(start), std::nullopt});
    queue.push_back(job.run);
  };
  auto release = [&](const std::vector<Pending>& left) {
    if (waiting.empty()) return;
    ++epoch;
    on_stack.resize(work.size(), 0);
    for (const Pending& p : left)
      if (!set_aside(p.walk))
        for (NodeId v : p.walk) on_stack[v] = epoch;
    std::size_t kept = 0;
    for (std::size_t j : waiting) {
      bool settled = true;
      for (NodeId v : jobs[j].item.walk)
        if (on_stack[v] == epoch) {
          settled = false;
          break;
        }
      if (!settled) {
        waiting[kept++] = j;
        continue;
      }
      // (An early run's start is read by a worker only: compared here unchanged.)
      if (jobs[j].run != kNoRun && same_start(runs[jobs[j].run].start, work)) continue;
      if (jobs[j].run != kNoRun) jobs[j].discarded = jobs[j].run;
      queue_run(jobs[j]);
    }
    waiting.resize(kept);
    bool idle;
    {
      std::lock_guard<std::mutex> lock(mutex);
      idle = taken == queue.size();
    }
    if (idle)
      for (std::size_t j : waiting)
        if (jobs[j].run == kNoRun) {
          queue_run(jobs[j]);  // early
          break;
        }
    ready.notify_all();
  };
  std::exception_ptr error;
  try {
    // This thread splits the top level meanwhile: one worker fewer until then.
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    split_loops(
        stack, work, options, diagonal, stats, threads, set_aside,
        [&](Pending&& t) {
          std::lock_guard<std::mutex> lock(mutex);
          waiting.push_back(jobs.size());
          jobs.push_back({std::move(t), kNoRun});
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
    // The safety net, before any merge changes a valence: a task whose walk
    // did change after all is run again (below) from the final state.
    std::vector<std::optional<TaskStart>> again(jobs.size());
    for (std::size_t i = 0; i < jobs.size(); ++i)
      if (!same_start(runs[jobs[i].run].start, work)) again[i] = task_start(jobs[i].item.walk, jobs[i].item.depth, work);
    // Merge in task order as each is done.
    const std::size_t top = work.size();
    Expectation expect(jobs, [](const Job& j) -> const Walk& { return j.item.walk; });
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      TaskResult r;
      Run& run = runs[jobs[i].run];
      if (jobs[i].discarded != kNoRun) {  // queued before this one: done by now or soon
        Run& old = runs[jobs[i].discarded];
        std::optional<TaskResult> dropped;
        {
          std::unique_lock<std::mutex> lock(mutex);
          ready.wait(lock, [&] { return old.result.has_value(); });
          dropped = std::move(old.result);
          old.result.reset();
        }
        old.start = TaskStart{};
      }
      {
        std::unique_lock<std::mutex> lock(mutex);
        ready.wait(lock, [&] { return run.result.has_value(); });
        r = std::move(*run.result);
        run.result.reset();
      }
      const TaskStart* start = &run.start;
      if (again[i]) {
        if (!r.error && r.pooled) meshes.give(std::move(r.local));
        start = &*again[i];
        r = run_task(*start, options, diagonal, meshes);
      }
      merge(r, *start, work, stats, meshes, expect.nodes, expect.quads);
      if (i == 0) expect.after_first(top, work);
      run.start = TaskStart{};
      again[i].reset();
      std::vector<NodeId>().swap(jobs[i].item.walk);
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
  const std::vector<NodeId> line = place_line_nodes(work, walk, walk[a], walk[b], split.m);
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
  split_loops(stack, work, options, diagonal, stats, 1, set_aside, [&](Pending&& t) { tasks.push_back(std::move(t)); },
              [](const std::vector<Pending>&) {});
  if (tasks.empty()) return stats;

  // Every task starts from the nodes as they are now and sees nothing of
  // the others; their results are appended in task order.
  std::vector<TaskStart> starts;
  starts.reserve(tasks.size());
  for (const Pending& t : tasks) starts.push_back(task_start(t.walk, t.depth, work));
  const std::size_t top = work.size();
  MeshPool meshes;
  Expectation expect(tasks, [](const Pending& p) -> const Walk& { return p.walk; });
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    TaskResult r = run_task(starts[i], options, diagonal, meshes);
    merge(r, starts[i], work, stats, meshes, expect.nodes, expect.quads);
    if (i == 0) expect.after_first(top, work);
  }
  return stats;
}

}  // namespace quadsplit::detail
