// Shared by the fuzz targets: a check that libFuzzer records as a crash, the limits the XML
// targets read with, and what a user does next with a document that was read successfully
// (dcshape info's queries, the geometry the renderer and the editor use, saving it again).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "dcshape/formats/curveset_xml.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/model/cubic.h"
#include "dcshape/model/document.h"
#include "dcshape/model/junctions.h"

namespace dcshape::fuzz {

/// A violated property: print it and abort, which libFuzzer reports as a crash with the input.
[[noreturn]] inline void fail(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "fuzz check failed: %s\n%s\n", what, detail.c_str());
  std::abort();
}
#define DCSHAPE_FUZZ_CHECK(cond, detail)                 \
  do {                                                   \
    if (!(cond)) ::dcshape::fuzz::fail(#cond, (detail)); \
  } while (0)

/// The readers' own defaults, except the totals: low enough that an input of a few kilobytes
/// can reach the "more than N control points / stops" errors too.
inline ReadLimits fuzz_limits() {
  ReadLimits limits;
  limits.max_control_points = 2000;
  limits.max_stops = 2000;
  return limits;
}

/// Every error message names the file first, as the apps print it.
inline void check_message(const Error& error, const std::string& name) {
  DCSHAPE_FUZZ_CHECK(error.message.rfind(name + ":", 0) == 0, error.message);
  DCSHAPE_FUZZ_CHECK(error.message.size() > name.size() + 2, error.message);
}

/// What dcshape info, the renderer and the editor ask of a document just read. The geometry
/// checks are oracles that hold for any finite cubic: the tight box contains the curve, the arc
/// length lies between the chord and the control polygon, the closest point is no farther than
/// either end.
inline void exercise(const Document& doc) {
  const Topology topo = find_topology(doc);
  std::size_t joints = 0;
  for (const Path& p : doc.paths)
    joints += static_cast<std::size_t>(std::max(p.segment_count() - 1, 0));
  DCSHAPE_FUZZ_CHECK(topo.joints.size() == joints, "joint count");
  for (const Junction& j : topo.junctions) {
    DCSHAPE_FUZZ_CHECK(j.ends.size() >= 2, "a junction of fewer than two ends");
    for (const PathEnd& e : j.ends) {
      DCSHAPE_FUZZ_CHECK(e.path >= 0 && static_cast<std::size_t>(e.path) < doc.paths.size(),
                         "junction end out of range");
    }
  }
  (void)topo.smooth_junction_count();
  (void)topo.smooth_joint_count();
  (void)doc.closed_path_count();
  (void)doc.control_bounds();
  (void)doc.color_stop_count();
  (void)doc.blur_stop_count();

  // Geometry is the costly part: a bounded number of segments per input keeps runs fast.
  int budget = 64;
  const Vec2 centre{0.5 * doc.width, 0.5 * doc.height};
  for (const Path& path : doc.paths) {
    const int m = path.segment_count();
    for (const auto* stops : {&path.left, &path.right}) {
      for (const ColorStop& s : *stops) {
        DCSHAPE_FUZZ_CHECK(s.u >= 0.0 && s.u <= m, "stop outside [0, m]");
        const Rgb c = interpolate_color(*stops, s.u + 0.25);
        for (const double v : {c.r, c.g, c.b}) {
          DCSHAPE_FUZZ_CHECK(v >= -1e-9 && v <= 255.0 + 1e-9, "interpolated colour outside 0..255");
        }
      }
    }
    for (const BlurStop& b : path.blur) {
      DCSHAPE_FUZZ_CHECK(path.blur_at(b.u) >= 0.0, "negative interpolated blur");
    }
    for (int s = 0; s < m && budget > 0; ++s, --budget) {
      const Cubic c = path.segment(s);
      const double scale =
          1.0 + std::max({std::abs(c.p[0].x), std::abs(c.p[0].y), std::abs(c.p[1].x),
                          std::abs(c.p[1].y), std::abs(c.p[2].x), std::abs(c.p[2].y),
                          std::abs(c.p[3].x), std::abs(c.p[3].y)});
      const double slack = 1e-9 * scale;
      const Box2 box = c.bounds();
      for (const double t : {0.125, 0.5, 0.875}) {
        const Vec2 q = c.eval(t);
        DCSHAPE_FUZZ_CHECK(q.x >= box.min.x - slack && q.x <= box.max.x + slack &&
                               q.y >= box.min.y - slack && q.y <= box.max.y + slack,
                           "Cubic::bounds misses a point of the curve");
      }
      const double length = c.arc_length();
      const double chord = distance(c.p[0], c.p[3]);
      const double polygon =
          distance(c.p[0], c.p[1]) + distance(c.p[1], c.p[2]) + distance(c.p[2], c.p[3]);
      DCSHAPE_FUZZ_CHECK(length >= chord - slack && length <= polygon + slack,
                         "arc length outside [chord, control polygon]");
      const ClosestPoint cp = closest_point(c, centre);
      DCSHAPE_FUZZ_CHECK(cp.t >= 0.0 && cp.t <= 1.0, "closest point parameter outside [0, 1]");
      DCSHAPE_FUZZ_CHECK(cp.distance <= distance(c.p[0], centre) + slack &&
                             cp.distance <= distance(c.p[3], centre) + slack,
                         "closest point farther than an end");
    }
  }
}

/// `b` is `a` read back from write_curveset_xml(a): coordinates, colours, blur, flags and kept
/// attributes and elements exactly; stop positions to the writer's 1e-9 rounding of globalID.
inline void check_same_document(const Document& a, const Document& b) {
  DCSHAPE_FUZZ_CHECK(a.width == b.width && a.height == b.height, "canvas changed");
  DCSHAPE_FUZZ_CHECK(a.kept_attributes == b.kept_attributes, "root attributes changed");
  DCSHAPE_FUZZ_CHECK(a.paths.size() == b.paths.size(), "path count changed");
  auto near = [](double u, double v) { return std::abs(u - v) <= 1e-9 * (1.0 + std::abs(u)); };
  for (std::size_t i = 0; i < a.paths.size(); ++i) {
    const Path& p = a.paths[i];
    const Path& q = b.paths[i];
    const std::string where = "path " + std::to_string(i);
    DCSHAPE_FUZZ_CHECK(p.points == q.points, where + ": control points changed");
    DCSHAPE_FUZZ_CHECK(p.left_neumann == q.left_neumann && p.right_neumann == q.right_neumann,
                       where + ": Neumann flags changed");
    DCSHAPE_FUZZ_CHECK(p.kept_attributes == q.kept_attributes, where + ": attributes changed");
    DCSHAPE_FUZZ_CHECK(p.kept_elements == q.kept_elements, where + ": kept elements changed");
    for (const auto& [sp, sq] : {std::pair{&p.left, &q.left}, std::pair{&p.right, &q.right}}) {
      DCSHAPE_FUZZ_CHECK(sp->size() == sq->size(), where + ": colour stop count changed");
      for (std::size_t k = 0; k < sp->size(); ++k) {
        DCSHAPE_FUZZ_CHECK(near((*sp)[k].u, (*sq)[k].u) && (*sp)[k].color == (*sq)[k].color,
                           where + ": colour stop " + std::to_string(k) + " changed");
      }
    }
    DCSHAPE_FUZZ_CHECK(p.blur.size() == q.blur.size(), where + ": blur stop count changed");
    for (std::size_t k = 0; k < p.blur.size(); ++k) {
      DCSHAPE_FUZZ_CHECK(near(p.blur[k].u, q.blur[k].u) && p.blur[k].sigma == q.blur[k].sigma,
                         where + ": blur stop " + std::to_string(k) + " changed");
    }
  }
}

/// Saving what was read and reading it again, twice: the writer's output must parse and give back
/// the same document.
inline void check_round_trip(const Document& doc) {
  const std::string text = write_curveset_xml(doc);
  const Result<Document> again = parse_curveset_xml(text, "written.xml");
  DCSHAPE_FUZZ_CHECK(again.ok(), again.ok() ? std::string() : again.error().message + "\n" + text);
  check_same_document(doc, *again);
  const std::string twice = write_curveset_xml(*again);
  const Result<Document> third = parse_curveset_xml(twice, "written.xml");
  DCSHAPE_FUZZ_CHECK(third.ok(), third.ok() ? std::string() : third.error().message);
  check_same_document(*again, *third);
}

/// What parse_document adds to a reader's document: the junction structure (the file's, or the
/// one its geometry shows). Everything else is the reader's document exactly; the structure names
/// existing path ends, and saving the loaded document and loading it again gives it back.
inline void check_loaded(const LoadedDocument& loaded, const Document& read) {
  Document bare = loaded.document;
  bare.junctions.reset();
  Document plain = read;
  plain.junctions.reset();
  DCSHAPE_FUZZ_CHECK(bare == plain, "parse_document and the reader disagree");
  DCSHAPE_FUZZ_CHECK(loaded.document.junctions.has_value(), "a loaded document without junctions");
  const JunctionStructure& js = *loaded.document.junctions;
  for (const auto& meeting : js.junctions) {
    for (const PathEnd& e : meeting.ends) {
      DCSHAPE_FUZZ_CHECK(e.path >= 0 && static_cast<std::size_t>(e.path) < read.paths.size(),
                         "a stored junction names a path that is not there");
    }
  }
  const Result<LoadedDocument> again =
      parse_document(write_curveset_xml(loaded.document), "written.xml");
  DCSHAPE_FUZZ_CHECK(again.ok(), again.ok() ? std::string() : again.error().message);
  DCSHAPE_FUZZ_CHECK(again->document.junctions == loaded.document.junctions,
                     "the junctions saved are not the junctions read back");
}

}  // namespace dcshape::fuzz
