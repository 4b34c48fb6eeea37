// A start sampler at every corner of the parameter ranges (tests/libsim/param_corners.h): for
// the moves' MDP tests and the attack task's. Each corner's sampler must finish, with finite
// start states or with its one-line StartStateError (skills/common/start_sampler.h), never a
// hang (ctest's timeout would catch one).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "libsim/geometry.h"
#include "libsim/world_state.h"
#include "skills/common/start_sampler.h"
#include "tests/libsim/param_corners.h"

namespace stormer::skills::testing {

/// For every corner: `make(params)` builds the sampler, `sample(sampler, seed)` draws a start
/// for seeds 0..starts-1 and `finite(start)` must hold for each; or a draw throws
/// StartStateError, whose message must be one line starting "<name> start sampler: no ".
/// Returns the labels of the corners whose sampler threw.
template <typename Make, typename Sample, typename Finite>
std::vector<std::string> SampleAtEveryCorner(std::string_view name, Make make, Sample sample,
                                             Finite finite, int starts = 200) {
  std::vector<std::string> threw;
  const std::string prefix = std::string(name) + " start sampler: no ";
  for (const sim::testing::ParamCorner& c : sim::testing::ParamCorners()) {
    try {
      const auto sampler = make(c.params);
      for (int seed = 0; seed < starts; ++seed) {
        if (!finite(sample(sampler, static_cast<uint64_t>(seed)))) {
          ADD_FAILURE() << c.label << ": a start that is not finite (seed " << seed << ")";
          break;
        }
      }
    } catch (const StartStateError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(prefix, 0), 0u) << c.label << ": " << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << c.label;
      threw.push_back(c.label);
    }
  }
  return threw;
}

/// Whether both coordinates are finite.
inline bool Finite(sim::Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

/// Whether the player's position and velocity are finite.
inline bool Finite(const sim::Player& p) { return Finite(p.pos) && Finite(p.vel); }

/// Whether the ball's position and velocity are finite.
inline bool Finite(const sim::Ball& b) { return Finite(b.pos) && Finite(b.vel); }

}  // namespace stormer::skills::testing
