// Talking to a real rcssserver 19 on loopback: a UDP socket with a timeout on every wait, and the
// server as a child process on free ports with a fresh configuration folder, stopped by its
// process id. Nothing here requires the server to exist: FindServer says where it is or that it
// is missing (and how to get it: scripts/rcssserver.sh).
//
// Errors are rcss::ServerError, one line: a missing binary, a server that does not start, dies
// (with the last line it printed) or stops answering.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "libsim/params.h"

namespace stormer::rcss {

/// The server is missing, refused us, died or stopped answering; what() is one line.
class ServerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A UDP socket bound to 127.0.0.1 on a port the system picks. Move-only.
class UdpSocket {
 public:
  UdpSocket();  // ServerError if the socket cannot be made
  ~UdpSocket();
  UdpSocket(UdpSocket&& o) noexcept;
  UdpSocket& operator=(UdpSocket&& o) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  /// Sends `message` plus a terminating NUL to 127.0.0.1:port.
  void SendTo(uint16_t port, std::string_view message);
  /// The next datagram (trailing NULs dropped) and the port it came from, or nullopt when none
  /// arrives within timeout_ms.
  std::optional<std::string> Receive(int timeout_ms, uint16_t* from_port);
  uint16_t port() const { return port_; }

 private:
  int fd_ = -1;
  uint16_t port_ = 0;
};

/// A port on 127.0.0.1 that was free a moment ago (bound and released); two calls in a row give
/// different ports. Races with other programs are possible but rare; the server reports a port
/// in use by exiting, which Start turns into an error.
uint16_t FreePort();

/// The server binary: `explicit_path` if given, else $RCSS_SERVER, else
/// <source>/build/rcssserver/bin/rcssserver (scripts/rcssserver.sh) if it exists; "" when none
/// is found.
std::string FindServer(const std::string& explicit_path = {});

/// How to start the server.
struct ServerOptions {
  std::string binary;    // the rcssserver executable (FindServer)
  bool noise = true;     // false: ball_rand, player_rand, kick_rand 0 and no wind
  bool referee = false;  // coach_w_referee: goals, outs and restarts by the server's referee
  // player::random_seed, the seed of the heterogeneous player types (the same types on every
  // run; negative: the server's default, -1, seeds them from the clock). The server's noise has
  // no seed to set: rcssserver 19 seeds it from the clock, so noisy runs differ run to run.
  int random_seed = 1;
  std::vector<std::string> extra;  // further server::/player:: options, "server::name=value"
  double start_timeout_s = 10.0;   // for the server to answer its first client
};

/// The options every run uses (../shared/rcssserver/README.md, "Run it the way a test should"):
/// synch mode, fullstate for both sides, the trainer on, no halves, offside or auto mode, no logs,
/// allow_mult_default_type; the ports; then noise, referee and the random seed as asked, then
/// `extra`.
std::vector<std::string> ServerArguments(const ServerOptions& options, uint16_t port,
                                         uint16_t coach_port, uint16_t olcoach_port);

/// `params` with every "server::name=value" / "player::name=value" argument of `arguments` that
/// names a parameter libsim knows applied: the physics a server started so should report.
/// ServerError for a value libsim refuses.
sim::Params WithServerArguments(sim::Params params, const std::vector<std::string>& arguments);

/// A running server (a child process): started on free loopback ports with a fresh
/// configuration folder (RCSS_CONF_DIR and HOME point there, so nothing in ~/ is touched), its
/// output in a file there; stopped by its process id (SIGTERM, then SIGKILL after 2 s) and the
/// folder removed when destroyed. Move-only.
class ServerProcess {
 public:
  /// Starts the server. ServerError if the binary is missing or not executable, or the process
  /// cannot be started or exits at once (with the last line of its output).
  static ServerProcess Start(const ServerOptions& options);
  ServerProcess() = default;
  ~ServerProcess();
  ServerProcess(ServerProcess&& o) noexcept;
  ServerProcess& operator=(ServerProcess&& o) noexcept;
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  uint16_t port() const { return port_; }              // players
  uint16_t coach_port() const { return coach_port_; }  // the trainer
  pid_t pid() const { return pid_; }
  /// The arguments it was started with (ServerArguments), without the binary.
  const std::vector<std::string>& arguments() const { return arguments_; }
  /// The executable it runs (absolute).
  const std::string& binary() const { return binary_; }
  /// False once the process has exited (reaped).
  bool Alive();
  /// ServerError "rcssserver (pid N) exited with code C: LAST LINE" if it is no longer running.
  void CheckAlive();
  /// The last non-empty line the server printed ("" if none).
  std::string LastOutputLine() const;
  /// Stops the server now (what the destructor does).
  void Stop();

 private:
  pid_t pid_ = -1;
  int status_ = 0;
  bool reaped_ = false;
  uint16_t port_ = 0, coach_port_ = 0, olcoach_port_ = 0;
  std::string dir_;       // the configuration folder (removed at Stop)
  std::string log_path_;  // the server's stdout and stderr
  std::vector<std::string> arguments_;
  std::string binary_;
};

}  // namespace stormer::rcss
