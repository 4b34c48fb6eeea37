// A small hand-made episode written as an .rcg log for the replay tests (libview, and the
// browser test of tests/apps): two attackers (left 1 and 2) and a defender of another player type
// (right 1), a pass from A1 to A2 and a shot, each decision logged as the benchmark logs it (with
// the T of the world it was made in, before that cycle's show) and every cycle the defender's
// earliest-reach annotation on the log board.
#pragma once

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "libsim/geometry.h"
#include "libsim/params.h"
#include "libsim/rcg_writer.h"
#include "libsim/world_state.h"

namespace stormer::view::testing {

/// The decisions of the fixture: (T, text).
inline std::vector<std::pair<int, std::string>> FixtureDecisions() {
  return {{0, "A1: pass"}, {0, "A2: wait"}, {5, "A2: intercept"}, {9, "A2: shoot-middle"}};
}

/// The fixture's states, one per cycle T = 0..13 (the ball rolls from A1 to A2, then to goal).
inline std::vector<sim::WorldState> FixtureStates(const sim::Params& params) {
  using sim::Side;
  std::vector<sim::WorldState> states;
  sim::WorldState s;
  s.mode = sim::PlayMode::kPlayOn;
  const int a1 = s.AddPlayer(params, Side::kLeft, 1, {20.0, -5.0}, sim::Deg2Rad(10.0));
  const int a2 = s.AddPlayer(params, Side::kLeft, 2, {30.0, 8.0}, sim::Deg2Rad(-120.0));
  const int d1 = s.AddPlayer(params, Side::kRight, 1, {38.0, 0.0}, sim::Deg2Rad(180.0));
  s.players[d1].type_id = 4;
  s.players[d1].type.kickable_margin = 0.8;
  s.players[d1].type.player_size = 0.35;
  s.ball.pos = {20.6, -5.0};
  for (int t = 0; t <= 13; ++t) {
    s.time = t;
    s.cycle = t;
    if (t == 13) {
      s.mode = sim::PlayMode::kAfterGoalL;
      s.score_l = 1;
    }
    states.push_back(s);
    // the pass rolls towards A2 for 9 cycles, then the shot goes to the goal
    const sim::Vec2 target = t < 9 ? sim::Vec2{29.6, 7.6} : sim::Vec2{53.0, 0.0};
    const double k = t < 9 ? 1.0 / (9 - t) : 0.3;
    s.ball.vel = (target - s.ball.pos) * k;
    s.ball.pos += s.ball.vel;
    s.players[a1].pos += sim::Vec2{0.3, 0.1};
    s.players[a2].pos += sim::Vec2{-0.05, 0.0};
    s.players[d1].pos += sim::Vec2{-0.4, 0.2};
    s.players[d1].body = sim::Deg2Rad(170.0 - 5.0 * t);
  }
  return states;
}

/// The reach annotation of a fixture state (the defender's point: just ahead of the ball).
inline std::string FixtureReach(const sim::WorldState& s) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "(reach (r 1) %.2f %.2f %d)", s.ball.pos.x + 2.0,
                s.ball.pos.y + 1.0, 3 + s.time % 4);
  return buf;
}

/// Writes the fixture log to `path`.
inline void WriteFixtureLog(const std::string& path) {
  const sim::Params params;
  sim::RcgSettings settings;
  settings.team_l = "attack";
  settings.team_r = "defence";
  settings.start_date = "202612250000";
  sim::RcgWriter log(path, params, settings);
  const std::vector<std::pair<int, std::string>> decisions = FixtureDecisions();
  size_t next = 0;
  for (const sim::WorldState& s : FixtureStates(params)) {
    // the decisions made in the previous cycle's world precede this show, as in the benchmark
    while (next < decisions.size() && decisions[next].first < s.time) {
      log.Message(decisions[next].first, decisions[next].second);
      ++next;
    }
    log.Message(s.time, FixtureReach(s), 2);
    log.Write(s);
  }
  log.Close();
}

}  // namespace stormer::view::testing
