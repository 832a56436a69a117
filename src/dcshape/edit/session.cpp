#include "dcshape/edit/session.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <cmath>
#include <limits>

#include "dcshape/mesh/domain.h"
#include "dcshape/model/groups.h"
#include "dcshape/model/rig_presets.h"

namespace dcshape {

namespace {

bool same(const PointHandle& a, const PointHandle& b) {
  return a.rest == b.rest && a.translate == b.translate && a.rotate_deg == b.rotate_deg && a.scale == b.scale &&
         a.pin == b.pin;
}

bool same(const std::vector<PointHandle>& a, const std::vector<PointHandle>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same(a[i], b[i])) return false;
  return true;
}

bool same(const Cage& a, const Cage& b) { return a.rest == b.rest && a.target == b.target; }

// The same canvas and control points (what a binding depends on; groups and colours aside).
bool same_geometry(const Document& a, const Document& b) {
  if (a.width != b.width || a.height != b.height || a.paths.size() != b.paths.size()) return false;
  for (std::size_t p = 0; p < a.paths.size(); ++p)
    if (a.paths[p].points != b.paths[p].points) return false;
  return true;
}

// The index i < n whose position_of(i) is nearest p within radius (canvas pixels), or −1.
template <class PositionOf>
int nearest_within(int n, PositionOf&& position_of, Vec2 p, double radius) {
  int best = -1;
  double best_d = radius;
  for (int i = 0; i < n; ++i) {
    const double d = distance(position_of(i), p);
    if (d <= best_d) {
      best = i;
      best_d = d;
    }
  }
  return best;
}

Rig rig_of(const std::vector<PointHandle>& handles, const Cage& cage, const Selection& region) {
  Rig r;
  r.handles = handles;
  r.cage = cage;
  r.region = region;
  return r;
}

// Handle h resting at `at` with an identity transform (a pin stays a pin).
PointHandle at_rest(const PointHandle& h, Vec2 at) {
  PointHandle r{at, {}, 0.0, 1.0};
  r.pin = h.pin;
  return r;
}

}  // namespace

// What the worker thread and the session share. The worker writes `result`/`error`/`seconds`
// and then sets `done`; the session reads them only after seeing `done`.
struct EditorSession::Job {
  std::mutex mutex;
  BindStage stage{"meshing", 0, 0};
  std::atomic<bool> cancel{false};
  std::atomic<bool> done{false};
  Document doc;
  std::vector<PointHandle> rests;  // the handles bound, at rest with identity transforms
  Cage cage;                       // the cage bound, target == rest
  Selection region;                // the paths bound (empty: all)
  std::shared_ptr<const Binding> previous;  // the last binding, the weights' start
  std::shared_ptr<const Deformer> result;
  std::string error;
  double seconds = 0;
};

EditorSession::EditorSession(Document doc, const SessionOptions& options)
    : options_(options), doc_(std::move(doc)) {
  local_ = std::make_unique<LocalEditor>(doc_, local_history_, options_.local);
}

EditorSession::~EditorSession() { cancel_bind(); }

namespace {

// The handles at rest where they are now, identity transforms: what a bind binds.
std::vector<PointHandle> rebased(const std::vector<PointHandle>& handles) {
  std::vector<PointHandle> r;
  r.reserve(handles.size());
  for (const PointHandle& h : handles) r.push_back(at_rest(h, h.rest + h.translate));
  return r;
}

}  // namespace

Vec2 EditorSession::handle_position(int i) const {
  const PointHandle& h = handles_[std::size_t(i)];
  return h.rest + h.translate;
}

int EditorSession::handle_at(Vec2 p, double radius) const {
  return nearest_within(int(handles_.size()), [&](int i) { return handle_position(i); }, p, radius);
}

Vec2 EditorSession::cage_vertex(int v) const { return cage_.target[std::size_t(v)]; }

int EditorSession::cage_vertex_at(Vec2 p, double radius) const {
  return nearest_within(int(cage_.target.size()), [&](int v) { return cage_vertex(v); }, p, radius);
}

void EditorSession::push(SessionStep step) {
  if (posed_) {
    // The pose set_time made is folded in: the step starts where the last one ended.
    step.paths = make_step(posed_->doc, doc_, step.label);
    step.handles_before = std::move(posed_->handles);
    step.cage_before = std::move(posed_->cage);
    posed_.reset();
  }
  if (!step.timeline_before && !step.timeline_after) step.timeline_before = step.timeline_after = timeline_;
  if (step.paths.empty() && !step.whole_before && same(step.handles_before, step.handles_after) &&
      same(step.cage_before, step.cage_after) && step.region_before == step.region_after &&
      step.timeline_before == step.timeline_after)
    return;
  step.id = next_step_id_++;
  undo_.push_back(std::move(step));
  redo_.clear();
  ++generation_;
}

SessionStep EditorSession::begin_step(const char* label) const {
  SessionStep s;
  s.label = label;
  s.handles_before = handles_;
  s.cage_before = cage_;
  s.region_before = s.region_after = region_;
  return s;
}

void EditorSession::commit_step(SessionStep s) {
  s.handles_after = handles_;
  s.cage_after = cage_;
  s.region_after = region_;
  push(std::move(s));
  stale_ = true;
  bind_error_.clear();
  restart_if_running();
}

int EditorSession::add_handle(Vec2 p) {
  cancel_handle_drag();
  SessionStep s = begin_step("add handle");
  handles_.push_back(PointHandle{p, {}, 0.0, 1.0});
  commit_step(std::move(s));
  return int(handles_.size()) - 1;
}

int EditorSession::add_pin(Vec2 p) {
  cancel_handle_drag();
  SessionStep s = begin_step("add pin");
  PointHandle h{p, {}, 0.0, 1.0};
  h.pin = true;
  handles_.push_back(h);
  commit_step(std::move(s));
  return int(handles_.size()) - 1;
}

void EditorSession::set_selection(Selection selection) {
  std::sort(selection.begin(), selection.end());
  selection.erase(std::unique(selection.begin(), selection.end()), selection.end());
  const int n = int(doc_.paths.size());
  selection.erase(std::remove_if(selection.begin(), selection.end(), [n](int p) { return p < 0 || p >= n; }),
                  selection.end());
  selection_ = std::move(selection);
}

Status EditorSession::set_region(Selection region) {
  std::sort(region.begin(), region.end());
  region.erase(std::unique(region.begin(), region.end()), region.end());
  if (Status ok = check_region(region, doc_, "bind selection"); !ok && !region.empty()) {
    // Paths without segments (nothing to deform) are left out; an index out of range is an error.
    if (region.back() >= int(doc_.paths.size()) || region.front() < 0) return ok;
    region.erase(std::remove_if(region.begin(), region.end(),
                                [this](int p) { return doc_.paths[std::size_t(p)].segment_count() == 0; }),
                 region.end());
  }
  if (region == region_) return {};
  cancel_handle_drag();
  SessionStep s = begin_step(region.empty() ? "bind every path" : "bind selection");
  region_ = std::move(region);
  live_ = deformer_is_live();  // the last binding was made for another region: it waits for the next
  commit_step(std::move(s));
  return {};
}

void EditorSession::remove_handle(int i) {
  if (i < 0 || i >= int(handles_.size())) return;
  cancel_handle_drag();
  // The live deformer cannot do without a handle it knows (a handle added since it can go).
  if (i < bound_handles()) live_ = false;
  SessionStep s = begin_step("remove handle");
  handles_.erase(handles_.begin() + i);
  commit_step(std::move(s));
}

Status EditorSession::set_cage(const std::vector<Vec2>& polygon) {
  if (Status ok = check_cage(polygon, "cage"); !ok) return ok;
  cancel_handle_drag();
  live_ = false;
  SessionStep s = begin_step(has_cage() ? "replace cage" : "add cage");
  cage_.rest = polygon;
  cage_.target = polygon;
  commit_step(std::move(s));
  return {};
}

Status EditorSession::set_default_cage(int n, double margin) {
  if (doc_.paths.empty()) return Error{"cage: the document has no paths to put a cage around"};
  return set_cage(ellipse_cage(doc_, n, margin).cage.rest);
}

void EditorSession::remove_cage() {
  if (!has_cage()) return;
  cancel_handle_drag();
  live_ = false;
  SessionStep s = begin_step("remove cage");
  cage_ = {};
  commit_step(std::move(s));
}

namespace {

// A replacement keeps the canvas and the paths' count (the history's steps are per path).
Status same_layout(const Document& now, const Document& next) {
  if (next.width != now.width || next.height != now.height || next.paths.size() != now.paths.size())
    return Error{"the document has another canvas size or number of paths"};
  return {};
}

}  // namespace

Status EditorSession::replace_document(const Document& doc, const std::string& label) {
  if (Status ok = same_layout(doc_, doc); !ok) return ok;
  cancel_handle_drag();
  if (local_->dragging()) local_->cancel_drag();
  live_ = false;
  SessionStep s = begin_step(label.c_str());
  s.paths = make_step(doc_, doc, label);
  doc_ = doc;
  local_->document_changed();
  commit_step(std::move(s));
  return {};
}

namespace {

// The polygon a rig's cage stands at now (target, else rest), checked as set_cage checks.
Result<std::vector<Vec2>> cage_polygon_of(const Rig& rig) {
  if (!rig.has_cage()) return std::vector<Vec2>{};
  const std::vector<Vec2>& polygon = rig.cage.target.empty() ? rig.cage.rest : rig.cage.target;
  if (Status ok = check_cage(polygon, rig.cage.target.empty() ? "rig: cage.rest" : "rig: cage.target"); !ok)
    return ok.error();
  return polygon;
}

}  // namespace

Status EditorSession::set_rig(const Rig& rig) {
  Result<std::vector<Vec2>> polygon = cage_polygon_of(rig);
  if (!polygon) return polygon.error();
  if (Status ok = check_region(rig.region, doc_, "rig"); !ok) return ok;
  cancel_handle_drag();
  live_ = false;
  SessionStep s = begin_step("load rig");
  handles_ = rebased(rig.handles);
  cage_.rest = cage_.target = *polygon;
  region_ = rig.region;
  commit_step(std::move(s));
  return {};
}

Status EditorSession::replace_all(const Document& doc, const Rig& rig, const std::string& label) {
  if (Status ok = same_layout(doc_, doc); !ok) return ok;
  Result<std::vector<Vec2>> polygon = cage_polygon_of(rig);
  if (!polygon) return polygon.error();
  if (Status ok = check_region(rig.region, doc, "rig"); !ok) return ok;
  cancel_handle_drag();
  if (local_->dragging()) local_->cancel_drag();
  live_ = false;
  SessionStep s = begin_step(label.c_str());
  s.paths = make_step(doc_, doc, label);
  doc_ = doc;
  local_->document_changed();
  handles_ = rebased(rig.handles);
  cage_.rest = cage_.target = *polygon;
  region_ = rig.region;
  commit_step(std::move(s));
  return {};
}

std::uint64_t EditorSession::replace_whole_document(Document doc, const std::string& label) {
  commit_pose();
  cancel_handle_drag();
  if (local_->dragging()) local_->cancel_drag();
  SessionStep s = begin_step(label.c_str());
  s.whole_before = std::make_shared<const Document>(std::move(doc_));
  s.whole_after = std::make_shared<const Document>(std::move(doc));
  s.timeline_before = timeline_;
  s.timeline_after = nullptr;
  doc_ = *s.whole_after;
  handles_.clear();
  cage_ = Cage{};
  region_.clear();
  selection_.clear();
  timeline_.reset();
  live_ = false;
  local_->document_changed();
  commit_step(std::move(s));
  return top_step();
}

bool EditorSession::step_applied(std::uint64_t id) const {
  // Ids increase along the undo stack.
  auto it = std::lower_bound(undo_.begin(), undo_.end(), id, [](const SessionStep& s, std::uint64_t v) { return s.id < v; });
  return id != 0 && it != undo_.end() && it->id == id;
}

BindState EditorSession::bind_state() const {
  if (handles_.empty() && !has_cage()) return BindState::kNoHandles;
  if (job_ && !job_->done.load()) return BindState::kRunning;
  if (!stale_ && live_) return BindState::kReady;
  return bind_error_.empty() ? BindState::kStale : BindState::kFailed;
}

BindStage EditorSession::bind_progress() const {
  if (!job_) return {};
  std::lock_guard<std::mutex> lock(job_->mutex);
  return job_->stage;
}

int EditorSession::pending_handles() const {
  if (!job_ || job_->done.load()) return 0;
  return int(job_->rests.size() + job_->cage.rest.size());
}

int EditorSession::bound_handles() const {
  if (!live_ || !deformer_) return 0;
  return deformer_->handle_count() - int(cage_.rest.size());
}

std::vector<Affine2> EditorSession::live_transforms() const {
  std::vector<Affine2> t = handle_transforms(rig());
  if (live_ && deformer_) t.resize(std::size_t(deformer_->handle_count()));
  return t;
}

bool EditorSession::can_drag_handle(int i) const {
  return i >= 0 && i < bound_handles() && !handles_[std::size_t(i)].pin;
}

bool EditorSession::can_drag_cage() const { return live_ && deformer_ && has_cage(); }

void EditorSession::rebase() {
  for (PointHandle& h : handles_) h = at_rest(h, h.rest + h.translate);
  cage_.rest = cage_.target;
}

void EditorSession::retire_job() {
  if (!job_) return;
  job_->cancel.store(true);
  retired_.emplace_back(std::move(job_), std::move(worker_));
  job_.reset();
}

void EditorSession::reap_retired(bool wait) {
  for (auto it = retired_.begin(); it != retired_.end();) {
    if (wait || it->first->done.load()) {
      if (it->second.joinable()) it->second.join();
      it = retired_.erase(it);
    } else {
      ++it;
    }
  }
}

void EditorSession::restart_if_running() {
  if (job_ && !job_->done.load()) start_bind();
}

void EditorSession::start_bind() {
  if (dragging_handle() || dragging_local()) return;
  // A bind rests the handles where they are when it lands: a pose of set_time becomes a step
  // first, so that undo goes back through it.
  commit_pose();
  retire_job();
  reap_retired(false);
  if (handles_.empty() && !has_cage()) return;
  bind_error_.clear();
  auto job = std::make_shared<Job>();
  job->doc = doc_;
  // The binding is made on the shape as it is now, the handles resting where they are; the
  // session's handles are rebased when its result lands (poll), so that until then the live
  // deformer keeps their transforms.
  job->rests = rebased(handles_);
  job->cage = Cage{cage_.target, cage_.target};
  job->region = region_;
  if (deformer_) job->previous = deformer_->shared_binding();
  job_ = job;
  const SessionOptions options = options_;
  worker_ = std::thread([job, options] {
    if (options.on_bind_start) options.on_bind_start(int(job->rests.size() + job->cage.rest.size()));
    const auto t0 = std::chrono::steady_clock::now();
    BindProgress progress = [&job](const BindStage& s) {
      {
        std::lock_guard<std::mutex> lock(job->mutex);
        job->stage = s;
      }
      return !job->cancel.load();
    };
    Result<Binding> b = dcshape::bind(job->doc, rig_of(job->rests, job->cage, job->region), options.bind, nullptr, progress,
                                      "rig", job->previous.get());
    job->previous.reset();
    if (!b) {
      job->error = b.error().message;
    } else if (job->cancel.load()) {
      job->error = "cancelled";
    } else {
      Result<Deformer> d = Deformer::build(job->doc, std::make_shared<const Binding>(std::move(*b)), options.deform);
      if (!d)
        job->error = d.error().message;
      else
        job->result = std::make_shared<const Deformer>(std::move(*d));
    }
    job->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    job->done.store(true);
  });
}

void EditorSession::cancel_bind() {
  retire_job();
  reap_retired(true);
}

bool EditorSession::poll() {
  reap_retired(false);
  // A result landing mid-drag waits for the drag's end (it rebases the handles).
  if (!job_ || !job_->done.load() || dragging_handle() || dragging_local()) return false;
  if (worker_.joinable()) worker_.join();
  std::shared_ptr<Job> job = std::move(job_);
  job_.reset();
  bind_seconds_ = job->seconds;
  // Edits made while the bind ran make its result stale: keep it only if the rig and the
  // geometry are as they were (a group named meanwhile does not matter).
  const bool current = same(job->rests, rebased(handles_)) && job->cage.rest == cage_.target &&
                       job->region == region_ && same_geometry(job->doc, doc_);
  if (!job->error.empty()) {
    if (job->error != "cancelled") bind_error_ = job->error;
    stale_ = true;
  } else if (current) {
    deformer_ = job->result;
    rebase();
    live_ = true;
    stale_ = false;
    bind_error_.clear();
  } else {
    stale_ = true;
  }
  return true;
}

void EditorSession::wait_for_bind() {
  if (worker_.joinable()) worker_.join();
  poll();
}

bool EditorSession::start_rig_drag(int index, int count) {
  if (!live_ || !deformer_ || index < 0 || index >= count || dragging_local() || dragging_handle()) return false;
  drag_start_doc_ = doc_;
  drag_start_handles_ = handles_;
  drag_start_cage_ = cage_;
  return true;
}

bool EditorSession::begin_handle_drag(int i) {
  if (i >= 0 && i < int(handles_.size()) && handles_[std::size_t(i)].pin) return false;  // a pin never moves
  if (!start_rig_drag(i, bound_handles())) return false;
  drag_handle_ = i;
  return true;
}

bool EditorSession::begin_cage_drag(int v) {
  if (!start_rig_drag(v, int(cage_.target.size()))) return false;
  drag_cage_ = v;
  return true;
}

void EditorSession::move_handle_drag(Vec2 position) {
  if (drag_cage_ >= 0) {
    move_handle_drag(position, 0.0, 1.0);
    return;
  }
  if (drag_handle_ < 0) return;
  const PointHandle& h = handles_[std::size_t(drag_handle_)];
  move_handle_drag(position, h.rotate_deg, h.scale);
}

void EditorSession::update_document() {
  const auto t0 = std::chrono::steady_clock::now();
  thread_local std::vector<Vec2> points;
  if (!deformer_->update(live_transforms(), points)) return;
  for (Vec2 p : points)
    if (!is_finite(p)) return;
  deformer_->apply(points, doc_);
  update_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void EditorSession::move_handle_drag(Vec2 position, double rotate_deg, double scale) {
  if (!dragging_handle() || !std::isfinite(position.x) || !std::isfinite(position.y) || !std::isfinite(rotate_deg) ||
      !std::isfinite(scale))
    return;
  if (drag_cage_ >= 0) {
    cage_.target[std::size_t(drag_cage_)] = position;
  } else {
    PointHandle& h = handles_[std::size_t(drag_handle_)];
    h.translate = position - h.rest;
    h.rotate_deg = rotate_deg;
    h.scale = scale;
  }
  update_document();
}

bool EditorSession::end_handle_drag() {
  if (!dragging_handle()) return false;
  SessionStep s;
  s.label = drag_cage_ >= 0 ? "move cage vertex" : "move handle";
  s.paths = make_step(drag_start_doc_, doc_, s.label);
  s.handles_before = std::move(drag_start_handles_);
  s.handles_after = handles_;
  s.cage_before = std::move(drag_start_cage_);
  s.cage_after = cage_;
  drag_handle_ = drag_cage_ = -1;
  const bool changed =
      !s.paths.empty() || !same(s.handles_before, s.handles_after) || !same(s.cage_before, s.cage_after);
  if (!changed) return false;  // a click: no step (a pose of set_time stays as it is)
  push(std::move(s));
  local_->document_changed();
  if (changed) restart_if_running();
  return changed;
}

void EditorSession::cancel_handle_drag() {
  if (!dragging_handle()) return;
  doc_ = drag_start_doc_;
  handles_ = drag_start_handles_;
  cage_ = drag_start_cage_;
  drag_handle_ = drag_cage_ = -1;
}

Pick EditorSession::begin_local_drag(Vec2 q) {
  if (dragging_handle() || local_->dragging()) return {};
  drag_start_doc_ = doc_;
  return local_->begin_drag(q);
}

void EditorSession::move_local_drag(Vec2 cursor) { local_->move_drag(cursor); }

bool EditorSession::end_local_drag() {
  if (!local_->dragging()) return false;
  local_->end_drag();
  local_history_.clear();
  SessionStep s;
  s.label = "drag curve";
  s.paths = make_step(drag_start_doc_, doc_, s.label);
  s.handles_before = s.handles_after = handles_;
  s.cage_before = s.cage_after = cage_;
  if (s.paths.empty()) return false;
  push(std::move(s));
  stale_ = true;  // the shape changed in a way the binding did not make
  live_ = false;
  restart_if_running();
  return true;
}

void EditorSession::cancel_local_drag() { local_->cancel_drag(); }

void EditorSession::set_pick_radii(double radius, double end_radius) {
  LocalEditor::Options o = local_->options();
  if (!(radius > 0) || !(end_radius >= 0) || (o.pick.radius == radius && o.pick.end_radius == end_radius)) return;
  o.pick.radius = radius;
  o.pick.end_radius = std::min(end_radius, radius);
  local_->set_options(o);
  options_.local = o;
}

void EditorSession::set_local_mode(EditMode mode) {
  if (local_->dragging()) local_->cancel_drag();
  LocalEditor::Options o = local_->options();
  o.pick.mode = mode;
  local_->set_options(o);
  options_.local = o;
}

bool EditorSession::deformer_is_live() const {
  if (!deformer_) return false;
  const std::size_t nc = cage_.rest.size();
  const BindMesh& mesh = deformer_->binding().mesh;
  const std::size_t bound_nc = mesh.domain.is_cage ? mesh.domain.boundary.size() : 0;
  const std::size_t k = std::size_t(deformer_->handle_count());
  if (bound_nc != nc || k < nc || k - nc > handles_.size()) return false;
  // The cage and the first handles rest where the binding put them (its handle vertices, cage
  // first); handles added since are at rest; and the transforms deform the binding's document
  // into this one.
  for (std::size_t i = 0; i < k; ++i) {
    const int v = mesh.handle_vertex[i];
    const Vec2 rest = i < nc ? cage_.rest[i] : handles_[i - nc].rest;
    if (!(rest == Vec2{mesh.V(v, 0), mesh.V(v, 1)})) return false;
  }
  for (std::size_t i = k - nc; i < handles_.size(); ++i)
    if (!same(handles_[i], at_rest(handles_[i], handles_[i].rest))) return false;
  if (deformer_->binding().region != region_) return false;
  std::vector<Affine2> t = handle_transforms(rig());
  t.resize(k);
  std::vector<Vec2> points;
  if (!deformer_->update(t, points)) return false;
  Document d = deformer_->rest();
  deformer_->apply(points, d);
  return same_geometry(d, doc_);  // a group changed since the bind does not matter to it
}

Status EditorSession::set_group(const Selection& paths, const std::string& name, bool add) {
  cancel_handle_drag();
  if (local_->dragging()) local_->cancel_drag();
  Document after = doc_;
  if (add) {
    if (Status ok = add_to_group(after, paths, name); !ok) return ok;
  } else {
    remove_from_group(after, paths, name);
  }
  SessionStep s = begin_step(add ? "add to group" : "remove from group");
  s.paths = make_step(doc_, after, s.label);
  s.handles_after = handles_;
  s.cage_after = cage_;
  doc_ = std::move(after);
  local_->document_changed();
  push(std::move(s));  // the geometry is the same: the binding stays as it is
  return {};
}

void EditorSession::apply_step(const SessionStep& s, bool forward) {
  if (s.whole_before) {
    doc_ = forward ? *s.whole_after : *s.whole_before;
    if (!forward || s.whole_before->paths.size() != s.whole_after->paths.size()) selection_.clear();
  }
  for (const PathChange& c : s.paths.changes) doc_.paths[std::size_t(c.path)] = forward ? c.after : c.before;
  if (!same(s.handles_before, s.handles_after)) handles_ = forward ? s.handles_after : s.handles_before;
  if (!same(s.cage_before, s.cage_after)) cage_ = forward ? s.cage_after : s.cage_before;
  if (s.region_before != s.region_after) region_ = forward ? s.region_after : s.region_before;
  if (s.timeline_before != s.timeline_after) timeline_ = forward ? s.timeline_after : s.timeline_before;
  live_ = deformer_is_live();
  stale_ = !(live_ && std::size_t(deformer_->handle_count()) == cage_.rest.size() + handles_.size());
  local_->document_changed();
  restart_if_running();
}

bool EditorSession::undo() {
  cancel_handle_drag();
  if (local_->dragging()) local_->cancel_drag();
  drop_pose();
  if (undo_.empty()) return false;
  SessionStep s = std::move(undo_.back());
  undo_.pop_back();
  apply_step(s, false);
  redo_.push_back(std::move(s));
  ++generation_;
  return true;
}

bool EditorSession::redo() {
  cancel_handle_drag();
  if (local_->dragging()) local_->cancel_drag();
  drop_pose();
  if (redo_.empty()) return false;
  SessionStep s = std::move(redo_.back());
  redo_.pop_back();
  apply_step(s, true);
  undo_.push_back(std::move(s));
  ++generation_;
  return true;
}

Rig EditorSession::rig() const { return rig_of(handles_, cage_, region_); }

// --- Authoring.

Status EditorSession::author(const std::function<Status(Document&)>& op, const std::string& label,
                             const std::string& merge_key) {
  // A pose of set_time becomes a step of its own first: the edit starts from a state a step holds.
  commit_pose();
  Document next = doc_;
  if (Status ok = op(next); !ok) return ok;
  if (next == doc_) return {};
  const bool merge = !merge_key.empty() && !undo_.empty() && undo_.back().merge_key == merge_key && redo_.empty();
  const bool shrunk = next.paths.size() < doc_.paths.size();
  // The binding still fits when only colours, blur or groups changed: same points, same junctions.
  const bool same_shape = same_geometry(doc_, next) && doc_.junctions == next.junctions;
  SessionStep s;
  if (merge) {
    s = std::move(undo_.back());
    undo_.pop_back();
  } else {
    s = begin_step(label.c_str());
    s.merge_key = merge_key;
  }
  // What the step restores: the state before (a merged step's first "before").
  Document before = merge && s.whole_before ? *s.whole_before : doc_;
  if (merge && !s.whole_before)
    for (const PathChange& c : s.paths.changes) before.paths[std::size_t(c.path)] = c.before;
  // Per-path changes cannot say that paths came or went, or that the junctions changed (a split,
  // a merge, a reversal, a join): those steps hold the whole document.
  const bool whole = (merge && s.whole_before) || before.paths.size() != next.paths.size() ||
                     before.junctions != next.junctions;
  if (whole) {
    s.paths = {};
    s.whole_before = std::make_shared<const Document>(before);
    s.whole_after = std::make_shared<const Document>(next);
  } else {
    s.paths = make_step(before, next, label);
  }
  // Appended paths leave the region's and the selection's indices as they were; after a
  // deletion they no longer name the same paths.
  if (shrunk) {
    region_.clear();
    selection_.clear();
  }
  doc_ = std::move(next);
  local_->document_changed();
  if (!same_shape) live_ = false;  // the shape changed in a way no binding made
  s.handles_after = handles_;
  s.cage_after = cage_;
  s.region_after = region_;
  push(std::move(s));
  if (!same_shape) {
    stale_ = true;
    bind_error_.clear();
    restart_if_running();
  }
  return {};
}

// --- Animation.

namespace {

Status check_timing(double fps, double duration) {
  if (!(fps > 0 && fps <= 1000)) return Error{"animation: fps must be in (0, 1000]"};
  if (!(duration >= 0 && duration <= 1e6)) return Error{"animation: the duration must be in [0, 10^6] seconds"};
  if (duration * fps >= double(kMaxAnimationFrames))
    return Error{"animation: " + std::to_string(fps) + " fps for " + std::to_string(duration) + " s is more than " +
                 std::to_string(kMaxAnimationFrames) + " frames"};
  return {};
}

// The rig at rest: the same rest positions and cage, identity transforms.
Rig rest_rig(const Rig& r) {
  Rig out = r;
  for (PointHandle& h : out.handles) h = at_rest(h, h.rest);
  out.cage.target = out.cage.rest;
  return out;
}

}  // namespace

void EditorSession::push_timeline(Timeline next, const char* label) {
  cancel_handle_drag();
  if (local_->dragging()) local_->cancel_drag();
  const Animation& now = timeline_ ? timeline_->animation : next.animation;
  if (timeline_ && next.rest == timeline_->rest && next.animation.keys == now.keys && next.animation.fps == now.fps &&
      next.animation.duration == now.duration)
    return;  // nothing changed: no step
  SessionStep s = begin_step(label);
  s.handles_after = handles_;
  s.cage_after = cage_;
  s.timeline_before = timeline_;
  timeline_ = std::make_shared<const Timeline>(std::move(next));
  s.timeline_after = timeline_;
  push(std::move(s));
}

Status EditorSession::new_animation(double fps, double duration) {
  if (Status ok = check_timing(fps, duration); !ok) return ok;
  if (dragging_handle() || dragging_local()) return Error{"new animation: a drag is running"};
  if (bind_state() != BindState::kReady || bound_handles() != int(handles_.size()))
    return Error{"new animation: the rig must be bound first (every handle)"};
  Timeline t;
  t.animation.rig = rest_rig(rig());
  t.animation.fps = fps;
  t.animation.duration = duration;
  t.animation.keys.push_back(key_of_rig(rig(), 0.0));
  t.rest = std::make_shared<const Document>(deformer_->rest());
  time_ = 0;
  push_timeline(std::move(t), "new animation");
  return {};
}

Status EditorSession::load_animation(Animation anim) {
  if (anim.keys.empty()) return Error{"animation: it has no keys"};
  for (std::size_t k = 0; k < anim.keys.size(); ++k)
    if (anim.keys[k].handles.size() != anim.rig.handles.size() || anim.keys[k].cage.size() != anim.rig.cage.rest.size())
      return Error{"animation: keys[" + std::to_string(k) + "]: other handle or cage vertex counts than its rig's"};
  anim.rig = rest_rig(anim.rig);
  Result<std::vector<Vec2>> polygon = cage_polygon_of(anim.rig);
  if (!polygon) return polygon.error();
  if (Status ok = check_region(anim.rig.region, doc_, "animation: rig"); !ok) return ok;
  cancel_handle_drag();
  if (local_->dragging()) local_->cancel_drag();
  drop_pose();  // the rest document is the one the last step left
  live_ = false;
  SessionStep s = begin_step("load animation");
  handles_ = anim.rig.handles;
  cage_.rest = cage_.target = *polygon;
  region_ = anim.rig.region;
  s.timeline_before = timeline_;
  timeline_ = std::make_shared<const Timeline>(Timeline{std::move(anim), std::make_shared<const Document>(doc_)});
  s.timeline_after = timeline_;
  time_ = 0;
  commit_step(std::move(s));
  return {};
}

void EditorSession::close_animation() {
  if (!timeline_) return;
  cancel_handle_drag();
  if (local_->dragging()) local_->cancel_drag();
  SessionStep s = begin_step("close animation");
  s.handles_after = handles_;
  s.cage_after = cage_;
  s.timeline_before = timeline_;
  timeline_.reset();
  push(std::move(s));
}

std::string EditorSession::pose_problem() const {
  if (!timeline_) return "there is no animation (Animation > New animation)";
  if (dragging_handle() || dragging_local()) return "a drag is running";
  const BindState b = bind_state();
  if (b == BindState::kRunning) return "the rig is binding";
  const Rig& r = timeline_->animation.rig;
  const bool same_rig = handles_.size() == r.handles.size() && cage_.rest == r.cage.rest && region_ == r.region &&
                        std::equal(handles_.begin(), handles_.end(), r.handles.begin(),
                                   [](const PointHandle& a, const PointHandle& h) { return a.rest == h.rest && a.pin == h.pin; });
  if (!same_rig || (b == BindState::kReady && !same_geometry(deformer_->rest(), *timeline_->rest)))
    return "the rig or the curves changed since the animation began (a handle, the cage, the region or a curve "
           "edit): undo back, or start a new animation";
  if (b != BindState::kReady || bound_handles() != int(handles_.size())) return "the rig is not bound yet";
  return "";
}

void EditorSession::drop_pose() {
  if (!posed_) return;
  doc_ = std::move(posed_->doc);
  handles_ = std::move(posed_->handles);
  cage_ = std::move(posed_->cage);
  posed_.reset();
  live_ = deformer_is_live();
  stale_ = !(live_ && std::size_t(deformer_->handle_count()) == cage_.rest.size() + handles_.size());
  local_->document_changed();
  ++poses_;
}

Status EditorSession::set_time(double t) {
  if (!std::isfinite(t)) return Error{"time: not a finite number"};
  if (std::string why = pose_problem(); !why.empty()) return Error{"cannot pose the animation: " + why};
  const Keyframe pose = pose_key_at(timeline_->animation, t);
  if (!posed_) posed_ = std::make_unique<Unposed>(Unposed{doc_, handles_, cage_});
  for (std::size_t i = 0; i < handles_.size(); ++i) {
    handles_[i].translate = pose.handles[i].translate;
    handles_[i].rotate_deg = pose.handles[i].rotate_deg;
    handles_[i].scale = pose.handles[i].scale;
  }
  for (std::size_t v = 0; v < cage_.rest.size(); ++v) cage_.target[v] = cage_.rest[v] + pose.cage[v];
  time_ = t;
  ++poses_;
  if (same(handles_, posed_->handles) && same(cage_, posed_->cage)) {
    doc_ = std::move(posed_->doc);  // back where the last step left it, bit for bit
    posed_.reset();
  } else {
    update_document();
  }
  local_->document_changed();
  return {};
}

Keyframe EditorSession::current_key(double t) const { return key_of_rig(rig(), t); }

Result<int> EditorSession::set_key(double t, std::optional<Interpolation> interpolation) {
  if (std::string why = pose_problem(); !why.empty()) return Error{"set key: " + why};
  Timeline next = *timeline_;
  const int near = key_near(next.animation, t, key_tolerance(next.animation));
  Keyframe key = current_key(t);
  key.interpolation = interpolation ? *interpolation
                      : near >= 0  ? next.animation.keys[std::size_t(near)].interpolation
                                   : Interpolation::kSmooth;
  Result<int> at = put_key(next.animation, std::move(key));
  if (!at) return at.error();
  push_timeline(std::move(next), near >= 0 ? "replace key" : "set key");
  return at;
}

Result<int> EditorSession::paste_key(double t, Keyframe key) {
  if (!timeline_) return Error{"paste pose: there is no animation"};
  Timeline next = *timeline_;
  key.time = t;
  Result<int> at = put_key(next.animation, std::move(key));
  if (!at) return Error{"paste pose: " + at.error().message};
  push_timeline(std::move(next), "paste pose");
  return at;
}

Status EditorSession::delete_key(int k) {
  if (!timeline_) return Error{"delete key: there is no animation"};
  Timeline next = *timeline_;
  if (Status ok = remove_key(next.animation, k); !ok) return Error{"delete key: " + ok.error().message};
  push_timeline(std::move(next), "delete key");
  return {};
}

Result<int> EditorSession::move_key(int k, double t) {
  if (!timeline_) return Error{"move key: there is no animation"};
  Timeline next = *timeline_;
  Result<int> at = dcshape::move_key(next.animation, k, t);
  if (!at) return at.error();
  if (next.animation.keys == timeline_->animation.keys) return at;
  push_timeline(std::move(next), "move key");
  return at;
}

Status EditorSession::set_key_interpolation(int k, Interpolation interpolation) {
  if (!timeline_ || k < 0 || k >= int(timeline_->animation.keys.size())) return Error{"interpolation: no key " + std::to_string(k)};
  if (timeline_->animation.keys[std::size_t(k)].interpolation == interpolation) return {};
  Timeline next = *timeline_;
  next.animation.keys[std::size_t(k)].interpolation = interpolation;
  push_timeline(std::move(next), "interpolation");
  return {};
}

Status EditorSession::set_animation_timing(double fps, double duration) {
  if (!timeline_) return Error{"animation: there is none"};
  if (Status ok = check_timing(fps, duration); !ok) return ok;
  if (timeline_->animation.fps == fps && timeline_->animation.duration == duration) return {};
  if (timeline_->animation.keys.back().time * fps >= double(kMaxAnimationFrames))
    return Error{"animation: at " + std::to_string(fps) + " fps the last key's time is more than " +
                 std::to_string(kMaxAnimationFrames) + " frames"};
  Timeline next = *timeline_;
  next.animation.fps = fps;
  next.animation.duration = duration;
  push_timeline(std::move(next), "animation timing");
  return {};
}

void EditorSession::commit_pose() {
  cancel_handle_drag();  // a drag's half-way state is no step's
  if (local_->dragging()) local_->cancel_drag();
  if (!posed_) return;
  char label[64];
  std::snprintf(label, sizeof label, "pose at %.2f s", time_);
  SessionStep s;
  s.label = label;
  s.handles_after = handles_;
  s.cage_after = cage_;
  s.region_before = s.region_after = region_;
  push(std::move(s));  // folds the pose in
}

}  // namespace dcshape
