// dcshape bench trace: the tracer against its targets (docs/tracing.md): the original
// software's documents beside traces of their PNGs at the same and at twice their segments,
// the photographs of data/photos at several budgets beside sampled colours, and time and peak
// memory by stage from 256² to 2048².
#pragma once

#include <string>
#include <vector>

namespace dcshape::cli {

struct BenchTraceArgs {
  std::vector<std::string> data;          ///< more folders of CurveSetXML documents with their PNGs
  std::string photos;                     ///< the photographs' folder (default: data/photos)
  std::vector<int> budgets{500, 1000, 2000, 4000};
  std::vector<int> sizes{256, 512, 1024, 2048};
  int threads = 0;
  std::string markdown;
  bool json = false;
  bool skip_originals = false, skip_photos = false, skip_scaling = false;
  bool ablations = false;  ///< also the variants of docs/tracing.md (TraceOptions::tuning) on six cases
};

/// Runs the benchmark, prints Markdown (or JSON), returns the exit status (1 if a trace failed).
int run_bench_trace(const BenchTraceArgs& args);

}  // namespace dcshape::cli
