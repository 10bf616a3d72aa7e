// Planar polygons for the world's extruded obstacles: orientation, convexity and the split
// of a simple (possibly non-convex) outline into convex parts, because ODE's convex geom
// (dConvex) only takes convex hulls. The split is ear clipping followed by Hertel-Mehlhorn
// merging (drop every triangulation diagonal whose removal keeps both sides convex), which
// gives at most four times the minimum number of convex parts.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace skinsim::models {

using Polygon2d = std::vector<Eigen::Vector2d>;

// Signed area (m^2): positive for counter-clockwise vertex order.
double signed_area(const Polygon2d& poly);

// True when the polygon is convex (counter-clockwise, no reflex vertex; collinear allowed).
bool is_convex_ccw(const Polygon2d& poly);

// True when no two non-adjacent edges of the closed outline touch or cross.
bool is_simple(const Polygon2d& poly);

// Removes consecutive duplicate and collinear vertices (within `tol_m`).
Polygon2d remove_collinear(const Polygon2d& poly, double tol_m = 1e-12);

// Why the outline cannot be an obstacle (a non-finite vertex, fewer than 3 distinct
// non-collinear vertices, zero area, a self-intersection), or "" when it can. The scenario
// loader asks this, so validate reports what convex_decomposition would refuse.
std::string polygon_problem(const Polygon2d& outline);

// Splits a simple polygon (either orientation, >= 3 vertices, non-zero area) into convex
// counter-clockwise parts whose union is the polygon. Deterministic: the same outline gives
// the same parts in the same order. Throws skinsim::InputError for a degenerate or
// self-intersecting outline.
std::vector<Polygon2d> convex_decomposition(const Polygon2d& outline);

}  // namespace skinsim::models
