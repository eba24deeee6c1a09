#pragma once
// Number formatting shared by messages, CLI text and files: shortest form that round-trips to
// `significant` digits, "nan", "inf" and "-inf" spelled out, never locale-dependent.

#include <string>

namespace exo {

/// `value` with up to `significant` significant digits, trailing zeros removed.
std::string formatNumber(double value, int significant = 6);

/// `value` with exactly `decimals` digits after the point (fixed notation).
std::string formatFixed(double value, int decimals);

}  // namespace exo
