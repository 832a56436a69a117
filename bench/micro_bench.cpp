// Micro-benchmarks of the model and format routines (Google Benchmark). Each routine runs beside
// a plain baseline in the same run, so the ratio means something on a busy machine:
//   closest_point            vs  dense sampling of 1024 points (no refinement)
//   find_topology (grid)     vs  all-pairs endpoint clustering
//   parse_curveset_xml       (poivron, roses)
//
//   ./build/release/bench/micro_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <random>

#include "dcshape/formats/atomic_file.h"
#include "dcshape/formats/curveset_xml.h"
#include "dcshape/formats/document_io.h"
#include "dcshape/model/cubic.h"
#include "dcshape/model/junctions.h"

namespace dcshape {
namespace {

std::vector<std::pair<Cubic, Vec2>> random_queries(int n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 512.0);
  std::vector<std::pair<Cubic, Vec2>> q;
  for (int i = 0; i < n; ++i) q.push_back({Cubic{{Vec2{u(rng), u(rng)}, Vec2{u(rng), u(rng)}, Vec2{u(rng), u(rng)}, Vec2{u(rng), u(rng)}}}, Vec2{u(rng), u(rng)}});
  return q;
}

void BM_ClosestPoint(benchmark::State& state) {
  const auto q = random_queries(1024);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [c, p] = q[i++ & 1023];
    benchmark::DoNotOptimize(closest_point(c, p));
  }
}
BENCHMARK(BM_ClosestPoint);

void BM_ClosestPointDenseSamplingBaseline(benchmark::State& state) {
  const auto q = random_queries(1024);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [c, p] = q[i++ & 1023];
    double best = 1e300;
    for (int k = 0; k <= 1024; ++k) best = std::min(best, squared_norm(c.eval(k / 1024.0) - p));
    benchmark::DoNotOptimize(best);
  }
}
BENCHMARK(BM_ClosestPointDenseSamplingBaseline);

const Document& roses() {
  static const Document doc = [] {
    Result<LoadedDocument> d = load_document(DCSHAPE_DATA_DIR "/examples/roses.xml");
    return d ? d->document : Document{};
  }();
  return doc;
}

void BM_FindTopologyRoses(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(find_topology(roses()));
}
BENCHMARK(BM_FindTopologyRoses)->Unit(benchmark::kMillisecond);

// Baseline: every pair of endpoints compared (what the spatial grid avoids).
void BM_EndpointPairsBaseline(benchmark::State& state) {
  std::vector<Vec2> ends;
  for (const Path& p : roses().paths)
    if (p.segment_count() > 0) {
      ends.push_back(p.points.front());
      ends.push_back(p.points.back());
    }
  for (auto _ : state) {
    std::size_t close = 0;
    for (std::size_t a = 0; a < ends.size(); ++a)
      for (std::size_t b = a + 1; b < ends.size(); ++b) close += squared_norm(ends[a] - ends[b]) <= 0.25;
    benchmark::DoNotOptimize(close);
  }
}
BENCHMARK(BM_EndpointPairsBaseline)->Unit(benchmark::kMillisecond);

void BM_ParseCurveSetXml(benchmark::State& state, const char* name) {
  Result<std::string> text = read_file(std::string(DCSHAPE_DATA_DIR "/examples/") + name);
  if (!text) {
    state.SkipWithError(text.error().message.c_str());
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(parse_curveset_xml(*text, name));
  state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(text->size()));
}
BENCHMARK_CAPTURE(BM_ParseCurveSetXml, poivron, "poivron.xml")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ParseCurveSetXml, roses, "roses.xml")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dcshape

BENCHMARK_MAIN();
