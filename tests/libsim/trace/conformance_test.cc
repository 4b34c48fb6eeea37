// Tests of libsim/trace/conformance and report: the simulator reproduces every public
// rcssserver 19 episode at print precision (one test per episode), the noisy statistics agree
// with the server's as two samples, and the checker can fail (perturbed physics, shifted
// command timing, wrong state bits, shifted server samples).
#include "libsim/trace/conformance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "libsim/trace/report.h"
#include "libsim/trace/trace_file.h"

namespace stormer::sim::trace {
namespace {

std::string TraceDir() { return std::string(STORMER_SOURCE_DIR) + "/data/traces/rcssserver-19/"; }

// The public episodes, read once; empty if the file is unreadable (the tests then fail).
const std::vector<TraceEpisode>& PublicEpisodes() {
  static const std::vector<TraceEpisode>* eps = [] {
    auto* v = new std::vector<TraceEpisode>;
    try {
      *v = ReadTraceFile(TraceDir() + "public.jsonl");
    } catch (const TraceError&) {
    }
    return v;
  }();
  return *eps;
}

const std::vector<TraceEpisode>& NoisyEpisodes() {
  static const std::vector<TraceEpisode>* eps =
      new std::vector<TraceEpisode>(ReadTraceFile(TraceDir() + "noisy.jsonl"));
  return *eps;
}

const TraceEpisode& PublicEpisode(const std::string& name) {
  for (const TraceEpisode& ep : PublicEpisodes()) {
    if (ep.name == name) return ep;
  }
  throw TraceError("no public episode " + name);
}

std::vector<std::string> PublicNames() {
  std::vector<std::string> names;
  for (const TraceEpisode& ep : PublicEpisodes()) names.push_back(ep.name);
  if (names.empty()) names.push_back("public_jsonl_unreadable");
  return names;
}

std::string Explain(const EpisodeResult& r) {
  std::string s = r.name + " (" + r.category + "): ";
  if (r.first_failure) {
    const ValueReport& f = *r.first_failure;
    s += "first failure t=" + std::to_string(f.t) + " " + f.what + " expected " + f.expected +
         " got " + f.got + " (" + std::to_string(f.units) + " u); " +
         std::to_string(r.failed_values) + " values failed";
  }
  if (r.worst) s += "; worst " + std::to_string(r.worst_units) + " u at " + r.worst->what;
  return s;
}

// --- every public episode, free-running, within one print unit ---------------------------

class PublicEpisodeTest : public ::testing::TestWithParam<std::string> {};

TEST_P(PublicEpisodeTest, MatchesServerAtPrintPrecision) {
  ASSERT_FALSE(PublicEpisodes().empty()) << "cannot read " << TraceDir() << "public.jsonl";
  const TraceEpisode& ep = PublicEpisode(GetParam());
  const EpisodeResult r = CheckEpisode(ep, CheckSettings{});
  EXPECT_EQ(r.records, static_cast<int>(ep.steps.size()));
  EXPECT_TRUE(r.passed) << Explain(r);
  EXPECT_EQ(r.discrete_failed, 0) << Explain(r);
}

INSTANTIATE_TEST_SUITE_P(Public, PublicEpisodeTest, ::testing::ValuesIn(PublicNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

TEST(ConformanceTest, WholePublicFilePasses) {
  const ConformanceReport report = CheckTraces(PublicEpisodes(), CheckSettings{}, "public.jsonl");
  EXPECT_EQ(report.episodes, 63);
  EXPECT_EQ(report.skipped_noisy, 0);
  EXPECT_EQ(report.categories.size(), 12u);
  EXPECT_TRUE(report.passed()) << FormatReport(report, false);
  EXPECT_LE(report.max_position_error, 1e-4);
}

// --- the checker can fail ------------------------------------------------------------------

void SetEpisodeParam(TraceEpisode* ep, const std::string& name, const std::string& value) {
  for (auto& [n, v] : ep->params) {
    if (n == name) {
      v = value;
      return;
    }
  }
  ep->params.emplace_back(name, value);
}

TEST(ConformanceTest, PerturbedBallDecayFails) {
  TraceEpisode ep = PublicEpisode("roll_pub_00");
  SetEpisodeParam(&ep, "ball_decay", "0.9401");
  const EpisodeResult r = CheckEpisode(ep, CheckSettings{});
  EXPECT_FALSE(r.passed);
  ASSERT_TRUE(r.first_failure.has_value());
  EXPECT_EQ(r.first_failure->what.rfind("ball.", 0), 0u) << r.first_failure->what;
  EXPECT_GT(r.stats[static_cast<int>(Quantity::kBallPos)].failed, 0);
}

TEST(ConformanceTest, PerturbedPlayerDecayFailsInDashEpisodes) {
  TraceEpisode ep = PublicEpisode("dash_pub_00");
  SetEpisodeParam(&ep, "player_decay", "0.4001");
  // player_type_0 carries the type's decay, which the physics uses.
  for (auto& [n, v] : ep.player_type_0) {
    if (n == "player_decay") v = 0.4001;
  }
  EXPECT_FALSE(CheckEpisode(ep, CheckSettings{}).passed);
}

TEST(ConformanceTest, LargeToleranceAcceptsSmallPerturbation) {
  TraceEpisode ep = PublicEpisode("roll_pub_00");
  SetEpisodeParam(&ep, "ball_decay", "0.94000001");
  EXPECT_FALSE(CheckEpisode(ep, CheckSettings{}).passed);
  CheckSettings loose;
  loose.tolerance_units = 1000.0;
  EXPECT_TRUE(CheckEpisode(ep, loose).passed);
}

TEST(ConformanceTest, CommandsOneCycleLateFail) {
  // The commands listed with record t act in the step producing record t; acting a cycle
  // later must show.
  TraceEpisode ep = PublicEpisode("kick_pub_00");
  ASSERT_FALSE(ep.steps[0].commands.empty());
  ASSERT_TRUE(ep.steps[1].commands.empty());
  std::swap(ep.steps[0].commands, ep.steps[1].commands);
  const EpisodeResult r = CheckEpisode(ep, CheckSettings{});
  EXPECT_FALSE(r.passed);
  ASSERT_TRUE(r.first_failure.has_value());
  EXPECT_EQ(r.first_failure->t, 1);
}

TEST(ConformanceTest, WrongStateBitsFail) {
  TraceEpisode ep = PublicEpisode("kick_pub_00");
  ASSERT_TRUE(ep.steps[0].players[0].state.has_value());
  ep.steps[0].players[0].state = *ep.steps[0].players[0].state ^ kKickFault;
  const EpisodeResult r = CheckEpisode(ep, CheckSettings{});
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.discrete_failed, 1);
  ASSERT_TRUE(r.first_failure.has_value());
  EXPECT_EQ(r.first_failure->what, "l1.state");
  CheckSettings no_bits;
  no_bits.check_state_bits = false;
  EXPECT_TRUE(CheckEpisode(ep, no_bits).passed);
}

TEST(ConformanceTest, WrongScoreAndModeFail) {
  TraceEpisode ep = PublicEpisode("goal_pub_00");
  ep.steps[10].score_l = 2;
  ep.steps[20].pmode = "play_on";
  const EpisodeResult r = CheckEpisode(ep, CheckSettings{});
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.discrete_failed, 2);
  EXPECT_EQ(r.first_failure->what, "score");
}

TEST(ConformanceTest, RefereeFollowsParams) {
  // The goal episodes need the referee (run B); switching it off loses the goal.
  TraceEpisode ep = PublicEpisode("goal_pub_00");
  EXPECT_TRUE(CheckEpisode(ep, CheckSettings{}).referee);
  SetEpisodeParam(&ep, "coach_w_referee", "0");
  const EpisodeResult r = CheckEpisode(ep, CheckSettings{});
  EXPECT_FALSE(r.referee);
  EXPECT_FALSE(r.passed);
}

TEST(ConformanceTest, AngleErrorsWrapAt180) {
  // A record printed at -180 and a simulated +180 are the same angle.
  TraceEpisode ep = PublicEpisode("turn_pub_00");
  const EpisodeResult base = CheckEpisode(ep, CheckSettings{});
  ASSERT_TRUE(base.passed) << Explain(base);
  for (TraceStep& s : ep.steps) {
    for (TracePlayer& p : s.players) p.body += p.body > 0 ? -360.0 : 360.0;
  }
  const EpisodeResult shifted = CheckEpisode(ep, CheckSettings{});
  EXPECT_TRUE(shifted.passed) << Explain(shifted);
}

TEST(ConformanceTest, InitialOverlapHint) {
  // No public start state overlaps (every record-1 collision bit comes from step 1 itself).
  for (const TraceEpisode& ep : PublicEpisodes()) {
    EXPECT_FALSE(InitialOverlap(ep, ParamsFor(ep))) << ep.name;
  }
  // The noisy file's kick start state does not overlap either: its first repeat's displaced
  // player came from the ball's position before the trainer moved it (PHYSICS.md §16).
  EXPECT_FALSE(InitialOverlap(NoisyEpisodes().front(), ParamsFor(NoisyEpisodes().front())));
  TraceEpisode ep = PublicEpisode("kick_pub_00");
  ep.initial_ball.pos = ep.initial_players[0].pos + Vec2{0.3, 0.0};
  EXPECT_TRUE(InitialOverlap(ep, ParamsFor(ep)));
}

// --- tolerance arithmetic ------------------------------------------------------------------

TEST(ConformanceTest, PrintUnit) {
  EXPECT_DOUBLE_EQ(PrintUnit(12.3457), 1e-4);
  EXPECT_DOUBLE_EQ(PrintUnit(-0.0123457), 1e-7);
  EXPECT_DOUBLE_EQ(PrintUnit(8000.0), 1e-2);
  EXPECT_DOUBLE_EQ(PrintUnit(122982.0), 1.0);
  EXPECT_DOUBLE_EQ(PrintUnit(1.0), 1e-5);
  EXPECT_DOUBLE_EQ(PrintUnit(3.2e-17), 1e-22);
  EXPECT_EQ(PrintUnit(0.0), 0.0);
}

TEST(ConformanceTest, TwoSampleZ) {
  double se = 0.0;
  EXPECT_DOUBLE_EQ(MeanZ(0.0, 1.0, 100, 0.2, 1.0, 100, &se), 0.2 / std::sqrt(0.02));
  EXPECT_DOUBLE_EQ(se, std::sqrt(0.02));
  EXPECT_NEAR(StdZ(1.0, 101, 1.1, 101, &se), 0.1 / std::sqrt(1.0 / 200 + 1.21 / 200), 1e-12);
  EXPECT_EQ(MeanZ(1.0, 0.0, 10, 1.0, 0.0, 10), 0.0);
  EXPECT_TRUE(std::isinf(MeanZ(1.0, 0.0, 10, 2.0, 0.0, 10)));
}

// --- noisy statistics ----------------------------------------------------------------------

TEST(NoisyTest, AgreesWithServerOnAllTwelveNumbers) {
  const NoisyReport report = CheckNoisy(NoisyEpisodes(), NoisySettings{}, "noisy.jsonl");
  ASSERT_EQ(report.scenarios.size(), 3u);
  EXPECT_EQ(report.numbers, 12);
  EXPECT_TRUE(report.passed()) << FormatReport(report, true);
  for (const NoisyScenarioResult& sc : report.scenarios) {
    EXPECT_EQ(sc.repeats, 200) << sc.name;
    for (const NoisyNumber& n : sc.numbers) {
      EXPECT_EQ(n.n_server, 200);
      EXPECT_EQ(n.n_sim, 200);
      EXPECT_LT(std::fabs(n.z), 3.3) << sc.name << " " << n.quantity << " " << n.statistic;
    }
  }
}

TEST(NoisyTest, ComparesTheObjectsThatMove) {
  const NoisyReport report = CheckNoisy(NoisyEpisodes(), NoisySettings{});
  ASSERT_EQ(report.scenarios.size(), 3u);
  for (const NoisyScenarioResult& sc : report.scenarios) {
    // The kick's player (displaced in the server's first repeat by the trainer set-up) and the
    // dash scenario's parked ball stay out.
    if (sc.name == "noisy_kick" || sc.name == "noisy_roll") {
      EXPECT_EQ(sc.moving, std::vector<std::string>{"ball"}) << sc.name;
    } else {
      EXPECT_EQ(sc.moving, std::vector<std::string>{"l1"}) << sc.name;
    }
    EXPECT_EQ(sc.numbers.size(), 4u);
  }
  EXPECT_EQ(report.scenarios[0].final_t, 11);
}

TEST(NoisyTest, DeterministicForASeed) {
  NoisySettings s;
  s.seed = 42;
  const NoisyReport a = CheckNoisy(NoisyEpisodes(), s);
  const NoisyReport b = CheckNoisy(NoisyEpisodes(), s);
  ASSERT_EQ(a.scenarios.size(), b.scenarios.size());
  for (size_t i = 0; i < a.scenarios.size(); ++i) {
    for (size_t j = 0; j < a.scenarios[i].numbers.size(); ++j) {
      EXPECT_EQ(a.scenarios[i].numbers[j].sim, b.scenarios[i].numbers[j].sim);
    }
  }
}

TEST(NoisyTest, ShiftedServerSampleFails) {
  std::vector<TraceEpisode> eps = NoisyEpisodes();
  for (TraceEpisode& ep : eps) {
    if (ep.name == "noisy_roll") ep.steps.back().ball.pos.x += 0.5;
  }
  const NoisyReport report = CheckNoisy(eps, NoisySettings{});
  EXPECT_FALSE(report.passed());
  EXPECT_EQ(report.failed_scenarios, 1);
  EXPECT_EQ(report.failed_numbers, 1);
}

TEST(NoisyTest, NoNoisyEpisodesIsAnError) {
  EXPECT_THROW(CheckNoisy(PublicEpisodes(), NoisySettings{}), TraceError);
}

// --- reports -------------------------------------------------------------------------------

TEST(ReportTest, SummaryLinesAndJson) {
  std::vector<TraceEpisode> eps = {PublicEpisode("roll_pub_00"), PublicEpisode("kick_pub_00")};
  SetEpisodeParam(&eps[1], "ball_decay", "0.9401");
  const ConformanceReport report = CheckTraces(eps, CheckSettings{}, "two.jsonl");
  EXPECT_EQ(report.episodes, 2);
  EXPECT_EQ(report.failed, 1);
  const std::string text = FormatReport(report, false);
  const std::string last = text.substr(text.rfind('\n', text.size() - 2) + 1);
  EXPECT_EQ(last.rfind("trace-check: 2 episodes, 1 failed, max position error ", 0), 0u) << last;
  EXPECT_EQ(last.substr(last.size() - 3), " m\n");
  EXPECT_NE(text.find("FAIL kick_pub_00"), std::string::npos);
  EXPECT_EQ(text.find("roll_pub_00"), std::string::npos);  // passed, not verbose
  EXPECT_NE(FormatReport(report, true).find("ok   roll_pub_00"), std::string::npos);

  const nlohmann::json j = ToJson(report);
  EXPECT_EQ(j["episodes"], 2);
  EXPECT_EQ(j["failed"], 1);
  EXPECT_EQ(j["passed"], false);
  EXPECT_EQ(j["summary"], SummaryLine(report));
  EXPECT_EQ(j["results"][1]["passed"], false);
  EXPECT_EQ(j["categories"].size(), 2u);
  EXPECT_TRUE(j["categories"][0]["max_abs_error"]["pl_pos"].is_null());  // no players
}

TEST(ReportTest, NoisySummaryLine) {
  const NoisyReport report = CheckNoisy(NoisyEpisodes(), NoisySettings{});
  EXPECT_EQ(SummaryLine(report),
            "trace-check: 3 scenarios, 0 failed, 0 of 12 numbers with |z| >= 3.3");
  const nlohmann::json j = ToJson(report);
  EXPECT_EQ(j["scenarios"].size(), 3u);
  EXPECT_EQ(j["numbers"], 12);
  EXPECT_EQ(j["summary"], SummaryLine(report));
}

}  // namespace
}  // namespace stormer::sim::trace
