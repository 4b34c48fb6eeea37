// replay: turns .rcg game logs (the benchmark's, the demo's, any written by libsim) into
// self-contained HTML replays for the browser: the pitch to scale, the players and the ball, the
// decisions at the player who made them, play / pause / step / speed / scrub (libview/replay.h).
// Each page is written atomically beside its log (x.rcg -> x.html) or to --out (one log only).
// Exit codes: 0 done, 2 bad input (a missing or malformed log: "FILE:LINE: message"; a bad flag;
// an unwritable output), 1 other.
#include "libview/replay.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "apps/cli.h"
#include "libio/output_claim.h"

int main(int argc, char** argv) {
  CLI::App app{"stormer replay: .rcg game logs as self-contained HTML replays"};
  std::vector<std::string> logs;
  std::string out;
  std::string title;
  app.add_option("logs", logs, "the .rcg logs (each page is written beside its log)")->required();
  app.add_option("--out", out, "the page's path (one log only; default: the log's, as .html)");
  app.add_option("--title", title, "the page's heading (default: the log's file name)");
  if (const int code = stormer::apps::ParseOrExit(app, argc, argv, "replay"); code >= 0) {
    return code;
  }
  return stormer::apps::GuardedRun("replay", [&]() {
    if (!out.empty() && logs.size() != 1) {
      throw std::invalid_argument("--out: names one page, but " + std::to_string(logs.size()) +
                                  " logs are given");
    }
    std::vector<stormer::io::RunFile> outputs, inputs;
    std::vector<std::string> pages;
    for (const std::string& log : logs) {
      pages.push_back(out.empty() ? stormer::view::ReplayPathFor(log) : out);
      outputs.push_back({"page", pages.back()});
      inputs.push_back({"log", log});
    }
    const stormer::io::OutputClaim claim = stormer::io::OutputClaim::Claim(outputs, inputs);
    for (size_t i = 0; i < logs.size(); ++i) {
      const stormer::view::ReplaySummary s = stormer::view::WriteReplay(logs[i], pages[i], title);
      std::error_code ec;
      const std::filesystem::path abs = std::filesystem::absolute(pages[i], ec);
      std::printf(
          "replay: %s -> %s (%d frames, %d decisions, last cycle %d, %s, %d:%d); open "
          "file://%s\n",
          logs[i].c_str(), pages[i].c_str(), s.frames, s.decisions, s.last_cycle,
          s.final_mode.c_str(), s.score_l, s.score_r,
          ec ? pages[i].c_str() : abs.lexically_normal().c_str());
    }
    return 0;
  });
}
