// The skill benchmark on the real rcssserver: every move's learned policy and baseline on the
// same held-out starts in libsim and on a server this starts (players l1 and r1 and the trainer,
// ServerMoveEngine), rows side by side (skills::EngineBench). The server's physics must be the
// preset's (as the server's arguments change it: noise off, no halves, ...): a server that
// reports other values is refused before any episode, naming the first parameter that differs.
// Both engines run under the server's physics, so with noise off the libsim rows are the
// noise-free runs each server episode is checked against (column agree).
#pragma once

#include <string>
#include <vector>

#include "libsim/params.h"
#include "rcss/transfer/server_bench.h"
#include "skills/common/skill_bench.h"
#include "skills/common/skill_def.h"

namespace stormer::rcss {

/// What a skill benchmark on the server found.
struct ServerSkillBenchReport {
  std::vector<skills::SkillBenchReport> skills;  // one per skill, in the order given
  bool stopped = false;                          // interrupted: the last rows are partial
};

/// Runs the skill benchmark of each of `defs` (settings as in-sim: variants, episodes, test set,
/// nets; one preset) in libsim and on one server started here. Throws rcss::ServerError (server
/// missing, dying or silent, other physics), skills::SkillError and rl::FileError (nets).
ServerSkillBenchReport RunSkillBenchmarkOnServer(const std::vector<const skills::SkillDef*>& defs,
                                                 skills::SkillBenchSettings settings,
                                                 const ServerBenchSettings& server);

}  // namespace stormer::rcss
