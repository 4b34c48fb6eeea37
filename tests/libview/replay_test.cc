#include "libview/replay.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "libview/templates.h"
#include "tests/libview/replay_fixture.h"

namespace stormer::view {
namespace {

using nlohmann::json;

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

class ReplayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = ::testing::TempDir() + "/replay_test.XXXXXX";
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
    log_ = dir_ + "/episode.rcg";
    testing::WriteFixtureLog(log_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return dir_ + "/" + name; }

  std::string dir_;
  std::string log_;
};

TEST_F(ReplayTest, EveryShowIsAFrameWithItsPlayersBallModeAndScore) {
  const sim::RcgLog log = sim::ReadRcg(log_);
  const json d = ReplayData(log, "fixture", log_);
  ASSERT_EQ(d["frames"].size(), log.shows.size());
  ASSERT_EQ(d["players"].size(), 3u);  // l1, l2, r1 in (side, unum) order
  EXPECT_EQ(d["players"][0]["side"], "l");
  EXPECT_EQ(d["players"][1]["unum"], 2);
  EXPECT_EQ(d["players"][2]["side"], "r");
  EXPECT_EQ(d["players"][2]["type"], 4);
  // kickable radius: the type's player_size + kickable_margin + the server's ball_size
  EXPECT_DOUBLE_EQ(d["players"][0]["kickable"].get<double>(), 0.3 + 0.7 + 0.085);
  EXPECT_DOUBLE_EQ(d["players"][2]["kickable"].get<double>(), 0.35 + 0.8 + 0.085);
  EXPECT_EQ(d["teams"][0], "attack");
  EXPECT_EQ(d["teams"][1], "defence");
  for (size_t f = 0; f < log.shows.size(); ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    const json& fr = d["frames"][f];
    const sim::RcgShow& s = log.shows[f];
    EXPECT_EQ(fr["t"], s.time);
    EXPECT_EQ(fr["ball"][0].get<double>(), s.ball_pos.x);
    EXPECT_EQ(fr["ball"][1].get<double>(), s.ball_pos.y);
    int live = 0;
    for (const sim::RcgPlayerEntry& e : s.players) {
      if (e.state == 0) continue;
      const int k =
          (e.side == sim::Side::kLeft ? 0 : 2) + (e.side == sim::Side::kLeft ? e.unum - 1 : 0);
      ASSERT_FALSE(fr["p"][k].is_null());
      EXPECT_EQ(fr["p"][k][0].get<double>(), e.pos.x);
      EXPECT_EQ(fr["p"][k][1].get<double>(), e.pos.y);
      EXPECT_EQ(fr["p"][k][2].get<double>(), e.body);
      ++live;
    }
    EXPECT_EQ(live, 3);
    EXPECT_EQ(fr["mode"], f + 1 == log.shows.size() ? "goal_l" : "play_on");
    EXPECT_EQ(fr["score"][0], f + 1 == log.shows.size() ? 1 : 0);
  }
}

TEST_F(ReplayTest, HoldersAreThePlayersWithTheBallInTheirKickableArea) {
  const sim::RcgLog log = sim::ReadRcg(log_);
  const json d = ReplayData(log, "fixture", log_);
  int with_holder = 0;
  for (size_t f = 0; f < log.shows.size(); ++f) {
    const json& fr = d["frames"][f];
    std::vector<int> expected;
    for (size_t k = 0; k < d["players"].size(); ++k) {
      const double dx = fr["p"][k][0].get<double>() - fr["ball"][0].get<double>();
      const double dy = fr["p"][k][1].get<double>() - fr["ball"][1].get<double>();
      if (std::hypot(dx, dy) <= d["players"][k]["kickable"].get<double>()) {
        expected.push_back(static_cast<int>(k));
      }
    }
    EXPECT_EQ(fr["holders"].get<std::vector<int>>(), expected) << "frame " << f;
    with_holder += expected.empty() ? 0 : 1;
  }
  EXPECT_EQ(d["frames"][0]["holders"], json::array({0}));  // A1 at the ball at the start
  EXPECT_GE(with_holder, 2);
}

TEST_F(ReplayTest, DecisionsLandInTheFrameTheyWereMadeInAndReachPointsInTheirCycle) {
  const sim::RcgLog log = sim::ReadRcg(log_);
  const json d = ReplayData(log, "fixture", log_);
  const auto expected = testing::FixtureDecisions();
  ASSERT_EQ(d["decisions"].size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    const json& dec = d["decisions"][i];
    // the frame whose show has the decision's T (the world it was made in)
    EXPECT_EQ(d["frames"][dec["frame"].get<int>()]["t"], expected[i].first);
    EXPECT_EQ(dec["t"], expected[i].first);
    const std::string text = expected[i].second;
    EXPECT_EQ(dec["player"], text[1] == '1' ? 0 : 1);
    EXPECT_EQ(dec["text"], text.substr(4));
  }
  EXPECT_TRUE(d["messages"].empty());
  EXPECT_EQ(d["result"], "(result 202612250000 attack_1-vs-defence_0)");
  const sim::Params params;
  const auto states = testing::FixtureStates(params);
  for (size_t f = 0; f < states.size(); ++f) {
    const json& r = d["frames"][f]["reach"];
    ASSERT_EQ(r.size(), 1u) << "frame " << f;
    EXPECT_EQ(r[0][0], 2);  // the defender's slot
    EXPECT_NEAR(r[0][1].get<double>(), states[f].ball.pos.x + 2.0, 0.006);
    EXPECT_NEAR(r[0][2].get<double>(), states[f].ball.pos.y + 1.0, 0.006);
    EXPECT_EQ(r[0][3], 3 + static_cast<int>(f) % 4);
  }
}

TEST_F(ReplayTest, OtherMessagesAreListedAndABadReachAnnotationNamesFileAndLine) {
  std::string text = ReadText(log_);
  const std::string marker = "(show 3 ";
  const size_t at = text.find(marker);
  ASSERT_NE(at, std::string::npos);
  text.insert(at, "(msg 3 1 \"referee: hello\")\n");
  WriteText(Path("other.rcg"), text);
  const json d = ReplayData(sim::ReadRcg(Path("other.rcg")), "x", "other.rcg");
  ASSERT_EQ(d["messages"].size(), 1u);
  EXPECT_EQ(d["messages"][0]["text"], "referee: hello");
  EXPECT_EQ(d["messages"][0]["frame"], 3);

  std::string bad = ReadText(log_);
  const size_t r = bad.find("(msg 2 2 \"(reach (r 1) ");
  ASSERT_NE(r, std::string::npos);
  bad.insert(r + std::string("(msg 2 2 \"(reach (r 1) ").size(), "x");
  WriteText(Path("bad.rcg"), bad);
  const int line = 1 + static_cast<int>(std::count(bad.begin(), bad.begin() + r, '\n'));
  try {
    ReplayData(sim::ReadRcg(Path("bad.rcg")), "x", Path("bad.rcg"));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(
                  Path("bad.rcg") + ": line " + std::to_string(line) + ": reach annotation", 0),
              0u)
        << e.what();
  }
  // numbers that are no unum or no count (a conversion to int would be undefined)
  for (const char* group :
       {"(reach (r 1e300) 1 2 3)", "(reach (r 1.5) 1 2 3)", "(reach (r 1) 1 2 -1)",
        "(reach (r 1) 1 2 1e300)", "(reach (r 1) nan 2 3)", "(reach (r 1) 1 2 3"}) {
    std::string odd = ReadText(log_);
    const size_t q = odd.find("(msg 2 2 \"") + std::string("(msg 2 2 \"").size();
    odd.replace(q, odd.find("\")", q) - q, group);
    WriteText(Path("odd.rcg"), odd);
    EXPECT_THROW(ReplayData(sim::ReadRcg(Path("odd.rcg")), "x", "odd.rcg"), std::runtime_error)
        << group;
  }
  // a reach for a slot that is not on the field
  std::string ghost = ReadText(log_);
  ghost.replace(ghost.find("(reach (r 1) "), 13, "(reach (r 7) ");
  WriteText(Path("ghost.rcg"), ghost);
  EXPECT_THROW(ReplayData(sim::ReadRcg(Path("ghost.rcg")), "x", "ghost.rcg"), std::runtime_error);
}

TEST_F(ReplayTest, ThePageEmbedsTheCheckedInTemplateAndNoMessageCanCloseItsScript) {
  const std::string tmpl =
      ReadText(std::string(STORMER_SOURCE_DIR) + "/libview/replay_template.html");
  ASSERT_FALSE(tmpl.empty());
  EXPECT_EQ(std::string(kReplayTemplate), tmpl);  // the build embeds the file as it is
  EXPECT_EQ(std::string(kIndexTemplate),
            ReadText(std::string(STORMER_SOURCE_DIR) + "/libview/index_template.html"));

  std::string text = ReadText(log_);
  text.insert(text.find("(show 2 "),
              "(msg 2 1 \"</script><script>alert(1)</script> @@STORMER_DATA@@ & \")\n");
  WriteText(Path("evil.rcg"), text);
  const json d =
      ReplayData(sim::ReadRcg(Path("evil.rcg")), "<b>title</b> @@STORMER_TITLE@@", "evil.rcg");
  const std::string page = ReplayHtml(d);
  EXPECT_EQ(page.find("@@STORMER_DATA@@"), page.rfind("@@STORMER_DATA@@"));  // only the message's
  EXPECT_EQ(page.find("<b>title</b>"), std::string::npos);
  EXPECT_NE(page.find("&lt;b&gt;title&lt;/b&gt;"), std::string::npos);
  // exactly the template's two script blocks close
  size_t closes = 0;
  for (size_t at = page.find("</script>"); at != std::string::npos;
       at = page.find("</script>", at + 1)) {
    ++closes;
  }
  EXPECT_EQ(closes, 2u);
  // the data block parses back to the model
  const std::string open = "<script type=\"application/json\" id=\"replay-data\">";
  const size_t a = page.find(open) + open.size();
  const size_t b = page.find("</script>", a);
  EXPECT_EQ(json::parse(page.substr(a, b - a)), d);
}

TEST_F(ReplayTest, WriteReplayWritesAtomicallyAndAMalformedLogWritesNothing) {
  const std::string page = Path("episode.html");
  EXPECT_EQ(ReplayPathFor(log_), page);
  EXPECT_EQ(ReplayPathFor("a/b.log"), "a/b.log.html");
  const ReplaySummary s = WriteReplay(log_, page);
  EXPECT_EQ(s.frames, 14);
  EXPECT_EQ(s.decisions, 4);
  EXPECT_EQ(s.last_cycle, 13);
  EXPECT_EQ(s.final_mode, "goal_l");
  EXPECT_EQ(s.score_l, 1);
  const std::string good = ReadText(page);
  EXPECT_NE(good.find("episode.rcg"), std::string::npos);  // the default title

  std::string text = ReadText(log_);
  text.insert(text.find("(show 4 "), "(show oops)\n");
  WriteText(Path("broken.rcg"), text);
  const int line =
      1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find("(show oops)"), '\n'));
  try {
    WriteReplay(Path("broken.rcg"), page);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(Path("broken.rcg") + ":" + std::to_string(line) + ":", 0),
              0u)
        << e.what();
  }
  EXPECT_EQ(ReadText(page), good);  // untouched
  for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();
  }
  EXPECT_THROW(WriteReplay(Path("missing.rcg"), Path("missing.html")), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(Path("missing.html")));
}

TEST(ReplayIndexTest, OneEscapedRowPerEntryLinkingItsPage) {
  const std::string page = ReplayIndexHtml("runs <1>", "set 1",
                                           {{"2v1", "learned", "goal", 0, 24, "2v1-learned-0.html"},
                                            {"2v2", "r&d", "lost", 1, 9, "2v2-r&d-1.html"}});
  EXPECT_NE(page.find("<title>runs &lt;1&gt;</title>"), std::string::npos);
  EXPECT_NE(page.find("<a href=\"2v1-learned-0.html\">"), std::string::npos);
  EXPECT_NE(page.find("<td>r&amp;d</td>"), std::string::npos);
  EXPECT_NE(page.find("<td class=\"lost\">lost</td><td>9</td>"), std::string::npos);
  EXPECT_EQ(page.find("@@STORMER"), std::string::npos);
  EXPECT_EQ(EscapeHtml("a<b>&\"'"), "a&lt;b&gt;&amp;&quot;&#39;");
}

}  // namespace
}  // namespace stormer::view
