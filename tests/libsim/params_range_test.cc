// Tests of libsim/params_range.h and the ranges of params_table.h at their corners: with any
// parameter at either end of its valid range (one at a time, pairs kept in order), a refereed,
// noisy 2v2 demo game steps with finite state and writes its .rcg, and a short soak of 2v2 and
// 11v11 games under random (also illegal) commands stays finite. Nothing may hang (ctest's
// timeout would catch it) and nothing may overflow.
#include "libsim/params_range.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "libsim/params.h"
#include "libsim/rcg_writer.h"
#include "libsim/scenario.h"
#include "libsim/soak.h"
#include "libsim/step.h"
#include "tests/libsim/param_corners.h"

namespace stormer::sim {
namespace {

// The first non-finite value of the state, named ("player 2 vel"); "" if all are finite.
std::string NonFinite(const WorldState& s) {
  auto bad = [](Vec2 v) { return !std::isfinite(v.x) || !std::isfinite(v.y); };
  if (bad(s.ball.pos)) return "ball pos";
  if (bad(s.ball.vel)) return "ball vel";
  for (int i = 0; i < s.num_players; ++i) {
    const Player& p = s.players[i];
    const std::string who = "player " + std::to_string(i) + " ";
    if (bad(p.pos)) return who + "pos";
    if (bad(p.vel)) return who + "vel";
    for (double v : {p.body, p.neck, p.stamina, p.effort, p.recovery, p.capacity}) {
      if (!std::isfinite(v)) return who + "angle or stamina";
    }
  }
  return "";
}

TEST(ParamCornersTest, EveryRangedRowHasTwoValidCorners) {
  size_t ranged = 0;
  for (const ParamInfo& info : ParamTable()) {
    const bool numeric = info.kind == ParamKind::kReal || info.kind == ParamKind::kInt;
    if (numeric && info.range.IsFinite()) ++ranged;
  }
  const std::vector<testing::ParamCorner> corners = testing::ParamCorners();
  EXPECT_EQ(corners.size(), 2 * ranged);
  for (const testing::ParamCorner& c : corners) {
    EXPECT_NO_THROW(ValidateParams(c.params)) << c.label;
    EXPECT_NO_THROW(ValidatePlayerType(DefaultPlayerType(c.params))) << c.label;
  }
}

// With every parameter at each end of its range, the demo's noisy, refereed 2v2 game (every
// player chasing the ball) runs 60 cycles with finite state and its .rcg is written (one
// player_type line per type: 32767 at player_types' upper end).
TEST(ParamCornersTest, EveryCornerPlaysADemoGameIntoAnRcg) {
  const std::string path =
      ::testing::TempDir() + "/stormer_corner_" + std::to_string(getpid()) + ".rcg";
  RcgSettings rcg;
  rcg.start_date = "202401010000";
  for (const testing::ParamCorner& c : testing::ParamCorners()) {
    std::string bad;
    try {
      RcgWriter log(path, c.params, rcg);
      RunDemoEpisode(c.params, DemoSettings{.seed = 1, .cycles = 60}, [&](const WorldState& s) {
        if (bad.empty()) bad = NonFinite(s);
        if (bad.empty()) log.Write(s);
      });
      log.Close();
    } catch (const std::exception& e) {
      ADD_FAILURE() << c.label << ": " << e.what();
    }
    EXPECT_EQ(bad, "") << c.label;
  }
  std::remove(path.c_str());
}

// The soak's random commands (kicks, tackles, catches, moves, garbage values) in 2v2 and 11v11
// games at every corner: no value of the world ever stops being finite. (Other invariants, such
// as the pitch's margin, need not hold for a 10 m player.)
TEST(ParamCornersTest, EveryCornerSoaksFinitely) {
  SoakSettings settings;
  settings.cycles = 300;
  settings.game_cycles = 150;  // a 2v2 game, then an 11v11 one
  settings.max_reports = 1 << 20;
  for (const testing::ParamCorner& c : testing::ParamCorners()) {
    const SoakResult r = RunSoak(c.params, settings);
    EXPECT_EQ(r.cycles, settings.cycles) << c.label;
    for (const std::string& v : r.first_violations) {
      if (v.find("is not finite") != std::string::npos) {
        ADD_FAILURE() << c.label << ": " << v;
        break;
      }
    }
  }
}

}  // namespace
}  // namespace stormer::sim
