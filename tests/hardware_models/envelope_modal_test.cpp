// detail::modal_exponentials against Eigen's (eig * h).array().exp(), bit for bit: random
// stable and unstable real eigenvalues and conjugate pairs in either order, signed zeros,
// tiny and large arguments (sincos range reduction).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "../../hardware_models/src/envelope_modal.h"
#include "skinsim/core/rng.h"

namespace skinsim::hardware_models::envelope {
namespace {

// True when the two complex vectors have identical bits.
bool same_bits(const Eigen::Vector3cd& a, const Eigen::Vector3cd& b) {
  return std::memcmp(a.data(), b.data(), sizeof(std::complex<double>) * 3) == 0;
}

TEST(EnvelopeModal, ExponentialsEqualEigensBitForBit) {
  Rng rng(5, "envelope-modal-test");
  auto u = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
  auto log_u = [&](double lo, double hi) { return std::exp(u(std::log(lo), std::log(hi))); };
  int pairs = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    const double real_eig = -log_u(1e-3, 1e6) * (trial % 17 == 0 ? -1.0 : 1.0);
    const double alpha = -log_u(1e-3, 1e6) * (trial % 13 == 0 ? -1.0 : 1.0);
    const double beta = log_u(1e-6, 1e7);
    const std::complex<double> p(alpha, beta), q(alpha, -beta);
    Eigen::Vector3cd eig;
    switch (trial % 4) {
      case 0:
        eig << real_eig, p, q;
        break;
      case 1:
        eig << q, real_eig, p;
        break;
      case 2:
        eig << std::complex<double>(real_eig, -0.0), p, std::complex<double>(alpha, 0.0);
        break;
      default:
        eig << p, q, std::complex<double>(0.0, 0.0);
        break;
    }
    pairs += trial % 4 < 2;
    const double h = log_u(1e-10, 10.0);
    const Eigen::Vector3cd want = (eig * h).array().exp();
    ASSERT_TRUE(same_bits(detail::modal_exponentials(eig, h), want))
        << "trial " << trial << " h " << h;
  }
  EXPECT_GT(pairs, 50000);
}

}  // namespace
}  // namespace skinsim::hardware_models::envelope
