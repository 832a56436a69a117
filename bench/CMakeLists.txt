# benchmarks (filled in by the render issue)
