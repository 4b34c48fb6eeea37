// A per-process temporary file path for the librl tests: <tmp>/librl_<suite>_<pid>_<name>.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace stormer::rl::testing {

inline std::string TempPath(const std::string& suite, const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("librl_" + suite + "_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

}  // namespace stormer::rl::testing
