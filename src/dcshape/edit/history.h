// History: one linear undo/redo history of document edits, whatever made them.
//
// Index: PathChange · EditStep (a generic step: the changed paths before and after) ·
// make_step (diff two document states) · History (undo / redo stacks).
//
// A step knows nothing of the tool that made it: a local drag (local_edit.h) and a global
// deformation alike push the paths they changed, before and after. Undo writes the "before"
// paths back, redo the "after" ones: copies, so the document comes back bit for bit.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "dcshape/model/document.h"

namespace dcshape {

/// One path's state before and after an edit.
struct PathChange {
  int path = 0;  ///< index into Document::paths
  Path before;
  Path after;
};

/// One undoable edit. Paths keep their indices (an edit that adds or removes paths is not
/// representable yet; the editor has none so far).
struct EditStep {
  std::string label;                ///< what the user did, for an "Undo …" menu entry: "drag"
  std::vector<PathChange> changes;  ///< sorted by path, each path at most once
  bool empty() const { return changes.empty(); }
};

/// The step from `before` to `after`: every path that differs (operator==), both states copied.
/// Both documents must have the same number of paths.
EditStep make_step(const Document& before, const Document& after, std::string label);

class History {
 public:
  /// Records a step that has already been applied to the document, and forgets the redo
  /// stack. An empty step (nothing changed) is not recorded. Returns whether it was.
  bool push(EditStep step);

  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  std::size_t undo_count() const { return undo_.size(); }
  std::size_t redo_count() const { return redo_.size(); }
  /// Label of the step undo() would revert ("" when none).
  const std::string& undo_label() const;
  const std::string& redo_label() const;

  /// Reverts the last step in `doc` (which must be the state that step left). False when there
  /// is nothing to undo.
  bool undo(Document& doc);
  /// Re-applies the last undone step. False when there is nothing to redo.
  bool redo(Document& doc);
  void clear();

 private:
  std::vector<EditStep> undo_;
  std::vector<EditStep> redo_;
};

}  // namespace dcshape
