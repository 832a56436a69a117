// Index: the plan (options from the detail level) · the steps of trace(): edges and chains,
// curves within the budget, blur stops, colour stops (fit, thin, fit again), the junction
// structure, the score · trace() of a Picture.
#include "dcshape/trace/tracer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "dcshape/model/junctions.h"
#include "dcshape/render/image_metrics.h"
#include "dcshape/render/renderer.h"
#include "dcshape/trace/budget.h"
#include "dcshape/trace/chains.h"
#include "dcshape/trace/color_fit.h"
#include "dcshape/trace/curve_fit.h"
#include "dcshape/trace/edge_blur.h"
#include "dcshape/trace/edges.h"
#include "dcshape/trace/knots.h"
#include "dcshape/trace/stop_operator.h"
#include "dcshape/util/thread_pool.h"

namespace dcshape {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// What the detail level sets (docs/tracing.md has the table).
struct Plan {
  double detail = 0.5;
  EdgeOptions edges;
  ChainOptions chains;
  CurveFitOptions curves;
  double knot_spacing = 6.0;            // pixels of arc between the first fit's colour knots
  double thin_tolerance = 10.0 / 255.0;  // colour units: the thinned stops keep the fit this well
  double smoothness = 2.0;              // of the first fit (trace/color_fit.h), so that thinning finds few stops
  int fit_iterations = 30;              // the first fit (dense knots), in 3 rounds
  int refit_iterations = 15;            // the second (thinned knots), in 2 rounds
};

Plan plan_for(const TraceOptions& o) {
  Plan p;
  // Unset: 0.5, or with a budget 1 (find every edge there is and let the budget choose).
  p.detail = o.detail >= 0.0 ? o.detail : (o.max_segments > 0 ? 1.0 : 0.5);
  const double d = p.detail;
  p.edges.high = 0.08 * std::pow(0.1, d);  // 0.08 … 0.008 colour units per pixel
  p.edges.low = 0.4 * p.edges.high;
  p.curves.tolerance = 1.6 - 1.0 * d;       // 1.6 … 0.6 px
  p.chains.min_pixels = int(std::lround(10 - 6 * d));
  p.knot_spacing = 10.0 - 6.0 * d;          // 10 … 4 px
  p.thin_tolerance = (o.tuning.stop_tolerance >= 0 ? o.tuning.stop_tolerance : 14.0 - 8.0 * d) / 255.0;
  p.smoothness = o.tuning.smoothness >= 0 ? o.tuning.smoothness : 3.0 - 2.0 * d;
  return p;
}

class Tracer {
 public:
  Tracer(const Image& picture, const TraceOptions& options)
      : picture_(picture), options_(options), plan_(plan_for(options)),
        pool_(std::make_shared<ThreadPool>(options.threads)) {}

  Result<TraceResult> run() {
    const auto start = Clock::now();
    Document& doc = result_.document;
    doc.width = picture_.width;
    doc.height = picture_.height;
    TraceReport& report = result_.report;
    report.width = picture_.width;
    report.height = picture_.height;
    report.detail = plan_.detail;

    stage("edges", 0.0);
    edges_ = detect_edges(picture_, plan_.edges);
    for (std::uint8_t e : edges_.edge) report.edge_pixels += e;
    if (Status s = next("chains", 0.04); !s) return s.error();
    graph_ = link_edges(edges_, plan_.chains);
    report.chains = int(graph_.chains.size());
    if (Status s = next("curves", 0.06); !s) return s.error();
    choose_curves();
    report.chains_kept = int(doc.paths.size());
    if (Status s = next("blur", 0.1); !s) return s.error();
    if (options_.blur) set_blur();
    if (Status s = next("colours", 0.11); !s) return s.error();
    if (Status s = fit_stops(); !s) return s.error();
    // Ends that meet are junctions, smooth where the fit made their tangents one.
    doc.junctions = structure_of(find_topology(doc));
    // A picture without edges is its colour: the document's background (seen only where no
    // curve crosses the canvas, so it is left black when there are curves).
    if (doc.paths.empty()) doc.background = mean_colour();
    if (Status s = next("score", 0.93); !s) return s.error();
    if (Status s = score(); !s) return s.error();
    finish_stage();

    report.paths = int(doc.paths.size());
    report.segments = doc.segment_count();
    report.closed_paths = doc.closed_path_count();
    report.junctions = int(doc.junctions->junctions.size());
    report.color_stops = doc.color_stop_count();
    report.blur_stops = doc.blur_stop_count();
    report.total_ms = ms_since(start);
    if (options_.progress) options_.progress("done", 1.0);
    return std::move(result_);
  }

 private:
  bool cancelled() const { return options_.cancel != nullptr && options_.cancel->load(std::memory_order_relaxed); }

  void stage(const char* name, double done) {
    stage_name_ = name;
    stage_start_ = Clock::now();
    if (options_.progress) options_.progress(name, done);
  }
  void finish_stage() { result_.report.times.push_back({stage_name_, ms_since(stage_start_)}); }
  Status next(const char* name, double done) {
    finish_stage();
    if (cancelled()) return Error{kTraceCancelled};
    stage(name, done);
    return Status::success();
  }

  Rgb mean_colour() const {
    double m[3] = {0, 0, 0};
    const std::size_t n = std::size_t(picture_.width) * picture_.height;
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) m[c] += picture_.data[i * 3 + std::size_t(c)];
    return Rgb{std::round(m[0] / double(n) * 255.0), std::round(m[1] / double(n) * 255.0), std::round(m[2] / double(n) * 255.0)};
  }

  // Every chain fitted at its own tolerance and, under a budget, at looser ones; the budget
  // (trace/budget.h) chooses which are drawn and how tightly, by their contrast² × length, more
  // for edges that live across scales. A chain's own tolerance is the detail's, scaled down for
  // a strong edge (a strong edge drawn off its place costs more: 0.3 of it where the sides
  // differ by a quarter of the colour range), to 0.2 px at the least.
  void choose_curves() {
    const std::size_t n = graph_.chains.size();
    std::vector<std::vector<FittedPath>> fits(n);
    std::vector<BudgetChoice> choices(n);
    profiles_.assign(n, EdgeProfile{});
    const double base = plan_.curves.tolerance;
    for (std::size_t c = 0; c < n; ++c) {
      const EdgeChain& ch = graph_.chains[c];
      if (ch.points.size() < 2 || ch.length < 1.0) continue;
      profiles_[c] = chain_profile(picture_, ch.points);
      const double life = ch.mean_lifetime / double(plan_.edges.scales.size());
      const double contrast = profiles_[c].contrast;
      BudgetChoice& choice = choices[c];
      choice.value = contrast * contrast * ch.length * (0.25 + life);
      choice.tolerances.push_back(options_.tuning.contrast_tolerance
                                      ? std::clamp(base * 0.075 / std::max(contrast, 0.01), 0.2, base)
                                      : base);
      if (options_.max_segments > 0)
        for (double f : {1.0, 1.6, 2.5, 4.0})
          if (base * f > choice.tolerances.back() * 1.2) choice.tolerances.push_back(base * f);
      for (double tol : choice.tolerances) {
        CurveFitOptions co = plan_.curves;
        co.tolerance = tol;
        fits[c].push_back(fit_chain(ch.points, co));
        choice.segments.push_back(int(fits[c].back().points.size() - 1) / 3);
      }
    }
    const std::vector<int> chosen = choose_within_budget(choices, options_.max_segments);
    Document& doc = result_.document;
    for (std::size_t c = 0; c < n; ++c) {
      if (chosen[c] < 0 || fits[c].empty()) continue;
      Path p;
      p.points = std::move(fits[c][std::size_t(chosen[c])].points);
      doc.paths.push_back(std::move(p));
      chain_of_path_.push_back(c);
    }
  }

  // Each path's blur is its edge's, measured across it on the picture (trace/edge_blur.h),
  // to a tenth of a pixel; an edge too faint to measure, or sharper than a quarter pixel, is
  // sharp.
  void set_blur() {
    for (std::size_t i = 0; i < result_.document.paths.size(); ++i) {
      double sigma = profiles_[chain_of_path_[i]].sigma;
      if (!options_.tuning.blur_from_profile) {
        // The median over the chain's pixels of the two-scale estimate, less the render's own
        // pixel-wide ramp.
        const EdgeChain& ch = graph_.chains[chain_of_path_[i]];
        std::vector<float> b;
        for (std::size_t q : ch.pixels) b.push_back(edges_.blur[q]);
        std::nth_element(b.begin(), b.begin() + std::ptrdiff_t(b.size() / 2), b.end());
        const double m = b[b.size() / 2];
        sigma = std::sqrt(std::max(0.0, m * m - 1.0 / 12.0));
      }
      result_.document.paths[i].blur = {BlurStop{0.0, sigma >= 0.25 ? std::round(sigma * 10.0) / 10.0 : 0.0}};
    }
  }

  // The colour stops: knots every few pixels fitted by least squares through the renderer
  // (with its blur), thinned to where the colour changes, fitted again; then written as the
  // files hold them, integers 0 … 255.
  Status fit_stops() {
    Document& doc = result_.document;
    if (doc.paths.empty()) return Status::success();
    const KnotSet dense = knots_by_arc_length(doc, plan_.knot_spacing);
    StopOperatorOptions so;
    if (options_.blur) {
      Result<std::vector<float>> sigma = blur_field(doc, pool_);
      if (!sigma) return sigma.error();
      so.sigma = std::move(*sigma);
    }
    StopOperator op(pool_);
    if (Status s = op.prepare(doc, dense, so); !s) return s;
    KnotColors c = initial_knot_colors(op, dense, picture_);
    const int total = plan_.fit_iterations + plan_.refit_iterations;
    ColorFitOptions fo;
    fo.cancel = options_.cancel;
    fo.iterations = plan_.fit_iterations;
    fo.rounds = std::max(1, options_.tuning.fit_rounds);
    fo.smoothness = plan_.smoothness;
    int done_before = 0;
    fo.on_iteration = [&](int it, double) {
      if (options_.progress) options_.progress("colours", 0.11 + 0.82 * double(done_before + it) / total);
    };
    if (options_.fit_colours) {
      const ColorFitReport fr = fit_colors(op, dense, picture_, c, fo);
      if (fr.cancelled) return Error{kTraceCancelled};
      result_.report.fit_iterations += fr.iterations;
    }
    KnotColors thin;
    const KnotSet knots = thin_knots(dense, c, plan_.thin_tolerance, thin);
    c = std::move(thin);
    if (options_.fit_colours) {
      if (Status s = op.prepare(doc, knots, so); !s) return s;
      fo.iterations = plan_.refit_iterations;
      fo.rounds = 2;
      fo.smoothness = 0.0;  // the thinned knots fit freely
      done_before = plan_.fit_iterations;
      const ColorFitReport fr = fit_colors(op, knots, picture_, c, fo);
      if (fr.cancelled) return Error{kTraceCancelled};
      result_.report.fit_iterations += fr.iterations;
    }
    for (std::size_t p = 0; p < doc.paths.size(); ++p)
      for (bool right : {false, true}) {
        const KnotSet::Side& side = knots.side(int(p), right);
        std::vector<ColorStop>& stops = right ? doc.paths[p].right : doc.paths[p].left;
        stops.clear();
        for (std::size_t j = 0; j < side.u.size(); ++j) {
          const auto row = c.row(side.first + Eigen::Index(j));
          stops.push_back({side.u[j], Rgb{std::round(row[0] * 255.0), std::round(row[1] * 255.0), std::round(row[2] * 255.0)}});
        }
        drop_redundant(stops);
      }
    return Status::success();
  }

  // Stops that the ones beside them give anyway (within half a level, so the render cannot
  // tell), and a side of one colour as one stop.
  static void drop_redundant(std::vector<ColorStop>& stops) {
    auto near = [](const Rgb& a, const Rgb& b) {
      return std::fabs(a.r - b.r) <= 0.5 && std::fabs(a.g - b.g) <= 0.5 && std::fabs(a.b - b.b) <= 0.5;
    };
    std::vector<ColorStop> kept;
    for (std::size_t j = 0; j < stops.size(); ++j) {
      if (!kept.empty() && j + 1 < stops.size()) {
        const ColorStop& a = kept.back();
        const ColorStop& b = stops[j + 1];
        const double t = (stops[j].u - a.u) / (b.u - a.u);
        const Rgb mid{a.color.r + t * (b.color.r - a.color.r), a.color.g + t * (b.color.g - a.color.g), a.color.b + t * (b.color.b - a.color.b)};
        if (near(mid, stops[j].color)) continue;
      }
      kept.push_back(stops[j]);
    }
    if (kept.size() == 2 && near(kept[0].color, kept[1].color)) kept.pop_back();
    stops = std::move(kept);
  }

  Status score() {
    Renderer renderer(pool_);
    RenderOptions ro;
    ro.keep_work_memory = false;
    ro.cancel = options_.cancel;
    Result<Image> img = renderer.render(result_.document, ro);
    if (!img) return img.error().message == kRenderCancelled ? Error{kTraceCancelled} : img.error();
    result_.render = std::move(*img);
    const Image8 a = to_rgb8(picture_, pool_.get()), b = to_rgb8(result_.render, pool_.get());
    result_.report.psnr = psnr_rgb(a, b);
    result_.report.ssim = ssim_rgb(a, b);
    return Status::success();
  }

  const Image& picture_;
  const TraceOptions& options_;
  const Plan plan_;
  std::shared_ptr<ThreadPool> pool_;
  TraceResult result_;
  EdgeMap edges_;
  ChainGraph graph_;
  std::vector<EdgeProfile> profiles_;       // per chain
  std::vector<std::size_t> chain_of_path_;  // per path: its chain
  std::string stage_name_;
  Clock::time_point stage_start_;
};

}  // namespace

Result<TraceResult> trace(const Image& picture, const TraceOptions& options) {
  if (picture.channels != 3)
    return Error{"a picture to trace has 3 channels (R, G, B), not " + std::to_string(picture.channels)};
  if (picture.width < 2 || picture.height < 2)
    return Error{"a picture of " + std::to_string(picture.width) + " × " + std::to_string(picture.height) +
                 " pixels is too small to trace (at least 2 × 2)"};
  if (picture.data.size() != std::size_t(picture.width) * picture.height * 3)
    return Error{"the picture's pixels do not match its size"};
  if (options.max_segments < 0)
    return Error{"the segment budget is " + std::to_string(options.max_segments) + " (at least 1, or 0 for no limit)"};
  if (!(options.detail <= 1.0) || (options.detail < 0.0 && options.detail != kAutoDetail))
    return Error{"the detail level must be between 0 and 1"};
  for (float v : picture.data)
    if (!std::isfinite(v)) return Error{"the picture has a value that is not a number (NaN or infinite)"};
  Image clamped;
  const Image* src = &picture;
  if (std::any_of(picture.data.begin(), picture.data.end(), [](float v) { return v < 0.0f || v > 1.0f; })) {
    clamped = picture;
    for (float& v : clamped.data) v = std::clamp(v, 0.0f, 1.0f);
    src = &clamped;
  }
  return Tracer(*src, options).run();
}

Result<TraceResult> trace(const Picture& picture, const TraceOptions& options) {
  Picture flat = picture;
  flatten_alpha(flat, {float(options.background.r / 255.0), float(options.background.g / 255.0),
                       float(options.background.b / 255.0)});
  Image img;
  img.width = flat.width;
  img.height = flat.height;
  img.channels = 3;
  img.data = std::move(flat.rgb);
  return trace(img, options);
}

}  // namespace dcshape
