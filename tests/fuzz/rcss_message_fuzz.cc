// Fuzz target: a datagram from rcssserver through the client's parsers (rcss/protocol.h):
// ParseMessage, then by its head ParsePlayerInit, ApplyParamMessage, ParsePlayerType,
// ParseFullState or ParseSeeGlobal (and UpdateWorld of a 2v1 world for a parsed fullstate). A
// refused message must be one short line (rcss::ProtocolError); an accepted fullstate must give
// finite numbers.
#include <cmath>
#include <stdexcept>
#include <string>

#include "libsim/params.h"
#include "libsim/world_state.h"
#include "rcss/protocol.h"
#include "tests/fuzz/fuzz_targets.h"

namespace stormer::fuzz {

void FuzzRcssMessage(std::string_view data) {
  try {
    const sim::Sexp m = rcss::ParseMessage(data);
    const std::string_view head = m.head();
    sim::Params params;
    if (head == "init" || head == "error") {
      const rcss::PlayerInit init = rcss::ParsePlayerInit(m);
      Check(init.unum >= 1 && init.unum <= 11, "init unum outside 1..11");
    } else if (head == "server_param" || head == "player_param") {
      rcss::ApplyParamMessage(m, &params);
    } else if (head == "player_type") {
      int id = -1;
      rcss::ParsePlayerType(m, params, &id);
      Check(id >= 0, "negative player type id");
    } else if (head == "fullstate" || head == "see_global") {
      const rcss::SeenWorld w =
          head == "fullstate" ? rcss::ParseFullState(m) : rcss::ParseSeeGlobal(m, "TL");
      Check(std::isfinite(w.ball_pos.x) && std::isfinite(w.ball_vel.y), "a non-finite ball");
      for (const rcss::SeenPlayer& p : w.players) {
        Check(std::isfinite(p.pos.x) && std::isfinite(p.body_deg), "a non-finite player");
      }
      sim::WorldState world;
      world.AddPlayer(params, sim::Side::kLeft, 1, {});
      world.AddPlayer(params, sim::Side::kLeft, 2, {});
      world.AddPlayer(params, sim::Side::kRight, 1, {});
      rcss::UpdateWorld(w, &world);
      for (int i = 0; i < world.num_players; ++i) {
        const double b = world.players[i].body;
        Check(b >= -4.0 && b <= 4.0, "a body angle outside [-pi, pi]");
      }
    }
  } catch (const rcss::ProtocolError& e) {
    Check(std::string_view(e.what()).find('\n') == std::string_view::npos,
          "error message spans several lines: " + std::string(e.what()));
    CheckShortError(e.what());
  }
}

}  // namespace stormer::fuzz
