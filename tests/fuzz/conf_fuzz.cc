// Fuzz target: rcssserver conf-file text through ApplyConf (libsim/params.h). A refused text
// must give one short ParamsError line "fuzz.conf:LINE: ..."; an accepted one must give Params
// inside every parameter's valid range whose full listing (ParamsToConf) reads back to the same
// Params, and under which a few cycles of a noisy, refereed 2v2 game end with finite state (a
// parameter that hangs a loop is a timeout).
#include <cmath>
#include <string>

#include "libsim/params.h"
#include "libsim/scenario.h"
#include "tests/fuzz/fuzz_targets.h"

namespace stormer::fuzz {

void FuzzConf(std::string_view data) {
  sim::Params params;
  try {
    sim::ApplyConf(data, "fuzz.conf", &params);
  } catch (const sim::ParamsError& e) {
    CheckOneLineError(e.what(), "fuzz.conf:");
    CheckShortError(e.what());
    Check(params == sim::Params{}, "a refused conf changed the Params");
    return;
  }
  try {
    sim::ValidateParams(params);
  } catch (const sim::ParamsError& e) {
    throw FuzzFinding(std::string("accepted conf fails ValidateParams: ") + e.what());
  }
  sim::Params again;
  sim::ApplyConf(sim::ParamsToConf(params), "listing", &again);
  Check(again == params, "the listing of an accepted conf does not read back to the same Params");
  bool finite = true;
  sim::RunDemoEpisode(
      params, sim::DemoSettings{.seed = 1, .cycles = 10}, [&finite](const sim::WorldState& w) {
        finite = finite && std::isfinite(w.ball.pos.x) && std::isfinite(w.ball.pos.y);
        for (int i = 0; i < w.num_players; ++i) {
          finite = finite && std::isfinite(w.players[i].pos.x) && std::isfinite(w.players[i].pos.y);
        }
      });
  Check(finite, "a game under an accepted conf's Params leaves finite positions");
}

}  // namespace stormer::fuzz
