// Fuzz target: .rcg game-log text through ParseRcg (libsim/rcg_writer.h). A refused text must
// give one std::runtime_error line "fuzz.rcg:LINE: ..."; every record of an accepted log must
// point at a show index inside the log.
#include <stdexcept>
#include <string>

#include "libsim/rcg_writer.h"
#include "tests/fuzz/fuzz_targets.h"

namespace stormer::fuzz {

void FuzzRcg(std::string_view data) {
  sim::RcgLog log;
  try {
    log = sim::ParseRcg(data, "fuzz.rcg");
  } catch (const std::runtime_error& e) {
    CheckOneLineError(e.what(), "fuzz.rcg:");
    return;
  }
  const int shows = static_cast<int>(log.shows.size());
  for (const sim::RcgPlayModeRecord& r : log.playmodes) {
    Check(r.show_index >= 0 && r.show_index <= shows, "playmode show_index outside the log");
  }
  for (const sim::RcgTeamRecord& r : log.teams) {
    Check(r.show_index >= 0 && r.show_index <= shows, "team show_index outside the log");
  }
  for (const sim::RcgMessageRecord& r : log.messages) {
    Check(r.show_index >= 0 && r.show_index <= shows, "msg show_index outside the log");
  }
}

}  // namespace stormer::fuzz
