#pragma once
// Binomial coefficients C(n, k), n ≤ 12 (the Bernstein degrees the kernels use), as a compile-time
// table: the Bernstein products and Halley steps use them as constants in their hot loops.
namespace cdecom {

struct BinomialTable {
  double c[13][13] = {};
  constexpr BinomialTable() {
    for (int n = 0; n <= 12; ++n) {
      c[n][0] = 1;
      for (int k = 1; k <= n; ++k) c[n][k] = c[n][k - 1] * (n - k + 1) / k;
    }
  }
};
inline constexpr BinomialTable kBinomial;

}  // namespace cdecom
