// Animation: poses of a rig on a timeline — keyframes of every handle's and cage vertex's
// transform — and the pose between them.
//
// Index: Interpolation · HandlePose · Keyframe · Animation · pose_at / pose_key_at · frame_count /
// frame_time · editing keys (key_of_rig, key_near, put_key, remove_key, move_key).
//
// A key holds, for each point handle of the rig (in its order), a translate (pixels), a rotate
// (degrees) and a scale, and for each cage vertex a translate; a pin keeps the identity whatever
// its key says. The interpolation named by key k shapes the span from key k to key k + 1:
//   - constant: key k's pose until key k + 1;
//   - linear: translate and rotate linear in time (rotation as an angle, so 350° to 10° turns
//     back through 180°, as typed), scale geometric (s_k^(1−u) · s_{k+1}^u);
//   - smooth: a cubic Hermite through the keys with Catmull–Rom tangents (for non-uniform times:
//     m_k = (p_{k+1} − p_{k−1}) / (t_{k+1} − t_{k−1}); one-sided at the first and last key), on
//     translate, rotate and log(scale). Where neighbouring spans are both smooth the motion is
//     C1 in time at the key; it passes through every key.
// Before the first key the pose is the first key's, after the last the last's.
#pragma once

#include <string>
#include <vector>

#include "dcshape/model/rig.h"
#include "dcshape/util/result.h"

namespace dcshape {

enum class Interpolation { kConstant, kLinear, kSmooth };

/// "constant", "linear", "smooth".
const char* to_string(Interpolation i);

/// One handle's transform in a key (PointHandle's translate, rotate_deg, scale).
struct HandlePose {
  Vec2 translate;           ///< pixels
  double rotate_deg = 0.0;  ///< degrees, clockwise on screen
  double scale = 1.0;       ///< > 0 (interpolated geometrically)
  bool operator==(const HandlePose&) const = default;
};

struct Keyframe {
  double time = 0.0;  ///< seconds, ≥ 0; strictly increasing along Animation::keys
  Interpolation interpolation = Interpolation::kSmooth;  ///< of the span that starts here
  std::vector<HandlePose> handles;  ///< #point handles of the rig
  std::vector<Vec2> cage;           ///< #cage vertices: each one's translate, pixels
  /// The key's object as read, so that its unknown fields stay with it when keys are moved,
  /// added or removed (formats/animation_json.h); null for a key made in code.
  nlohmann::json extra;
  /// The same key: time, interpolation and pose (the kept fields are not compared).
  bool operator==(const Keyframe& o) const {
    return time == o.time && interpolation == o.interpolation && handles == o.handles && cage == o.cage;
  }
};

struct Animation {
  /// The document animated and the rig file, as written in the animation file (relative to
  /// it); `rig` is the rig's rest state (its transforms are ignored: the keys give them).
  std::string document;
  std::string rig_file;
  Rig rig;
  double fps = 24.0;      ///< frames per second, > 0
  double duration = 0.0;  ///< seconds; 0: the last key's time
  std::vector<Keyframe> keys;
  /// The whole file as read, so that unknown fields survive a round trip (formats/animation_json.h).
  nlohmann::json extra = nlohmann::json::object();

  /// The length played: `duration`, or the last key's time when it is 0.
  double length() const;
};

/// The rig at time `t` (seconds): `anim.rig`'s rest positions with the interpolated transforms
/// (see above). `anim` must have at least one key, and every key the rig's handle and cage
/// vertex counts (parse_animation checks both).
Rig pose_at(const Animation& anim, double t);
/// The same pose written into `rig`, which has anim.rig's handles and cage (a copy made once):
/// its transforms and cage target change, nothing is copied (a frame loop's way).
void pose_rig(const Animation& anim, double t, Rig& rig);
/// The same pose as a key at time t (its interpolation: the span's): #rig point handles'
/// transforms (pins: the identity) and #cage vertices' translates. No rig copy: what the
/// editor calls every played frame.
Keyframe pose_key_at(const Animation& anim, double t);

/// The most frames an animation may have (the animation reader refuses more).
inline constexpr int kMaxAnimationFrames = 10'000'000;

/// Frames of the animation: floor(length · fps + 1e-9) + 1 (frame 0 at t = 0, the last at or
/// before the end), at most kMaxAnimationFrames; frame i is at i / fps.
int frame_count(const Animation& anim);
inline double frame_time(const Animation& anim, int frame) { return frame / anim.fps; }

// --- Editing keys (the editor's timeline; each keeps `keys` sorted by time).

/// The key of `posed`'s transforms at time `t`: each point handle's translate, rotate and scale
/// (pins: the identity), each cage vertex's target − rest (#target == #rest, or no cage).
Keyframe key_of_rig(const Rig& posed, double t, Interpolation interpolation = Interpolation::kSmooth);
/// The key nearest `t` within `tolerance` seconds (≥ 0), or −1.
int key_near(const Animation& anim, double t, double tolerance);
/// Half a frame, seconds: keys closer than this to a time are "at" it (put_key replaces them).
inline double key_tolerance(const Animation& anim) { return 0.5 / anim.fps; }
/// Puts `key` into the animation: it replaces the key within key_tolerance of key.time, else
/// goes in time order. Returns its index. Errors (nothing changes): a time that is negative or
/// not finite; handle or cage vertex counts other than the rig's; a scale outside
/// [10^-6, 10^6] or a non-finite value (named: "handles[2].scale"); more than
/// kMaxAnimationFrames frames.
Result<int> put_key(Animation& anim, Keyframe key);
/// Removes key k. Errors: k out of range, the last key (an animation keeps at least one).
Status remove_key(Animation& anim, int k);
/// Moves key k to time `t` (the keys stay sorted: it may pass others). Returns its new index.
/// Errors (nothing changes): k out of range, a bad time, another key within key_tolerance of t.
Result<int> move_key(Animation& anim, int k, double t);

}  // namespace dcshape
