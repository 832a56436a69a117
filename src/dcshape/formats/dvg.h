// DVG: the "Diffusion Vector Graphics" text format of harry75369/DiffusionCurves (Chaoya Li,
// 2014; its doc/file-format.md), see docs/formats.md.
//
//   [
//     { id: 0,
//       control: [(x,y),(x,y),...],        control points, fractions of the canvas
//       lcolor: [(r,g,b,t),...],           left colours at curve parameter t, all in [0, 1]
//       rcolor: [(r,g,b,t),...],
//       blur: [(s,t),...] }                blur s ∈ [0, 1] at t
//     ...
//   ]
// Two spellings are read: keys bare and lists bare (the Haskell program's, haskell/data/*.dvg),
// or keys quoted and each list inside a string (the Python program's, read with json.load and
// eval). Objects may be separated by commas or not (the Haskell parser takes none), and `--`
// starts a comment to the end of the line (the Haskell lexer's).
//
// Mapping, as the original programs draw (python/main.py: x·w, y·h on a 100 × 75 canvas, the
// image flipped top to bottom when saved, so y points up):
// - a point (x, y) is the pixel (x·W, (1 − y)·H) of a W × H canvas; W × H is the file's
//   `-- dcshape canvas W H` comment when it has one (dcshape writes it), else 100 × 75;
// - 4, 7, ... points (3m+1) are m cubic segments; 2 and 3 points a line and a quadratic, read
//   as the cubic each is exactly. (The original programs evaluate all the points as one Bézier
//   of degree n−1, which is the same curve for n ≤ 4 only.)
// - t ∈ [0, 1] is uniform over the segments: u = t·m; colours 0..1 are read as 0..255;
// - blur s is a fraction of the canvas like x and y: σ = s·min(W, H) pixels.
// - "(0,5,0.5)" in a blur list, three numbers where (s, t) are expected and the first two whole,
//   is the typo of the Python sample (python/sample-01.dvg): read as (0.5, 0.5), with a warning
//   naming the line.
//
// Error messages read "file.dvg:LINE: curve N: problem" (N counts from 1 in file order).
#pragma once

#include <string>
#include <string_view>

#include "dcshape/formats/curveset_xml.h"
#include "dcshape/formats/foreign_text.h"
#include "dcshape/util/result.h"

namespace dcshape {

/// The canvas of a .dvg without a canvas comment: that of harry75369's Python program.
inline constexpr int kDvgDefaultWidth = 100;
inline constexpr int kDvgDefaultHeight = 75;

/// The comment the writer puts after the opening '[' (the Haskell lexer skips it).
inline constexpr std::string_view kDvgCanvasComment = "-- dcshape canvas";

/// Parses .dvg text (either spelling). `name` is used in messages. Warnings: the decimal-comma
/// repair, and the default canvas when the file names none.
Result<ForeignDocument> parse_dvg(std::string_view text, const std::string& name,
                                  const ReadLimits& limits = {});

/// Writes `doc` as .dvg in the Haskell program's spelling (bare keys and lists, no commas
/// between curves), with the canvas comment. Numbers to 15 significant digits, so that a .dvg
/// read and written again gives back the numbers it had (to 15 digits). `lost` names what the
/// format cannot hold: Neumann sides (written without colours: black), groups, kept attributes
/// and elements, the junction structure, paths of more than one segment (which the original
/// programs would draw as one Bézier of degree 3m). `doc` should pass save_document's checks.
ForeignText write_dvg(const Document& doc);

}  // namespace dcshape
