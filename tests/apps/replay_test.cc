// The replay tool end to end: its input checks (one-line errors, nothing written), and the page it
// writes loaded in a real browser (Debian's chromium, headless): the page's test hook steps to a
// known frame with the keyboard and reports where the pitch, the ball and every player are on
// screen; they must match the log within a pixel at the drawn scale, with the decision of that
// cycle shown at its player. A screenshot of one frame is kept as a test artefact
// (build/tests/artefacts/replay-frame.png). Without chromium the browser tests are skipped with a
// message (scripts/test.sh installs it, so CI runs them).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "libsim/rcg_writer.h"
#include "tests/apps/tool_process.h"
#include "tests/libview/replay_fixture.h"

namespace stormer::apps::testing {
namespace {

using nlohmann::json;

constexpr int kWidth = 1280, kHeight = 800;

// The browser: $STORMER_CHROMIUM, else the first of Debian's and others' usual paths; "" if none.
std::string FindChromium() {
  if (const char* env = std::getenv("STORMER_CHROMIUM"); env != nullptr && *env != '\0') {
    return env;
  }
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome",
                        "/usr/bin/google-chrome-stable"}) {
    if (std::filesystem::exists(p)) return p;
  }
  return "";
}

#define SKIP_WITHOUT_CHROMIUM(browser)                                                         \
  const std::string browser = FindChromium();                                                  \
  if (browser.empty()) {                                                                       \
    GTEST_SKIP() << "chromium not found (apt-get install chromium, or set STORMER_CHROMIUM): " \
                    "the browser test of the replay page is skipped";                          \
  }

// Headless chromium on `url` with `mode` ("--dump-dom" or "--screenshot=PATH"); its own profile
// folder, so that parallel tests never share one. Returns stdout.
std::string RunChromium(const std::string& browser, const ScratchDir& dir, const std::string& mode,
                        const std::string& url, const std::string& stem) {
  ToolProcess p(
      {browser, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
       "--no-first-run", "--user-data-dir=" + dir.File("profile-" + stem),
       "--window-size=" + std::to_string(kWidth) + "," + std::to_string(kHeight), mode, url},
      dir.File(stem + ".out"), dir.File(stem + ".err"));
  const ExitStatus status = p.Wait(120.0);
  EXPECT_TRUE(status.exited && status.code == 0)
      << browser << " " << mode << " " << url << ": code " << status.code << "\n"
      << p.Stderr();
  return p.Stdout();
}

std::string Unescape(std::string s) {
  const std::vector<std::pair<std::string, std::string>> entities = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&amp;", "&"}};
  for (const auto& [from, to] : entities) {
    for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
      s.replace(at, from.size(), to);
    }
  }
  return s;
}

// The test hook's report in a dumped DOM.
json HookReport(const std::string& dom) {
  const size_t at = dom.find("id=\"stormer-test\"");
  if (at == std::string::npos) return nullptr;
  const size_t a = dom.find('>', at) + 1;
  const size_t b = dom.find("</pre>", a);
  if (b == std::string::npos || b == a) return nullptr;
  return json::parse(Unescape(dom.substr(a, b - a)));
}

// Writes the fixture log and its page (with the replay tool); returns the page's path.
std::string FixturePage(const ScratchDir& dir) {
  const std::string log = dir.File("episode.rcg");
  view::testing::WriteFixtureLog(log);
  std::string out;
  RunTool({ToolPath("replay"), log, "--out", dir.File("episode.html")}, dir.File("replay"), &out);
  EXPECT_NE(out.find("14 frames, 4 decisions"), std::string::npos) << out;
  return dir.File("episode.html");
}

// Every drawn player and the ball where the log has them: the pitch outline's screen box spans
// the 105 x 68 m pitch, so a point (x, y) is at left + (x + 52.5) * sx, top + (y + 34) * sy.
void ExpectPositionsMatchTheLog(const json& r, const sim::RcgShow& show) {
  const double left = r["pitch"]["left"], top = r["pitch"]["top"];
  const double sx = r["pitch"]["width"].get<double>() / 105.0;
  const double sy = r["pitch"]["height"].get<double>() / 68.0;
  EXPECT_NEAR(sx, sy, 0.01) << "not drawn to scale";
  EXPECT_GT(sx, 1.0);
  auto expect_at = [&](const json& at, double x, double y, const std::string& what) {
    EXPECT_NEAR(at[0].get<double>(), left + (x + 52.5) * sx, 1.0) << what << " x";
    EXPECT_NEAR(at[1].get<double>(), top + (y + 34.0) * sy, 1.0) << what << " y";
  };
  expect_at(r["ball"], show.ball_pos.x, show.ball_pos.y, "ball");
  int drawn = 0;
  for (const sim::RcgPlayerEntry& e : show.players) {
    if (e.state == 0) continue;
    const char side = e.side == sim::Side::kLeft ? 'l' : 'r';
    bool found = false;
    for (const json& p : r["players"]) {
      if (p["side"] != std::string(1, side) || p["unum"] != e.unum) continue;
      found = true;
      EXPECT_TRUE(p["shown"].get<bool>());
      expect_at(p["at"], e.pos.x, e.pos.y, std::string(1, side) + std::to_string(e.unum));
      ++drawn;
    }
    EXPECT_TRUE(found) << side << e.unum;
  }
  EXPECT_EQ(drawn, 3);
}

TEST(ReplayToolTest, BadInputGivesOneLineNamingTheFileAndWritesNothing) {
  ScratchDir dir;
  const std::string log = dir.File("episode.rcg");
  view::testing::WriteFixtureLog(log);
  std::string text = ReadText(log);
  const size_t show4 = text.find("(show 4 ");
  text.insert(show4, "(show oops)\n");
  { std::ofstream(dir.File("broken.rcg"), std::ios::binary) << text; }
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + show4, '\n'));
  struct Case {
    std::vector<std::string> args;
    std::string mention;
  };
  const std::vector<Case> cases = {
      {{dir.File("broken.rcg")}, dir.File("broken.rcg") + ":" + std::to_string(line) + ":"},
      {{dir.File("missing.rcg")}, dir.File("missing.rcg")},
      {{log, dir.File("broken.rcg"), "--out", dir.File("x.html")}, "--out"},
      {{"--bogus", log}, "--bogus"},
      {{}, "logs"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> argv = {ToolPath("replay")};
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    ToolProcess p(argv, dir.File("bad.out"), dir.File("bad.err"));
    const ExitStatus status = p.Wait(60.0);
    const std::string err = p.Stderr();
    EXPECT_TRUE(status.exited);
    EXPECT_EQ(status.code, 2) << err;
    EXPECT_EQ(err.find('\n'), err.size() - 1) << "not one line: " << err;
    EXPECT_NE(err.find(c.mention), std::string::npos) << err;
  }
  for (const char* page : {"broken.html", "missing.html", "x.html", "episode.html"}) {
    EXPECT_FALSE(std::filesystem::exists(dir.File(page))) << page;
  }
}

TEST(ReplayToolTest, WritesEachPageBesideItsLog) {
  ScratchDir dir;
  view::testing::WriteFixtureLog(dir.File("a.rcg"));
  view::testing::WriteFixtureLog(dir.File("b.rcg"));
  std::string out;
  RunTool({ToolPath("replay"), dir.File("a.rcg"), dir.File("b.rcg")}, dir.File("replay"), &out);
  for (const char* page : {"a.html", "b.html"}) {
    const std::string html = ReadText(dir.File(page));
    EXPECT_NE(html.find("id=\"replay-data\""), std::string::npos) << page;
    EXPECT_NE(out.find(dir.File(page)), std::string::npos) << out;
  }
  // self-contained: nothing is fetched from anywhere
  const std::string html = ReadText(dir.File("a.html"));
  for (const char* ref : {"http://", "https://", "src=", "@import", "url("}) {
    size_t at = html.find(ref);
    // the SVG namespace is a name, not a fetch
    while (at != std::string::npos && html.compare(at, 26, "http://www.w3.org/2000/svg") == 0) {
      at = html.find(ref, at + 1);
    }
    EXPECT_EQ(at, std::string::npos) << ref;
  }
}

TEST(ReplayBrowserTest, TheFrameSteppedToShowsTheLogsPositionsAndItsDecision) {
  SKIP_WITHOUT_CHROMIUM(browser);
  ScratchDir dir;
  const std::string page = FixturePage(dir);
  const sim::RcgLog log = sim::ReadRcg(dir.File("episode.rcg"));
  // Nine presses of the right arrow from the first frame: frame 9, cycle 9, where A2 shoots.
  const json r = HookReport(
      RunChromium(browser, dir, "--dump-dom", "file://" + page + "#steps=9&test", "steps"));
  ASSERT_FALSE(r.is_null()) << "the page wrote no test report";
  EXPECT_EQ(r["frame"], 9);
  EXPECT_EQ(r["cycle"], log.shows[9].time);
  EXPECT_EQ(r["mode"], "play_on");
  ExpectPositionsMatchTheLog(r, log.shows[9]);
  // the decision of this cycle, at the player who made it, and highlighted in the list
  ASSERT_TRUE(r["labels"][1].is_object());
  EXPECT_EQ(r["labels"][1]["text"], "shoot-middle");
  EXPECT_TRUE(r["labels"][1]["fresh"].get<bool>());
  // under it A2's earlier decisions of the last 10 frames, newest first
  EXPECT_EQ(r["labels"][1]["earlier"], json::array({"intercept", "wait"}));
  EXPECT_EQ(r["labels"][0]["text"], "pass");  // A1's only decision, 9 frames ago
  EXPECT_TRUE(r["labels"][0]["earlier"].empty());
  EXPECT_TRUE(r["labels"][2].is_null());  // the defender decides nothing
  EXPECT_EQ(r["active_decision"]["text"], "A2 shoot-middle");
  EXPECT_EQ(r["active_decision"]["frame"], 9);
  // the kickable area of the ball holder (A2, 0.4 m from the ball), the defender's reach point
  EXPECT_EQ(r["kickable"], json::array({false, true, false}));
  EXPECT_EQ(r["reach"], 1);
}

TEST(ReplayBrowserTest, TheWholePitchViewAndTheLastCycleToo) {
  SKIP_WITHOUT_CHROMIUM(browser);
  ScratchDir dir;
  const std::string page = FixturePage(dir);
  const sim::RcgLog log = sim::ReadRcg(dir.File("episode.rcg"));
  const json r = HookReport(
      RunChromium(browser, dir, "--dump-dom", "file://" + page + "#cycle=13&whole&test", "whole"));
  ASSERT_FALSE(r.is_null()) << "the page wrote no test report";
  EXPECT_EQ(r["frame"], 13);
  EXPECT_EQ(r["mode"], "goal_l");
  EXPECT_EQ(r["score"], json::array({1, 0}));
  ExpectPositionsMatchTheLog(r, log.shows[13]);
  // the whole pitch fits the window
  EXPECT_GE(r["pitch"]["left"].get<double>(), 0.0);
  EXPECT_LE(r["pitch"]["left"].get<double>() + r["pitch"]["width"].get<double>(), kWidth);
}

TEST(ReplayBrowserTest, AScreenshotOfOneFrameIsKept) {
  SKIP_WITHOUT_CHROMIUM(browser);
  ScratchDir dir;
  const std::string page = FixturePage(dir);
  const std::filesystem::path artefacts =
      std::filesystem::path(STORMER_BIN_DIR).parent_path() / "tests" / "artefacts";
  std::filesystem::create_directories(artefacts);
  const std::string png = (artefacts / "replay-frame.png").string();
  std::filesystem::remove(png);
  RunChromium(browser, dir, "--screenshot=" + png, "file://" + page + "#frame=9", "shot");
  const std::string bytes = ReadText(png);
  ASSERT_GT(bytes.size(), 24u) << png;
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  auto be32 = [&](size_t at) {
    return (static_cast<uint32_t>(static_cast<unsigned char>(bytes[at])) << 24) |
           (static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 1])) << 16) |
           (static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 2])) << 8) |
           static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 3]));
  };
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  EXPECT_EQ(be32(16), static_cast<uint32_t>(kWidth));
  EXPECT_EQ(be32(20), static_cast<uint32_t>(kHeight));
  EXPECT_GT(bytes.size(), 20000u) << "an empty page?";
}

}  // namespace
}  // namespace stormer::apps::testing
