// Ray bundles other than the product's profile spiral, for the tests only: the spiral of
// equal solid angle with profile weights (dense, the tests' converged reference) and Gauss
// rings in cos(theta) for the profile-weighted measure. Each is given to Optics through its
// RayBundle constructor. Both draw their rotation as the product does (Rng(seed, "optics")),
// so a test's bundle is the one the former optics.bundle key built.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include "skinsim/core/rng.h"
#include "skinsim/core/units.h"
#include "skinsim/hardware_models/optics.h"

namespace skinsim::testing {

struct BundleCone {
  double half_angle_rad, sigma_rad, r0, golden;
};

inline BundleCone bundle_cone(const hardware_models::OpticsParams& optics,
                              const hardware_models::SkinLayoutParams& layout, std::uint64_t seed) {
  Rng rng(seed, "optics");
  const double r0 = rng.uniform();
  return {units::deg_to_rad(layout.beam_half_angle_deg),
          units::deg_to_rad(optics.beam_profile_sigma_deg), r0, 0.5 * (std::sqrt(5.0) - 1.0)};
}

// `rays` rays at equal solid angle over the cap (ray i at cos(theta) = 1 - (i + 1/2)/N
// (1 - cos theta_max), golden-ratio azimuths), weights proportional to the profile.
inline hardware_models::RayBundle spiral_bundle(
    int rays, const hardware_models::OpticsParams& optics = {},
    const hardware_models::SkinLayoutParams& layout = {},
    std::uint64_t seed = hardware_models::kDefaultOpticsSeed) {
  const BundleCone c = bundle_cone(optics, layout, seed);
  const double one_minus_cos = 1.0 - std::cos(c.half_angle_rad);
  hardware_models::RayBundle b;
  double wsum = 0.0;
  for (int i = 0; i < rays; ++i) {
    const double ct = 1.0 - (i + 0.5) / rays * one_minus_cos;
    const double st = std::sqrt(std::max(0.0, 1.0 - ct * ct));
    double frac = i * c.golden + c.r0;
    frac -= std::floor(frac);
    const double ph = 2.0 * units::kPi * frac;
    b.dirs.emplace_back(st * std::cos(ph), st * std::sin(ph), ct);
    const double t = std::acos(ct);
    b.weights.push_back(std::exp(-t * t / (2.0 * c.sigma_rad * c.sigma_rad)));
    wsum += b.weights.back();
  }
  for (auto& w : b.weights) w /= wsum;
  return b;
}

// Gauss quadrature for the profile-weighted measure on the cap in u = cos(theta): n nodes
// u_j and weights W_j (sum 1) with sum W_j g(u_j) = int g(u) p(u) du / int p(u) du exactly
// for polynomials g of degree < 2n. Recurrence coefficients by the discretised Stieltjes
// procedure (composite Simpson, 4000 intervals, in t = (u - u0) / (1 - u0)), nodes and
// weights from the Jacobi matrix (Golub-Welsch).
inline std::vector<std::pair<double, double>> profile_gauss_nodes(int n, double half_angle_rad,
                                                                  double sigma_rad) {
  const int m = 4000;
  const double u0 = std::cos(half_angle_rad);
  const auto at = [](int k) { return static_cast<std::size_t>(k); };
  std::vector<double> t(m + 1), w(m + 1);
  for (int k = 0; k <= m; ++k) {
    t[at(k)] = static_cast<double>(k) / m;
    const double u = u0 + t[at(k)] * (1.0 - u0);
    const double th = std::acos(std::min(1.0, u));
    w[at(k)] = (k == 0 || k == m ? 1.0 : (k % 2 ? 4.0 : 2.0)) *
               std::exp(-th * th / (2.0 * sigma_rad * sigma_rad));
  }
  std::vector<double> alpha(at(n)), beta(at(n));
  std::vector<double> prev(m + 1, 0.0), cur(m + 1, 1.0), next(m + 1);
  double norm_prev = 1.0;
  for (int j = 0; j < n; ++j) {
    double nrm = 0.0, xm = 0.0;
    for (int k = 0; k <= m; ++k) {
      const double c2 = w[at(k)] * cur[at(k)] * cur[at(k)];
      nrm += c2;
      xm += c2 * t[at(k)];
    }
    alpha[at(j)] = xm / nrm;
    beta[at(j)] = j == 0 ? nrm : nrm / norm_prev;
    for (int k = 0; k <= m; ++k)
      next[at(k)] =
          (t[at(k)] - alpha[at(j)]) * cur[at(k)] - (j == 0 ? 0.0 : beta[at(j)]) * prev[at(k)];
    prev.swap(cur);
    cur.swap(next);
    norm_prev = nrm;
  }
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j) {
    jac(j, j) = alpha[at(j)];
    if (j + 1 < n) jac(j, j + 1) = jac(j + 1, j) = std::sqrt(beta[at(j + 1)]);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(jac);
  std::vector<std::pair<double, double>> out;
  for (int j = 0; j < n; ++j) {
    const double v0 = eig.eigenvectors()(0, j);
    out.emplace_back(u0 + eig.eigenvalues()(j) * (1.0 - u0), v0 * v0);
  }
  return out;
}

// `rings` rings at the Gauss nodes of profile_gauss_nodes, ring j with n_j rays at evenly
// spaced azimuths (n_j proportional to sin(theta_j), at least 3, sum `rays`; largest
// remainders), each ring turned by its own golden-ratio offset from the seeded r0; ray
// weight W_j / n_j. Needs rays >= 3 rings.
inline hardware_models::RayBundle rings_bundle(
    int rays, int rings, const hardware_models::OpticsParams& optics = {},
    const hardware_models::SkinLayoutParams& layout = {},
    std::uint64_t seed = hardware_models::kDefaultOpticsSeed) {
  if (rings < 1 || rays < 3 * rings)
    throw std::invalid_argument("rings_bundle: needs rings >= 1 and rays >= 3 x rings");
  const BundleCone c = bundle_cone(optics, layout, seed);
  const auto nodes = profile_gauss_nodes(rings, c.half_angle_rad, c.sigma_rad);
  const auto at = [](int k) { return static_cast<std::size_t>(k); };
  std::vector<double> sines;
  double sum_s = 0.0;
  for (const auto& [u, w] : nodes) {
    sines.push_back(std::sqrt(std::max(0.0, 1.0 - u * u)));
    sum_s += sines.back();
  }
  // Rays per ring: 3 each, the rest shared in proportion to sin(theta_j).
  const int spare = rays - 3 * rings;
  std::vector<int> count(at(rings), 3);
  std::vector<std::pair<double, int>> remainders;
  int given = 0;
  for (int j = 0; j < rings; ++j) {
    const double share = spare * sines[at(j)] / sum_s;
    const int whole = static_cast<int>(std::floor(share));
    count[at(j)] += whole;
    given += whole;
    remainders.emplace_back(-(share - whole), j);
  }
  std::sort(remainders.begin(), remainders.end());
  for (int k = 0; k < spare - given; ++k) ++count[at(remainders[at(k)].second)];
  hardware_models::RayBundle b;
  for (int j = 0; j < rings; ++j) {
    const auto [u, w] = nodes[at(j)];
    const double st = sines[at(j)];
    const int n = count[at(j)];
    double offset = c.r0 + j * c.golden;
    offset -= std::floor(offset);
    for (int k = 0; k < n; ++k) {
      const double ph = 2.0 * units::kPi * (k + offset) / n;
      b.dirs.emplace_back(st * std::cos(ph), st * std::sin(ph), u);
      b.weights.push_back(w / n);
    }
  }
  double wsum = 0.0;
  for (double w : b.weights) wsum += w;
  for (auto& w : b.weights) w /= wsum;
  return b;
}

}  // namespace skinsim::testing
