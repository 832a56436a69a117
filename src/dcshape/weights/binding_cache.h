// A binding cached on disk beside its rig: reused while the document's geometry, the handles'
// rest positions and the bind options are unchanged, rebuilt (and rewritten) otherwise.
//
// Index: default_binding_path · CachedBinding · load_or_bind.
#pragma once

#include <memory>
#include <string>

#include "dcshape/weights/binding.h"

namespace dcshape {

/// The cache file of a rig: the rig's path with its extension replaced by ".dcbind"
/// ("shapes/rig.json" → "shapes/rig.dcbind"; no extension: ".dcbind" appended).
std::string default_binding_path(const std::string& rig_path);

struct CachedBinding {
  std::shared_ptr<const Binding> binding;
  bool from_cache = false;  ///< true: read from the cache, no binding computed
  BindReport report;        ///< of the bind (zeros when from_cache)
  double load_seconds = 0;  ///< reading the cache (when from_cache)
  /// Why the cache was not used or not written ("…: made for another document"), empty if it was.
  std::string note;
};

/// Returns the binding in `cache_path` if it matches `doc`, `rig` and `options`; otherwise binds
/// and, if `cache_path` is not empty, writes the result there (atomically; a failed write is
/// reported in `note`, not an error). An unreadable or stale cache is never an error either.
Result<CachedBinding> load_or_bind(const Document& doc, const Rig& rig, const BindOptions& options,
                                   const std::string& cache_path, const BindProgress& progress = {},
                                   const std::string& name = "rig");

}  // namespace dcshape
