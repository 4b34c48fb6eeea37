// The kick's entry in the skill table (skills/common/skill_def.h): variants are the speed
// classes "1.0", "2.0", "2.5", "3.0" (task names kick-<class>); the shipped nets are trained by
// online RTDP (2000 trials per cycle, learning rate 0.3, a 5-20-1 net, K5 encoding, timeouts
// backed up as failures); the benchmark compares the learned kick (quick win on) with the
// hand-coded baseline and reports beside the success rate the rate on the observed next-cycle
// velocity / ball_decay ("rate_observed", METHODS.md §1.2).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "librl/net_file.h"
#include "libsim/params.h"
#include "skills/common/skill_def.h"
#include "skills/kick/kick_mdp.h"

namespace stormer::skills {

/// The kick's skill-table entry.
const SkillDef& KickSkillDef();

/// Parses a speed class: "1.0", "2.0", "2.5", "3.0" (any spelling of those numbers, e.g. "2.50";
/// text with a '.') or an index "0".."3". nullopt for anything else.
std::optional<int> ParseKickSpeedClass(std::string_view text);

/// "1.0", "2.0", "2.5", "3.0".
std::string KickClassText(int speed_class);

/// True if class c can reach S+ under `params` (v* - speed_tolerance <= ball_speed_max); the
/// 3.0 class cannot under the paper preset (ball_speed_max 2.7).
bool KickClassFeasible(const sim::Params& params, int speed_class);

/// The kick MDP settings of a class and encoding: the defaults with target_speed = the class
/// maximum.
KickMdpSettings KickClassMdpSettings(int speed_class, KickEncoding encoding);

/// Every KickMdpSettings field as "name=value" text (stored in checkpoints and net files; a
/// checkpoint from other MDP settings is refused).
std::string DescribeKickMdpSettings(const KickMdpSettings& settings);

/// The encoding a kick net file was trained with (its "encoding" metadata, K5 if absent);
/// throws SkillError naming `path` for an unknown one.
KickEncoding KickNetEncoding(const rl::NetFile& file, const std::string& path);

}  // namespace stormer::skills
