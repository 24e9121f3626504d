// Timing of factor() and solve() for stage sizes typical of iceplan's collocation KKT systems.
// Not a test: prints a table. Matrices are random KKT-shaped (diagonally dominant Hessian part,
// negative constraint part) so every factorization succeeds.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "kkt/block_tridiagonal_ldlt.hpp"

namespace {

using Clock = std::chrono::steady_clock;

void FillRandom(iceplan::kkt::BlockTridiagonalLdlt& ldlt, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  for (int s = 0; s < ldlt.num_stages(); ++s) {
    const int n = ldlt.stage_size(s);
    const int nx = (2 * n) / 3;  // First two thirds "primal" (positive), rest "dual" (negative).
    double* a = ldlt.diagonal_block(s);
    for (int j = 0; j < n; ++j) {
      for (int i = j; i < n; ++i) a[i + j * n] = 0.1 * g(rng);
      a[j + j * n] = j < nx ? 5.0 + n : -(5.0 + n);
    }
    if (s + 1 < ldlt.num_stages()) {
      double* b = ldlt.coupling_block(s);
      const int m = ldlt.stage_size(s + 1);
      for (int i = 0; i < n * m; ++i) b[i] = 0.1 * g(rng);
    }
  }
}

// A KKT-shaped system like the collocation NLP's: per stage `primal` variables (an indefinite
// Hessian part) then multiplier rows with a zero diagonal; the coupling block has the
// collocation's pattern (only the variables of stage s couple to stage s+1). The stage LDL^T
// then pivots as on real systems (interchanges and 2x2 pivots), which FillRandom never does.
void FillKkt(iceplan::kkt::BlockTridiagonalLdlt& ldlt, int primal, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  for (int s = 0; s < ldlt.num_stages(); ++s) {
    const int n = ldlt.stage_size(s);
    const int nx = std::min(primal, n);
    double* a = ldlt.diagonal_block(s);
    for (int j = 0; j < n; ++j) {
      for (int i = j; i < n; ++i) {
        double v = 0.0;
        if (i < nx) {
          v = g(rng) * (i == j ? 3.0 : 0.5);
        } else if (j < nx) {
          v = g(rng);
        }
        a[i + j * n] = v;
      }
    }
    if (s + 1 < ldlt.num_stages()) {
      double* b = ldlt.coupling_block(s);
      const int m = ldlt.stage_size(s + 1);
      for (int c = 0; c < m; ++c) {
        for (int r = 0; r < nx; ++r) b[r + c * n] = (c < primal ? 0.2 : 1.0) * g(rng);
      }
    }
  }
}

// Minimum of `reps` timings of f, in microseconds: robust against a noisy shared machine.
template <class F>
double MinMicros(int reps, F&& f) {
  std::vector<double> t(reps);
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    f();
    t[r] = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
  }
  return *std::min_element(t.begin(), t.end());
}

// One factor/solve timing row for the given stage sizes.
// primal > 0: FillKkt with that many variables per stage, else FillRandom.
void Row(const char* label, const std::vector<int>& sizes, int primal = 0) {
  iceplan::kkt::BlockTridiagonalLdlt ldlt(sizes);
  std::mt19937_64 rng(42);
  if (primal > 0) {
    FillKkt(ldlt, primal, rng);
  } else {
    FillRandom(ldlt, rng);
  }
  std::vector<double> rhs(static_cast<std::size_t>(ldlt.dimension()) * 8, 1.0);
  bool ok = true;
  const int reps = ldlt.dimension() > 1000 ? 201 : 2001;
  const double tf = MinMicros(reps, [&] { ok = ldlt.factor() && ok; });
  const double ts = MinMicros(reps, [&] { ldlt.solve(rhs.data(), 1); });
  const double t8 = MinMicros(reps, [&] { ldlt.solve(rhs.data(), 8); });
  std::printf("%-10s %7d %6d | %12.1f %12.1f %14.1f%s\n", label, static_cast<int>(sizes.size()),
              ldlt.dimension(), tf, ts, t8, ok ? "" : "  (factor failed!)");
}

}  // namespace

int main() {
  std::printf("%-10s %7s %6s | %12s %12s %14s\n", "n_s", "stages", "dim", "factor [us]",
              "solve [us]", "solve x8 [us]");
  for (int n : {12, 14, 25, 28, 55}) {
    for (int stages : {30, 60}) {
      std::vector<int> sizes(stages, n);
      sizes.front() = n / 2;  // First and last stages are smaller in collocation.
      sizes.back() = (2 * n) / 3;
      Row(std::to_string(n).c_str(), sizes);
    }
  }
  // The stage sizes of the online KKT system (mpc_targets_1s: 2 + 30 x 14 = 422 rows) and of B15's
  // (2 + 60 x 28).
  std::vector<int> online(31, 14);
  online.front() = 2;
  Row("online", online);
  std::vector<int> b15(61, 28);
  b15.front() = 2;
  Row("b15", b15);
  // The same sizes with KKT-shaped values: 8 of 14 and 15 of 28 rows are variables.
  Row("online kkt", online, 8);
  Row("b15 kkt", b15, 15);
  return 0;
}
