// The colour fit: the knot colours whose render is nearest the picture, by least squares with
// the renderer as the operator (Paige & Saunders 1982, LSQR, on M of trace/stop_operator.h).
//
// min_c ‖M c − picture‖² (+ damp² ‖c − c₀‖²): R, G and B are three problems with the same
// operator, run side by side (each has its own scalars), so every iteration costs one M and one
// Mᵀ for all three. The start c₀ is the picture averaged over the pixels next to each knot
// (initial_knot_colors): most of the fit is already there, and LSQR corrects what the diffusion
// does between the curves.
#pragma once

#include <atomic>
#include <functional>

#include "dcshape/render/image.h"
#include "dcshape/trace/stop_operator.h"
#include "dcshape/util/result.h"

namespace dcshape {

struct ColorFitOptions {
  int iterations = 24;  ///< LSQR iterations in all (each one M and one Mᵀ)
  /// The iterations are split into this many rounds, each from the colours of the last clamped
  /// to [0, 1], with the knots held at a bound that the fit pushes outward (an active set).
  int rounds = 3;
  /// Weight λ of the knots' differences along each side: the fit minimizes ‖M c − picture‖² +
  /// λ² Σ ‖c_{k+1} − c_k‖² over consecutive knots of a side, which keeps neighbouring stops from
  /// trading colour against each other where the picture cannot tell them apart. 0: none.
  double smoothness = 0.0;
  /// Tikhonov damping toward the start (in the units of the picture's values per knot): 0 is
  /// the plain least-squares fit.
  double damp = 0.0;
  /// Stop early when an iteration lowers the residual's estimated norm by less than this
  /// fraction in every channel.
  double min_improvement = 1e-3;
  /// If set: read after every iteration; once true the fit stops with the colours reached
  /// (ColorFitReport::cancelled).
  const std::atomic<bool>* cancel = nullptr;
  /// Called after every iteration with its number and the residual's RMS estimate (all
  /// channels, picture units); may be empty.
  std::function<void(int iteration, double rms)> on_iteration;
};

struct ColorFitReport {
  int iterations = 0;
  double rms_start = 0.0;  ///< RMS of M c₀ − picture over the pixels and channels
  double rms_end = 0.0;    ///< LSQR's estimate of the final RMS (before clamping to [0, 1])
  bool cancelled = false;
};

/// The start of the fit: for each knot, the picture's colour averaged over the pixels whose
/// Dirichlet terms read it, by those terms' weights (what the render pins next to the curve).
/// A knot no pixel reads (a short path between pixel centres) takes the value of its side's
/// nearest knot that has one, or the picture's mean. `picture`: width × height × 3, [0, 1].
KnotColors initial_knot_colors(const StopOperator& op, const KnotSet& knots, const Image& picture);

/// The knots that keep each side's colours within `tolerance` (colour units, any channel) of
/// what the fitted colours `c` give between knots, by Douglas–Peucker along the side (its first
/// and last knots always kept): a side of one colour keeps one knot. Returns the new knots, and
/// their colours in `kept` (K' × 3).
KnotSet thin_knots(const KnotSet& knots, const KnotColors& c, double tolerance, KnotColors& kept);

/// Fits `c` (K × 3, in/out: the start on entry, the fit on return, clamped to [0, 1]) to
/// `picture` (the operator's width × height × 3, [0, 1]).
/// `knots`: those the operator was prepared with (for the smoothness term).
ColorFitReport fit_colors(StopOperator& op, const KnotSet& knots, const Image& picture, KnotColors& c,
                          const ColorFitOptions& options = {});

}  // namespace dcshape
