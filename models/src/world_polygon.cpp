// Convex decomposition of simple polygons: ear clipping, then Hertel-Mehlhorn merging.
#include "skinsim/models/world_polygon.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "skinsim/core/error.h"

namespace skinsim::models {
namespace {

using Vec = Eigen::Vector2d;

// z of (b - a) x (c - a): > 0 when a, b, c turn left.
double cross3(const Vec& a, const Vec& b, const Vec& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// Tolerance for a cross product on this polygon's length scale (relative, not absolute).
double cross_tolerance(const Polygon2d& poly) {
  double extent = 0.0;
  for (const Vec& p : poly) extent = std::max({extent, std::abs(p.x()), std::abs(p.y())});
  return 1e-12 * std::max(extent * extent, 1e-12);
}

// Point p inside or on the closed triangle a, b, c (counter-clockwise).
bool in_triangle_closed(const Vec& p, const Vec& a, const Vec& b, const Vec& c, double tol) {
  return cross3(a, b, p) >= -tol && cross3(b, c, p) >= -tol && cross3(c, a, p) >= -tol;
}

// Closed segments p1-p2 and q1-q2 share at least one point.
bool segments_touch(const Vec& p1, const Vec& p2, const Vec& q1, const Vec& q2, double tol) {
  const double d1 = cross3(q1, q2, p1), d2 = cross3(q1, q2, p2);
  const double d3 = cross3(p1, p2, q1), d4 = cross3(p1, p2, q2);
  auto on_segment = [](const Vec& a, const Vec& b, const Vec& p) {
    return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
           std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
  };
  if (((d1 > tol && d2 < -tol) || (d1 < -tol && d2 > tol)) &&
      ((d3 > tol && d4 < -tol) || (d3 < -tol && d4 > tol)))
    return true;
  if (std::abs(d1) <= tol && on_segment(q1, q2, p1)) return true;
  if (std::abs(d2) <= tol && on_segment(q1, q2, p2)) return true;
  if (std::abs(d3) <= tol && on_segment(p1, p2, q1)) return true;
  if (std::abs(d4) <= tol && on_segment(p1, p2, q2)) return true;
  return false;
}

// Ear clipping of a counter-clockwise simple polygon into triangles of vertex indices.
std::vector<std::vector<int>> triangulate(const Polygon2d& poly, double tol) {
  std::vector<int> idx(poly.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
  std::vector<std::vector<int>> tris;
  while (idx.size() > 3) {
    const std::size_t m = idx.size();
    bool clipped = false;
    for (std::size_t k = 0; k < m && !clipped; ++k) {
      const int i0 = idx[(k + m - 1) % m], i1 = idx[k], i2 = idx[(k + 1) % m];
      const Vec &a = poly[i0], &b = poly[i1], &c = poly[i2];
      if (cross3(a, b, c) <= tol) continue;  // reflex or flat corner: not an ear
      bool ear = true;
      for (int j : idx) {
        if (j == i0 || j == i1 || j == i2) continue;
        if (in_triangle_closed(poly[j], a, b, c, tol)) {
          ear = false;
          break;
        }
      }
      if (!ear) continue;
      tris.push_back({i0, i1, i2});
      idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    if (!clipped) throw InputError("polygon: ear clipping found no ear (outline not simple?)");
  }
  tris.push_back(idx);
  return tris;
}

// Joins parts p and q across their shared edge if they have one (p: a->b, q: b->a).
bool merge_across_edge(const std::vector<int>& p, const std::vector<int>& q,
                       std::vector<int>& merged) {
  const std::size_t np = p.size(), nq = q.size();
  for (std::size_t s = 0; s < np; ++s) {
    const int a = p[s], b = p[(s + 1) % np];
    for (std::size_t t = 0; t < nq; ++t) {
      if (q[t] != b || q[(t + 1) % nq] != a) continue;
      merged.clear();
      for (std::size_t k = 0; k < np; ++k) merged.push_back(p[(s + 1 + k) % np]);  // b .. a
      for (std::size_t k = 2; k < nq; ++k)
        merged.push_back(q[(t + k) % nq]);  // after a .. before b
      return true;
    }
  }
  return false;
}

// Vertices of an index list.
Polygon2d gather(const Polygon2d& poly, const std::vector<int>& ids) {
  Polygon2d out;
  out.reserve(ids.size());
  for (int i : ids) out.push_back(poly[i]);
  return out;
}

}  // namespace

double signed_area(const Polygon2d& poly) {
  double twice = 0.0;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
    const Vec &a = poly[i], &b = poly[(i + 1) % n];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

bool is_convex_ccw(const Polygon2d& poly) {
  const std::size_t n = poly.size();
  if (n < 3 || signed_area(poly) <= 0.0) return false;
  const double tol = cross_tolerance(poly);
  for (std::size_t i = 0; i < n; ++i)
    if (cross3(poly[i], poly[(i + 1) % n], poly[(i + 2) % n]) < -tol) return false;
  return true;
}

bool is_simple(const Polygon2d& poly) {
  const std::size_t n = poly.size();
  if (n < 3) return false;
  const double tol = cross_tolerance(poly);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // adjacent edges share a vertex
      if (segments_touch(poly[i], poly[(i + 1) % n], poly[j], poly[(j + 1) % n], tol)) return false;
    }
  }
  return true;
}

Polygon2d remove_collinear(const Polygon2d& poly, double tol_m) {
  Polygon2d out = poly;
  bool changed = true;
  while (changed && out.size() >= 3) {
    changed = false;
    const std::size_t n = out.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec &prev = out[(i + n - 1) % n], &cur = out[i], &next = out[(i + 1) % n];
      const double span = (next - prev).norm();
      const bool duplicate = (cur - prev).norm() <= tol_m;
      const bool collinear = std::abs(cross3(prev, cur, next)) <= tol_m * std::max(span, tol_m);
      if (duplicate || collinear) {
        out.erase(out.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        break;
      }
    }
  }
  return out;
}

std::string polygon_problem(const Polygon2d& outline) {
  for (const Vec& p : outline)
    if (!p.allFinite()) return "non-finite vertex";
  const Polygon2d poly = remove_collinear(outline);
  if (poly.size() < 3) return "fewer than 3 distinct, non-collinear vertices";
  if (!is_simple(poly)) return "outline intersects itself";
  if (!(std::abs(signed_area(poly)) > 0.0)) return "zero area";
  return "";
}

std::vector<Polygon2d> convex_decomposition(const Polygon2d& outline) {
  if (const std::string why = polygon_problem(outline); !why.empty())
    throw InputError("polygon: " + why);
  Polygon2d poly = remove_collinear(outline);
  if (signed_area(poly) < 0.0) std::reverse(poly.begin(), poly.end());
  if (is_convex_ccw(poly)) return {poly};

  const double tol = cross_tolerance(poly);
  std::vector<std::vector<int>> parts = triangulate(poly, tol);
  // Hertel-Mehlhorn: remove diagonals while both sides stay convex; first pair in index
  // order wins, so the result is deterministic.
  std::vector<int> merged;
  bool any = true;
  while (any) {
    any = false;
    for (std::size_t i = 0; i < parts.size() && !any; ++i) {
      for (std::size_t j = i + 1; j < parts.size() && !any; ++j) {
        if (!merge_across_edge(parts[i], parts[j], merged)) continue;
        if (!is_convex_ccw(gather(poly, merged))) continue;
        parts[i] = merged;
        parts.erase(parts.begin() + static_cast<std::ptrdiff_t>(j));
        any = true;
      }
    }
  }
  std::vector<Polygon2d> out;
  out.reserve(parts.size());
  for (const auto& ids : parts) out.push_back(remove_collinear(gather(poly, ids)));
  return out;
}

}  // namespace skinsim::models
