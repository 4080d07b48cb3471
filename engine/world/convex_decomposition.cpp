// SPDX-License-Identifier: GPL-3.0-or-later
#include "posturelab/world/convex_decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace posturelab {
namespace {

// cross(b − a, c − a): > 0 when a → b → c turns left.
double turn(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d u = b - a;
  const Eigen::Vector2d v = c - a;
  return u.x() * v.y() - u.y() * v.x();
}

// Sign of a turn with a tolerance scaled by the two edge lengths: −1, 0 or +1.
int turnSign(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double t = turn(a, b, c);
  const double scale = (b - a).norm() * (c - a).norm();
  constexpr double kRelativeTolerance = 1e-12;
  if (t > kRelativeTolerance * scale) return 1;
  if (t < -kRelativeTolerance * scale) return -1;
  return 0;
}

// p on the closed segment [a, b], given that a, b, p are collinear.
bool onSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

// Closed segments [a, b] and [c, d] share at least one point.
bool segmentsMeet(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                  const Eigen::Vector2d& d) {
  const int o1 = turnSign(a, b, c);
  const int o2 = turnSign(a, b, d);
  const int o3 = turnSign(c, d, a);
  const int o4 = turnSign(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;  // proper crossing
  // An end point on the other segment (touching, or collinear overlap).
  return (o1 == 0 && onSegment(a, b, c)) || (o2 == 0 && onSegment(a, b, d)) ||
         (o3 == 0 && onSegment(c, d, a)) || (o4 == 0 && onSegment(c, d, b));
}

// p inside or on the counter-clockwise triangle (a, b, c).
bool inTriangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                const Eigen::Vector2d& p) {
  return turnSign(a, b, p) >= 0 && turnSign(b, c, p) >= 0 && turnSign(c, a, p) >= 0;
}

bool convexIndexPolygon(const PolygonVertices& v, const std::vector<int>& part) {
  const std::size_t m = part.size();
  for (std::size_t k = 0; k < m; ++k) {
    if (turnSign(v[part[k]], v[part[(k + 1) % m]], v[part[(k + 2) % m]]) < 0) return false;
  }
  return true;
}

// Position of the directed edge a → b on the cycle `part`, or −1.
int findEdge(const std::vector<int>& part, int a, int b) {
  const int m = static_cast<int>(part.size());
  for (int k = 0; k < m; ++k) {
    if (part[k] == a && part[(k + 1) % m] == b) return k;
  }
  return -1;
}

// The union of two counter-clockwise parts sharing the diagonal: p has a → b, q has b → a.
// Walking p from b round to a, then q from after a to before b.
std::vector<int> mergeAcross(const std::vector<int>& p, int edgeInP, const std::vector<int>& q,
                             int edgeInQ) {
  const int mp = static_cast<int>(p.size());
  const int mq = static_cast<int>(q.size());
  std::vector<int> merged;
  merged.reserve(p.size() + q.size() - 2);
  for (int k = 0; k < mp; ++k) merged.push_back(p[(edgeInP + 1 + k) % mp]);  // b … a
  for (int k = 2; k < mq; ++k) merged.push_back(q[(edgeInQ + k) % mq]);      // after a … before b
  return merged;
}

}  // namespace

double signedDoubleArea(const PolygonVertices& polygon) {
  double area = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % n];
    area += a.x() * b.y() - a.y() * b.x();  // shoelace: 2A = Σ x_i y_{i+1} − x_{i+1} y_i
  }
  return area;
}

bool isConvexCounterClockwise(const PolygonVertices& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (turnSign(polygon[i], polygon[(i + 1) % n], polygon[(i + 2) % n]) < 0) return false;
  }
  return signedDoubleArea(polygon) > 0.0;
}

Result<std::vector<PolygonVertices>> convexDecomposition(const PolygonVertices& polygon,
                                                         int maxVertices) {
  if (maxVertices < 3) {
    return fail("convex decomposition: at most " + std::to_string(maxVertices) +
                " vertices per part is fewer than a triangle");
  }
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    if (!polygon[i].allFinite()) {
      return fail("polygon vertex " + std::to_string(i + 1) + " is not finite");
    }
  }
  // Drop repeated vertices (also the closing one, if the first is repeated at the end).
  PolygonVertices unique;
  unique.reserve(polygon.size());
  for (const Eigen::Vector2d& p : polygon) {
    if (unique.empty() || p != unique.back()) unique.push_back(p);
  }
  while (unique.size() > 1 && unique.front() == unique.back()) unique.pop_back();
  if (unique.size() < 3) {
    return fail("polygon has " + std::to_string(unique.size()) +
                " distinct vertices; at least 3 are needed");
  }
  // Drop straight-through vertices; a vertex whose edges fold back onto each other is a spike.
  PolygonVertices v;
  v.reserve(unique.size());
  for (std::size_t i = 0; i < unique.size(); ++i) {
    const std::size_t n = unique.size();
    const Eigen::Vector2d& prev = unique[(i + n - 1) % n];
    const Eigen::Vector2d& next = unique[(i + 1) % n];
    if (turnSign(prev, unique[i], next) == 0) {
      if ((unique[i] - prev).dot(next - unique[i]) < 0.0) {
        return fail("polygon folds back on itself at vertex " + std::to_string(i + 1) +
                    " (a polygon must be simple)");
      }
      continue;
    }
    v.push_back(unique[i]);
  }
  const int n = static_cast<int>(v.size());
  if (n < 3) return fail("polygon has zero area");
  // Simple: no two non-adjacent edges meet.
  for (int i = 0; i < n; ++i) {
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing vertex
      if (segmentsMeet(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n])) {
        return fail("polygon edges " + std::to_string(i + 1) + " and " + std::to_string(j + 1) +
                    " cross or touch (a polygon must be simple, not self-intersecting)");
      }
    }
  }
  if (signedDoubleArea(v) == 0.0) return fail("polygon has zero area");
  if (signedDoubleArea(v) < 0.0) std::reverse(v.begin(), v.end());
  if (n <= maxVertices && isConvexCounterClockwise(v)) return std::vector<PolygonVertices>{v};

  // Ear clipping: a convex vertex whose triangle holds no other remaining vertex is an ear.
  std::vector<std::vector<int>> parts;
  std::vector<int> remaining(n);
  for (int i = 0; i < n; ++i) remaining[i] = i;
  while (remaining.size() > 3) {
    const int m = static_cast<int>(remaining.size());
    bool clipped = false;
    for (int k = 0; k < m && !clipped; ++k) {
      const int a = remaining[(k + m - 1) % m];
      const int b = remaining[k];
      const int c = remaining[(k + 1) % m];
      if (turnSign(v[a], v[b], v[c]) <= 0) continue;
      bool empty = true;
      for (int other : remaining) {
        if (other == a || other == b || other == c) continue;
        if (inTriangle(v[a], v[b], v[c], v[other])) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      parts.push_back({a, b, c});
      remaining.erase(remaining.begin() + k);
      clipped = true;
    }
    if (!clipped) return fail("polygon could not be triangulated (nearly degenerate)");
  }
  parts.push_back(remaining);

  // Hertel–Mehlhorn: remove diagonals while both sides stay one convex part of ≤ maxVertices.
  bool merged = true;
  while (merged) {
    merged = false;
    for (std::size_t p = 0; p < parts.size() && !merged; ++p) {
      const int mp = static_cast<int>(parts[p].size());
      for (int e = 0; e < mp && !merged; ++e) {
        const int a = parts[p][e];
        const int b = parts[p][(e + 1) % mp];
        for (std::size_t q = p + 1; q < parts.size() && !merged; ++q) {
          const int eq = findEdge(parts[q], b, a);
          if (eq < 0) continue;
          if (parts[p].size() + parts[q].size() - 2 > static_cast<std::size_t>(maxVertices)) continue;
          std::vector<int> candidate = mergeAcross(parts[p], e, parts[q], eq);
          if (!convexIndexPolygon(v, candidate)) continue;
          parts[p] = std::move(candidate);
          parts.erase(parts.begin() + static_cast<std::ptrdiff_t>(q));
          merged = true;
        }
      }
    }
  }

  std::vector<PolygonVertices> result;
  result.reserve(parts.size());
  for (const std::vector<int>& part : parts) {
    PolygonVertices vertices;
    vertices.reserve(part.size());
    for (int index : part) vertices.push_back(v[index]);
    result.push_back(std::move(vertices));
  }
  return result;
}

}  // namespace posturelab
