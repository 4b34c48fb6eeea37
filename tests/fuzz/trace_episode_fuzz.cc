// Fuzz target: one traces-file line through ParseEpisode (libsim/trace/trace_file.h). A refused
// line must give one TraceError line "fuzz.jsonl:7: ..."; for an accepted episode the builders
// the checker runs next (ParamsFor, PlayerTypeFor, InitialState, CommandsFor) must work without
// an exception, and its parameters must lie inside their valid ranges.
#include <string>

#include "libsim/params.h"
#include "libsim/trace/trace_file.h"
#include "tests/fuzz/fuzz_targets.h"

namespace stormer::fuzz {

void FuzzTraceEpisode(std::string_view data) {
  sim::trace::TraceEpisode episode;
  try {
    episode = sim::trace::ParseEpisode(std::string(data), "fuzz.jsonl", 7);
  } catch (const sim::trace::TraceError& e) {
    CheckOneLineError(e.what(), "fuzz.jsonl:7: ");
    return;
  }
  const sim::Params params = sim::trace::ParamsFor(episode);
  sim::ValidateParams(params);
  sim::trace::PlayerTypeFor(episode, params);
  sim::trace::InitialState(episode, params, /*seed=*/1);
  for (const sim::trace::TraceStep& step : episode.steps) {
    Check(sim::trace::CommandsFor(episode, step).size() == episode.initial_players.size(),
          "CommandsFor does not give one command per player");
  }
}

}  // namespace stormer::fuzz
