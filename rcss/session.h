// Players and a trainer on one rcssserver, driven from one thread in lockstep (synch mode): every
// cycle the server sends each player its fullstate and the trainer its see_global, then
// (think); it steps once every client has answered (done).
//
//   rcss::ServerProcess server = rcss::ServerProcess::Start({.binary = rcss::FindServer()});
//   rcss::Session session(&server);
//   const int p = session.AddPlayer(sim::Side::kLeft, false);
//   session.Start();                       // trainer: play_on; lockstep from here
//   rcss::Cycle c = session.AwaitCycle();  // each client's sensors of cycle c.time
//   session.Trainer(rcss::TrainerMoveBall({10, 5}, {0, 0}));  // waits for (ok move)
//   session.Send(p, sim::Command::Kick(50, 0));
//   session.Done();                        // the server steps
//
// Connecting: each client's init goes to the server's port, the replies come from a port of its
// own, which the client then talks to. Until Start() returns, every (think) is answered at once
// (the server runs before_kick_off cycles while clients connect); Start() sets play_on (the
// clock runs from then on) and answers thinks until one cycle T in which every client has its
// (think) and none has answered: the lockstep starts there, and each AwaitCycle() returns the
// next cycle (T, T+1, ...). Every wait has a time limit; a server that died or stops answering is
// a ServerError naming the client and the cycle.
#pragma once

#include <atomic>
#include <exception>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "libsim/command.h"
#include "libsim/params.h"
#include "rcss/protocol.h"
#include "rcss/server.h"

namespace stormer::rcss {

/// What the clients received in one cycle.
struct Cycle {
  int time = 0;
  std::vector<SeenWorld> fullstate;  // per player, in AddPlayer order
  std::optional<SeenWorld> global;   // the trainer's see_global
  std::vector<std::string> heard;    // referee messages the players heard ("goal_l_1", ...)
};

class Session {
 public:
  struct Settings {
    std::string team_l = "stormer_l";  // the teams' names (one token each)
    std::string team_r = "stormer_r";
    int timeout_ms = 5000;  // for any one message
  };
  Session(ServerProcess* server, Settings settings);
  explicit Session(ServerProcess* server) : Session(server, Settings()) {}
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// Connects a player (ServerError / ProtocolError if refused); returns its index. The first
  /// player's parameter messages define params() and types().
  int AddPlayer(sim::Side side, bool goalie);
  /// Sets play_on and enters the lockstep (see the file comment); connects the trainer first.
  void Start();

  const sim::Params& params() const { return params_; }
  const std::vector<sim::PlayerType>& types() const { return types_; }
  const std::vector<std::string>& unknown_params() const { return unknown_params_; }
  int num_players() const { return static_cast<int>(players_.size()); }
  /// The team name of a side.
  const std::string& team(sim::Side side) const {
    return side == sim::Side::kLeft ? settings_.team_l : settings_.team_r;
  }

  /// Lets the server run on while this thread does other work: a background thread answers
  /// every (think) (about 40 cycles a second, the sensors dropped), since a synch-mode server
  /// waits 1.25 s at most for an answer and quits after 20 cycles missed in a row. The next
  /// AwaitCycle, Trainer, Send or Done stops it and enters the lockstep again in a fresh cycle
  /// (as Start does); an error the thread met (a dead server) is thrown there.
  void Idle();

  /// Waits for the next cycle's (think) of every client and returns their sensors.
  Cycle AwaitCycle();
  /// Sends a trainer command and waits for its (ok ...) ((error ...) is a ProtocolError).
  void Trainer(std::string_view command);
  /// Sends player `player`'s command of this cycle (nothing for a none command).
  void Send(int player, const sim::Command& command);
  /// Every client answers (done): the server steps.
  void Done();

 private:
  struct Client {
    std::string name;  // "l1", "r2", "trainer"
    UdpSocket socket;
    uint16_t server_port = 0;
    bool trainer = false;
    int last_time = -1;             // the time of the last sensor message
    bool think_pending = false;     // a (think) received and not answered
    int think_time = -1;            // the time of the pending think
    std::optional<SeenWorld> seen;  // this cycle's fullstate / see_global
    std::vector<std::string> heard;
  };

  // Receives one message for `c` (ServerError after the time limit); nullopt never.
  std::string Receive(Client* c, std::string_view waiting_for);
  // Handles a message: sensors, think, hear; returns its head.
  std::string_view Handle(Client* c, const std::string& text);
  // Reads what has arrived for every client and answers each (think) of a cycle before
  // `answer_before` at once; returns when nothing arrives within `quiet_ms` (or after the
  // time limit of one message).
  void Pump(int answer_before, int quiet_ms);
  // Answers thinks until every client holds an unanswered (think) of one cycle a little ahead.
  void EnterLockstep();
  // Stops the Idle thread (if running), rethrows its error, and enters the lockstep again.
  void Resume();

  ServerProcess* server_;
  Settings settings_;
  sim::Params params_;
  std::vector<sim::PlayerType> types_;
  std::vector<std::string> unknown_params_;
  std::vector<Client> players_;
  std::optional<Client> trainer_;
  bool started_ = false;
  std::thread idle_;
  std::atomic<bool> idle_stop_{false};
  std::exception_ptr idle_error_;
};

}  // namespace stormer::rcss
