// discretize(): a CurveDomain (curves with node control) to a Domain.
//
// Steps: validate every value -> curves -> chain the pieces of each loop and
// leader (a piece may run either way; ends meet within the tolerance and are
// joined exactly) -> join leader ends that lie on a loop or another leader
// (the piece they touch gets a node there) -> the edge count each piece
// interval wants from its node control -> refuse sizes that would give too
// many nodes or quads, before anything large is allocated -> nodes -> loops
// oriented (outer counter-clockwise, holes clockwise) -> exact checks -> even
// counts per face (free intervals bumped where it harms least) -> Domain with
// tags from the names and the size sources.
//
// Intervals: a piece is cut at its polyline corners and at the points where
// leaders join it; every interval gets at least one edge, and the nodes of
// an interval follow equal steps of the integral of 1/h (h the wanted edge
// length along it), which for a linearly graded h is a geometric progression.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <numeric>

#include "geometry/predicates.hpp"
#include "io/json_curves.hpp"
#include "io/json_discrete.hpp"
#include "io/poly_text.hpp"
#include "quadsplit/errors.hpp"
#include "quadsplit/json_domain.hpp"

namespace quadsplit {
namespace detail::json {
namespace {

using poly::format_number;
using poly::format_point;

constexpr double kMaxBoundaryNodes = 5e7;  // as the .poly reader's --size limit
constexpr double kMaxQuads = 2147483648.0;  // 2^31
constexpr double kMaxCoordinate = 1e150;    // so the exact predicates cannot overflow
constexpr double kMaxSamples = 4e6;         // size-field samples along all pieces (about 1 s)
constexpr std::size_t kMaxNameLength = 64;
constexpr int kLineSourcePoints = 64;       // point sources a line source becomes, at most
// The finest sizes the mesher resolves, relative to the domain's bounding-box
// diagonal: boundary edges (its clearance is 4e-9) and size sources (whose
// grading multiplies the quads near them).
constexpr double kMinBoundarySize = 1e-7;
constexpr double kMinSourceSize = 1e-5;

[[noreturn]] void fail(const std::string& pointer, const std::string& message) { throw InputError(message, pointer); }

double distance(const Point& a, const Point& b) { return std::hypot(b.x - a.x, b.y - a.y); }

std::string kind_name(PieceKind kind) {
  switch (kind) {
    case PieceKind::Line: return "line";
    case PieceKind::Polyline: return "polyline";
    case PieceKind::Arc: return "arc";
    case PieceKind::Circle: return "circle";
    case PieceKind::Spline: return "spline";
  }
  return "piece";
}

/// Estimated counts as digits while meaningful, else in exponent form.
std::string count_text(double count) {
  if (count < 1e15) return std::to_string(std::llround(count));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2g", count);
  return buffer;
}

void check_point(const Point& p, const std::string& pointer) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y))
    fail(pointer, "the point " + format_point(p) + " is not finite; give finite numbers [x, y]");
  if (std::fabs(p.x) > kMaxCoordinate || std::fabs(p.y) > kMaxCoordinate)
    fail(pointer, "the point " + format_point(p) + " is beyond +-1e150; scale the domain down");
}

void check_name(const std::string& name, const std::string& pointer) {
  if (name.empty()) return;
  const auto ok_first = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
  const auto ok = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'; };
  if (name.size() > kMaxNameLength || !ok_first(name.front()) || !std::all_of(name.begin(), name.end(), ok))
    fail(pointer, "the name \"" + name.substr(0, kMaxNameLength) + (name.size() > kMaxNameLength ? "..." : "") +
                      "\" cannot be a boundary name; use up to 64 letters, digits, '_', '-' or '.', starting with a "
                      "letter or '_' (names become Gmsh physical names and Abaqus set names)");
}

void check_size_value(double size, const std::string& pointer, const std::string& what) {
  if (!std::isfinite(size) || size < 0.0)
    fail(pointer, what + " is " + format_number(size) + "; give a finite size > 0 (an edge length)");
}

// ---------------------------------------------------------------------------
// Validation and curves.

bool is_full_turn(const CurvePiece& p) {
  return p.kind == PieceKind::Circle ||
         (p.kind == PieceKind::Arc && p.points.empty() && std::fabs(p.end_deg - p.start_deg) >= 360.0);
}

void validate_piece(const CurvePiece& p, const std::string& ptr, bool in_loop, std::size_t chain_pieces) {
  check_name(p.name, ptr + "/name");
  const std::string kind = kind_name(p.kind);
  const std::size_t n = p.points.size();
  const auto need_points = [&](std::size_t at_least, std::size_t at_most, const std::string& hint) {
    if (n < at_least || n > at_most)
      fail(ptr + "/points", (p.kind == PieceKind::Arc ? "an " : "a ") + kind + " needs " + hint + ", got " +
                                std::to_string(n) + " points");
  };
  switch (p.kind) {
    case PieceKind::Line: need_points(2, 2, "exactly 2 points [[x0, y0], [x1, y1]] (use a polyline for more)"); break;
    case PieceKind::Polyline: need_points(2, SIZE_MAX, "at least 2 points"); break;
    case PieceKind::Spline: need_points(2, SIZE_MAX, "at least 2 points"); break;
    case PieceKind::Arc:
      if (n != 0) need_points(3, 3, "exactly 3 points (start, a point on the arc, end)");
      break;
    case PieceKind::Circle:
      if (n != 0) fail(ptr + "/points", "a circle has no points; give \"center\" and \"radius\"");
      break;
  }
  for (std::size_t i = 0; i < n; ++i) check_point(p.points[i], ptr + "/points/" + std::to_string(i));
  if (p.kind == PieceKind::Line && p.points[0] == p.points[1])
    fail(ptr + "/points/1", "the line starts and ends at " + format_point(p.points[0]) +
                                ", so it has zero length; move one end");
  if (p.kind == PieceKind::Polyline || p.kind == PieceKind::Spline)
    for (std::size_t i = 1; i < n; ++i)
      if (p.points[i] == p.points[i - 1])
        fail(ptr + "/points/" + std::to_string(i), "this point repeats the one before it, " +
                                                       format_point(p.points[i]) + ", so the " + kind +
                                                       " has a zero-length part; remove one of them");
  if (p.kind == PieceKind::Spline && n >= 2 && p.points.front() == p.points.back() && n < 4)
    fail(ptr + "/points", "a closed spline (last point = first) needs at least 3 different points");
  if ((p.kind == PieceKind::Arc && n == 0) || p.kind == PieceKind::Circle) {
    check_point(p.center, ptr + "/center");
    if (!std::isfinite(p.radius) || !(p.radius > 0.0))
      fail(ptr + "/radius", "the radius is " + format_number(p.radius) + "; give a radius > 0");
    if (!std::isfinite(p.start_deg)) fail(ptr + "/start", "the start angle is not finite; give degrees");
  }
  if (p.kind == PieceKind::Arc && n == 0) {
    if (!std::isfinite(p.end_deg)) fail(ptr + "/end", "the end angle is not finite; give degrees");
    const double sweep = p.end_deg - p.start_deg;
    if (sweep == 0.0)
      fail(ptr + "/end", "start and end angle are both " + format_number(p.start_deg) +
                             ", so the arc sweeps nothing; give different angles (degrees, counter-clockwise if "
                             "end > start)");
    if (std::fabs(sweep) > 360.0)
      fail(ptr + "/end", "the arc sweeps " + format_number(sweep) +
                             " degrees, more than a full turn; keep |end - start| <= 360 (or use a circle)");
  }
  if (p.kind == PieceKind::Arc && n == 3) {
    const Point &a = p.points[0], &m = p.points[1], &b = p.points[2];
    if (a == b) fail(ptr + "/points/2", "the arc ends where it starts; a three-point arc cannot close, use a circle");
    if (orient2d(a, m, b) == 0)
      fail(ptr + "/points/1", "the three points lie on one straight line (or repeat), so they define no arc; "
                              "move the middle point off the line, or use a line");
  }
  if (is_full_turn(p) && (!in_loop || chain_pieces > 1))
    fail(ptr, std::string("a ") + (p.kind == PieceKind::Circle ? "circle" : "full-turn arc") +
                  (in_loop ? " must be the only piece of its loop" : " cannot be part of a leader (a leader is open)") +
                  "; use arcs of less than a full turn to join it to other pieces");
  if (p.nodes < 0) fail(ptr + "/nodes", "nodes is " + std::to_string(p.nodes) + "; give an edge count >= 1");
  if (p.nodes > kMaxBoundaryNodes)
    fail(ptr + "/nodes", "nodes is " + std::to_string(p.nodes) + ", more than the limit of " +
                             count_text(kMaxBoundaryNodes) + " boundary nodes; give fewer");
  const std::string size_ptr = ptr + (p.size_end != 0.0 ? "/size/0" : "/size");
  check_size_value(p.size, size_ptr, "the size");
  check_size_value(p.size_end, ptr + "/size/1", "the size at the end");
  if (p.size_end > 0.0 && !(p.size > 0.0)) fail(size_ptr, "a graded size needs both ends > 0: [from, to]");
  if (p.nodes > 0 && p.size > 0.0 && p.size_end == 0.0)
    fail(ptr + "/size", "give either \"nodes\" or a single \"size\", not both (with \"nodes\", \"size\" may be a "
                        "pair [from, to] that only sets the grading)");
}

Curve make_curve(const CurvePiece& p) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  switch (p.kind) {
    case PieceKind::Line:
    case PieceKind::Polyline: return Curve::polyline(p.points);
    case PieceKind::Spline: return Curve::spline(p.points, p.method);
    case PieceKind::Circle: return Curve::arc(p.center, p.radius, p.start_deg * kDeg, 2.0 * std::numbers::pi);
    case PieceKind::Arc:
      if (p.points.empty()) return Curve::arc(p.center, p.radius, p.start_deg * kDeg, (p.end_deg - p.start_deg) * kDeg);
      break;
  }
  // Three-point arc: circumcentre relative to the first point.
  const Point &a = p.points[0], &m = p.points[1], &b = p.points[2];
  const double bx = m.x - a.x, by = m.y - a.y, cx = b.x - a.x, cy = b.y - a.y;
  const double d = 2.0 * (bx * cy - by * cx);
  const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  const Point center{a.x + (cy * b2 - by * c2) / d, a.y + (bx * c2 - cx * b2) / d};
  const double radius = distance(center, a);
  const double ta = std::atan2(a.y - center.y, a.x - center.x), tb = std::atan2(b.y - center.y, b.x - center.x);
  const double turn = 2.0 * std::numbers::pi;
  double sweep;
  if (orient2d(a, m, b) > 0) {
    sweep = std::fmod(tb - ta + 2.0 * turn, turn);
  } else {
    sweep = -std::fmod(ta - tb + 2.0 * turn, turn);
  }
  return Curve::arc(center, radius, ta, sweep, &a, &b);
}

// ---------------------------------------------------------------------------
// Joints: points shared by piece ends, as slots that can be merged.

class Slots {
 public:
  int add(const Point& p) {
    point_.push_back(p);
    parent_.push_back(static_cast<int>(parent_.size()));
    return parent_.back();
  }
  int find(int s) {
    while (parent_[s] != s) s = parent_[s] = parent_[parent_[s]];
    return s;
  }
  const Point& at(int s) { return point_[find(s)]; }
  void set(int s, const Point& p) { point_[find(s)] = p; }
  /// `from` takes `to`'s point.
  void merge(int from, int to) {
    from = find(from);
    to = find(to);
    if (from != to) parent_[from] = to;
  }

 private:
  std::vector<Point> point_;
  std::vector<int> parent_;
};

// ---------------------------------------------------------------------------
// Sizes along a piece: F(s) = integral of 1/h, in edges.

struct SizeLaw {
  enum class Kind { Uniform, Graded, PerSegment, Table } kind = Kind::Uniform;
  double h0 = 1.0, h1 = 1.0, length = 1.0;
  std::vector<double> bounds;      // PerSegment: segment ends, from 0 to length
  std::vector<double> ts, tf;      // Table: s and F

  double F(double s) const {
    switch (kind) {
      case Kind::Uniform: return s / h0;
      case Kind::Graded: {
        const double g = (h1 - h0) / length;
        return std::fabs(g) * length < 1e-12 * h0 ? s / h0 : std::log1p(g * s / h0) / g;
      }
      case Kind::PerSegment: {
        const std::size_t j = std::min<std::size_t>(
            static_cast<std::size_t>(std::upper_bound(bounds.begin(), bounds.end(), s) - bounds.begin()),
            bounds.size() - 1);
        const std::size_t k = std::max<std::size_t>(j, 1);
        return static_cast<double>(k - 1) + (s - bounds[k - 1]) / (bounds[k] - bounds[k - 1]);
      }
      case Kind::Table: {
        const std::size_t j = std::clamp<std::size_t>(
            static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.end(), s) - ts.begin()), 1, ts.size() - 1);
        const double span = ts[j] - ts[j - 1];
        return tf[j - 1] + (span > 0 ? (tf[j] - tf[j - 1]) * (s - ts[j - 1]) / span : 0.0);
      }
    }
    return s;
  }
  double inverse(double v) const {
    switch (kind) {
      case Kind::Uniform: return v * h0;
      case Kind::Graded: {
        const double g = (h1 - h0) / length;
        return std::fabs(g) * length < 1e-12 * h0 ? v * h0 : h0 * std::expm1(g * v) / g;
      }
      case Kind::PerSegment: {
        const double j = std::clamp(std::floor(v), 0.0, static_cast<double>(bounds.size() - 2));
        const std::size_t k = static_cast<std::size_t>(j);
        return bounds[k] + (v - j) * (bounds[k + 1] - bounds[k]);
      }
      case Kind::Table: {
        const std::size_t j = std::clamp<std::size_t>(
            static_cast<std::size_t>(std::upper_bound(tf.begin(), tf.end(), v) - tf.begin()), 1, tf.size() - 1);
        const double span = tf[j] - tf[j - 1];
        return ts[j - 1] + (span > 0 ? (ts[j] - ts[j - 1]) * (v - tf[j - 1]) / span : 0.0);
      }
    }
    return v;
  }
};

/// Distance from p to segment a-b.
double segment_distance(const Point& p, const Point& a, const Point& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return distance(p, {a.x + dx * t, a.y + dy * t});
}

double source_size(const std::vector<CurveSizeSource>& sources, const Point& p) {
  double h = INFINITY;
  for (const CurveSizeSource& s : sources) {
    const double d = s.points.size() == 1 ? distance(p, s.points[0]) : segment_distance(p, s.points[0], s.points[1]);
    h = std::min(h, s.size + (s.growth - 1.0) * d);
  }
  return h;
}

// ---------------------------------------------------------------------------
// The state of a discretization.

struct PieceState {
  const CurvePiece* spec = nullptr;
  std::string pointer;
  int chain = 0;
  int index = 0;  // in its chain
  Curve curve;
  bool reversed = false;
  Point lo, hi;   // bounding box of the samples
  bool fixed = false;
  SizeLaw law;
  std::string size_pointer;  // what sets its sizes, for messages ("" = --size)
  std::vector<std::pair<double, int>> forced;  // (arc length, slot), sorted, first 0 and last length
  std::vector<int> units;                      // per interval
};

struct ChainState {
  bool loop = true;
  int index = 0;
  std::string pointer;
  std::vector<int> pieces;  // into Discretizer::pieces_
  std::vector<int> joints;  // slots; a loop has one per piece, a leader one more
  double size = 0.0;
  std::string name;
};

class Discretizer {
 public:
  Discretizer(const CurveDomain& domain, const DiscretizeOptions& options) : domain_(domain), options_(options) {}
  Domain run();

 private:
  void validate();
  void build_chains();
  void chain_pieces(ChainState& chain);
  void snap_leader_ends();
  bool snap(int slot, int own_chain, bool to_loops);
  void choose_laws();
  void estimate_and_count();
  double domain_area() const;
  void check_fine_sizes();
  void check_quads(double boundary_edges, double loop_length);
  std::vector<DiscreteChain> discretize_chains();
  std::vector<Point> piece_nodes(const PieceState& p, std::vector<int>* edge_units);
  Domain assemble(const std::vector<DiscreteChain>& chains);

  const CurveDomain& domain_;
  const DiscretizeOptions& options_;
  std::vector<PieceState> pieces_;
  std::vector<ChainState> chains_;  // outer loop, holes, leaders
  std::vector<Unit> units_;
  Slots slots_;
  double tol_ = 0.0, diag_ = 0.0;
  Point lo_, hi_;
  double default_size_ = 0.0;
  double area_ = 0.0;
  std::string default_pointer_;  // "/size", or "" for DiscretizeOptions::size
};

void Discretizer::validate() {
  if (!std::isfinite(domain_.tolerance) || !(domain_.tolerance > 0.0) || domain_.tolerance > 0.01)
    fail("/tolerance", "the tolerance is " + format_number(domain_.tolerance) +
                           "; give a fraction of the domain's size in (0, 0.01], e.g. 1e-6");
  check_size_value(domain_.size, "/size", "the default size");
  if (!std::isfinite(options_.size) || options_.size < 0.0)
    fail("", "the default size (--size) is " + format_number(options_.size) + "; give a finite size > 0");
  // The caller's size (the CLI's --size) replaces the file's default size.
  default_size_ = options_.size > 0.0 ? options_.size : domain_.size;
  default_pointer_ = options_.size > 0.0 ? "" : "/size";
  if (domain_.loops.empty())
    fail("/loops", "there are no loops; give the outer boundary as the first loop (and holes after it)");
  for (std::size_t l = 0; l < domain_.loops.size(); ++l) {
    const CurveLoop& loop = domain_.loops[l];
    const std::string ptr = "/loops/" + std::to_string(l);
    if (loop.pieces.empty()) fail(ptr + "/pieces", "this loop has no pieces; give at least one");
    check_name(loop.name, ptr + "/name");
    check_size_value(loop.size, ptr + "/size", "the loop's size");
    for (std::size_t k = 0; k < loop.pieces.size(); ++k)
      validate_piece(loop.pieces[k], ptr + "/pieces/" + std::to_string(k), true, loop.pieces.size());
  }
  for (std::size_t l = 0; l < domain_.leaders.size(); ++l) {
    const CurveLeader& leader = domain_.leaders[l];
    const std::string ptr = "/leaders/" + std::to_string(l);
    if (leader.pieces.empty()) fail(ptr + "/pieces", "this leader has no pieces; give at least one");
    check_name(leader.name, ptr + "/name");
    check_size_value(leader.size, ptr + "/size", "the leader's size");
    for (std::size_t k = 0; k < leader.pieces.size(); ++k)
      validate_piece(leader.pieces[k], ptr + "/pieces/" + std::to_string(k), false, leader.pieces.size());
  }
  for (std::size_t k = 0; k < domain_.size_sources.size(); ++k) {
    const CurveSizeSource& s = domain_.size_sources[k];
    const std::string ptr = "/size_sources/" + std::to_string(k);
    if (s.points.size() == 1) {
      check_point(s.points[0], ptr + "/point");
    } else if (s.points.size() == 2) {
      check_point(s.points[0], ptr + "/line/0");
      check_point(s.points[1], ptr + "/line/1");
      if (s.points[0] == s.points[1])
        fail(ptr + "/line/1", "the line's two points are the same; use a \"point\" source or move one end");
    } else {
      fail(ptr, "a size source needs a \"point\" [x, y] or a \"line\" [[x0, y0], [x1, y1]]");
    }
    if (!std::isfinite(s.size) || !(s.size > 0.0))
      fail(ptr + "/size", "the size is " + format_number(s.size) + "; give a finite size > 0");
    if (!std::isfinite(s.growth) || !(s.growth >= 1.0))
      fail(ptr + "/growth", "the growth is " + format_number(s.growth) +
                                "; give a finite rate >= 1 (1.2: edges 20% longer per edge length of distance)");
  }
}

void Discretizer::build_chains() {
  const auto add_chain = [&](bool loop, int index, const std::vector<CurvePiece>& pieces, double size,
                             const std::string& name) {
    ChainState chain;
    chain.loop = loop;
    chain.index = index;
    chain.pointer = (loop ? "/loops/" : "/leaders/") + std::to_string(index);
    chain.size = size;
    chain.name = name;
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      PieceState p;
      p.spec = &pieces[k];
      p.pointer = chain.pointer + "/pieces/" + std::to_string(k);
      p.chain = static_cast<int>(chains_.size());
      p.index = static_cast<int>(k);
      p.curve = make_curve(pieces[k]);
      p.lo = p.hi = p.curve.samples().front();
      for (const Point& q : p.curve.samples()) {
        p.lo = {std::min(p.lo.x, q.x), std::min(p.lo.y, q.y)};
        p.hi = {std::max(p.hi.x, q.x), std::max(p.hi.y, q.y)};
      }
      chain.pieces.push_back(static_cast<int>(pieces_.size()));
      pieces_.push_back(std::move(p));
    }
    chains_.push_back(std::move(chain));
  };
  for (std::size_t l = 0; l < domain_.loops.size(); ++l)
    add_chain(true, static_cast<int>(l), domain_.loops[l].pieces, domain_.loops[l].size, domain_.loops[l].name);
  for (std::size_t l = 0; l < domain_.leaders.size(); ++l)
    add_chain(false, static_cast<int>(l), domain_.leaders[l].pieces, domain_.leaders[l].size, domain_.leaders[l].name);

  lo_ = hi_ = pieces_.front().lo;
  for (const PieceState& p : pieces_) {
    lo_ = {std::min(lo_.x, p.lo.x), std::min(lo_.y, p.lo.y)};
    hi_ = {std::max(hi_.x, p.hi.x), std::max(hi_.y, p.hi.y)};
  }
  diag_ = distance(lo_, hi_);
  if (!(diag_ > 0.0) || !std::isfinite(diag_))
    fail("/loops", "the domain has no extent (all its points coincide) or is too large; check the coordinates");
  tol_ = domain_.tolerance * diag_;
  for (ChainState& chain : chains_) chain_pieces(chain);
}

void Discretizer::chain_pieces(ChainState& chain) {
  const std::size_t m = chain.pieces.size();
  const auto start_of = [&](std::size_t k) -> const Point& {
    const PieceState& p = pieces_[chain.pieces[k]];
    return p.reversed ? p.curve.end() : p.curve.start();
  };
  const auto end_of = [&](std::size_t k) -> const Point& {
    const PieceState& p = pieces_[chain.pieces[k]];
    return p.reversed ? p.curve.start() : p.curve.end();
  };
  const auto ptr = [&](std::size_t k) { return pieces_[chain.pieces[k]].pointer; };
  const std::string tolerance = " (tolerance " + approx(tol_) + ")";
  if (m >= 2) {
    // Orient the first piece towards the second, then each piece on from the last.
    PieceState& first = pieces_[chain.pieces[0]];
    const PieceState& second = pieces_[chain.pieces[1]];
    const auto near_second = [&](const Point& q) {
      return std::min(distance(q, second.curve.start()), distance(q, second.curve.end()));
    };
    if (near_second(first.curve.end()) > tol_) {
      if (near_second(first.curve.start()) <= tol_) {
        first.reversed = true;
      } else {
        const double gap = std::min(near_second(first.curve.end()), near_second(first.curve.start()));
        fail(ptr(1), ptr(0) + " and " + ptr(1) + " do not meet: their nearest ends are " + approx(gap) +
                         " apart" + tolerance + "; the pieces of a " + (chain.loop ? "loop" : "leader") +
                         " must follow each other end to end, so make those points the same");
      }
    }
    for (std::size_t k = 1; k < m; ++k) {
      PieceState& p = pieces_[chain.pieces[k]];
      const Point& at = end_of(k - 1);
      if (distance(at, p.curve.start()) <= tol_) continue;
      if (distance(at, p.curve.end()) <= tol_) {
        p.reversed = true;
        continue;
      }
      const Point& near = distance(at, p.curve.start()) <= distance(at, p.curve.end()) ? p.curve.start() : p.curve.end();
      fail(ptr(k), std::string(chain.loop ? "the loop " : "the leader ") + chain.pointer + " is broken: " + ptr(k - 1) +
                       " ends at " + format_point(at) + " but the nearest end of " + ptr(k) + " is " +
                       format_point(near) + ", " + approx(distance(at, near)) + " away" + tolerance +
                       "; make these points the same (or reorder the pieces)");
    }
  }
  const double closing = distance(end_of(m - 1), start_of(0));
  if (chain.loop && closing > tol_)
    fail(ptr(m - 1), "the loop " + chain.pointer + " is not closed: " + ptr(m - 1) + " ends at " +
                         format_point(end_of(m - 1)) + " but the loop starts at " + format_point(start_of(0)) + " (" +
                         ptr(0) + "), a gap of " + approx(closing) + tolerance +
                         "; end the last piece where the first begins");
  if (!chain.loop && closing <= tol_)
    fail(chain.pointer, "the leader ends where it starts, at " + format_point(start_of(0)) +
                            "; a leader must be an open chain: make it a hole (a loop), or split it into two leaders");

  // Joint points: the user's own coordinates win over computed ones.
  const auto joint = [&](std::size_t before, std::size_t after) {
    const PieceState& a = pieces_[chain.pieces[before]];
    const PieceState& b = pieces_[chain.pieces[after]];
    return slots_.add(a.curve.exact_ends() || !b.curve.exact_ends() ? end_of(before) : start_of(after));
  };
  if (chain.loop) {
    for (std::size_t k = 0; k < m; ++k) chain.joints.push_back(joint((k + m - 1) % m, k));
  } else {
    chain.joints.push_back(slots_.add(start_of(0)));
    for (std::size_t k = 1; k < m; ++k) chain.joints.push_back(joint(k - 1, k));
    chain.joints.push_back(slots_.add(end_of(m - 1)));
  }
  for (std::size_t k = 0; k < m; ++k) {
    PieceState& p = pieces_[chain.pieces[k]];
    const int first = chain.joints[k];
    const int last = chain.loop ? chain.joints[(k + 1) % m] : chain.joints[k + 1];
    p.forced.emplace_back(0.0, p.reversed ? last : first);
    const auto& cs = p.curve.corner_positions();
    const auto& cp = p.curve.corner_points();
    for (std::size_t i = 0; i < cs.size(); ++i) p.forced.emplace_back(cs[i], slots_.add(cp[i]));
    p.forced.emplace_back(p.curve.length(), p.reversed ? first : last);
  }
}

/// Joins leader end `slot` to the nearest piece of a loop (to_loops) or of
/// another leader within the tolerance. Returns true if it was joined.
bool Discretizer::snap(int slot, int own_chain, bool to_loops) {
  const Point at = slots_.at(slot);
  int best = -1;
  double best_d = INFINITY, best_s = 0.0;
  Point on;
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const PieceState& p = pieces_[i];
    if (p.chain == own_chain || chains_[p.chain].loop != to_loops) continue;
    if (at.x < p.lo.x - tol_ || at.x > p.hi.x + tol_ || at.y < p.lo.y - tol_ || at.y > p.hi.y + tol_) continue;
    double d = INFINITY;
    Point nearest;
    const double s = p.curve.closest(at, &d, &nearest);
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(i);
      best_s = s;
      on = nearest;
    }
  }
  if (best < 0 || best_d > tol_) return false;
  PieceState& p = pieces_[best];
  for (const auto& [s, other] : p.forced)
    if (distance(slots_.at(other), on) <= tol_ || distance(slots_.at(other), at) <= tol_) {
      slots_.merge(slot, other);
      return true;
    }
  slots_.set(slot, on);
  const auto it = std::upper_bound(p.forced.begin(), p.forced.end(), std::make_pair(best_s, -1));
  p.forced.insert(it, {best_s, slot});
  return true;
}

void Discretizer::snap_leader_ends() {
  std::vector<std::pair<int, int>> ends;  // (slot, chain)
  for (std::size_t c = 0; c < chains_.size(); ++c)
    if (!chains_[c].loop) {
      ends.emplace_back(chains_[c].joints.front(), static_cast<int>(c));
      ends.emplace_back(chains_[c].joints.back(), static_cast<int>(c));
    }
  std::vector<char> joined(ends.size(), 0);
  for (std::size_t k = 0; k < ends.size(); ++k) joined[k] = snap(ends[k].first, ends[k].second, true);
  for (std::size_t k = 0; k < ends.size(); ++k)
    if (!joined[k]) snap(ends[k].first, ends[k].second, false);
}

void Discretizer::choose_laws() {
  const bool sources = !domain_.size_sources.empty();
  double max_rate = 0.0;
  for (const CurveSizeSource& s : domain_.size_sources) max_rate = std::max(max_rate, s.growth - 1.0);
  max_rate = std::min(max_rate, 4.0);  // steeper fields are near-steps; finer sampling would not help
  double samples = 0.0;
  for (PieceState& p : pieces_) {
    const CurvePiece& spec = *p.spec;
    const ChainState& chain = chains_[p.chain];
    SizeLaw& law = p.law;
    law.length = p.curve.length();
    const bool graded = spec.size_end > 0.0;
    if (spec.nodes > 0) {
      p.fixed = true;
      p.size_pointer = p.pointer + "/nodes";
      law.kind = graded ? SizeLaw::Kind::Graded : SizeLaw::Kind::Uniform;
      law.h0 = graded ? spec.size : law.length;
      law.h1 = graded ? spec.size_end : law.length;
      continue;
    }
    if (spec.size > 0.0) {
      p.size_pointer = p.pointer + (graded ? "/size/0" : "/size");
      law.kind = graded ? SizeLaw::Kind::Graded : SizeLaw::Kind::Uniform;
      law.h0 = spec.size;
      law.h1 = graded ? spec.size_end : spec.size;
      continue;
    }
    const double base = chain.size > 0.0 ? chain.size : default_size_;
    p.size_pointer = chain.size > 0.0 ? chain.pointer + "/size" : default_pointer_;
    const bool straight = spec.kind == PieceKind::Line || spec.kind == PieceKind::Polyline;
    if (!(base > 0.0) && !straight)
      fail(p.pointer, "this " + kind_name(spec.kind) +
                          " has no node control; give it \"nodes\" or \"size\", or give its " +
                          (chain.loop ? "loop" : "leader") + " or the whole domain a \"size\" (or use --size)");
    // Segment ends of a polyline (a line is one segment).
    std::vector<double> bounds{0.0};
    for (double s : p.curve.corner_positions()) bounds.push_back(s);
    bounds.push_back(law.length);
    if (!sources) {
      if (base > 0.0) {
        law.kind = SizeLaw::Kind::Uniform;
        law.h0 = law.h1 = base;
      } else {
        law.kind = SizeLaw::Kind::PerSegment;
        law.bounds = std::move(bounds);
      }
      continue;
    }
    // The size sources cap the default size: F by the trapezoidal rule, in
    // steps small enough that h cannot halve within one.
    const auto h_at = [&](double s) {
      double h = base;
      if (!(h > 0.0)) {
        const std::size_t j = std::clamp<std::size_t>(
            static_cast<std::size_t>(std::upper_bound(bounds.begin(), bounds.end(), s) - bounds.begin()), 1,
            bounds.size() - 1);
        h = bounds[j] - bounds[j - 1];
      }
      return std::min(h, source_size(domain_.size_sources, p.curve.at(s)));
    };
    law.kind = SizeLaw::Kind::Table;
    law.ts.push_back(0.0);
    law.tf.push_back(0.0);
    double s = 0.0, inv = 1.0 / h_at(0.0);
    while (s < law.length) {
      const double step = std::min(0.5 * (1.0 / inv) / (1.0 + 2.0 * max_rate), law.length / 8.0);
      const double next = std::min(law.length, s + step);
      const double inv_next = 1.0 / h_at(next);
      law.tf.push_back(law.tf.back() + 0.5 * (inv + inv_next) * (next - s));
      law.ts.push_back(next);
      s = next;
      inv = inv_next;
      if (++samples > kMaxSamples)
        fail("/size_sources",
             "the size sources ask for too many boundary nodes (over " + count_text(kMaxSamples) +
                 " size samples along the pieces); use larger source sizes or growth rates");
    }
  }
}

void Discretizer::estimate_and_count() {
  // Intervals and their wanted counts.
  double total = 0.0, loop_edges = 0.0, loop_length = 0.0, worst = 0.0;
  const PieceState* worst_piece = nullptr;
  std::vector<std::vector<double>> wanted(pieces_.size());
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    PieceState& p = pieces_[i];
    double sum = 0.0;
    for (std::size_t k = 0; k + 1 < p.forced.size(); ++k) {
      const double w = std::max(p.law.F(p.forced[k + 1].first) - p.law.F(p.forced[k].first), 1e-12);
      wanted[i].push_back(w);
      sum += w;
    }
    const double edges = p.fixed ? static_cast<double>(p.spec->nodes) : sum;
    if (!std::isfinite(edges) || edges > worst) {
      worst = std::isfinite(edges) ? edges : INFINITY;
      worst_piece = &p;
    }
    total += edges;
    if (chains_[p.chain].loop) {
      loop_edges += edges;
      loop_length += p.curve.length();
    }
  }
  if (!(total <= kMaxBoundaryNodes)) {
    const std::string& at = worst_piece->size_pointer;
    fail(at, "the sizes ask for about " + count_text(total) + " boundary nodes, more than the limit of " +
                 count_text(kMaxBoundaryNodes) + " (" + worst_piece->pointer + " alone wants " + count_text(worst) +
                 "); use a larger " + (at.empty() ? std::string("--size") : "size"));
  }
  check_quads(loop_edges, loop_length);

  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    PieceState& p = pieces_[i];
    const std::vector<double>& w = wanted[i];
    std::vector<int> counts(w.size(), 1);
    if (p.fixed) {
      const int n = p.spec->nodes;
      if (static_cast<std::size_t>(n) < w.size())
        fail(p.pointer + "/nodes", "nodes is " + std::to_string(n) + " but the piece has " + std::to_string(w.size()) +
                                       " parts that each need an edge (its polyline segments, cut where leaders "
                                       "join it); give at least " + std::to_string(w.size()));
      // Largest remainders of n * w / sum(w), every part at least one edge.
      const double sum = std::accumulate(w.begin(), w.end(), 0.0);
      std::vector<double> share(w.size());
      int given = 0;
      for (std::size_t k = 0; k < w.size(); ++k) {
        share[k] = n * w[k] / sum;
        counts[k] = std::max(1, static_cast<int>(std::floor(share[k])));
        given += counts[k];
      }
      std::vector<std::size_t> order(w.size());
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return share[a] - counts[a] > share[b] - counts[b];
      });
      for (std::size_t k = 0; given < n; k = (k + 1) % order.size(), ++given) ++counts[order[k]];
      for (std::size_t k = order.size(); given > n;) {
        k = k == 0 ? order.size() - 1 : k - 1;
        if (counts[order[k]] > 1) {
          --counts[order[k]];
          --given;
        }
      }
    }
    // A free arc gets an edge per quarter turn at least: a chord never stands
    // in for more (a half circle of one edge would lie on its own diameter).
    std::vector<int> least(w.size(), 1);
    if (!p.fixed && p.curve.radius() > 0.0)
      for (std::size_t k = 0; k < w.size(); ++k) {
        const double turn = (p.forced[k + 1].first - p.forced[k].first) / p.curve.radius();
        least[k] = std::max(1, static_cast<int>(std::ceil(turn / (0.5 * std::numbers::pi) - 1e-9)));
      }
    if (!p.fixed)
      for (std::size_t k = 0; k < w.size(); ++k) counts[k] = std::max(least[k], static_cast<int>(std::lround(w[k])));
    const double sum = std::accumulate(w.begin(), w.end(), 0.0);
    for (std::size_t k = 0; k < w.size(); ++k) {
      if (p.fixed && k > 0) units_.back().next = static_cast<int>(units_.size());
      p.units.push_back(static_cast<int>(units_.size()));
      Unit unit;
      unit.fixed = p.fixed;
      unit.wanted = p.fixed ? std::max(1e-12, p.spec->nodes * w[k] / sum) : w[k];
      unit.count = counts[k];
      unit.min_count = least[k];
      units_.push_back(unit);
    }
  }
}

/// Refuses sizes that would give more than 2^31 quads: the domain's area over
/// the square of the mean boundary spacing, plus what each size source adds.
/// Area inside the outer loop and outside the holes, from the curves' samples.
double Discretizer::domain_area() const {
  double area = 0.0;
  for (const ChainState& chain : chains_) {
    if (!chain.loop) continue;
    double twice = 0.0;
    Point first{}, prev{};
    bool started = false;
    for (int i : chain.pieces) {
      const PieceState& p = pieces_[i];
      const std::vector<Point>& s = p.curve.samples();
      for (std::size_t k = 0; k < s.size(); ++k) {
        const Point& q = p.reversed ? s[s.size() - 1 - k] : s[k];
        if (!started) {
          first = prev = q;
          started = true;
          continue;
        }
        twice += prev.x * q.y - prev.y * q.x;
        prev = q;
      }
    }
    twice += prev.x * first.y - prev.y * first.x;
    area += (chain.index == 0 ? 0.5 : -0.5) * std::fabs(twice);
  }
  return std::max(area, 0.0);
}

/// Sizes finer than the mesher resolves are refused before anything is sampled.
void Discretizer::check_fine_sizes() {
  const double boundary_floor = kMinBoundarySize * diag_, source_floor = kMinSourceSize * diag_;
  const auto check = [&](double h, const std::string& pointer, double floor, const char* what) {
    if (h > 0.0 && h < floor)
      fail(pointer, std::string(what) + " " + format_number(h) + " is below " + approx(floor) + " (" +
                        approx(floor / diag_) + " of the domain's extent " + approx(diag_) +
                        "), finer than the mesher resolves; use a larger size" + (pointer.empty() ? " (--size)" : ""));
  };
  for (const ChainState& chain : chains_) {
    check(chain.size, chain.pointer + "/size", boundary_floor, "the size");
    for (int i : chain.pieces) {
      const PieceState& p = pieces_[i];
      const bool graded = p.spec->size_end > 0.0;
      check(p.spec->size, p.pointer + (graded ? "/size/0" : "/size"), boundary_floor, "the size");
      check(p.spec->size_end, p.pointer + "/size/1", boundary_floor, "the size");
    }
  }
  check(default_size_, default_pointer_, boundary_floor, "the default size");
  for (std::size_t k = 0; k < domain_.size_sources.size(); ++k)
    check(domain_.size_sources[k].size, "/size_sources/" + std::to_string(k) + "/size", source_floor,
          "the size source's size");
}

void Discretizer::check_quads(double boundary_edges, double loop_length) {
  const double area = area_;
  double quads = loop_length > 0.0 ? area * (boundary_edges / loop_length) * (boundary_edges / loop_length) : 0.0;
  std::string blame = "the boundary sizes";
  std::string where = default_pointer_;
  double biggest = 0.0;
  for (std::size_t k = 0; k < domain_.size_sources.size(); ++k) {
    const CurveSizeSource& s = domain_.size_sources[k];
    const double rate = s.growth - 1.0, s0 = s.size, reach = diag_;
    const double disc = rate * reach > 1e-6 * s0
                            ? 2.0 * std::numbers::pi / (rate * rate) *
                                  (std::log1p(rate * reach / s0) + s0 / (s0 + rate * reach) - 1.0)
                            : std::numbers::pi * reach * reach / (s0 * s0);
    double away = 0.0;  // distance from the source to the domain's box
    for (const Point& q : s.points) {
      const double dx = std::max({lo_.x - q.x, 0.0, q.x - hi_.x}), dy = std::max({lo_.y - q.y, 0.0, q.y - hi_.y});
      away = std::max(away, std::hypot(dx, dy));
    }
    const double near = s0 + rate * away;
    const double add = std::min(disc, area / (near * near));
    quads += add;
    if (add > biggest) {
      biggest = add;
      blame = "size source /size_sources/" + std::to_string(k);
      where = "/size_sources/" + std::to_string(k) + "/size";
    }
  }
  if (!(quads <= kMaxQuads))
    fail(where, "the mesh would have about " + count_text(quads) + " quads, more than the limit of 2^31; " + blame +
                    " ask for edges too small for a domain of area " + format_number(area) +
                    ": use a larger size" + (where.empty() ? " (--size)" : ""));
}

std::vector<Point> Discretizer::piece_nodes(const PieceState& p, std::vector<int>* edge_units) {
  std::vector<Point> nodes;
  for (std::size_t k = 0; k + 1 < p.forced.size(); ++k) {
    const double sa = p.forced[k].first, sb = p.forced[k + 1].first;
    const int count = units_[p.units[k]].count;
    nodes.push_back(slots_.at(p.forced[k].second));
    const double fa = p.law.F(sa), fb = p.law.F(sb);
    for (int j = 1; j < count; ++j) {
      const double s = std::clamp(p.law.inverse(fa + (fb - fa) * j / count), sa, sb);
      nodes.push_back(p.curve.at(s));
    }
    if (edge_units) edge_units->insert(edge_units->end(), static_cast<std::size_t>(count), p.units[k]);
  }
  nodes.push_back(slots_.at(p.forced.back().second));
  return nodes;
}

/// Exact orientation of a simple closed chain: the turn at its lowest-leftmost node.
int orientation(const std::vector<Point>& nodes) {
  const std::size_t n = nodes.size();
  std::size_t i = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (nodes[k].x < nodes[i].x || (nodes[k].x == nodes[i].x && nodes[k].y < nodes[i].y)) i = k;
  return orient2d(nodes[(i + n - 1) % n], nodes[i], nodes[(i + 1) % n]);
}

std::vector<DiscreteChain> Discretizer::discretize_chains() {
  std::vector<DiscreteChain> out;
  out.reserve(chains_.size());
  for (const ChainState& chain : chains_) {
    DiscreteChain d;
    d.loop = chain.loop;
    d.index = chain.index;
    d.pointer = chain.pointer;
    for (std::size_t k = 0; k < chain.pieces.size(); ++k) {
      const PieceState& p = pieces_[chain.pieces[k]];
      std::vector<int> units;
      std::vector<Point> nodes = piece_nodes(p, &units);
      if (p.reversed) {
        std::reverse(nodes.begin(), nodes.end());
        std::reverse(units.begin(), units.end());
      }
      d.nodes.insert(d.nodes.end(), nodes.begin(), nodes.end() - 1);
      d.edge_unit.insert(d.edge_unit.end(), units.begin(), units.end());
      d.edge_piece.insert(d.edge_piece.end(), units.size(), static_cast<int>(k));
    }
    if (!chain.loop) {
      d.nodes.push_back(slots_.at(chain.joints.back()));
    } else if (d.nodes.size() >= 3) {
      // Outer boundary counter-clockwise, holes clockwise.
      const int turn = orientation(d.nodes);
      if ((chain.index == 0 && turn < 0) || (chain.index > 0 && turn > 0)) {
        std::reverse(d.nodes.begin() + 1, d.nodes.end());
        std::reverse(d.edge_unit.begin(), d.edge_unit.end());
        std::reverse(d.edge_piece.begin(), d.edge_piece.end());
      }
    }
    if (chain.loop && d.nodes.size() < 3)
      fail(chain.pointer, "the loop has only " + std::to_string(d.nodes.size()) +
                              " nodes; a loop needs at least 3: give its pieces more nodes or a smaller size");
    out.push_back(std::move(d));
  }
  return out;
}

Domain Discretizer::assemble(const std::vector<DiscreteChain>& chains) {
  Domain domain;
  std::map<std::string, int> tag_of;
  std::vector<int> piece_tag(pieces_.size());
  int holes = 0, leaders = 0;
  for (const ChainState& chain : chains_) {
    const std::string fallback = !chain.name.empty() ? chain.name
                                 : !chain.loop        ? "leader_" + std::to_string(++leaders)
                                 : chain.index == 0   ? std::string("outer")
                                                      : "hole_" + std::to_string(++holes);
    for (int i : chain.pieces) {
      const std::string& name = pieces_[i].spec->name.empty() ? fallback : pieces_[i].spec->name;
      const auto [it, inserted] = tag_of.try_emplace(name, static_cast<int>(tag_of.size()) + 1);
      if (inserted) domain.tag_names[it->second] = name;
      piece_tag[i] = it->second;
    }
  }
  for (std::size_t c = 0; c < chains.size(); ++c) {
    const DiscreteChain& d = chains[c];
    std::vector<int> tags(d.edge_piece.size());
    for (std::size_t k = 0; k < tags.size(); ++k) tags[k] = piece_tag[chains_[c].pieces[d.edge_piece[k]]];
    if (d.loop)
      domain.loops.push_back({d.nodes, std::move(tags)});
    else
      domain.leaders.push_back({d.nodes, std::move(tags)});
  }
  for (const CurveSizeSource& s : domain_.size_sources) {
    if (s.points.size() == 1) {
      domain.size_sources.push_back({s.points[0], s.size, s.growth});
      continue;
    }
    // A line source as points along it, at most kLineSourcePoints, spaced at
    // least its size apart (the field differs by at most (growth-1)*spacing/2).
    const double len = distance(s.points[0], s.points[1]);
    const int n = std::clamp(static_cast<int>(std::ceil(len / s.size)), 1, kLineSourcePoints - 1);
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      const Point p{s.points[0].x + (s.points[1].x - s.points[0].x) * t,
                    s.points[0].y + (s.points[1].y - s.points[0].y) * t};
      domain.size_sources.push_back({p, s.size, s.growth});
    }
  }
  return domain;
}

Domain Discretizer::run() {
  validate();
  build_chains();
  snap_leader_ends();
  area_ = domain_area();
  check_fine_sizes();
  check_quads(0.0, 0.0);  // the size sources alone, before any sampling
  choose_laws();
  estimate_and_count();
  std::vector<DiscreteChain> chains = discretize_chains();
  DiscreteGraph graph = build_discrete_graph(chains);
  check_discrete_geometry(chains, graph);
  std::vector<int> before(units_.size());
  for (std::size_t u = 0; u < units_.size(); ++u) before[u] = units_[u].count;
  make_faces_even(chains, graph, units_);
  bool changed = false;
  for (std::size_t u = 0; u < units_.size(); ++u) changed = changed || units_[u].count != before[u];
  if (changed) {
    // One more node on a few intervals: place again and check again.
    chains = discretize_chains();
    graph = build_discrete_graph(chains);
    check_discrete_geometry(chains, graph);
  }
  return assemble(chains);
}

}  // namespace
}  // namespace detail::json

Domain discretize(const CurveDomain& domain, const DiscretizeOptions& options) {
  return detail::json::Discretizer(domain, options).run();
}

}  // namespace quadsplit
