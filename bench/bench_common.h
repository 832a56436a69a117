// Shared pieces of the benchmark programs: machine name, peak memory, medians, timing, one
// forked process per dataset (dcshape/util/measure.h, also used by `dcshape bench`).
#pragma once

#include "dcshape/util/measure.h"

namespace dcshape::bench {

using dcshape::kBuildType;
using dcshape::machine_name;
using dcshape::median;
using dcshape::now_ms;
using dcshape::peak_rss_mb;
using dcshape::run_in_child;

}  // namespace dcshape::bench
