#include "rcss/session.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <thread>

namespace stormer::rcss {
namespace {

using Clock = std::chrono::steady_clock;

int MillisLeft(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  return left.count() > 0 ? static_cast<int>(left.count()) : 0;
}

std::string SideName(sim::Side side) { return side == sim::Side::kLeft ? "l" : "r"; }

}  // namespace

Session::Session(ServerProcess* server, Settings settings)
    : server_(server), settings_(std::move(settings)) {
  if (settings_.team_l.empty() || settings_.team_r.empty() ||
      settings_.team_l == settings_.team_r) {
    throw std::invalid_argument("rcss session: two different, non-empty team names are needed");
  }
}

std::string_view Session::Handle(Client* c, const std::string& text) {
  if (text.empty()) return {};  // the server sends empty datagrams now and then
  const sim::Sexp m = ParseMessage(text);
  const std::string_view head = m.head();
  if (head == "fullstate" && !c->trainer) {
    c->seen = ParseFullState(m);
    c->last_time = c->seen->time;
  } else if (head == "see_global" && c->trainer) {
    c->seen = ParseSeeGlobal(m, settings_.team_l);
    c->last_time = c->seen->time;
  } else if (head == "think") {
    c->think_pending = true;
    c->think_time = c->last_time;
  } else if (head == "hear" && m.items.size() >= 4 && m.items[2].text == "referee") {
    c->heard.emplace_back(m.items[3].text);
  } else if (head == "error" && !c->trainer && c->server_port != 0) {
    throw ProtocolError(c->name + ": the server answered '" + ClipMessage(text) + "'");
  }
  return head;
}

std::string Session::Receive(Client* c, std::string_view waiting_for) {
  const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(settings_.timeout_ms);
  for (;;) {
    uint16_t from = 0;
    const std::optional<std::string> m =
        c->socket.Receive(std::min(100, MillisLeft(deadline)), &from);
    if (m) {
      if (c->server_port == 0) c->server_port = from;  // the reply to init names the client's port
      return *m;
    }
    server_->CheckAlive();
    if (MillisLeft(deadline) == 0) {
      throw ServerError("rcssserver (pid " + std::to_string(server_->pid()) +
                        ") stopped answering: no " + std::string(waiting_for) + " for " + c->name +
                        " within " + std::to_string(settings_.timeout_ms) + " ms (cycle " +
                        std::to_string(c->last_time) + ")");
    }
  }
}

void Session::Pump(int answer_before, int quiet_ms) {
  // never longer than one message's time limit, however busy the server is
  const Clock::time_point give_up = Clock::now() + std::chrono::milliseconds(settings_.timeout_ms);
  std::vector<Client*> all;
  for (Client& p : players_) all.push_back(&p);
  if (trainer_) all.push_back(&*trainer_);
  Clock::time_point quiet_until = Clock::now() + std::chrono::milliseconds(quiet_ms);
  while (Clock::now() < quiet_until && Clock::now() < give_up) {
    bool any = false;
    for (Client* c : all) {
      uint16_t from = 0;
      while (std::optional<std::string> m = c->socket.Receive(0, &from)) {
        any = true;
        Handle(c, *m);
      }
      if (c->think_pending && c->think_time < answer_before) {
        c->socket.SendTo(c->server_port, rcss::Done());
        c->think_pending = false;
      }
    }
    if (any) {
      quiet_until = Clock::now() + std::chrono::milliseconds(quiet_ms);
    } else {
      server_->CheckAlive();
      // wait on the first socket briefly (a short sleep that wakes on a message)
      uint16_t from = 0;
      if (std::optional<std::string> m = all.front()->socket.Receive(2, &from)) {
        Handle(all.front(), *m);
        quiet_until = Clock::now() + std::chrono::milliseconds(quiet_ms);
      }
    }
  }
}

int Session::AddPlayer(sim::Side side, bool goalie) {
  if (started_) throw std::logic_error("rcss session: AddPlayer after Start");
  Client c;
  c.name = "player " + std::to_string(players_.size() + 1);
  c.socket.SendTo(server_->port(), PlayerInitCommand(team(side), goalie));
  const bool first = players_.empty();
  // init, then server_param, player_param and the player types (the first player reads them)
  bool have_init = false, have_server = false, have_player = false;
  while (!have_init || (first && (!have_server || !have_player ||
                                  static_cast<int>(types_.size()) < params_.player_types))) {
    const std::string text = Receive(&c, have_init ? "parameters" : "reply to its init");
    if (text.empty()) continue;
    const sim::Sexp m = ParseMessage(text);
    const std::string_view head = m.head();
    if (!have_init) {
      if (head != "init" && head != "error") continue;
      const PlayerInit init = ParsePlayerInit(m);
      if (init.side != side) {
        throw ProtocolError("the server put the player on side " + SideName(init.side) + ", not " +
                            SideName(side));
      }
      c.name = SideName(side) + std::to_string(init.unum);
      have_init = true;
    } else if (first && (head == "server_param" || head == "player_param")) {
      for (std::string& u : ApplyParamMessage(m, &params_)) unknown_params_.push_back(u);
      (head == "server_param" ? have_server : have_player) = true;
      if (have_server && have_player) {
        try {
          sim::ValidateParams(params_);
        } catch (const sim::ParamsError& e) {
          throw ProtocolError(std::string("the server's parameters: ") + e.what());
        }
      }
    } else if (first && head == "player_type") {
      int id = -1;
      const sim::PlayerType t = ParsePlayerType(m, params_, &id);
      if (id != static_cast<int>(types_.size())) {
        throw ProtocolError("player type " + std::to_string(id) + " out of order");
      }
      types_.push_back(t);
    } else {
      Handle(&c, text);
    }
  }
  players_.push_back(std::move(c));
  Pump(/*answer_before=*/1 << 30, /*quiet_ms=*/5);
  return static_cast<int>(players_.size()) - 1;
}

void Session::Start() {
  if (started_) throw std::logic_error("rcss session: Start twice");
  if (players_.empty()) throw std::logic_error("rcss session: Start without players");
  trainer_.emplace();
  trainer_->name = "trainer";
  trainer_->trainer = true;
  trainer_->socket.SendTo(server_->coach_port(), TrainerInit());
  for (;;) {
    const std::string text = Receive(&*trainer_, "reply to the trainer's init");
    if (text.empty()) continue;
    const sim::Sexp m = ParseMessage(text);
    if (m.head() == "init") break;
    if (m.head() == "error") {
      throw ProtocolError("the server refused the trainer: " + ClipMessage(text));
    }
  }
  Trainer("(eye on)");
  Trainer(TrainerChangeMode(sim::PlayMode::kPlayOn));
  EnterLockstep();
  started_ = true;
}

void Session::EnterLockstep() {
  // Lockstep from a cycle T a little ahead: answer every think before T, hold those of T.
  // (The server steps as fast as the thinks are answered now: never wait for a quiet moment.)
  int latest = 0;
  for (const Client& p : players_) latest = std::max(latest, p.last_time);
  latest = std::max(latest, trainer_->last_time);
  const int start = latest + 2;
  const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(settings_.timeout_ms);
  for (;;) {
    Pump(start, 2);
    bool all = trainer_->think_pending && trainer_->think_time == start;
    for (const Client& p : players_) all = all && p.think_pending && p.think_time == start;
    if (all) break;
    server_->CheckAlive();
    if (MillisLeft(deadline) == 0) {
      throw ServerError("rcssserver (pid " + std::to_string(server_->pid()) +
                        ") did not reach cycle " + std::to_string(start) + " with every client");
    }
  }
}

Session::~Session() {
  if (idle_.joinable()) {
    idle_stop_ = true;
    idle_.join();
  }
}

void Session::Idle() {
  if (!started_) throw std::logic_error("rcss session: Idle before Start");
  if (idle_.joinable()) return;
  idle_stop_ = false;
  idle_error_ = nullptr;
  idle_ = std::thread([this] {
    try {
      while (!idle_stop_) {
        Pump(/*answer_before=*/1 << 30, /*quiet_ms=*/1);
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    } catch (...) {
      idle_error_ = std::current_exception();
    }
  });
}

void Session::Resume() {
  if (!idle_.joinable()) return;
  idle_stop_ = true;
  idle_.join();
  if (idle_error_) {
    const std::exception_ptr e = idle_error_;
    idle_error_ = nullptr;
    std::rethrow_exception(e);
  }
  EnterLockstep();
}

Cycle Session::AwaitCycle() {
  if (!started_) throw std::logic_error("rcss session: AwaitCycle before Start");
  Resume();
  std::vector<Client*> all;
  for (Client& p : players_) all.push_back(&p);
  all.push_back(&*trainer_);
  for (Client* c : all) {
    while (!c->think_pending) Handle(c, Receive(c, "(think)"));
  }
  Cycle cycle;
  cycle.time = trainer_->think_time;
  for (Client* c : all) {
    if (c->think_time != cycle.time) {
      throw ProtocolError("out of step: " + c->name + " is at cycle " +
                          std::to_string(c->think_time) + ", the trainer at " +
                          std::to_string(cycle.time));
    }
    if (!c->seen) throw ProtocolError(c->name + ": no sensors before (think)");
    cycle.heard.insert(cycle.heard.end(), c->heard.begin(), c->heard.end());
    c->heard.clear();
  }
  for (Client& p : players_) cycle.fullstate.push_back(*p.seen);
  cycle.global = trainer_->seen;
  return cycle;
}

void Session::Trainer(std::string_view command) {
  Resume();
  Client& t = *trainer_;
  t.socket.SendTo(t.server_port, command);
  for (;;) {
    const std::string text = Receive(&t, "reply to '" + ClipMessage(command) + "'");
    const std::string_view head = Handle(&t, text);
    if (head == "ok" || head == "init") return;
    if (head == "error" || head == "warning") {
      throw ProtocolError("the server answered '" + ClipMessage(text) + "' to the trainer's '" +
                          ClipMessage(command) + "'");
    }
  }
}

void Session::Send(int player, const sim::Command& command) {
  Resume();
  Client& p = players_.at(static_cast<size_t>(player));
  const std::string text = PlayerCommand(command);
  if (!text.empty()) p.socket.SendTo(p.server_port, text);
}

void Session::Done() {
  Resume();
  for (Client& p : players_) {
    p.socket.SendTo(p.server_port, rcss::Done());
    p.think_pending = false;
  }
  trainer_->socket.SendTo(trainer_->server_port, rcss::Done());
  trainer_->think_pending = false;
}

}  // namespace stormer::rcss
