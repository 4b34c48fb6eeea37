// Small text helpers: exact numbers and hashes in files and messages.
#pragma once

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <string>

namespace stormer::rl {

/// The shortest text that reads back as exactly `v`.
inline std::string ExactText(double v) {
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

/// A 64-bit value as 16 hex digits (Params hashes in messages).
inline std::string HexText(uint64_t v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace stormer::rl
