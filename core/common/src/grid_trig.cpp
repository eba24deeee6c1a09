// Trigonometric tables for uniform angle grids (grid_trig.hpp, docs/decisions.md D-BENCH-3).

#include "exo/common/grid_trig.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

namespace exo {

namespace {

constexpr std::size_t kFine = 16;  // kh = (16 m + j) h, m and j < 16
static_assert(kFine * kFine == kTrigBlock);

void fill(TrigSteps& t, double h) {
  t.step_rad = h;
  for (std::size_t k = 0; k < kTrigBlock; ++k) t.kh[k] = static_cast<double>(k) * h;
  std::array<double, kFine> cf{}, sf{}, cc{}, sc{};
  for (std::size_t j = 0; j < kFine; ++j) {
    const double fine = static_cast<double>(j) * h;
    const double coarse = static_cast<double>(j * kFine) * h;
    cf[j] = std::cos(fine);
    sf[j] = std::sin(fine);
    cc[j] = std::cos(coarse);
    sc[j] = std::sin(coarse);
  }
  for (std::size_t m = 0; m < kFine; ++m)
    for (std::size_t j = 0; j < kFine; ++j) {
      const std::size_t k = m * kFine + j;
      t.cos_kh[k] = j == 0 ? cc[m] : m == 0 ? cf[j] : cc[m] * cf[j] - sc[m] * sf[j];
      t.sin_kh[k] = j == 0 ? sc[m] : m == 0 ? sf[j] : sc[m] * cf[j] + cc[m] * sf[j];
    }
}

}  // namespace

const TrigSteps& getTrigSteps(double step_rad) {
  thread_local TrigSteps table;
  thread_local bool built = false;
  if (!built || table.step_rad != step_rad) {
    fill(table, step_rad);
    built = true;
  }
  return table;
}

double findGridStep(const std::vector<double>& theta_rad, std::size_t min_size) {
  if (theta_rad.size() < min_size || theta_rad.size() < 2) return 0.0;
  const double h = theta_rad[1] - theta_rad[0];
  return std::isfinite(h) && h > 0.0 ? h : 0.0;
}

bool isBlockOnSteps(const double* theta_rad, std::size_t count, const TrigSteps& steps) {
  if (count > kTrigBlock) return false;
  const double a = theta_rad[0];
  // miss <= tol exactly when the bits of tol minus the bits of miss (both non-negative doubles,
  // which order as integers; NaN above all) do not wrap below zero: an OR of the differences,
  // which vectorises, keeps the sign bit of any that did.
  const std::uint64_t tol = std::bit_cast<std::uint64_t>(kOnStepRad);
  std::uint64_t off = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double miss = std::abs(theta_rad[k] - (a + steps.kh[k]));
    off |= tol - std::bit_cast<std::uint64_t>(miss);
  }
  return (off >> 63) == 0;
}

}  // namespace exo
