// The roses animation of the animation benchmarks (animate_bench, editor_fps_bench --playback):
// the bundled examples have no roses rig, so it is made here.
#pragma once

#include <algorithm>

#include "dcshape/model/animation.h"
#include "dcshape/model/rig_presets.h"

namespace dcshape::bench {

/// Roses: 8 handles on bench table1's jittered grid; keys at 0, 1, 2, 3, 4 s moving alternate
/// handles by up to 3 % of the canvas and back (smooth).
inline Animation roses_animation(const Document& doc) {
  Animation a;
  a.document = "roses.xml";
  a.rig = grid_handles(doc, 8);
  const double d = 0.03 * std::max(doc.width, doc.height);
  for (int k = 0; k <= 4; ++k) {
    Keyframe key;
    key.time = k;
    for (std::size_t i = 0; i < a.rig.handles.size(); ++i) {
      const double s = (k == 0 || k == 4) ? 0.0 : ((i + std::size_t(k)) % 2 ? 1.0 : -1.0);
      key.handles.push_back(HandlePose{{s * d, 0.5 * s * d}, 3.0 * s, 1.0});
    }
    a.keys.push_back(key);
  }
  a.duration = 4;
  return a;
}

}  // namespace dcshape::bench
