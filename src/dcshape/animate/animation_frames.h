// AnimationFrames: an animation's frames — the pose at each frame's time, the deformed
// document, its rendering — made in order, each render starting from the frame before.
//
// Index: kColdEvery · AnimationFrames (make · document · render).
//
// Frames come in groups of kColdEvery (24): the first frame of a group is rendered cold (by a
// fresh renderer), the others warm from the frame before (RenderOptions::warm_tolerance). A frame
// asked for out of order first renders, without returning them, the frames of its group before
// it. So a frame's pixels depend on its number (and the thread count) alone, and any range of
// frames — one process or many (`dcshape animate --frames A-B`) — gives the same bytes.
#pragma once

#include <memory>

#include "dcshape/deform/deformer.h"
#include "dcshape/model/animation.h"
#include "dcshape/render/renderer.h"

namespace dcshape {

inline constexpr int kColdEvery = 24;

class AnimationFrames {
 public:
  /// `rest`: the document animated; `binding`: of `anim.rig` to it (Binding::matches). Errors:
  /// the deformer's (a binding for another document or rig), an animation without keys.
  static Result<AnimationFrames> make(const Document& rest, const Animation& anim,
                                      std::shared_ptr<const Binding> binding, const DeformOptions& options = {},
                                      int threads = 0);

  int frame_count() const { return frames_; }
  const Animation& animation() const { return anim_; }
  const Deformer& deformer() const { return *deformer_; }

  /// The document of frame `frame` (0 ≤ frame < frame_count()): the rest document deformed by
  /// the pose at frame_time(frame). Errors: a frame out of range, a non-finite deformation.
  Status document(int frame, Document& out) const;

  /// Renders frame `frame` with `options` (its size; the same options for every frame of a
  /// run) into `out`, warm from the frame before when that was the last one rendered (see
  /// above). stats() describes the last render.
  Status render(int frame, const RenderOptions& options, Image& out);
  const RenderStats& stats() const { return renderer_->stats(); }
  /// Update (pose and deformer) and render times of the last render(), ms.
  double last_update_ms() const { return update_ms_; }
  double last_render_ms() const { return render_ms_; }

  AnimationFrames(AnimationFrames&&) = default;
  AnimationFrames& operator=(AnimationFrames&&) = default;

 private:
  AnimationFrames() = default;
  Status render_one(int frame, const RenderOptions& options, Image& out);
  Document rest_;
  Animation anim_;
  std::unique_ptr<Deformer> deformer_;
  std::unique_ptr<Renderer> renderer_;
  std::shared_ptr<ThreadPool> pool_;
  Document frame_doc_;                   // the frame being rendered
  mutable std::vector<Vec2> points_;     // document()'s control points
  mutable Rig posed_;                    // anim_.rig with the frame's pose (pose_rig)
  int threads_ = 0;
  int frames_ = 0;
  int last_ = -1;  // the frame the renderer holds, −1: none
  double update_ms_ = 0, render_ms_ = 0;
};

}  // namespace dcshape
