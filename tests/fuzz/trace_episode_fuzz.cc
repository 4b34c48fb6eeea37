// Fuzz target: one traces-file line through ParseEpisode (libsim/trace/trace_file.h). A refused
// line must give one short TraceError line "fuzz.jsonl:7: ..."; for an accepted episode the
// builders the checker runs next (ParamsFor, PlayerTypeFor, InitialState, CommandsFor) must work
// without an exception, its parameters and player type must lie inside their valid ranges, and
// its first 20 cycles must replay as trace-check replays them (a value that hangs a loop is a
// timeout; the file's own state values are not bounded, so the replay's may overflow).
#include <span>
#include <string>
#include <vector>

#include "libsim/params.h"
#include "libsim/step.h"
#include "libsim/trace/trace_file.h"
#include "tests/fuzz/fuzz_targets.h"

namespace stormer::fuzz {

void FuzzTraceEpisode(std::string_view data) {
  sim::trace::TraceEpisode episode;
  try {
    episode = sim::trace::ParseEpisode(std::string(data), "fuzz.jsonl", 7);
  } catch (const sim::trace::TraceError& e) {
    CheckOneLineError(e.what(), "fuzz.jsonl:7: ");
    CheckShortError(e.what());
    return;
  }
  const sim::Params params = sim::trace::ParamsFor(episode);
  sim::ValidateParams(params);
  sim::ValidatePlayerType(sim::trace::PlayerTypeFor(episode, params));
  sim::WorldState world = sim::trace::InitialState(episode, params, /*seed=*/1);
  const sim::StepOptions options{.noise = episode.noise, .referee = sim::trace::RefereeOn(params)};
  for (size_t k = 0; k < episode.steps.size(); ++k) {
    const std::vector<sim::Command> commands = sim::trace::CommandsFor(episode, episode.steps[k]);
    Check(commands.size() == episode.initial_players.size(),
          "CommandsFor does not give one command per player");
    if (k < 20) sim::Step(params, &world, commands, options);
  }
}

}  // namespace stormer::fuzz
