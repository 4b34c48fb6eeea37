// The moves on the real rcssserver (integration; skipped where the server is not built:
// scripts/rcssserver.sh): with noise off, each held-out start played on the server ends as in
// libsim's noise-free run (same outcome, same cycle count).
#include "rcss/transfer/move_transfer.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "librl/eval.h"
#include "rcss/server.h"
#include "rcss/session.h"
#include "skills/intercept/intercept_baseline.h"
#include "skills/intercept/intercept_mdp.h"
#include "skills/kick/kick_def.h"
#include "skills/kick/kick_mdp.h"
#include "skills/kick/kick_policy.h"
#include "tests/rcss/server_skip.h"

namespace stormer::rcss {
namespace {

struct Agreement {
  int n = 0, agree = 0, successes_server = 0, successes_sim = 0;
  std::string first_difference;
};

template <typename M, typename P>
Agreement Compare(Session* session, const M& mdp, P* policy, int episodes) {
  ServerMoveEngine engine(session);
  Agreement a;
  for (const auto& start : rl::HeldOutStarts(mdp, 1, episodes)) {
    const skills::MoveEpisode sim_run = skills::RunMoveEpisode(mdp, policy, start, 1);
    const skills::MoveEpisode server_run = skills::RunMoveEpisodeWith(mdp, policy, start, &engine);
    ++a.n;
    a.successes_sim += sim_run.success;
    a.successes_server += server_run.success;
    if (sim_run.success == server_run.success && sim_run.cycles == server_run.cycles) {
      ++a.agree;
    } else if (a.first_difference.empty()) {
      a.first_difference = "episode " + std::to_string(a.n - 1) + ": libsim " +
                           (sim_run.success ? "success" : "failure") + " after " +
                           std::to_string(sim_run.cycles) + ", server " +
                           (server_run.success ? "success" : "failure") + " after " +
                           std::to_string(server_run.cycles);
    }
  }
  return a;
}

TEST(MoveTransfer, WithNoiseOffTheInterceptAndTheKickEndOnTheServerAsInLibsim) {
  SKIP_WITHOUT_SERVER(binary);
  testing::TwoPlayerServer two(binary, /*noise=*/false);
  Session& session = two.session;
  const sim::Params& params = session.params();  // the server's: noise off

  const skills::InterceptMdp intercept(params);
  skills::InterceptBaselinePolicy chase(&intercept);
  const Agreement i = Compare(&session, intercept, &chase, 12);
  EXPECT_EQ(i.agree, i.n) << i.first_difference;
  EXPECT_GT(i.successes_server, 0);

  const skills::KickMdp kick(params, skills::KickClassMdpSettings(2, skills::KickEncoding::kK4));
  skills::BaselineKickPolicy baseline(&kick);
  const Agreement k = Compare(&session, kick, &baseline, 12);
  EXPECT_EQ(k.agree, k.n) << k.first_difference;
  EXPECT_GT(k.successes_server, 0);
  EXPECT_TRUE(two.server.Alive());
}

}  // namespace
}  // namespace stormer::rcss
