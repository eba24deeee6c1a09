#pragma once
// Temporary directories for tests: every one lives under one directory per test process
// (mkdtemp, so two runs never share it), and that directory is removed when the process exits.

#include <string>

namespace exo::testing {

/// A fresh, empty directory named `name` inside this process's scratch root.
std::string scratchDir(const std::string& name);

}  // namespace exo::testing
