#pragma once
// Cosines and sines along an angle grid without a transcendental call per sample
// (docs/decisions.md D-BENCH-3). The curves of the studio are sampled on uniform grids
// theta_i = theta_0 + i h. Cut into blocks of kTrigBlock samples, with a = the block's first
// angle and k = i minus the block's first index,
//     cos(a + k h) = cos a cos kh - sin a sin kh,   sin(a + k h) = sin a cos kh + cos a sin kh:
// one sincos per block and a table of cos kh, sin kh (TrigSteps). Each table entry is the angle
// addition of two true sincos values (kh = 16 m h + j h), so every result is within a few ulp of
// std::cos / std::sin and nothing accumulates along the grid (unlike a rotation recurrence).
// A sample that does not lie at a + k h (to kOnStepRad) is evaluated directly.

#include <array>
#include <cstddef>
#include <vector>

namespace exo {

inline constexpr std::size_t kTrigBlock = 256;
/// How far (rad) a sample may sit from a + k h and still take the table: 1e-15 rad moves a
/// 300 N m load by 3e-13 N m at most.
inline constexpr double kOnStepRad = 1e-15;

/// k h, cos kh and sin kh for k < kTrigBlock.
struct TrigSteps {
  double step_rad = 0.0;
  std::array<double, kTrigBlock> kh{};
  std::array<double, kTrigBlock> cos_kh{};
  std::array<double, kTrigBlock> sin_kh{};
};

/// The table for step h (rad). The last table built is kept per thread, since a studio
/// redraws on the same grid again and again: valid until this thread asks for another step.
const TrigSteps& getTrigSteps(double step_rad);

/// The grid's step theta_1 - theta_0 when the grid has at least `min_size` samples and a
/// positive first step; 0 otherwise (then evaluate each sample directly).
double findGridStep(const std::vector<double>& theta_rad, std::size_t min_size = 16);

/// True when theta_rad[k] lies at theta_rad[0] + k h for every k < count <= kTrigBlock (within
/// kOnStepRad): the block may use the table.
bool isBlockOnSteps(const double* theta_rad, std::size_t count, const TrigSteps& steps);

}  // namespace exo
