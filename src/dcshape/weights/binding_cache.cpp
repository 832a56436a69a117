#include "dcshape/weights/binding_cache.h"

#include <chrono>
#include <filesystem>

namespace dcshape {

std::string default_binding_path(const std::string& rig_path) {
  std::filesystem::path p(rig_path);
  p.replace_extension(".dcbind");
  return p.string();
}

Result<CachedBinding> load_or_bind(const Document& doc, const Rig& rig, const BindOptions& options,
                                   const std::string& cache_path, const BindProgress& progress,
                                   const std::string& name) {
  CachedBinding out;
  std::error_code ec;
  if (!cache_path.empty() && std::filesystem::exists(cache_path, ec)) {
    const auto t0 = std::chrono::steady_clock::now();
    Result<Binding> cached = load_binding(cache_path);
    if (!cached) {
      out.note = cached.error().message + " (rebuilt)";
    } else if (!cached->matches(doc, rig)) {
      out.note = cache_path + ": made for another document or other handles (rebuilt)";
    } else if (!cached->made_with(options)) {
      out.note = cache_path + ": made with other bind options (rebuilt)";
    } else {
      out.binding = std::make_shared<const Binding>(std::move(*cached));
      out.from_cache = true;
      out.load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return out;
    }
  }
  Result<Binding> b = bind(doc, rig, options, &out.report, progress, name);
  if (!b) return b.error();
  if (!cache_path.empty())
    if (Status s = save_binding(*b, cache_path); !s)
      out.note = (out.note.empty() ? "" : out.note + "; ") + "could not cache the binding: " + s.error().message;
  out.binding = std::make_shared<const Binding>(std::move(*b));
  return out;
}

}  // namespace dcshape
