// EditorSession: everything the editor edits, with no window — the document, the point handles
// and their binding, global and local edits in any order, and one undo history over both.
//
// Index: SessionOptions · BindState · Timeline · SessionStep · EditorSession (handles · cage ·
// binding on a worker thread · handle and cage drags · local drags · animation · undo/redo ·
// saved state · recovery).
//
// Global and local editing combine like this. A binding is made for the document as it is
// (the "base") and the handles' rest positions; a handle drag sets that handle's transform and
// the document becomes the deformation of the base. A local drag (or an undo that changes
// geometry the deformation did not make) makes the binding stale: the next bind is made on the
// current shape, and when it lands every handle rests where it then is with an identity
// transform (the "rebase"). Adding or removing a handle also makes it stale. Every completed
// drag, added or removed handle, cage set or removed is one step; undo restores document,
// handles and cage together, bit for bit.
//
// Binding keeps up with the editing: a change to the rig or the shape while a bind runs
// restarts it at once with the new rig (the old one is cancelled, not waited for); a bind
// starts from the last binding's weights (bind(..., previous)); and while it runs, the
// handles the last finished binding knows stay draggable through its deformer ("live"), the
// handles added since wait (can_drag_handle). Removing a bound handle, a cage change or a local
// edit ends the live deformer: everything waits for the next bind.
//
// The cage (at most one) is a closed polygon whose vertices are translation-only handles; with a
// cage the binding's domain is the cage (model/rig.h: cage vertices come first in the weights'
// order), and samples outside it follow the nearest point of its boundary.
//
// Animation (model/animation.h): a timeline's keys pose the rig as it rested when the animation
// began, over the document it was bound to. Moving the time cursor (set_time) poses the rig and
// deforms the document without a step, as scrubbing does in animation tools; the next step folds
// that pose in (its "before" is the state before the scrub), and undo or redo first drops it.
// Key edits are steps. Posing needs the binding ready and the rig and curves as the animation
// began (pose_problem() says why not: a handle added, a curve edited since).
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "dcshape/deform/deformer.h"
#include "dcshape/edit/local_edit.h"
#include "dcshape/model/animation.h"
#include "dcshape/model/selection.h"

namespace dcshape {

struct SessionOptions {
  BindOptions bind;
  DeformOptions deform;
  LocalEditor::Options local;
  /// Called on the worker thread as each bind starts, with its number of weight functions
  /// (instrumentation; the tests hold a bind there to edit while it runs).
  std::function<void(int handles)> on_bind_start;
};

enum class BindState {
  kNoHandles,  ///< nothing to bind
  kStale,      ///< handles exist, the binding is missing or out of date
  kRunning,    ///< a bind is running on the worker thread (known handles may still move)
  kReady,      ///< every handle's drags deform the document
  kFailed,     ///< the last bind failed (bind_error() says why); editing the rig retries
};

/// The animation the session keys: `animation.rig` is the rest rig (identity transforms) and
/// `rest` the document its keys pose (the binding's rest document).
struct Timeline {
  Animation animation;
  std::shared_ptr<const Document> rest;
};

/// One undoable step: the paths it changed and the handles and cage before and after.
struct SessionStep {
  EditStep paths;
  std::vector<PointHandle> handles_before, handles_after;
  Cage cage_before, cage_after;
  Selection region_before, region_after;  ///< the rig's region of interest (equal: unchanged)
  std::shared_ptr<const Timeline> timeline_before, timeline_after;  ///< the same pointer: unchanged
  /// The whole document before and after, for an edit that adds or removes paths (`paths`
  /// cannot say that); null otherwise.
  std::shared_ptr<const Document> whole_before, whole_after;
  /// Consecutive author() calls with the same non-empty key are one step (a colour dragged in
  /// a picker, a stop dragged along its curve).
  std::string merge_key;
  std::string label;
  std::uint64_t id = 0;  ///< unique in the session, increasing (the saved state is a step id)
};

class EditorSession {
 public:
  explicit EditorSession(Document doc, const SessionOptions& options = {});
  ~EditorSession();
  EditorSession(const EditorSession&) = delete;
  EditorSession& operator=(const EditorSession&) = delete;

  const Document& document() const { return doc_; }
  const std::vector<PointHandle>& handles() const { return handles_; }
  /// Where handle i is now (rest + translate), canvas pixels.
  Vec2 handle_position(int i) const;
  /// The handle whose current position is nearest `p` within `radius` (canvas pixels), or −1.
  int handle_at(Vec2 p, double radius) const;

  // --- Handles (each call is one step; the binding becomes stale).
  /// Adds a point handle at `p` (canvas pixels). Returns its index.
  int add_handle(Vec2 p);
  /// Adds a pin at `p` (canvas pixels): a handle that never moves (PointHandle::pin). It is
  /// bound like a handle, cannot be dragged, and is removed like one. Returns its index.
  int add_pin(Vec2 p);
  /// Removes handle i (what it deformed stays in the document; the binding becomes stale).
  void remove_handle(int i);

  // --- Cage (each call is one step; the binding becomes stale).
  bool has_cage() const { return !cage_.rest.empty(); }
  /// The cage: `rest` where it was bound, `target` where its vertices are now (#C each).
  const Cage& cage() const { return cage_; }
  /// Where cage vertex v is now, canvas pixels.
  Vec2 cage_vertex(int v) const;
  /// The cage vertex nearest `p` within `radius` (canvas pixels), or −1.
  int cage_vertex_at(Vec2 p, double radius) const;
  /// Sets the cage to `polygon` (#C ≥ 3 vertices, canvas pixels, closed implicitly, either
  /// orientation). Errors (nothing changes): fewer than 3 vertices, a non-finite vertex, zero
  /// area, crossing edges (named).
  Status set_cage(const std::vector<Vec2>& polygon);
  /// A cage of `n` vertices around every path in one click (model/rig_presets.h ellipse_cage,
  /// `margin` pixels outside the paths' box).
  Status set_default_cage(int n = 12, double margin = 10.0);
  void remove_cage();

  // --- Selection and region of interest.
  /// The selected paths (sorted, no repeats): what the editor draws selected and what "bind
  /// selection" binds. Not part of the history: undo and redo leave it as it is.
  const Selection& selection() const { return selection_; }
  /// Replaces the selection (sorted; repeats and indices out of range dropped). Not a step.
  void set_selection(Selection selection);
  /// The paths the rig binds and deforms (Rig::region; empty: every path).
  const Selection& region() const { return region_; }
  /// Sets the region (one step, "bind selection"; empty: every path, "bind every path"): the
  /// binding becomes stale, and the paths outside it stay where they are while handles move.
  /// Errors (nothing changes): an index that is not a path with segments.
  Status set_region(Selection region);

  /// Puts `paths` into the named group (add) or takes them out (Path::groups, saved with the
  /// document): one step; the binding stays as it is (the geometry does not change). Errors
  /// (nothing changes): add_to_group's.
  Status set_group(const Selection& paths, const std::string& name, bool add);

  // --- Binding.
  BindState bind_state() const;
  /// Why the last bind failed, in full ("handles: handles[3].rest (412, 80): outside the
  /// domain (the cage)"); empty once a bind succeeds or the rig changes.
  const std::string& bind_error() const { return bind_error_; }
  /// Stage and progress of the running bind ("meshing", "weights" k of n).
  BindStage bind_progress() const;
  /// Weight functions (cage vertices + point handles) of the running bind, 0 if none.
  int pending_handles() const;
  /// Starts binding the current document and handles on a worker thread; one that runs is
  /// cancelled and left to end on its own (it is not waited for). No-op without handles or
  /// during a drag (the drag's end restarts a bind that its change made out of date).
  void start_bind();
  /// Cancels the running bind and waits for its thread (a few milliseconds).
  void cancel_bind();
  /// Call once per frame: takes a finished bind's result (the deformer is built on the worker
  /// too). Returns true when the state changed.
  bool poll();
  /// Blocks until the running bind finishes, then polls (scripts and tests).
  void wait_for_bind();
  double last_bind_seconds() const { return bind_seconds_; }
  /// The live deformer (see above; null when there is none): its binding's mesh and weights
  /// are what the editor's overlays draw. It may know fewer handles than the session has:
  /// bound_handles().
  const Deformer* deformer() const { return live_ ? deformer_.get() : nullptr; }
  /// Point handles the live deformer knows: handles 0 … bound_handles() − 1 (0 without one).
  int bound_handles() const;
  /// The transforms of the live deformer's weight functions (its rig order), for its
  /// deform_vertices and the overlays.
  std::vector<Affine2> live_transforms() const;
  /// True when handle i can be dragged now: the live deformer knows it and it is not a pin.
  bool can_drag_handle(int i) const;
  /// True when the cage's vertices can be dragged now.
  bool can_drag_cage() const;

  // --- Global: dragging a handle or a cage vertex (needs BindState::kReady).
  /// Starts a drag of handle i. False if the binding is not ready or i is out of range.
  bool begin_handle_drag(int i);
  /// Starts a drag of cage vertex v; move_handle_drag(position) then moves it (rotation and
  /// scale do not apply to a cage vertex), end/cancel_handle_drag end it.
  bool begin_cage_drag(int v);
  /// Sets the dragged handle's transform: its position moves to `position`, and it turns by
  /// `rotate_deg` and scales by `scale` about itself; the document follows (one update).
  void move_handle_drag(Vec2 position, double rotate_deg, double scale);
  void move_handle_drag(Vec2 position);  ///< keeps the handle's rotation and scale
  /// Ends the drag: one step. Returns whether anything changed.
  bool end_handle_drag();
  void cancel_handle_drag();
  /// True while a point handle or a cage vertex is dragged.
  bool dragging_handle() const { return drag_handle_ >= 0 || drag_cage_ >= 0; }
  int dragged_handle() const { return drag_handle_; }
  int dragged_cage_vertex() const { return drag_cage_; }
  double last_update_ms() const { return update_ms_; }

  // --- Local: dragging a curve point or junction (local_edit.h).
  Pick begin_local_drag(Vec2 q);
  void move_local_drag(Vec2 cursor);
  bool end_local_drag();
  void cancel_local_drag();
  bool dragging_local() const { return local_ && local_->dragging(); }
  Pick pick(Vec2 q) const { return local_->pick(q); }
  /// Follow (default) or paper mode for local drags (edit/picking.h EditMode); not a step.
  void set_local_mode(EditMode mode);
  /// The pick radius and end radius of local drags and pick() (canvas pixels; the editor
  /// passes its 8 and 3 screen pixels at the current zoom); not a step, no drag is cancelled.
  void set_pick_radii(double radius, double end_radius);
  EditMode local_mode() const { return local_->options().pick.mode; }

  // --- Animation (see above). Key edits are steps; errors change nothing.
  /// The animation being keyed, or null.
  const Timeline* timeline() const { return timeline_.get(); }
  /// The same, shared: every edit makes a new Timeline, so a saved pointer tells whether the
  /// animation changed since (the editor's "animation modified").
  std::shared_ptr<const Timeline> shared_timeline() const { return timeline_; }
  /// Starts an animation of the rig as it rests now, with `fps`, a length of `duration` seconds
  /// and a first key at 0 s: the current pose (one step). Errors: the binding is not ready (every
  /// handle bound), a drag runs, fps outside (0, 1000], duration outside [0, 10^6].
  Status new_animation(double fps = 24.0, double duration = 3.0);
  /// Takes `anim` (read from a file; its document is this session's) as the timeline: the rig
  /// becomes its rest rig (set_rig), one step; posing waits for that rig's bind. Errors:
  /// set_rig's, an animation without keys or with other counts than its rig's.
  Status load_animation(Animation anim);
  /// Drops the animation (one step; the document stays as it is).
  void close_animation();
  /// "" when the rig can be posed now (set_time, set_key), else why not, in full.
  std::string pose_problem() const;
  bool can_pose() const { return pose_problem().empty(); }
  /// Poses the rig at `t` seconds (pose_key_at) and deforms the document: not a step (see above).
  Status set_time(double t);
  /// The time last posed, seconds.
  double time() const { return time_; }
  /// The current pose as a key at `t` (key_of_rig of the handles' transforms and cage).
  Keyframe current_key(double t) const;
  /// Sets a key at `t` from the current pose (replacing a key within half a frame): one step.
  /// `interpolation`: the replaced key's, else smooth, unless given. Returns the key's index.
  /// Errors: pose_problem(), put_key's.
  Result<int> set_key(double t, std::optional<Interpolation> interpolation = std::nullopt);
  /// Puts `key` (a copied pose) at `t`: one step. Errors: no animation, put_key's.
  Result<int> paste_key(double t, Keyframe key);
  Status delete_key(int k);
  /// Moves key k to `t`: one step. Returns its new index. Errors: move_key's.
  Result<int> move_key(int k, double t);
  Status set_key_interpolation(int k, Interpolation interpolation);
  /// Sets fps (0, 1000] and duration [0, 10^6] s (0: the last key's time): one step.
  Status set_animation_timing(double fps, double duration);
  /// Makes a pose set by set_time a step of its own ("pose at 1.50 s"); nothing if there is none.
  void commit_pose();
  /// True while the document shows a pose of set_time that no step holds.
  bool posed() const { return posed_ != nullptr; }

  // --- Authoring (model/path_ops.h): any change of the paths themselves.
  /// Runs `op` on a copy of the document and, when it succeeds and changes something, makes the
  /// copy the document as one step labelled `label`. When points or junctions changed the
  /// binding becomes stale, as after a local edit (it is made again on the new shape); a change
  /// of colours or blur alone keeps it. With a non-empty `merge_key` equal to the last step's,
  /// that step grows instead (and nothing can be redone in between). A step that adds or
  /// removes paths or changes the junctions holds the whole document. When paths are deleted the
  /// region and the selection are cleared (their indices no longer name the same paths); added
  /// paths leave them. A pose of set_time is committed first. Errors: op's (nothing changes).
  Status author(const std::function<Status(Document&)>& op, const std::string& label, const std::string& merge_key = "");

  // --- History.
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  std::string undo_label() const { return undo_.empty() ? "" : undo_.back().label; }
  std::string redo_label() const { return redo_.empty() ? "" : redo_.back().label; }
  bool undo();
  bool redo();

  // --- Saved state: modified() follows the history: false exactly when the steps applied are
  // those applied at the last mark_saved (undoing back to the saved state is clean again).
  /// (A pose of set_time alone does not count: the keys hold the animation, and the pose is
  /// what scrubbing shows. Saving commits it first: mark_saved.)
  bool modified() const { return unsaved_ || top_step() != saved_step_; }
  /// Counts every change of document, handles or cage (steps, undo, redo): the editor autosaves
  /// when it moves.
  std::uint64_t generation() const { return generation_; }
  /// Counts every change of what is shown: generation() and every set_time (the editor renders
  /// when it moves; it autosaves on generation() only).
  std::uint64_t shown_version() const { return generation_ + poses_; }
  /// The document as it is now is saved (a pose of set_time becomes a step first).
  void mark_saved() {
    commit_pose();
    saved_step_ = top_step();
    unsaved_ = false;
  }
  /// The document differs from its file even with no step (an autosave recovered over a file
  /// that changed since), until the next mark_saved.
  void mark_unsaved() { unsaved_ = true; }

  /// The rig of the current handles and cage (rest positions and transforms), for saving.
  Rig rig() const;
  /// Replaces the whole document by `doc` as one undoable step labelled `label` (a recovered
  /// autosave over the file it came from). Errors (nothing changes): a different canvas size or
  /// number of paths.
  Status replace_document(const Document& doc, const std::string& label = "recover");
  /// Replaces handles and cage by `rig`'s, placed where the rig puts them now (rest +
  /// transform; they rest there, with identity transforms): one step. Errors (nothing changes):
  /// a cage refused by set_cage.
  Status set_rig(const Rig& rig);
  /// replace_document and set_rig together, as one undoable step labelled `label` (recovering
  /// an autosave: undo shows the file as opened). The same errors; nothing changes on one.
  Status replace_all(const Document& doc, const Rig& rig, const std::string& label = "recover");
  /// Replaces the document by `doc` of any canvas size and number of paths, as opening another
  /// file would, as one undoable step labelled `label` that holds both whole documents (a traced
  /// picture's document: "use the trace"). The handles, cage and region, the animation and the
  /// selection belong to the document before: they go with it, and undo brings them back. A
  /// pose of set_time becomes a step of its own first, a drag is cancelled. Returns the step's
  /// id (step_applied).
  std::uint64_t replace_whole_document(Document doc, const std::string& label);
  /// True while step `id` is applied: done or redone, and not undone (a step undone and then
  /// dropped by a new step is never applied again).
  bool step_applied(std::uint64_t id) const;

  // --- Recovery: everything needed to continue after a crash.
  /// The current document, handles and cage (the history is not kept).
  struct Snapshot {
    Document document;
    Rig rig;
  };
  Snapshot snapshot() const { return {doc_, rig()}; }

 private:
  void rebase();  // the handles and cage rest where they are now, identity transforms
  void retire_job();         // cancels the running bind without waiting for it
  void reap_retired(bool wait);  // joins retired workers (all of them when `wait`)
  void restart_if_running();     // a change made the running bind out of date
  bool deformer_is_live() const;
  void push(SessionStep step);
  SessionStep begin_step(const char* label) const;  // handles and cage before
  void commit_step(SessionStep s);                   // handles and cage after; binding stale
  void update_document();                            // deforms doc_ by the current transforms
  // Checks that a drag of rig element `index` (of `count`) may start and takes the snapshot
  // that the drag's undo step restores; the caller then sets which element is dragged.
  bool start_rig_drag(int index, int count);
  void apply_step(const SessionStep& s, bool forward);
  void drop_pose();  // back to the state before set_time posed it
  void push_timeline(Timeline next, const char* label);  // one step: the timeline becomes `next`

  SessionOptions options_;
  Document doc_;
  std::vector<PointHandle> handles_;
  Cage cage_;  // target always #C (equal to rest after a rebase)
  Selection region_;     // the rig's region of interest (part of the history)
  Selection selection_;  // the selected paths (not part of the history)
  History local_history_;  // LocalEditor pushes here; the session moves it into its own steps
  std::unique_ptr<LocalEditor> local_;

  std::shared_ptr<const Deformer> deformer_;
  bool stale_ = true;   // the binding does not fit the current rig exactly
  bool live_ = false;   // deformer_ still deforms the document for the handles it knows
  std::string bind_error_;
  double bind_seconds_ = 0;

  struct Job;
  std::shared_ptr<Job> job_;
  std::thread worker_;
  std::vector<std::pair<std::shared_ptr<Job>, std::thread>> retired_;  // cancelled, still ending

  int drag_handle_ = -1, drag_cage_ = -1;
  Document drag_start_doc_;
  std::vector<PointHandle> drag_start_handles_;
  Cage drag_start_cage_;
  double update_ms_ = 0;

  std::shared_ptr<const Timeline> timeline_;
  double time_ = 0;
  // The state before set_time posed the document (null: not posed).
  struct Unposed {
    Document doc;
    std::vector<PointHandle> handles;
    Cage cage;
  };
  std::unique_ptr<Unposed> posed_;
  std::uint64_t poses_ = 0;

  std::vector<SessionStep> undo_, redo_;
  std::uint64_t top_step() const { return undo_.empty() ? 0 : undo_.back().id; }
  std::uint64_t generation_ = 0, next_step_id_ = 1, saved_step_ = 0;
  bool unsaved_ = false;
};

}  // namespace dcshape
