#include "dcshape/edit/cage_draft.h"

namespace dcshape {

CageDraft::Click CageDraft::click(Vec2 p, double radius) {
  if (!is_finite(p)) return Click::kIgnored;
  if (closed_) clear();
  if (vertices_.size() >= 3 && distance(p, vertices_.front()) <= radius) {
    closed_ = true;
    return Click::kClosed;
  }
  if (!vertices_.empty() && distance(p, vertices_.back()) <= radius) return Click::kIgnored;
  vertices_.push_back(p);
  return Click::kAdded;
}

bool CageDraft::close() {
  if (vertices_.size() < 3) return false;
  closed_ = true;
  return true;
}

void CageDraft::remove_last() {
  if (closed_) {
    closed_ = false;
    return;
  }
  if (!vertices_.empty()) vertices_.pop_back();
}

}  // namespace dcshape
