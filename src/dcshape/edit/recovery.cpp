#include "dcshape/edit/recovery.h"

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <system_error>

#include "dcshape/formats/atomic_file.h"
#include "dcshape/formats/curveset_xml.h"
#include "dcshape/formats/rig_json.h"

namespace dcshape {

namespace fs = std::filesystem;

std::string default_recovery_dir() {
  if (const char* d = std::getenv("DCSHAPE_RECOVERY_DIR"); d && *d) return d;
  if (const char* x = std::getenv("XDG_STATE_HOME"); x && *x) return (fs::path(x) / "dcshape" / "recovery").string();
  if (const char* h = std::getenv("HOME"); h && *h) return (fs::path(h) / ".local/state/dcshape/recovery").string();
  std::error_code ec;
  return (fs::temp_directory_path(ec) / "dcshape-recovery").string();
}

RecoveryStore::RecoveryStore(std::string dir) : dir_(std::move(dir)) {}

namespace {

// The document's absolute, normal path (the key of its recovery files); empty for none.
fs::path absolute_document_path(const std::string& document_path) {
  if (document_path.empty()) return {};
  std::error_code ec;
  fs::path abs = fs::absolute(document_path, ec);
  if (ec) abs = document_path;
  return abs.lexically_normal();
}

}  // namespace

std::string RecoveryStore::stem(const std::string& document_path) const {
  if (document_path.empty()) return (fs::path(dir_) / "untitled").string();
  const fs::path abs = absolute_document_path(document_path);
  const std::string key = abs.string();
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (unsigned char c : key) h = (h ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return (fs::path(dir_) / (abs.filename().string() + "-" + hex)).string();
}

Status RecoveryStore::save(const std::string& document_path, const Document& doc, const Rig& rig) const {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) return Error{dir_ + ": cannot create the recovery folder: " + ec.message()};
  const std::string s = stem(document_path);
  if (Status st = write_file_atomically(s + ".xml", write_curveset_xml(doc)); !st) return st;
  if (Status st = write_file_atomically(s + ".rig.json", write_rig(rig)); !st) return st;
  char when[32];
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &tm);
  nlohmann::json meta = {
      {"version", 1}, {"document", absolute_document_path(document_path).string()}, {"saved_at", when}};
  return write_file_atomically(s + ".json", meta.dump(2) + "\n");
}

Result<std::optional<Recovered>> RecoveryStore::find(const std::string& document_path) const {
  const std::string s = stem(document_path);
  std::error_code ec;
  if (!fs::exists(s + ".json", ec)) return std::optional<Recovered>{};
  Result<std::string> meta_text = read_file(s + ".json");
  if (!meta_text) return meta_text.error();
  Recovered r;
  try {
    const nlohmann::json meta = nlohmann::json::parse(*meta_text);
    if (meta.value("version", 0) != 1) return Error{s + ".json: version: expected 1"};
    r.saved_at = meta.value("saved_at", std::string());
  } catch (const std::exception& e) {
    return Error{s + ".json: not valid JSON: " + e.what()};
  }
  Result<std::string> xml = read_file(s + ".xml");
  if (!xml) return xml.error();
  Result<Document> d = parse_curveset_xml(*xml, s + ".xml");
  if (!d) return d.error();
  r.document = std::move(*d);
  Result<Rig> rig = read_rig(s + ".rig.json");
  if (!rig) return rig.error();
  r.rig = std::move(*rig);
  return std::optional<Recovered>(std::move(r));
}

void RecoveryStore::discard(const std::string& document_path) const {
  const std::string s = stem(document_path);
  std::error_code ec;
  fs::remove(s + ".json", ec);  // first: an incomplete recovery is never offered
  fs::remove(s + ".xml", ec);
  fs::remove(s + ".rig.json", ec);
}

}  // namespace dcshape
