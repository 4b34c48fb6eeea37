// Fuzz target: .rcg game-log text through ParseRcg (libsim/rcg_writer.h), then an accepted log
// through the replay page's model and page (libview/replay.h). A refused text must give one
// std::runtime_error line "fuzz.rcg:LINE: ..." (the model: "fuzz.rcg: ..."); every record of an
// accepted log must point at a show index inside the log, the model must have one frame per show,
// every decision in a frame of the log, and the page exactly the template's two script blocks.
#include <stdexcept>
#include <string>

#include "libsim/rcg_writer.h"
#include "libview/replay.h"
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
  nlohmann::json model;
  try {
    model = view::ReplayData(log, "fuzz", "fuzz.rcg");
  } catch (const std::runtime_error& e) {
    CheckOneLineError(e.what(), "fuzz.rcg:");
    return;
  }
  Check(static_cast<int>(model["frames"].size()) == shows, "a frame per show");
  for (const nlohmann::json& d : model["decisions"]) {
    const int f = d["frame"].get<int>();
    Check(f >= 0 && f < shows, "decision frame outside the log");
  }
  const std::string page = view::ReplayHtml(model);
  size_t closes = 0;
  for (size_t at = page.find("</script"); at != std::string::npos;
       at = page.find("</script", at + 1)) {
    ++closes;
  }
  Check(closes == 2, "a message closed the page's script block");
}

}  // namespace stormer::fuzz
