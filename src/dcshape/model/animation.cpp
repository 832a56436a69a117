#include "dcshape/model/animation.h"

#include <algorithm>
#include <cmath>

namespace dcshape {

namespace {

// The values of one channel (x, y, angle or log scale) at every key.
template <class Get>
std::vector<double> channel(const Animation& a, Get&& get) {
  std::vector<double> v;
  v.reserve(a.keys.size());
  for (const Keyframe& k : a.keys) v.push_back(get(k));
  return v;
}

// The Catmull–Rom tangent at key k (units per second).
double tangent(const std::vector<Keyframe>& keys, const std::vector<double>& v, std::size_t k) {
  const std::size_t n = keys.size();
  if (n < 2) return 0.0;
  const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 == n ? n - 1 : k + 1;
  const double dt = keys[b].time - keys[a].time;
  return dt > 0 ? (v[b] - v[a]) / dt : 0.0;
}

// The channel's value at time t in the span from key k to k + 1.
double value_in_span(const std::vector<Keyframe>& keys, const std::vector<double>& v, std::size_t k, double t) {
  const Keyframe& k0 = keys[k];
  const Keyframe& k1 = keys[k + 1];
  const double h = k1.time - k0.time;
  const double u = h > 0 ? std::clamp((t - k0.time) / h, 0.0, 1.0) : 1.0;
  switch (k0.interpolation) {
    case Interpolation::kConstant: return u >= 1.0 ? v[k + 1] : v[k];
    case Interpolation::kLinear: return v[k] + (v[k + 1] - v[k]) * u;
    case Interpolation::kSmooth: {
      const double u2 = u * u, u3 = u2 * u;
      const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
      return h00 * v[k] + h10 * h * tangent(keys, v, k) + h01 * v[k + 1] + h11 * h * tangent(keys, v, k + 1);
    }
  }
  return v[k];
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

Rig pose_at(const Animation& anim, double t) {
  Rig rig = anim.rig;
  const std::vector<Keyframe>& keys = anim.keys;
  if (keys.empty()) return rig;
  // The span: the last key at or before t (before the first key: the first; after the last:
  // the last, held).
  std::size_t k = 0;
  while (k + 1 < keys.size() && keys[k + 1].time <= t) ++k;
  const bool held = t <= keys.front().time || k + 1 == keys.size();
  auto at = [&](auto&& get) {
    const std::vector<double> v = channel(anim, get);
    return held ? v[t <= keys.front().time ? 0 : k] : value_in_span(keys, v, k, t);
  };
  for (std::size_t i = 0; i < rig.handles.size(); ++i) {
    PointHandle& h = rig.handles[i];
    if (h.pin) {
      h.translate = {};
      h.rotate_deg = 0.0;
      h.scale = 1.0;
      continue;
    }
    h.translate.x = at([i](const Keyframe& key) { return key.handles[i].translate.x; });
    h.translate.y = at([i](const Keyframe& key) { return key.handles[i].translate.y; });
    h.rotate_deg = at([i](const Keyframe& key) { return key.handles[i].rotate_deg; });
    h.scale = std::exp(at([i](const Keyframe& key) { return std::log(key.handles[i].scale); }));
  }
  if (rig.has_cage()) {
    rig.cage.target.resize(rig.cage.rest.size());
    for (std::size_t v = 0; v < rig.cage.rest.size(); ++v) {
      const Vec2 d{at([v](const Keyframe& key) { return key.cage[v].x; }), at([v](const Keyframe& key) { return key.cage[v].y; })};
      rig.cage.target[v] = rig.cage.rest[v] + d;
    }
  }
  return rig;
}

int frame_count(const Animation& anim) {
  const double n = std::floor(anim.length() * anim.fps + 1e-9);
  if (!(n >= 0)) return 1;
  return n >= kMaxAnimationFrames ? kMaxAnimationFrames : int(n) + 1;
}

}  // namespace dcshape
