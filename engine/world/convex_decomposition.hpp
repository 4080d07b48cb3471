// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Splitting a simple polygon into convex parts of at most a given number of vertices
/// (Box2D polygons have at most b2_maxPolygonVertices = 8): ear-clipping triangulation, then a
/// greedy Hertel–Mehlhorn merge of triangles across their shared diagonals while the union
/// stays convex and small enough. No Box2D here: plain geometry on Eigen vectors.

#include <vector>

#include <Eigen/Core>

#include "posturelab/core/result.hpp"

namespace posturelab {

/// A polygon as its vertices in order [m].
using PolygonVertices = std::vector<Eigen::Vector2d>;

/// Twice the signed area [m²]: positive for counter-clockwise vertex order.
double signedDoubleArea(const PolygonVertices& polygon);

/// True if every turn of the closed polygon is to the left or straight (counter-clockwise convex).
bool isConvexCounterClockwise(const PolygonVertices& polygon);

/// Convex parts of a simple polygon (either orientation, ≥ 3 vertices), each counter-clockwise
/// with 3 … maxVertices vertices; together they tile the polygon exactly (no gaps, no overlap).
/// Straight-through vertices (collinear with their neighbours) and repeated vertices are dropped
/// first. A convex polygon of ≤ maxVertices vertices is returned as it is (one part).
/// Refused, with the reason: fewer than 3 distinct vertices, a non-finite coordinate, zero area,
/// edges that cross or touch (the polygon is not simple: "edges 2 and 5 cross"), a spike that
/// folds back on its own edge. @param polygon the vertices [m] in order; @param maxVertices ≥ 3.
Result<std::vector<PolygonVertices>> convexDecomposition(const PolygonVertices& polygon,
                                                         int maxVertices = 8);

}  // namespace posturelab
