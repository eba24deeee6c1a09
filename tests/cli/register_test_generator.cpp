// exostudio-cli-testgen: the real CLI with the test-only fourth generator registered before
// main() (the one registration a new generator needs; tests/support/exo/testing/test_generator).

#include "exo/testing/test_generator/test_generator.hpp"

namespace {
const bool registered = [] {
  exo::testing::registerTestGenerator();
  return true;
}();
}  // namespace
