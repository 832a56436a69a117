// Local shape editing: what a drag of a picked point does to the curves (paper Section III-B).
//
// Index: DragOptions · kFollowMinT · DragSession (one drag, relative to its start) · apply_drag.
//
// By what was picked (picking.h), for a drag displacement Δ = cursor − click, pixels:
//  * simulation point (paper mode): the control point it stands for (c2 for s1, c3 for s2)
//    moves by Δ; nothing else of that segment moves.
//  * curve point at t (follow mode): B(t) moves by exactly Δ with the least change
//    |Δc2|² + |Δc3|². B(t) is linear in c2, c3 with Bernstein weights b1 = 3t(1−t)²,
//    b2 = 3t²(1−t), so the constraint is b1·Δc2 + b2·Δc3 = Δ; per coordinate, the minimum-norm
//    solution of one linear equation is along its normal (b1, b2):
//    Δc2 = b1·Δ/(b1² + b2²), Δc3 = b2·Δ/(b1² + b2²). Both weights vanish at the ends
//    (b1² + b2² ~ 9t² near t = 0): t is first clamped to [kFollowMinT, 1 − kFollowMinT], so a
//    grab within that of an end moves the curve point at the clamped parameter by exactly Δ
//    (handles move at most ~7.4·|Δ|). A grab at the end itself is an endpoint pick.
//  * joint, junction end, free path end: every end that meets there moves by Δ (C0 stays as
//    it was: coincident ends stay coincident bit for bit), and so does each end's tangent
//    control point (Eq. 6: c3' = c3 + Δ, d2' = d2 + Δ), which keeps every angle there.
// Smooth neighbours: where a moved c2 or c3 belongs to a smooth (G1) joint or junction pair
// (find_topology, at the drag's start), the tangent control point on the other side is
// turned to stay collinear and opposite, its length kept, unless DragOptions::keep_smooth is
// off. Corners are left untouched.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "dcshape/edit/history.h"
#include "dcshape/edit/picking.h"

namespace dcshape {

struct DragOptions {
  /// Turn the opposite handle at a smooth joint or junction so it stays collinear and opposite,
  /// its own length kept (G1, default), or let the drag break the smoothness.
  bool keep_smooth = true;
  /// Move the tangent control points with a dragged endpoint (Eq. 6), keeping its angles
  /// (default); off: only the endpoints move.
  bool keep_angles = true;
};

/// Follow-mode grabs are taken at t clamped to [kFollowMinT, 1 − kFollowMinT] (see above).
inline constexpr double kFollowMinT = 0.05;

/// One drag of one picked point. Every move is computed from the state at the drag's start,
/// so many moves give the same document, bit for bit, as one move to the last position.
class DragSession {
 public:
  DragSession() = default;  ///< inactive: moves nothing
  /// Starts a drag of `pick` (from picker.pick on `doc`, found) clicked at `click` (pixels).
  /// `picker` must have been built from `doc` as it is now.
  DragSession(const Document& doc, const Picker& picker, const Pick& pick, Vec2 click,
              const DragOptions& options = {});

  bool active() const { return pick_.found(); }
  const Pick& pick() const { return pick_; }
  Vec2 click() const { return click_; }

  /// Sets the paths this drag changes to their start state plus the drag to `cursor` (pixels).
  void move(Document& doc, Vec2 cursor) const;
  /// The same for a displacement Δ (pixels) from the start state.
  void apply(Document& doc, Vec2 delta) const;
  /// Puts the changed paths back as they were at the start.
  void cancel(Document& doc) const;
  /// The undoable step from the start state to `doc` now (only the paths this drag touched).
  EditStep step(const Document& doc, std::string label = "drag") const;

  /// Paths this drag may change, ascending.
  const std::vector<int>& paths() const { return paths_; }

 private:
  struct PointRef {
    int path, index;
    auto operator<=>(const PointRef&) const = default;
  };
  // A point that moves by weight·Δ.
  struct Move {
    PointRef point;
    double weight;
  };
  // After the moves: set `partner` = partner_pivot − length·unit(handle − pivot).
  struct SmoothFix {
    PointRef handle, pivot, partner, partner_pivot;
    double length;
  };
  void plan_smooth(const Document& doc, const Picker& picker, PointRef handle);
  Vec2& at(Document& doc, PointRef r) const;

  Pick pick_;
  Vec2 click_;
  std::vector<Move> moves_;
  std::vector<SmoothFix> fixes_;
  std::vector<int> paths_;         // touched paths, ascending
  std::vector<Path> start_paths_;  // their state at the start, same order
};

/// Applies one drag of `pick` by `delta` (pixels) to `doc` in place: DragSession(…).apply.
void apply_drag(Document& doc, const Picker& picker, const Pick& pick, Vec2 delta,
                const DragOptions& options = {});

/// The editor's local editing tool: picking, one drag at a time, every drag one step of
/// `history`. Holds references to `doc` and `history`, which must outlive it; after anything
/// else changes the document (a global deformation, an undo elsewhere) call document_changed().
class LocalEditor {
 public:
  struct Options {
    PickOptions pick;  ///< mode (follow by default) and radius (canvas pixels)
    DragOptions drag;
    JunctionOptions junctions;  ///< what counts as a junction and as smooth
  };
  LocalEditor(Document& doc, History& history, const Options& options);

  /// What a click at q (pixels) would grab; does not edit.
  Pick pick(Vec2 q) const { return picker_.pick(doc_, q, options_.pick); }
  /// Picks at q and starts dragging it. Nothing picked: no drag starts (the Pick says so).
  Pick begin_drag(Vec2 q);
  /// Moves the current drag to `cursor` (pixels); no-op without a drag.
  void move_drag(Vec2 cursor);
  /// Ends the drag: pushes it as one step (if it changed anything) and re-indexes. Returns
  /// whether a step was recorded.
  bool end_drag();
  /// Ends the drag leaving the document as it was at its start (no step).
  void cancel_drag();
  bool dragging() const { return drag_.active(); }

  /// Undo / redo through the history (ends a drag in progress first), then re-index.
  bool undo();
  bool redo();
  /// Re-index after a change made elsewhere.
  void document_changed() { picker_.rebuild(doc_, options_.junctions); }

  const Picker& picker() const { return picker_; }
  const Options& options() const { return options_; }
  void set_options(const Options& options);

 private:
  Document& doc_;
  History& history_;
  Options options_;
  Picker picker_;
  DragSession drag_;
};

}  // namespace dcshape
