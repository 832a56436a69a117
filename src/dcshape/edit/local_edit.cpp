// Local shape editing.
//
// Index: DragSession (plan: moved points, smooth fixes; apply) · apply_drag · LocalEditor.
#include "dcshape/edit/local_edit.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace dcshape {

namespace {

// A handle this short has no direction to keep a neighbour smooth against (pixels).
constexpr double kDegenerateHandle = 1e-12;

bool joint_is_smooth(const Topology& topo, int path, int index) {
  // Joints are listed path by path, index ascending.
  const auto it = std::lower_bound(
      topo.joints.begin(), topo.joints.end(), std::pair{path, index},
      [](const Joint& j, std::pair<int, int> key) { return std::pair{j.path, j.index} < key; });
  return it != topo.joints.end() && it->path == path && it->index == index && it->smooth;
}

}  // namespace

Vec2& DragSession::at(Document& doc, PointRef r) const {
  return doc.paths[static_cast<std::size_t>(r.path)].points[static_cast<std::size_t>(r.index)];
}

DragSession::DragSession(const Document& doc, const Picker& picker, const Pick& pick, Vec2 click,
                         const DragOptions& options)
    : pick_(pick), click_(click) {
  if (!pick.found()) return;
  assert(pick.path >= 0 && static_cast<std::size_t>(pick.path) < doc.paths.size());
  [[maybe_unused]] const Path& path = doc.paths[static_cast<std::size_t>(pick.path)];
  [[maybe_unused]] const int m = path.segment_count();
  auto point_of = [&](PointRef r) {
    return doc.paths[static_cast<std::size_t>(r.path)].points[static_cast<std::size_t>(r.index)];
  };

  std::vector<PointRef> handles;  // moved c2/c3 whose smooth neighbours must follow
  if (pick.is_endpoint()) {
    std::vector<PointRef> moved;
    auto add_end = [&](int p, bool at_end) {
      const int mp = doc.paths[static_cast<std::size_t>(p)].segment_count();
      moved.push_back({p, at_end ? 3 * mp : 0});
      if (options.keep_angles) moved.push_back({p, at_end ? 3 * mp - 1 : 1});
    };
    if (pick.kind == PickKind::kJoint) {
      moved.push_back({pick.path, pick.point});
      if (options.keep_angles) {
        moved.push_back({pick.path, pick.point - 1});
        moved.push_back({pick.path, pick.point + 1});
      }
    } else if (pick.kind == PickKind::kJunction) {
      assert(pick.junction >= 0 &&
             static_cast<std::size_t>(pick.junction) < picker.topology().junctions.size());
      for (const PathEnd& e : picker.topology().junctions[static_cast<std::size_t>(pick.junction)].ends)
        add_end(e.path, e.at_end);
    } else {
      add_end(pick.path, pick.point != 0);
    }
    std::sort(moved.begin(), moved.end());
    moved.erase(std::unique(moved.begin(), moved.end()), moved.end());
    for (PointRef r : moved) moves_.push_back({r, 1.0});
  } else if (pick.kind == PickKind::kSimulationPoint) {
    const PointRef r{pick.path, pick.point};
    moves_.push_back({r, 1.0});
    handles.push_back(r);
  } else {
    assert(pick.kind == PickKind::kCurvePoint && pick.segment >= 0 && pick.segment < m);
    const double t = std::clamp(pick.t, kFollowMinT, 1.0 - kFollowMinT);
    const double u = 1.0 - t;
    const double b1 = 3.0 * t * u * u, b2 = 3.0 * t * t * u;
    const double den = b1 * b1 + b2 * b2;
    const PointRef c2{pick.path, 3 * pick.segment + 1}, c3{pick.path, 3 * pick.segment + 2};
    moves_.push_back({c2, b1 / den});
    moves_.push_back({c3, b2 / den});
    handles = {c2, c3};
  }

  if (options.keep_smooth)
    for (PointRef h : handles) plan_smooth(doc, picker, h);
  // A neighbour that the drag moves itself (a one-segment closed path) is not also turned.
  std::erase_if(fixes_, [&](const SmoothFix& f) {
    return std::any_of(moves_.begin(), moves_.end(),
                       [&](const Move& mv) { return mv.point == f.partner; });
  });
  for (SmoothFix& f : fixes_) f.length = distance(point_of(f.partner), point_of(f.partner_pivot));

  for (const Move& mv : moves_) paths_.push_back(mv.point.path);
  for (const SmoothFix& f : fixes_) paths_.push_back(f.partner.path);
  std::sort(paths_.begin(), paths_.end());
  paths_.erase(std::unique(paths_.begin(), paths_.end()), paths_.end());
  for (int p : paths_) start_paths_.push_back(doc.paths[static_cast<std::size_t>(p)]);
}

void DragSession::plan_smooth(const Document& doc, const Picker& picker, PointRef handle) {
  const Path& path = doc.paths[static_cast<std::size_t>(handle.path)];
  const int m = path.segment_count();
  // c2 = 3s+1 hangs off the point 3s, c3 = 3s+2 off 3s+3.
  const int k = handle.index % 3 == 1 ? handle.index / 3 : handle.index / 3 + 1;
  const PointRef pivot{handle.path, 3 * k};
  if (k > 0 && k < m) {
    if (!joint_is_smooth(picker.topology(), handle.path, k)) return;
    const PointRef partner{handle.path, handle.index == 3 * k + 1 ? 3 * k - 1 : 3 * k + 1};
    fixes_.push_back({handle, pivot, partner, pivot, 0.0});
    return;
  }
  const PathEnd me{handle.path, k == m};
  const int j = picker.end_junctions()[2 * static_cast<std::size_t>(handle.path) + (k == m ? 1 : 0)];
  if (j < 0) return;
  const Junction& junction = picker.topology().junctions[static_cast<std::size_t>(j)];
  const auto me_it = std::find(junction.ends.begin(), junction.ends.end(), me);
  assert(me_it != junction.ends.end());
  const int mi = static_cast<int>(me_it - junction.ends.begin());
  for (const auto& [a, b] : junction.smooth_pairs) {
    if (a != mi && b != mi) continue;
    const PathEnd other = junction.ends[static_cast<std::size_t>(a == mi ? b : a)];
    const int mo = doc.paths[static_cast<std::size_t>(other.path)].segment_count();
    const PointRef other_pivot{other.path, other.at_end ? 3 * mo : 0};
    const PointRef partner{other.path, other.at_end ? 3 * mo - 1 : 1};
    fixes_.push_back({handle, pivot, partner, other_pivot, 0.0});
  }
}

void DragSession::apply(Document& doc, Vec2 delta) const {
  cancel(doc);
  for (const Move& mv : moves_) {
    const Path& start = start_paths_[static_cast<std::size_t>(
        std::lower_bound(paths_.begin(), paths_.end(), mv.point.path) - paths_.begin())];
    const Vec2 p0 = start.points[static_cast<std::size_t>(mv.point.index)];
    at(doc, mv.point) = mv.weight == 1.0 ? p0 + delta : p0 + delta * mv.weight;
  }
  for (const SmoothFix& f : fixes_) {
    const Path& start = start_paths_[static_cast<std::size_t>(
        std::lower_bound(paths_.begin(), paths_.end(), f.handle.path) - paths_.begin())];
    const Vec2 h = at(doc, f.handle);
    // Untouched while the handle has not moved: a click without a move changes nothing.
    if (h == start.points[static_cast<std::size_t>(f.handle.index)]) continue;
    const Vec2 v = h - at(doc, f.pivot);
    const double len = norm(v);
    if (len <= kDegenerateHandle) continue;
    at(doc, f.partner) = at(doc, f.partner_pivot) - v * (f.length / len);
  }
}

void DragSession::move(Document& doc, Vec2 cursor) const { apply(doc, cursor - click_); }

void DragSession::cancel(Document& doc) const {
  for (std::size_t i = 0; i < paths_.size(); ++i)
    doc.paths[static_cast<std::size_t>(paths_[i])].points = start_paths_[i].points;
}

EditStep DragSession::step(const Document& doc, std::string label) const {
  EditStep s;
  s.label = std::move(label);
  for (std::size_t i = 0; i < paths_.size(); ++i) {
    const Path& now = doc.paths[static_cast<std::size_t>(paths_[i])];
    if (!(now == start_paths_[i])) s.changes.push_back({paths_[i], start_paths_[i], now});
  }
  return s;
}

void apply_drag(Document& doc, const Picker& picker, const Pick& pick, Vec2 delta,
                const DragOptions& options) {
  DragSession(doc, picker, pick, Vec2{}, options).apply(doc, delta);
}

// ---------------------------------------------------------------------------------------------
// LocalEditor

LocalEditor::LocalEditor(Document& doc, History& history, const Options& options)
    : doc_(doc), history_(history), options_(options) {
  picker_.rebuild(doc_, options_.junctions);
}

void LocalEditor::set_options(const Options& options) {
  const bool reindex = options.junctions.distance_tolerance != options_.junctions.distance_tolerance ||
                       options.junctions.angle_tolerance_deg != options_.junctions.angle_tolerance_deg;
  options_ = options;
  if (reindex) document_changed();
}

Pick LocalEditor::begin_drag(Vec2 q) {
  if (dragging()) end_drag();
  const Pick p = pick(q);
  drag_ = DragSession(doc_, picker_, p, q, options_.drag);
  return p;
}

void LocalEditor::move_drag(Vec2 cursor) {
  if (dragging()) drag_.move(doc_, cursor);
}

bool LocalEditor::end_drag() {
  if (!dragging()) return false;
  const bool pushed = history_.push(drag_.step(doc_));
  drag_ = DragSession();
  if (pushed) document_changed();
  return pushed;
}

void LocalEditor::cancel_drag() {
  if (!dragging()) return;
  drag_.cancel(doc_);
  drag_ = DragSession();
}

bool LocalEditor::undo() {
  end_drag();
  const bool done = history_.undo(doc_);
  if (done) document_changed();
  return done;
}

bool LocalEditor::redo() {
  end_drag();
  const bool done = history_.redo(doc_);
  if (done) document_changed();
  return done;
}

}  // namespace dcshape
