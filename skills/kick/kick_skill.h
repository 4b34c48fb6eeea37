// The learned kick as an agent skill: "kick the ball in this direction with this speed" from a
// real world state (METHODS.md §1.2).
//
// The skill rotates the situation into the kick MDP's target frame about the kicking player (the
// physics is invariant under that rotation), values it with the net of the requested speed's
// class (the smallest class whose maximum is >= the speed) and acts by the learned policy's
// lookahead, with the S+ test on the requested speed. The command it returns is relative to the
// player's body, so it applies unchanged in the real world.
//
// Built once: one MDP and one lookahead policy (with its buffers) per loaded class; Command and
// Value allocate nothing per call. Not thread-safe (the policies keep scratch buffers, and the
// requested speed is set on the class's MDP): use one skill object per thread.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "librl/net.h"
#include "libsim/command.h"
#include "libsim/params.h"
#include "libsim/world_state.h"
#include "skills/kick/kick_mdp.h"
#include "skills/kick/kick_policy.h"

namespace stormer::skills {

/// The kick skill with one value net per speed class.
class KickSkill {
 public:
  /// Loads <nets_dir>/kick-<speed>-<preset_label>.net (nets_dir "" = DataDir()/nets) for every
  /// class reachable under `params`, each checked against the physics and the MDP; throws
  /// SkillError / rl::FileError naming the file.
  static KickSkill Load(const sim::Params& params, const std::string& preset_label,
                        const std::string& nets_dir = "");

  /// What Load reads: every reachable class's checked nets and their encodings (empty: class not
  /// available), e.g. to read them once and make many skills from them.
  struct Nets {
    std::array<std::vector<rl::Net>, kNumKickSpeedClasses> nets;
    std::array<KickEncoding, kNumKickSpeedClasses> encodings{};
  };
  static Nets LoadNets(const sim::Params& params, const std::string& preset_label,
                       const std::string& nets_dir = "");

  /// A skill from nets in memory: nets[c] are the value nets of speed class c (empty: class not
  /// available), encodings[c] their state encoding. Throws std::invalid_argument if a class's
  /// nets do not fit its MDP.
  KickSkill(const sim::Params& params, std::array<std::vector<rl::Net>, kNumKickSpeedClasses> nets,
            std::array<KickEncoding, kNumKickSpeedClasses> encodings = {
                KickEncoding::kK5, KickEncoding::kK5, KickEncoding::kK5, KickEncoding::kK5});

  KickSkill(KickSkill&&) = default;
  KickSkill& operator=(KickSkill&&) = default;

  /// The command that advances a kick of player `player` towards direction `direction_rad`
  /// (global frame) with departure speed `speed` (m/cycle). Throws std::invalid_argument when
  /// no net of a class covering `speed` is loaded.
  sim::Command Command(const sim::WorldState& world, int player, double direction_rad,
                       double speed);

  /// J: the expected cost-to-go of that kick from the situation (0 = certain quick success, 1 =
  /// failure), by the class's value net (terminal costs on S+ / S-).
  double Value(const sim::WorldState& world, int player, double direction_rad, double speed);

  /// The kick-MDP state of the situation (target frame), e.g. to test whether the kick is done.
  KickState ToTargetFrame(const sim::WorldState& world, int player, double direction_rad) const;

  bool HasClass(int speed_class) const { return classes_[speed_class] != nullptr; }

 private:
  struct Class {
    Class(const sim::Params& params, KickEncoding encoding, std::vector<rl::Net> nets, int c);
    KickMdp mdp;
    LearnedKickPolicy policy;
  };
  Class& ClassFor(double speed);

  sim::Params params_;
  // unique_ptr: the policy points at its class's MDP, which must not move.
  std::array<std::unique_ptr<Class>, kNumKickSpeedClasses> classes_;
};

}  // namespace stormer::skills
