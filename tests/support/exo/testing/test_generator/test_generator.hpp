#pragma once
// A fourth torque generator that exists only for the tests (issue 21): a torsion spring that
// lifts the arm until its free angle, tau = K (theta_free - theta) below theta_free, 0 above,
// stored energy K (theta_free - theta)^2 / 2. It has no drawing, no beta, no levels, no device
// file and no parts in the 3D view: every page and command must take it all the same, saying
// what does not apply. It is added as a new generator is: this folder (its Mechanism and its
// MechanismInfo) and one registration (registerTestGenerator, at run time).

#include <string>

namespace exo::testing {

inline constexpr const char* kTestGeneratorId = "test_torsion";

/// Registers the generator (once; later calls do nothing).
void registerTestGenerator();

/// A preset of it (exostudio-preset JSON) named `name`, for a file the studio or the CLI reads.
std::string testGeneratorPreset(const std::string& name = "test_torsion_spring");

}  // namespace exo::testing
