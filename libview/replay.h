// The replay viewer: one self-contained HTML page per .rcg log (no network, no external script
// or font) that plays the episode on a pitch drawn to scale, with each decision shown at the
// player who made it, and an index page per benchmark run linking the replays.
//
// Data flow: the log file -> sim::ReadRcg (libsim's reader of the logs we write) -> ReplayData,
// the page's model as JSON (the frames, the players, the decisions, the annotations) -> the
// checked-in template (libview/replay_template.html, embedded at build time) with the model
// inserted -> the page, written atomically (libio).
//
// What the model takes from the log (../shared/RCG.md):
// - every show is a frame: its cycle T, play mode and score (the latest playmode / team record
//   before it), the ball (position, velocity) and every live slot (STATE != 0) as
//   [x, y, body, neck, state];
// - the players: every slot live in some frame, with its kickable radius (its player type's
//   player_size + kickable_margin, plus the server's ball_size; defaults where absent), and per
//   frame the slots within it of the ball ("holders": the viewer rings their kickable area);
// - board-1 messages `A<n>: <move>` (`D<n>: ...`) are decisions of the left (right) unum n,
//   placed at the frame in which they were made: the frame whose T is the message's, at or just
//   before the next show (the benchmark writes a decision with the T of the world it was made in,
//   before that cycle's step); `(result ...)` is the final result; any other message is listed
//   as it is;
// - board-2 messages `(reach (S U) X Y C)...` (the benchmark's annotation: each defender's
//   earliest-reach point and its cycles, attack_bench.h) are the frame's reach points.
//
// The page (libview/replay_template.html) has a test hook: `#frame=N` or `#cycle=T` opens that
// frame paused, `#steps=K` presses the right-arrow key K times from the first frame, and `#test`
// then writes what is on screen (the pitch's, the ball's and every player's position in screen
// pixels, the decision labels shown) as JSON into <pre id="stormer-test">, for the browser test.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "libsim/rcg_writer.h"

namespace stormer::view {

/// The page's model of a parsed log (see the file comment). `title` heads the page. Throws
/// std::runtime_error "FILE: ..." (FILE = `filename`) for a log without a show, a parameter that
/// is not a number where one is needed, or a reach annotation that does not parse.
nlohmann::json ReplayData(const sim::RcgLog& log, std::string_view title,
                          std::string_view filename);

/// The self-contained page for a model (the template with the model inserted; `<` inside the
/// data is escaped so that no message can close the script block).
std::string ReplayHtml(const nlohmann::json& data);

/// What a written replay shows.
struct ReplaySummary {
  int frames = 0;
  int decisions = 0;
  int last_cycle = 0;
  std::string final_mode;  // the last frame's play mode, e.g. "goal_l"
  int score_l = 0, score_r = 0;
};

/// Reads the log at `rcg_path` and writes its page to `html_path` atomically (temporary file,
/// then rename: nothing is half-written, an existing page is replaced only by a complete one).
/// `title` "" = the log's file name. Errors: a missing or malformed log throws
/// std::runtime_error "FILE:LINE: message" (nothing is written), an output that cannot be
/// written io::FileError naming it.
ReplaySummary WriteReplay(const std::string& rcg_path, const std::string& html_path,
                          std::string_view title = {});

/// The page written beside a log: `x.rcg` -> `x.html` (any other name gets `.html` appended).
std::string ReplayPathFor(const std::string& rcg_path);

/// One row of a run's index page.
struct ReplayIndexEntry {
  std::string task, policy, outcome;
  int episode = 0;  // the episode's index in the held-out set
  int cycles = 0;
  std::string href;  // the replay page, relative to the index
};

/// The index page: a heading (`title`), a line of text (`subtitle`) and one row per entry
/// (task, policy, episode, outcome, cycles) linking its replay. Self-contained like a replay.
std::string ReplayIndexHtml(std::string_view title, std::string_view subtitle,
                            const std::vector<ReplayIndexEntry>& entries);

/// HTML text escaping (&, <, >, ", ').
std::string EscapeHtml(std::string_view text);

}  // namespace stormer::view
