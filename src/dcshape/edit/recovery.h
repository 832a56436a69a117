// Recovery files: the editor's autosave of the document and rig being edited, so that a crash
// loses nothing that was not already saved; offered back at the next start.
//
// Index: default_recovery_dir · Recovered · RecoveryStore (save · find · discard).
//
// One recovery per document path, in a folder of its own: <key>.xml (the document as
// CurveSetXML), <key>.rig.json (handles and cage) and <key>.json, written last, which makes the
// recovery complete: {"version": 1, "document": "<absolute path>", "saved_at": "<UTC ISO 8601>"}.
// <key> is the file's name and a 64-bit hash of its absolute path ("untitled" for none). Every
// file is written atomically (formats/atomic_file.h): a crash mid-save leaves the previous
// recovery whole.
#pragma once

#include <optional>
#include <string>

#include "dcshape/model/document.h"
#include "dcshape/model/rig.h"
#include "dcshape/util/result.h"

namespace dcshape {

/// $DCSHAPE_RECOVERY_DIR if set, else $XDG_STATE_HOME/dcshape/recovery, else
/// ~/.local/state/dcshape/recovery, else a folder in the system's temporary folder.
std::string default_recovery_dir();

struct Recovered {
  Document document;
  Rig rig;
  std::string saved_at;  ///< UTC, ISO 8601
};

class RecoveryStore {
 public:
  /// The folder is created when the first recovery is saved.
  explicit RecoveryStore(std::string dir = default_recovery_dir());
  const std::string& dir() const { return dir_; }

  /// Saves the recovery of `document_path` (may be empty: an untitled document). Errors name the
  /// file that could not be written; the previous recovery is then still whole.
  Status save(const std::string& document_path, const Document& doc, const Rig& rig) const;
  /// The recovery of `document_path`, if a complete one exists and reads back. A recovery that
  /// exists but does not read (a broken file) is reported as an Error naming it.
  Result<std::optional<Recovered>> find(const std::string& document_path) const;
  /// Removes the recovery of `document_path` (nothing if there is none).
  void discard(const std::string& document_path) const;
  /// The stem of the recovery files of `document_path` (dir/<key>), for messages and tests.
  std::string stem(const std::string& document_path) const;

 private:
  std::string dir_;
};

}  // namespace dcshape
