// The learned kick as an agent skill: "kick the ball in this direction with this speed" from a
// real world state (METHODS.md §1.2).
//
// The skill rotates the situation into the kick MDP's target frame about the kicking player (the
// physics is invariant under that rotation), values it with the net of the requested speed's
// class (the smallest class whose maximum is >= the speed) and acts by the learned policy's
// lookahead, with the S+ test on the requested speed. The command it returns is relative to the
// player's body, so it applies unchanged in the real world.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "librl/net.h"
#include "libsim/command.h"
#include "libsim/params.h"
#include "libsim/world_state.h"
#include "skills/kick/kick_mdp.h"

namespace stormer::skills {

/// The kick skill with one value net per speed class.
class KickSkill {
 public:
  /// Loads data/nets/kick-<speed>-<preset_label>.net for every class reachable under `params`
  /// (checked against its Params hash); throws KickBenchError / rl::FileError naming the file.
  static KickSkill Load(const sim::Params& params, const std::string& preset_label,
                        const std::string& nets_dir);

  /// A skill from nets in memory: nets[c] are the value nets of speed class c (empty: class not
  /// available), encodings[c] their state encoding.
  KickSkill(const sim::Params& params, std::array<std::vector<rl::Net>, kNumKickSpeedClasses> nets,
            std::array<KickEncoding, kNumKickSpeedClasses> encodings = {
                KickEncoding::kK5, KickEncoding::kK5, KickEncoding::kK5, KickEncoding::kK5});

  /// The command that advances a kick of player `player` towards direction `direction_rad`
  /// (global frame) with departure speed `speed` (m/cycle). Throws std::invalid_argument when
  /// no net of a class covering `speed` is loaded.
  sim::Command Command(const sim::WorldState& world, int player, double direction_rad,
                       double speed) const;

  /// The kick-MDP state of the situation (target frame), e.g. to test whether the kick is done.
  KickState ToTargetFrame(const sim::WorldState& world, int player, double direction_rad) const;

  bool HasClass(int speed_class) const { return !nets_[speed_class].empty(); }

 private:
  sim::Params params_;
  std::array<std::vector<rl::Net>, kNumKickSpeedClasses> nets_;
  std::array<KickEncoding, kNumKickSpeedClasses> encodings_;
};

}  // namespace stormer::skills
