// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/plant/contact.hpp"

#include <algorithm>

namespace posturelab {

double totalNormalForce(std::span<const ContactPoint> contacts) {
  double total = 0.0;
  for (const ContactPoint& c : contacts) total += c.normalForce;
  return total;
}

int linksInContact(std::span<const ContactPoint> contacts) {
  // Few points: count each link at its first occurrence.
  int count = 0;
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    bool seen = false;
    for (std::size_t j = 0; j < k && !seen; ++j) seen = contacts[j].link == contacts[k].link;
    if (!seen) ++count;
  }
  return count;
}

void ContactLog::reserve(int rows) { rowStart_.reserve(static_cast<std::size_t>(std::max(0, rows)) + 1); }

void ContactLog::appendRow(std::span<const ContactPoint> contacts) {
  points_.insert(points_.end(), contacts.begin(), contacts.end());
  rowStart_.push_back(static_cast<int>(points_.size()));
}

std::span<const ContactPoint> ContactLog::row(int k) const {
  if (k < 0 || k >= rows()) return {};
  const auto begin = static_cast<std::size_t>(rowStart_[static_cast<std::size_t>(k)]);
  const auto end = static_cast<std::size_t>(rowStart_[static_cast<std::size_t>(k) + 1]);
  return std::span<const ContactPoint>(points_.data() + begin, end - begin);
}

}  // namespace posturelab
