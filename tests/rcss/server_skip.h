// The integration tests against the real rcssserver run only where it is built
// (scripts/rcssserver.sh: build/rcssserver/) or RCSS_SERVER names it; elsewhere they are skipped
// with this message.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "rcss/server.h"
#include "rcss/session.h"

/// Declares `binary`, the server (rcss::FindServer), or skips the test with a message.
#define SKIP_WITHOUT_SERVER(binary)                                                          \
  const std::string binary = ::stormer::rcss::FindServer();                                  \
  if (binary.empty()) {                                                                      \
    GTEST_SKIP() << "rcssserver not built (scripts/rcssserver.sh, or set RCSS_SERVER): the " \
                    "integration tests against the real server are skipped";                 \
  }

namespace stormer::rcss::testing {

/// A server started with `noise` and a session with players l1 and r1, in lockstep (what the
/// move transfer runs on).
struct TwoPlayerServer {
  TwoPlayerServer(const std::string& binary, bool noise)
      : server(ServerProcess::Start(Options(binary, noise))), session(&server) {
    session.AddPlayer(sim::Side::kLeft, false);
    session.AddPlayer(sim::Side::kRight, false);
    session.Start();
  }
  static ServerOptions Options(const std::string& binary, bool noise) {
    ServerOptions o;
    o.binary = binary;
    o.noise = noise;
    return o;
  }
  ServerProcess server;
  Session session;
};

}  // namespace stormer::rcss::testing
