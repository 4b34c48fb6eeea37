#include "rcss/server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace stormer::rcss {
namespace {

[[noreturn]] void Fail(const std::string& what, int err) {
  throw ServerError(what + ": " + std::strerror(err));
}

sockaddr_in Loopback(uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// UdpSocket

UdpSocket::UdpSocket() {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) Fail("cannot make a UDP socket", errno);
  sockaddr_in a = Loopback(0);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    Fail("cannot bind a UDP socket on 127.0.0.1", err);
  }
  socklen_t len = sizeof a;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
  // room for a burst of messages (the 18 player types on connect)
  const int size = 1 << 20;
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &size, sizeof size);
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

UdpSocket::UdpSocket(UdpSocket&& o) noexcept : fd_(o.fd_), port_(o.port_) { o.fd_ = -1; }

UdpSocket& UdpSocket::operator=(UdpSocket&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    port_ = o.port_;
    o.fd_ = -1;
  }
  return *this;
}

void UdpSocket::SendTo(uint16_t port, std::string_view message) {
  std::string data(message);
  data.push_back('\0');
  const sockaddr_in a = Loopback(port);
  const ssize_t n =
      ::sendto(fd_, data.data(), data.size(), 0, reinterpret_cast<const sockaddr*>(&a), sizeof a);
  if (n < 0 || static_cast<size_t>(n) != data.size()) {
    Fail("cannot send to 127.0.0.1:" + std::to_string(port), errno);
  }
}

std::optional<std::string> UdpSocket::Receive(int timeout_ms, uint16_t* from_port) {
  pollfd p{fd_, POLLIN, 0};
  int r = 0;
  do {
    r = ::poll(&p, 1, timeout_ms);
  } while (r < 0 && errno == EINTR);
  if (r < 0) Fail("cannot wait for the server", errno);
  if (r == 0) return std::nullopt;
  std::string buf(65536, '\0');
  sockaddr_in from{};
  socklen_t len = sizeof from;
  const ssize_t n =
      ::recvfrom(fd_, buf.data(), buf.size(), 0, reinterpret_cast<sockaddr*>(&from), &len);
  if (n < 0) Fail("cannot receive from the server", errno);
  buf.resize(static_cast<size_t>(n));
  while (!buf.empty() && buf.back() == '\0') buf.pop_back();
  if (from_port != nullptr) *from_port = ntohs(from.sin_port);
  return buf;
}

uint16_t FreePort() {
  UdpSocket s;
  return s.port();
}

std::string FindServer(const std::string& explicit_path) {
  if (!explicit_path.empty()) return explicit_path;
  if (const char* env = std::getenv("RCSS_SERVER"); env != nullptr && *env != '\0') return env;
  const std::string built = std::string(STORMER_SOURCE_ROOT) + "/build/rcssserver/bin/rcssserver";
  if (::access(built.c_str(), X_OK) == 0) return built;
  return "";
}

std::vector<std::string> ServerArguments(const ServerOptions& o, uint16_t port, uint16_t coach_port,
                                         uint16_t olcoach_port) {
  std::vector<std::string> a = {
      "server::port=" + std::to_string(port),
      "server::coach_port=" + std::to_string(coach_port),
      "server::olcoach_port=" + std::to_string(olcoach_port),
      "server::synch_mode=true",
      "server::coach=true",
      "server::fullstate_l=true",
      "server::fullstate_r=true",
      "server::half_time=-1",
      "server::use_offside=false",
      "server::auto_mode=false",
      "server::game_logging=false",
      "server::text_logging=false",
      "server::keepaway_logging=false",
      "player::allow_mult_default_type=true",
      std::string("server::coach_w_referee=") + (o.referee ? "true" : "false"),
  };
  if (!o.noise) {
    for (const char* s :
         {"server::ball_rand=0", "server::player_rand=0", "server::kick_rand=0",
          "server::wind_none=true", "server::wind_force=0", "server::wind_rand=0"}) {
      a.emplace_back(s);
    }
  }
  if (o.random_seed >= 0) a.push_back("player::random_seed=" + std::to_string(o.random_seed));
  a.insert(a.end(), o.extra.begin(), o.extra.end());
  return a;
}

sim::Params WithServerArguments(sim::Params params, const std::vector<std::string>& arguments) {
  for (const std::string& a : arguments) {
    const size_t colons = a.find("::"), eq = a.find('=');
    if (colons == std::string::npos || eq == std::string::npos || eq < colons) continue;
    const std::string name = a.substr(colons + 2, eq - colons - 2);
    if (sim::FindParam(name) == nullptr) continue;
    std::string error;
    if (!sim::SetParam(&params, name, a.substr(eq + 1), &error)) {
      throw ServerError("server argument " + a + ": " + error);
    }
  }
  return params;
}

// ---------------------------------------------------------------------------------------------
// ServerProcess

ServerProcess ServerProcess::Start(const ServerOptions& options) {
  if (options.binary.empty()) {
    throw ServerError(
        "rcssserver not found: build it with scripts/rcssserver.sh (into "
        "build/rcssserver/), or name it with RCSS_SERVER or --server");
  }
  if (::access(options.binary.c_str(), X_OK) != 0) {
    Fail("rcssserver '" + options.binary + "' cannot be run", errno);
  }
  ServerProcess s;
  std::string tmpl = (std::filesystem::temp_directory_path() / "stormer-rcss.XXXXXX").string();
  if (::mkdtemp(tmpl.data()) == nullptr) Fail("cannot make a server folder", errno);
  s.dir_ = tmpl;
  s.log_path_ = s.dir_ + "/server.log";
  s.port_ = FreePort();
  do {
    s.coach_port_ = FreePort();
  } while (s.coach_port_ == s.port_);
  do {
    s.olcoach_port_ = FreePort();
  } while (s.olcoach_port_ == s.port_ || s.olcoach_port_ == s.coach_port_);

  s.arguments_ = ServerArguments(options, s.port_, s.coach_port_, s.olcoach_port_);
  // The server runs in its folder: a relative path is made absolute first.
  std::error_code ec;
  const std::string binary = std::filesystem::absolute(options.binary, ec).string();
  s.binary_ = binary;
  std::vector<std::string> args = {binary};
  for (const std::string& a : s.arguments_) args.push_back(a);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // the environment, with RCSS_CONF_DIR and HOME in the fresh folder
  std::vector<std::string> env_text;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string_view v(*e);
    if (v.rfind("RCSS_CONF_DIR=", 0) == 0 || v.rfind("HOME=", 0) == 0) continue;
    env_text.emplace_back(v);
  }
  env_text.push_back("RCSS_CONF_DIR=" + s.dir_);
  env_text.push_back("HOME=" + s.dir_);
  std::vector<char*> envp;
  for (std::string& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, s.log_path_.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addchdir_np(&fa, s.dir_.c_str());
  const int err = ::posix_spawn(&s.pid_, binary.c_str(), &fa, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  if (err != 0) {
    s.pid_ = -1;
    Fail("cannot start rcssserver '" + options.binary + "'", err);
  }
  // It listens within a few ms; a port in use or a bad option makes it exit at once.
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  s.CheckAlive();
  return s;
}

ServerProcess::~ServerProcess() { Stop(); }

ServerProcess::ServerProcess(ServerProcess&& o) noexcept { *this = std::move(o); }

ServerProcess& ServerProcess::operator=(ServerProcess&& o) noexcept {
  if (this != &o) {
    Stop();
    pid_ = o.pid_;
    status_ = o.status_;
    reaped_ = o.reaped_;
    port_ = o.port_;
    coach_port_ = o.coach_port_;
    olcoach_port_ = o.olcoach_port_;
    dir_ = std::move(o.dir_);
    log_path_ = std::move(o.log_path_);
    arguments_ = std::move(o.arguments_);
    binary_ = std::move(o.binary_);
    o.pid_ = -1;
    o.dir_.clear();
  }
  return *this;
}

bool ServerProcess::Alive() {
  if (pid_ < 0 || reaped_) return false;
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == pid_) {
    reaped_ = true;
    status_ = status;
    return false;
  }
  return true;
}

void ServerProcess::CheckAlive() {
  if (Alive()) return;
  std::string how;
  if (WIFEXITED(status_)) {
    how = "exited with code " + std::to_string(WEXITSTATUS(status_));
  } else if (WIFSIGNALED(status_)) {
    how = "was killed by signal " + std::to_string(WTERMSIG(status_));
  } else {
    how = "is not running";
  }
  const std::string last = LastOutputLine();
  throw ServerError("rcssserver (pid " + std::to_string(pid_) + ") " + how +
                    (last.empty() ? "" : ": " + last));
}

std::string ServerProcess::LastOutputLine() const {
  std::ifstream in(log_path_);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  if (last.size() > 160) last = last.substr(0, 157) + "...";
  return last;
}

void ServerProcess::Stop() {
  if (pid_ > 0 && !reaped_) {
    ::kill(pid_, SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (Alive() && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (!reaped_) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
      reaped_ = true;
      status_ = status;
    }
  }
  if (!dir_.empty()) {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
    dir_.clear();
  }
}

}  // namespace stormer::rcss
