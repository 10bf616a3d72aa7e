// The modal exponentials of the envelope receiver's propagator, e^{lambda_i h}, computed
// bit for bit as Eigen's (eig * h).array().exp() (glibc cexp per element) with fewer libm
// calls: a conjugate eigenvalue's exponential is the conjugate of its partner's (glibc's
// sincos is odd in sin, even in cos, so cexp(conj z) == conj(cexp z)), and a real one's is
// exp(x) (cexp of x + 0i is exp(x) * 1, exp(x) * 0 with the same exp).
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <complex>

namespace skinsim::hardware_models::envelope::detail {

// e^{eig_i h} for i = 0..2, equal bit for bit to (eig * h).array().exp(); tested.
inline Eigen::Vector3cd modal_exponentials(const Eigen::Vector3cd& eig, double h) {
  const Eigen::Vector3cd z = eig * h;
  Eigen::Vector3cd e;
  for (int i = 0; i < 3; ++i) {
    const double re = z(i).real(), im = z(i).imag();
    if (im == 0.0 && re <= 0.0) {  // real, no overflow branch in cexp: exp(re) (1, +-0)
      const double x = std::exp(re);
      e(i) = std::complex<double>(x, x * im);
      continue;
    }
    int partner = -1;  // an earlier, finite, conjugate eigenvalue
    if (im != 0.0 && std::isfinite(re) && std::isfinite(im))
      for (int j = 0; j < i; ++j)
        if (z(j).real() == re && z(j).imag() == -im) partner = j;
    e(i) = partner >= 0 ? std::conj(e(partner)) : std::exp(z(i));
  }
  return e;
}

}  // namespace skinsim::hardware_models::envelope::detail
