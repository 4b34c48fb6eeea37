// demo: simulates a short noisy 2v2 episode (every player chases the ball, referee on) and
// writes it as an .rcg game log for rcssmonitor or soccerwindow2. The output is claimed before
// the episode (a regular file or nothing, in an existing folder, not written by another run) and
// written atomically; Ctrl-C leaves the old file and no temporary one.
// Exit codes: 0 done, 2 bad input (flags, preset or conf, an unwritable path), 1 other; ended
// by SIGINT on Ctrl-C.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "apps/cli.h"
#include "libio/output_claim.h"
#include "libsim/params.h"
#include "libsim/rcg_writer.h"
#include "libsim/scenario.h"

int main(int argc, char** argv) {
  CLI::App app{"stormer demo: a 2v2 episode written as an .rcg game log"};
  std::string out = "demo.rcg";
  std::string preset = "v19";
  stormer::sim::DemoSettings settings;
  app.add_option("--out", out, "output .rcg path")->capture_default_str();
  app.add_option("--preset", preset, "parameter preset name or conf file")->capture_default_str();
  app.add_option("--seed", settings.seed, "world and noise seed")
      ->check(CLI::Range(uint64_t{0}, uint64_t{1} << 62))
      ->capture_default_str();
  app.add_option("--cycles", settings.cycles, "cycles to simulate")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  if (const int code = stormer::apps::ParseOrExit(app, argc, argv, "demo"); code >= 0) return code;
  return stormer::apps::GuardedRun("demo", [&]() {
    const stormer::sim::Params params = stormer::sim::LoadPreset(preset);
    const stormer::io::OutputClaim claim = stormer::io::OutputClaim::Claim(
        {{"--out", out}}, {{"--preset", stormer::sim::PresetPath(preset)}});
    std::printf("demo: preset %s, seed %llu, %d cycles -> %s\n", preset.c_str(),
                static_cast<unsigned long long>(settings.seed), settings.cycles, out.c_str());
    stormer::sim::RcgWriter writer(out, params);
    const stormer::sim::DemoResult r = stormer::sim::RunDemoEpisode(
        params, settings, [&](const stormer::sim::WorldState& s) { writer.Write(s); });
    writer.Close();
    std::printf("demo: %d cycles, score %d:%d, %d shows written to %s\n", r.cycles, r.goals_l,
                r.goals_r, writer.shows_written(), out.c_str());
    return 0;
  });
}
