// Index: the start (term-weighted averages) · channel-wise vector helpers · LSQR.
#include "dcshape/trace/color_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>

namespace dcshape {

KnotColors initial_knot_colors(const StopOperator& op, const KnotSet& knots, const Image& picture) {
  KnotColors sum;
  std::vector<double> weight;
  op.term_sums(picture, sum, weight);
  Eigen::RowVector3d mean(0, 0, 0);
  const std::size_t n = std::size_t(picture.width) * picture.height;
  for (std::size_t i = 0; i < n; ++i)
    for (int ch = 0; ch < 3; ++ch) mean[ch] += picture.data[i * 3 + ch];
  if (n > 0) mean /= double(n);
  KnotColors c(knots.count, 3);
  auto fill_side = [&](const KnotSet::Side& side) {
    const int K = int(side.u.size());
    int last = -1;  // the last knot with terms, walking forward
    std::vector<int> from(std::size_t(K), -1);
    for (int j = 0; j < K; ++j) {
      const int k = side.first + j;
      if (weight[std::size_t(k)] > 0.0) {
        c.row(k) = sum.row(k) / weight[std::size_t(k)];
        last = j;
      }
      from[std::size_t(j)] = last;
    }
    // Knots without terms: the nearest knot of the side that has them (before or after).
    int next = -1;
    for (int j = K - 1; j >= 0; --j) {
      const int k = side.first + j;
      if (weight[std::size_t(k)] > 0.0) {
        next = j;
        continue;
      }
      const int before = from[std::size_t(j)];
      int src = -1;
      if (before >= 0 && next >= 0)
        src = (side.u[std::size_t(j)] - side.u[std::size_t(before)] <= side.u[std::size_t(next)] - side.u[std::size_t(j)]) ? before : next;
      else
        src = before >= 0 ? before : next;
      if (src >= 0) c.row(k) = c.row(side.first + src);
      else c.row(k) = mean;
    }
  };
  for (std::size_t p = 0; p < knots.left.size(); ++p) {
    fill_side(knots.left[p]);
    fill_side(knots.right[p]);
  }
  return c;
}

KnotSet thin_knots(const KnotSet& knots, const KnotColors& c, double tolerance, KnotColors& kept) {
  KnotSet out;
  out.left.resize(knots.left.size());
  out.right.resize(knots.right.size());
  std::vector<Eigen::RowVector3d> colours;
  auto thin = [&](const KnotSet::Side& side, KnotSet::Side& to) {
    const int n = int(side.u.size());
    auto colour = [&](int j) { return Eigen::RowVector3d(c.row(side.first + j)); };
    std::vector<bool> keep(std::size_t(n), false);
    keep.front() = keep.back() = true;
    // Douglas–Peucker on (u, colour): the knot farthest from the line between two kept ones,
    // kept while it is farther than the tolerance.
    std::vector<std::pair<int, int>> spans{{0, n - 1}};
    while (!spans.empty()) {
      const auto [a, b] = spans.back();
      spans.pop_back();
      int worst = -1;
      double far = tolerance;
      for (int j = a + 1; j < b; ++j) {
        const double t = (side.u[std::size_t(j)] - side.u[std::size_t(a)]) / (side.u[std::size_t(b)] - side.u[std::size_t(a)]);
        const double d = (colour(j) - (colour(a) + t * (colour(b) - colour(a)))).cwiseAbs().maxCoeff();
        if (d > far) far = d, worst = j;
      }
      if (worst < 0) continue;
      keep[std::size_t(worst)] = true;
      spans.push_back({a, worst});
      spans.push_back({worst, b});
    }
    // One colour all along: one knot.
    if (n == 2 && (colour(0) - colour(1)).cwiseAbs().maxCoeff() <= tolerance) keep.back() = false;
    bool uniform = true;
    for (int j = 1; j < n && uniform; ++j) uniform = (colour(j) - colour(0)).cwiseAbs().maxCoeff() <= tolerance;
    for (int j = 0; j < n; ++j)
      if (keep[std::size_t(j)] && (!uniform || j == 0)) {
        to.u.push_back(side.u[std::size_t(j)]);
        colours.push_back(uniform ? Eigen::RowVector3d(c.block(side.first, 0, n, 3).colwise().mean()) : colour(j));
      }
  };
  for (std::size_t p = 0; p < knots.left.size(); ++p) {
    thin(knots.left[p], out.left[p]);
    thin(knots.right[p], out.right[p]);
  }
  out.renumber();
  kept.resize(out.count, 3);
  for (int k = 0; k < out.count; ++k) kept.row(k) = colours[std::size_t(k)];
  return out;
}

namespace {

using Channels = std::array<double, 3>;

Channels norms(const Image& a) {
  Channels s{0, 0, 0};
  const std::size_t n = a.data.size() / 3;
  for (std::size_t i = 0; i < n; ++i)
    for (int ch = 0; ch < 3; ++ch) s[ch] += double(a.data[i * 3 + ch]) * a.data[i * 3 + ch];
  for (double& v : s) v = std::sqrt(v);
  return s;
}

Channels norms(const KnotColors& a) {
  Channels s{0, 0, 0};
  for (int ch = 0; ch < 3; ++ch) s[ch] = a.col(ch).norm();
  return s;
}

// a ← a·diag(1/s) (a channel with s = 0 is left as it is).
void scale(Image& a, const Channels& s) {
  const std::size_t n = a.data.size() / 3;
  for (std::size_t i = 0; i < n; ++i)
    for (int ch = 0; ch < 3; ++ch)
      if (s[ch] > 0.0) a.data[i * 3 + ch] = float(a.data[i * 3 + ch] / s[ch]);
}

void scale(KnotColors& a, const Channels& s) {
  for (int ch = 0; ch < 3; ++ch)
    if (s[ch] > 0.0) a.col(ch) /= s[ch];
}

// The fit's data: the picture's pixels, and the knot-to-knot differences along each side
// scaled by the smoothness (whose target is 0): LSQR runs on [M; λD] c ≈ [picture; 0].
struct Data {
  Image image;
  KnotColors diff;  // one row per pair of consecutive knots of a side
};

class Augmented {
 public:
  Augmented(StopOperator& op, const KnotSet& knots, double smoothness) : op_(op), lambda_(smoothness) {
    if (lambda_ > 0.0)
      for (const auto* sides : {&knots.left, &knots.right})
        for (const KnotSet::Side& side : *sides)
          for (std::size_t j = 1; j < side.u.size(); ++j) pairs_.push_back({side.first + int(j) - 1, side.first + int(j)});
  }
  void apply(const KnotColors& v, Data& out) {
    op_.apply(v, out.image);
    out.diff.resize(Eigen::Index(pairs_.size()), 3);
    for (std::size_t i = 0; i < pairs_.size(); ++i)
      out.diff.row(Eigen::Index(i)) = lambda_ * (v.row(pairs_[i].second) - v.row(pairs_[i].first));
  }
  void apply_transpose(const Data& d, KnotColors& out) {
    op_.apply_transpose(d.image, out);
    for (std::size_t i = 0; i < pairs_.size(); ++i) {
      out.row(pairs_[i].second) += lambda_ * d.diff.row(Eigen::Index(i));
      out.row(pairs_[i].first) -= lambda_ * d.diff.row(Eigen::Index(i));
    }
  }

 private:
  StopOperator& op_;
  double lambda_;
  std::vector<std::pair<int, int>> pairs_;
};

Channels norms(const Data& d) {
  Channels a = norms(d.image);
  for (int ch = 0; ch < 3; ++ch) a[ch] = std::hypot(a[ch], d.diff.col(ch).norm());
  return a;
}

void scale(Data& d, const Channels& s) {
  scale(d.image, s);
  scale(d.diff, s);
}

// One round of LSQR (Paige & Saunders 1982, with damping) for x = c − c₀ from c₀ = c, over the
// knots that `free` (K × 3, 1 or 0) leaves free: the others stay where they are (their
// columns are taken out: v is masked after every transpose). Adds x to c.
struct RoundResult {
  int iterations = 0;
  double rms_start = 0.0, rms_end = 0.0;
  bool cancelled = false;
};

RoundResult lsqr_round(Augmented& A, const Image& picture, KnotColors& c, const KnotColors& free, int iterations,
                       const ColorFitOptions& opt, int done_before) {
  RoundResult rr;
  const double count = double(picture.data.size());
  // u = b − A c₀ (b: the picture, and zero differences).
  Data u;
  A.apply(c, u);
  for (std::size_t i = 0; i < u.image.data.size(); ++i) u.image.data[i] = picture.data[i] - u.image.data[i];
  u.diff = -u.diff;
  const Channels start = norms(u.image);
  rr.rms_start = std::sqrt((start[0] * start[0] + start[1] * start[1] + start[2] * start[2]) / count);
  rr.rms_end = rr.rms_start;
  Channels beta = norms(u);
  scale(u, beta);
  KnotColors v;
  A.apply_transpose(u, v);
  v = v.cwiseProduct(free);
  Channels alpha = norms(v);
  scale(v, alpha);
  KnotColors w = v;
  KnotColors x = KnotColors::Zero(c.rows(), 3);
  Channels phibar = beta, rhobar = alpha;
  bool active[3];
  for (int ch = 0; ch < 3; ++ch) active[ch] = alpha[ch] > 0.0 && beta[ch] > 0.0;
  Data av;
  KnotColors atu;
  for (int it = 0; it < iterations && (active[0] || active[1] || active[2]); ++it) {
    // Bidiagonalization: β u = A v − α u, α v = Aᵀ u − β v.
    A.apply(v, av);
    const std::size_t n = av.image.data.size() / 3;
    for (std::size_t i = 0; i < n; ++i)
      for (int ch = 0; ch < 3; ++ch)
        u.image.data[i * 3 + ch] = float(av.image.data[i * 3 + ch] - alpha[ch] * u.image.data[i * 3 + ch]);
    for (int ch = 0; ch < 3; ++ch) u.diff.col(ch) = av.diff.col(ch) - alpha[ch] * u.diff.col(ch);
    beta = norms(u);
    scale(u, beta);
    A.apply_transpose(u, atu);
    for (int ch = 0; ch < 3; ++ch) v.col(ch) = atu.col(ch).cwiseProduct(free.col(ch)) - beta[ch] * v.col(ch);
    alpha = norms(v);
    scale(v, alpha);
    // The plane rotations (with the damping's first), per channel.
    double rms2 = 0.0;
    for (int ch = 0; ch < 3; ++ch) {
      if (!active[ch]) {
        rms2 += phibar[ch] * phibar[ch];
        continue;
      }
      const double rb1 = std::sqrt(rhobar[ch] * rhobar[ch] + opt.damp * opt.damp);
      const double c1 = rhobar[ch] / rb1;
      phibar[ch] *= c1;
      const double rho = std::sqrt(rb1 * rb1 + beta[ch] * beta[ch]);
      const double cs = rb1 / rho, sn = beta[ch] / rho;
      const double theta = sn * alpha[ch];
      rhobar[ch] = -cs * alpha[ch];
      const double phi = cs * phibar[ch];
      const double before = std::fabs(phibar[ch]);  // φ̄ is signed; ‖r‖ = |φ̄|
      phibar[ch] *= sn;
      x.col(ch) += (phi / rho) * w.col(ch);
      w.col(ch) = v.col(ch) - (theta / rho) * w.col(ch);
      if (!(alpha[ch] > 0.0) || !(beta[ch] > 0.0) || before - std::fabs(phibar[ch]) < opt.min_improvement * before)
        active[ch] = false;
      rms2 += phibar[ch] * phibar[ch];
    }
    rr.iterations = it + 1;
    rr.rms_end = std::sqrt(rms2 / count);
    if (opt.on_iteration) opt.on_iteration(done_before + it + 1, rr.rms_end);
    if (opt.cancel != nullptr && opt.cancel->load(std::memory_order_relaxed)) {
      rr.cancelled = true;
      break;
    }
  }
  c += x;
  return rr;
}

}  // namespace

// Rounds of LSQR, each from the last one's colours clamped to [0, 1]: a knot the clamp holds at
// a bound, and that the residual would push further out, is fixed there for the next round
// (a projected, active-set least squares; the file format's colours are 0 … 255).
ColorFitReport fit_colors(StopOperator& op, const KnotSet& knots, const Image& picture, KnotColors& c, const ColorFitOptions& opt) {
  ColorFitReport report;
  Augmented A(op, knots, opt.smoothness);
  KnotColors free = KnotColors::Ones(c.rows(), 3);
  c = c.cwiseMax(0.0).cwiseMin(1.0);
  const int rounds = std::max(1, opt.rounds);
  for (int round = 0; round < rounds && report.iterations < opt.iterations; ++round) {
    const int budget = round + 1 == rounds ? opt.iterations - report.iterations
                                           : std::max(1, (opt.iterations - report.iterations) / (rounds - round));
    const KnotColors before = c;
    const RoundResult rr = lsqr_round(A, picture, c, free, budget, opt, report.iterations);
    if (round == 0) report.rms_start = rr.rms_start;
    report.iterations += rr.iterations;
    report.rms_end = rr.rms_end;
    if (rr.cancelled) {
      report.cancelled = true;
      break;
    }
    // Knots pushed out of range stay at their bound next round.
    for (Eigen::Index k = 0; k < c.rows(); ++k)
      for (int ch = 0; ch < 3; ++ch) {
        const double v = c(k, ch);
        if ((v <= 0.0 && v < before(k, ch)) || (v >= 1.0 && v > before(k, ch))) free(k, ch) = 0.0;
      }
    c = c.cwiseMax(0.0).cwiseMin(1.0);
    if (rr.iterations < budget) break;  // converged
  }
  return report;
}

}  // namespace dcshape
