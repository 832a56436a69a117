#include "dcshape/model/animation.h"

#include <algorithm>
#include <cmath>

namespace dcshape {

namespace {

// The Catmull–Rom tangent at key k (units per second) of the channel v(j) = value at key j.
template <class V>
double tangent(const std::vector<Keyframe>& keys, V&& v, std::size_t k) {
  const std::size_t n = keys.size();
  if (n < 2) return 0.0;
  const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 == n ? n - 1 : k + 1;
  const double dt = keys[b].time - keys[a].time;
  return dt > 0 ? (v(b) - v(a)) / dt : 0.0;
}

// The channel's value at time t in the span from key k to k + 1 (it reads keys k − 1 … k + 2).
template <class V>
double value_in_span(const std::vector<Keyframe>& keys, V&& v, std::size_t k, double t) {
  const Keyframe& k0 = keys[k];
  const Keyframe& k1 = keys[k + 1];
  const double h = k1.time - k0.time;
  const double u = h > 0 ? std::clamp((t - k0.time) / h, 0.0, 1.0) : 1.0;
  switch (k0.interpolation) {
    case Interpolation::kConstant: return u >= 1.0 ? v(k + 1) : v(k);
    case Interpolation::kLinear: return v(k) + (v(k + 1) - v(k)) * u;
    case Interpolation::kSmooth: {
      const double u2 = u * u, u3 = u2 * u;
      const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
      return h00 * v(k) + h10 * h * tangent(keys, v, k) + h01 * v(k + 1) + h11 * h * tangent(keys, v, k + 1);
    }
  }
  return v(k);
}

}  // namespace

const char* to_string(Interpolation i) {
  switch (i) {
    case Interpolation::kConstant: return "constant";
    case Interpolation::kLinear: return "linear";
    case Interpolation::kSmooth: return "smooth";
  }
  return "smooth";
}

double Animation::length() const {
  if (duration > 0) return duration;
  return keys.empty() ? 0.0 : keys.back().time;
}

Keyframe pose_key_at(const Animation& anim, double t) {
  const std::vector<Keyframe>& keys = anim.keys;
  Keyframe out;
  out.time = t;
  out.handles.assign(anim.rig.handles.size(), HandlePose{});
  out.cage.assign(anim.rig.cage.rest.size(), Vec2{});
  if (keys.empty()) return out;
  // The span: the last key at or before t (before the first key: the first; after the last:
  // the last, held).
  std::size_t k = 0;
  while (k + 1 < keys.size() && keys[k + 1].time <= t) ++k;
  const bool held = t <= keys.front().time || k + 1 == keys.size();
  const std::size_t held_key = t <= keys.front().time ? 0 : k;
  out.interpolation = keys[held_key].interpolation;
  auto at = [&](auto&& get) {
    auto v = [&](std::size_t j) { return get(keys[j]); };
    return held ? v(held_key) : value_in_span(keys, v, k, t);
  };
  for (std::size_t i = 0; i < out.handles.size(); ++i) {
    if (anim.rig.handles[i].pin) continue;  // the identity
    HandlePose& h = out.handles[i];
    h.translate.x = at([i](const Keyframe& key) { return key.handles[i].translate.x; });
    h.translate.y = at([i](const Keyframe& key) { return key.handles[i].translate.y; });
    h.rotate_deg = at([i](const Keyframe& key) { return key.handles[i].rotate_deg; });
    h.scale = std::exp(at([i](const Keyframe& key) { return std::log(key.handles[i].scale); }));
  }
  for (std::size_t v = 0; v < out.cage.size(); ++v)
    out.cage[v] = {at([v](const Keyframe& key) { return key.cage[v].x; }), at([v](const Keyframe& key) { return key.cage[v].y; })};
  return out;
}

Rig pose_at(const Animation& anim, double t) {
  Rig rig = anim.rig;
  pose_rig(anim, t, rig);
  return rig;
}

void pose_rig(const Animation& anim, double t, Rig& rig) {
  if (anim.keys.empty()) return;
  const Keyframe pose = pose_key_at(anim, t);
  for (std::size_t i = 0; i < rig.handles.size(); ++i) {
    PointHandle& h = rig.handles[i];
    h.translate = pose.handles[i].translate;
    h.rotate_deg = pose.handles[i].rotate_deg;
    h.scale = pose.handles[i].scale;
  }
  if (rig.has_cage()) {
    rig.cage.target.resize(rig.cage.rest.size());
    for (std::size_t v = 0; v < rig.cage.rest.size(); ++v) rig.cage.target[v] = rig.cage.rest[v] + pose.cage[v];
  }
}

int frame_count(const Animation& anim) {
  const double n = std::floor(anim.length() * anim.fps + 1e-9);
  if (!(n >= 0)) return 1;
  return n >= kMaxAnimationFrames ? kMaxAnimationFrames : int(n) + 1;
}

}  // namespace dcshape

namespace dcshape {

Keyframe key_of_rig(const Rig& posed, double t, Interpolation interpolation) {
  Keyframe k;
  k.time = t;
  k.interpolation = interpolation;
  for (const PointHandle& h : posed.handles)
    k.handles.push_back(h.pin ? HandlePose{} : HandlePose{h.translate, h.rotate_deg, h.scale});
  const bool moved = posed.cage.target.size() == posed.cage.rest.size();
  for (std::size_t v = 0; v < posed.cage.rest.size(); ++v)
    k.cage.push_back(moved ? posed.cage.target[v] - posed.cage.rest[v] : Vec2{});
  return k;
}

int key_near(const Animation& anim, double t, double tolerance) {
  int best = -1;
  double best_d = tolerance;
  for (std::size_t k = 0; k < anim.keys.size(); ++k) {
    const double d = std::fabs(anim.keys[k].time - t);
    if (d <= best_d) {
      best = int(k);
      best_d = d;
    }
  }
  return best;
}

namespace {

Status check_time(double t, const char* what) {
  if (!(std::isfinite(t) && t >= 0 && t <= 1e6))
    return Error{std::string(what) + ": the time must be in [0, 10^6] seconds"};
  return {};
}

Status check_key(const Animation& anim, const Keyframe& key) {
  if (Status ok = check_time(key.time, "key"); !ok) return ok;
  if (key.handles.size() != anim.rig.handles.size())
    return Error{"key: " + std::to_string(key.handles.size()) + " handles, the rig has " +
                 std::to_string(anim.rig.handles.size())};
  if (key.cage.size() != anim.rig.cage.rest.size())
    return Error{"key: " + std::to_string(key.cage.size()) + " cage vertices, the rig has " +
                 std::to_string(anim.rig.cage.rest.size())};
  for (std::size_t i = 0; i < key.handles.size(); ++i) {
    const HandlePose& h = key.handles[i];
    const std::string at = "key: handles[" + std::to_string(i) + "]";
    if (!is_finite(h.translate) || !std::isfinite(h.rotate_deg)) return Error{at + ": not a finite transform"};
    if (!(h.scale >= 1e-6 && h.scale <= 1e6)) return Error{at + ".scale: must be in [10^-6, 10^6]"};
  }
  for (std::size_t v = 0; v < key.cage.size(); ++v)
    if (!is_finite(key.cage[v])) return Error{"key: cage[" + std::to_string(v) + "]: not a finite translate"};
  return {};
}

int sorted_place(const Animation& anim, double t) {
  int k = 0;
  while (k < int(anim.keys.size()) && anim.keys[std::size_t(k)].time < t) ++k;
  return k;
}

}  // namespace

Result<int> put_key(Animation& anim, Keyframe key) {
  if (Status ok = check_key(anim, key); !ok) return ok.error();
  if (std::max(anim.duration, key.time) * anim.fps >= double(kMaxAnimationFrames))
    return Error{"key: at " + std::to_string(key.time) + " s the animation would have more than " +
                 std::to_string(kMaxAnimationFrames) + " frames"};
  const int near = key_near(anim, key.time, key_tolerance(anim));
  if (near >= 0) anim.keys.erase(anim.keys.begin() + near);  // replaced (keys closer than that stay apart)
  const int k = sorted_place(anim, key.time);
  anim.keys.insert(anim.keys.begin() + k, std::move(key));
  return k;
}

Status remove_key(Animation& anim, int k) {
  if (k < 0 || k >= int(anim.keys.size()))
    return Error{"key " + std::to_string(k) + ": there are " + std::to_string(anim.keys.size()) + " keys"};
  if (anim.keys.size() == 1) return Error{"key " + std::to_string(k) + ": the last key cannot go (an animation has at least one)"};
  anim.keys.erase(anim.keys.begin() + k);
  return {};
}

Result<int> move_key(Animation& anim, int k, double t) {
  if (k < 0 || k >= int(anim.keys.size()))
    return Error{"key " + std::to_string(k) + ": there are " + std::to_string(anim.keys.size()) + " keys"};
  if (Status ok = check_time(t, "move key"); !ok) return ok.error();
  if (std::max(anim.duration, t) * anim.fps >= double(kMaxAnimationFrames))
    return Error{"move key: at " + std::to_string(t) + " s the animation would have more than " +
                 std::to_string(kMaxAnimationFrames) + " frames"};
  for (std::size_t j = 0; j < anim.keys.size(); ++j)
    if (int(j) != k && std::fabs(anim.keys[j].time - t) < key_tolerance(anim))
      return Error{"move key: key " + std::to_string(j) + " is already at " + std::to_string(anim.keys[j].time) + " s"};
  Keyframe key = std::move(anim.keys[std::size_t(k)]);
  anim.keys.erase(anim.keys.begin() + k);
  key.time = t;
  const int at = sorted_place(anim, t);
  anim.keys.insert(anim.keys.begin() + at, std::move(key));
  return at;
}

}  // namespace dcshape
