// The integration tests against the real rcssserver run only where it is built
// (scripts/rcssserver.sh: build/rcssserver/) or RCSS_SERVER names it; elsewhere they are skipped
// with this message.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "rcss/server.h"

/// Declares `binary`, the server (rcss::FindServer), or skips the test with a message.
#define SKIP_WITHOUT_SERVER(binary)                                                          \
  const std::string binary = ::stormer::rcss::FindServer();                                  \
  if (binary.empty()) {                                                                      \
    GTEST_SKIP() << "rcssserver not built (scripts/rcssserver.sh, or set RCSS_SERVER): the " \
                    "integration tests against the real server are skipped";                 \
  }
