#include "dcshape/animate/animation_frames.h"

#include "dcshape/util/measure.h"

namespace dcshape {

Result<AnimationFrames> AnimationFrames::make(const Document& rest, const Animation& anim,
                                              std::shared_ptr<const Binding> binding, const DeformOptions& options,
                                              int threads) {
  if (anim.keys.empty()) return Error{"animate: the animation has no keys"};
  if (!binding || !binding->matches(rest, anim.rig))
    return Error{"animate: the binding was made for another document or rig"};
  Result<Deformer> d = Deformer::build(rest, std::move(binding), options);
  if (!d) return d.error();
  AnimationFrames f;
  f.rest_ = rest;
  f.anim_ = anim;
  f.posed_ = anim.rig;
  f.deformer_ = std::make_unique<Deformer>(std::move(*d));
  f.threads_ = threads;
  f.frames_ = dcshape::frame_count(anim);
  return f;
}

Status AnimationFrames::document(int frame, Document& out) const {
  if (frame < 0 || frame >= frames_)
    return Error{"animate: frame " + std::to_string(frame) + " is not in 0.." + std::to_string(frames_ - 1)};
  std::vector<Vec2>& points = points_;
  pose_rig(anim_, frame_time(anim_, frame), posed_);
  if (Status s = deformer_->update(handle_transforms(posed_), points); !s) return s;
  for (Vec2 p : points)
    if (!is_finite(p)) return Error{"animate: frame " + std::to_string(frame) + ": the deformed shape is not finite"};
  out = rest_;
  deformer_->apply(points, out);
  return {};
}

Status AnimationFrames::render_one(int frame, const RenderOptions& options, Image& out) {
  const double t0 = now_ms();
  Document& doc = frame_doc_;
  if (Status s = document(frame, doc); !s) return s;
  update_ms_ = now_ms() - t0;
  // The first frame of a group starts cold, in a fresh renderer on the same threads: its pixels
  // depend on nothing rendered before (a renderer that only dropped its solution still knows
  // which pixels the curves touched since its last frame, and a large cold render relaxes those).
  const bool cold = frame % kColdEvery == 0 || last_ != frame - 1;
  if (!pool_) pool_ = std::make_shared<ThreadPool>(threads_);
  if (cold || !renderer_) renderer_ = std::make_unique<Renderer>(pool_);
  const double t1 = now_ms();
  RenderOptions o = options;
  o.warm_start = !cold;
  if (Status s = renderer_->render_into(doc, o, out); !s) {
    last_ = -1;
    return s;
  }
  render_ms_ = now_ms() - t1;
  last_ = frame;
  return {};
}

Status AnimationFrames::render(int frame, const RenderOptions& options, Image& out) {
  if (frame < 0 || frame >= frames_)
    return Error{"animate: frame " + std::to_string(frame) + " is not in 0.." + std::to_string(frames_ - 1)};
  if (last_ != frame - 1 || frame % kColdEvery == 0) {
    // Out of order: the frames of this group before it first, as a run from its start would.
    for (int f = frame - frame % kColdEvery; f < frame; ++f)
      if (Status s = render_one(f, options, out); !s) return s;
  }
  return render_one(frame, options, out);
}

}  // namespace dcshape
