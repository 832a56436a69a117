// History.
#include "dcshape/edit/history.h"

#include <cassert>
#include <utility>

namespace dcshape {

EditStep make_step(const Document& before, const Document& after, std::string label) {
  assert(before.paths.size() == after.paths.size());
  EditStep step;
  step.label = std::move(label);
  for (std::size_t p = 0; p < before.paths.size(); ++p)
    if (!(before.paths[p] == after.paths[p]))
      step.changes.push_back({static_cast<int>(p), before.paths[p], after.paths[p]});
  return step;
}

bool History::push(EditStep step) {
  if (step.empty()) return false;
  undo_.push_back(std::move(step));
  redo_.clear();
  return true;
}

namespace {
const std::string kNoLabel;
}

const std::string& History::undo_label() const { return undo_.empty() ? kNoLabel : undo_.back().label; }
const std::string& History::redo_label() const { return redo_.empty() ? kNoLabel : redo_.back().label; }

bool History::undo(Document& doc) {
  if (undo_.empty()) return false;
  EditStep step = std::move(undo_.back());
  undo_.pop_back();
  for (const PathChange& c : step.changes) {
    assert(c.path >= 0 && static_cast<std::size_t>(c.path) < doc.paths.size());
    doc.paths[static_cast<std::size_t>(c.path)] = c.before;
  }
  redo_.push_back(std::move(step));
  return true;
}

bool History::redo(Document& doc) {
  if (redo_.empty()) return false;
  EditStep step = std::move(redo_.back());
  redo_.pop_back();
  for (const PathChange& c : step.changes) {
    assert(c.path >= 0 && static_cast<std::size_t>(c.path) < doc.paths.size());
    doc.paths[static_cast<std::size_t>(c.path)] = c.after;
  }
  undo_.push_back(std::move(step));
  return true;
}

void History::clear() {
  undo_.clear();
  redo_.clear();
}

}  // namespace dcshape
