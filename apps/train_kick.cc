// train-kick: trains one kick speed class with RTDP (skills/kick/kick_trainer.h) and writes the
// net file, a checkpoint after every cycle, and the learning curve (CSV and SVG).
//
//   train-kick --class 2.5 --preset v19 --cycles 30 [--out kick-2.5-v19.net] [--resume]
//
// Ctrl-C stops after the current cycle (its checkpoint is written), saves the net and the curve,
// and prints how to resume; a second Ctrl-C exits at once (the last checkpoint stays valid).
// Exit codes: 0 done, 130 interrupted, 2 bad input (flags, preset or conf, checkpoint), 1 other.
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdio>
#include <optional>
#include <string>

#include "librl/binary_io.h"
#include "libsim/params.h"
#include "skills/kick/kick_trainer.h"

namespace {

std::atomic<bool> g_stop{false};

void OnSigint(int) {
  if (g_stop.exchange(true)) _exit(130);
  static const char kMessage[] =
      "\ntrain-kick: interrupt: stopping after this cycle (Ctrl-C again to quit now)\n";
  const ssize_t ignored = write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
  (void)ignored;
}

// Shell-quotes a word if it needs it.
std::string Quote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_-./=:,+") == std::string::npos) {
    return s;
  }
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The command line that resumes run `s`.
std::string ResumeCommand(const stormer::skills::KickTrainSettings& s, const std::string& lr) {
  char speed[16];
  std::snprintf(speed, sizeof speed, "%.1f", stormer::skills::kKickSpeedClasses[s.speed_class]);
  return "train-kick --class " + std::string(speed) + " --preset " + Quote(s.preset) + " --seed " +
         std::to_string(s.seed) + " --cycles " + std::to_string(s.cycles) + " --trials " +
         std::to_string(s.trials_per_cycle) + " --lr " + lr + " --out " + Quote(s.out) +
         " --checkpoint " + Quote(s.checkpoint) + " --curve-csv " + Quote(s.curve_csv) +
         " --curve-svg " + Quote(s.curve_svg) + " --resume";
}

}  // namespace

int main(int argc, char** argv) {
  namespace skills = stormer::skills;
  CLI::App app{"train-kick: learn a kick speed class with RTDP (METHODS.md 1.2, 2)"};
  skills::KickTrainSettings settings;
  std::string speed_class = "2.5";
  std::string lr_text = "0.3";
  bool quiet = false;
  app.add_option("--class", speed_class, "speed class: 1.0, 2.0, 2.5, 3.0 or an index 0..3")
      ->capture_default_str();
  app.add_option("--preset", settings.preset, "parameter preset name (v19, paper) or conf file")
      ->capture_default_str();
  app.add_option("--seed", settings.seed, "training seed")->capture_default_str();
  app.add_option("--threads", settings.threads, "OpenMP threads (0 = all cores)")
      ->capture_default_str();
  app.add_option("--cycles", settings.cycles, "learning cycles to complete")->capture_default_str();
  app.add_option("--trials", settings.trials_per_cycle, "trials (start states) per cycle")
      ->capture_default_str();
  app.add_option("--lr", lr_text, "online backprop learning rate")->capture_default_str();
  app.add_option("--timeout-target", settings.timeout_target,
                 "target of the state a trial is cut in at t_max (< 0 = off, 1 = as a failure)")
      ->capture_default_str();
  std::string encoding = "K5";
  app.add_option("--encoding", encoding,
                 "value-net inputs: K5 (one net per class) or K4 (one net per 20-degree sector)")
      ->check(CLI::IsMember({"K5", "K4"}))
      ->capture_default_str();
  app.add_option("--eval-states", settings.eval_states, "held-out progress starts per cycle")
      ->capture_default_str();
  app.add_option("--out", settings.out, "net file (default kick-<speed>-<preset>.net in cwd)");
  app.add_option("--checkpoint", settings.checkpoint, "checkpoint file (default <out>.ckpt)");
  app.add_option("--curve-csv", settings.curve_csv, "learning-curve CSV (default <out stem>.csv)");
  app.add_option("--curve-svg", settings.curve_svg, "learning-curve SVG (default <out stem>.svg)");
  app.add_flag("--resume", settings.resume, "continue from the checkpoint");
  app.add_flag("--quiet", quiet, "print errors only");
  // Ranges are checked by ResolveKickTrainSettings (one-line messages).
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }

  const std::optional<int> c = skills::ParseKickSpeedClass(speed_class);
  if (!c) {
    std::fprintf(stderr,
                 "train-kick: --class %s: not a speed class (use 1.0, 2.0, 2.5, 3.0 or an index "
                 "0..3)\n",
                 speed_class.c_str());
    return 2;
  }
  settings.speed_class = *c;
  try {
    size_t used = 0;
    settings.learning_rate = std::stod(lr_text, &used);
    if (used != lr_text.size()) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    std::fprintf(stderr, "train-kick: --lr %s: not a number\n", lr_text.c_str());
    return 2;
  }

  skills::KickTrainCallbacks callbacks;
  callbacks.stop = &g_stop;
  skills::KickTrainResult result;
  try {
    settings = skills::ResolveKickTrainSettings(settings);
    if (!quiet)
      std::printf("train-kick\n%s\n", skills::DescribeKickTrainSettings(settings).c_str());
    const int cycles = settings.cycles;
    callbacks.progress = [quiet, cycles](const skills::KickCurvePoint& p) {
      if (quiet) return;
      std::printf(
          "cycle %d/%d  updates %lld  success %.3f [%.3f, %.3f] (held-out n=%d)  mean kicks %.1f  "
          "%.1f s\n",
          p.cycle, cycles, static_cast<long long>(p.updates), p.success_rate, p.ci_low, p.ci_high,
          p.n, p.mean_kicks, p.cycle_seconds);
      std::fflush(stdout);
    };
    struct sigaction action = {};
    action.sa_handler = OnSigint;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    result = skills::TrainKick(settings, callbacks);
  } catch (const std::runtime_error& e) {
    // Bad input: a preset conf (sim::ParamsError), a checkpoint or net file (rl::FileError),
    // settings the checkpoint refuses (skills::KickTrainError). The message names the file.
    std::fprintf(stderr, "train-kick: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "train-kick: error: %s\n", e.what());
    return 1;
  }

  const skills::KickTrainSettings& s = result.settings;
  if (result.stopped) {
    std::printf(
        "stopped after cycle %lld/%d (%lld updates); wrote %s (status interrupted), %s, %s\n"
        "checkpoint: %s\nresume with:\n  %s\n",
        static_cast<long long>(result.cycles_done), s.cycles,
        static_cast<long long>(result.updates), s.out.c_str(), s.curve_csv.c_str(),
        s.curve_svg.c_str(), s.checkpoint.c_str(), ResumeCommand(s, lr_text).c_str());
    return 130;
  }
  if (!quiet) {
    const skills::KickCurvePoint last =
        result.curve.empty() ? skills::KickCurvePoint{} : result.curve.back();
    std::printf(
        "done: %lld cycles, %lld updates, %.1f s; final held-out success %.3f [%.3f, %.3f]\n"
        "wrote %s, %s, %s (checkpoint %s)\n",
        static_cast<long long>(result.cycles_done), static_cast<long long>(result.updates),
        result.wall_seconds, last.success_rate, last.ci_low, last.ci_high, s.out.c_str(),
        s.curve_csv.c_str(), s.curve_svg.c_str(), s.checkpoint.c_str());
  }
  return 0;
}
