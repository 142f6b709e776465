#pragma once
// sinc, tanc, atanc with exact limits at 0 and no cancellation (design note §1). Below |t| = 1e-4
// a two-term series is used; its truncation error is below 1e-26.
#include <cmath>

namespace cdecom {

inline double sinc(double t) {
  const double t2 = t * t;
  return std::abs(t) >= 1e-4 ? std::sin(t) / t : 1.0 - t2 / 6.0 + t2 * t2 / 120.0;
}

// sinc(t) given sin(t) already computed (the same value sinc(t) returns).
inline double sinc_from(double t, double sin_t) {
  const double t2 = t * t;
  return std::abs(t) >= 1e-4 ? sin_t / t : 1.0 - t2 / 6.0 + t2 * t2 / 120.0;
}
inline double tanc(double t) {
  const double t2 = t * t;
  return std::abs(t) >= 1e-4 ? std::tan(t) / t : 1.0 + t2 / 3.0 + 2.0 * t2 * t2 / 15.0;
}

inline double atanc(double t) {
  const double t2 = t * t;
  return std::abs(t) >= 1e-4 ? std::atan(t) / t : 1.0 - t2 / 3.0 + t2 * t2 / 5.0;
}

}  // namespace cdecom
