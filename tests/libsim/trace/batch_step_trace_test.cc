// StepBatch on the recorded rcssserver traces: every episode of both trace files, replayed as
// Replay does it (conformance.cc: the episode's params, referee as RefereeOn says, the recorded
// commands), gives the same StateHash after every step in a batch as in a scalar replay, noise
// off and on. Episodes sharing params, referee and player count go into one batch; a batch runs
// as long as its longest episode, the others padded with empty commands. (In
// tests/libsim/trace because the trace reader is stormer_trace.)
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "libsim/batch_step.h"
#include "libsim/trace/conformance.h"
#include "libsim/trace/trace_file.h"

namespace stormer::sim::trace {
namespace {

std::string TraceDir() { return std::string(STORMER_SOURCE_DIR) + "/data/traces/rcssserver-19/"; }

struct Totals {
  long long episodes = 0;
  long long steps = 0;
  long long fast = 0;  // world-steps on the fast path (padding included)
};

// Replays all episodes of `file` both ways and compares.
void CheckFile(const std::string& file, bool noise, uint64_t seed, Totals* totals) {
  const std::vector<TraceEpisode> episodes = ReadTraceFile(TraceDir() + file);
  // Group by (params, referee, players), keeping file order inside a group.
  std::map<std::tuple<uint64_t, bool, size_t>, std::vector<const TraceEpisode*>> groups;
  for (const TraceEpisode& ep : episodes) {
    const Params p = ParamsFor(ep);
    groups[{ParamsHash(p), RefereeOn(p), ep.initial_players.size()}].push_back(&ep);
  }
  for (const auto& [key, eps] : groups) {
    const Params p = ParamsFor(*eps[0]);
    const StepOptions opt{.noise = noise, .referee = RefereeOn(p)};
    const int n = static_cast<int>(eps.size());
    const int np = static_cast<int>(std::get<2>(key));
    // The scalar replays, as the conformance check runs them.
    std::vector<std::vector<uint64_t>> want(n);
    size_t longest = 0;
    for (int i = 0; i < n; ++i) {
      ASSERT_TRUE(ParamsFor(*eps[i]) == p) << eps[i]->Where();
      Replay(*eps[i], p, noise, seed,
             [&](int, const WorldState& s) { want[i].push_back(StateHash(s)); });
      longest = std::max(longest, eps[i]->steps.size());
      totals->steps += static_cast<long long>(eps[i]->steps.size());
    }
    totals->episodes += n;
    WorldBatch batch(n, np);
    for (int i = 0; i < n; ++i) batch.Load(i, InitialState(*eps[i], p, seed));
    std::vector<Command> commands(static_cast<size_t>(n) * np);
    for (size_t t = 0; t < longest; ++t) {
      for (int i = 0; i < n; ++i) {
        const TraceEpisode& ep = *eps[i];
        const std::vector<Command> c =
            t < ep.steps.size() ? CommandsFor(ep, ep.steps[t]) : std::vector<Command>(np);
        ASSERT_EQ(c.size(), static_cast<size_t>(np)) << ep.Where();
        std::copy(c.begin(), c.end(), commands.begin() + static_cast<ptrdiff_t>(i) * np);
      }
      totals->fast += StepBatch(p, &batch, commands, opt).fast;
      for (int i = 0; i < n; ++i) {
        if (t >= eps[i]->steps.size()) continue;
        ASSERT_EQ(StateHash(batch.Get(i)), want[i][t])
            << eps[i]->Where() << " " << eps[i]->name << ": step " << t + 1 << ", noise " << noise;
      }
    }
  }
}

TEST(BatchStepTraceTest, EveryPublicEpisodeReplaysIdentically) {
  for (bool noise : {false, true}) {
    Totals t;
    CheckFile("public.jsonl", noise, 5, &t);
    EXPECT_EQ(t.episodes, 63);
    EXPECT_GT(t.fast, t.steps / 4) << "the fast path is exercised";
  }
}

TEST(BatchStepTraceTest, EveryNoisyEpisodeReplaysIdentically) {
  for (bool noise : {false, true}) {
    Totals t;
    CheckFile("noisy.jsonl", noise, 5, &t);
    EXPECT_EQ(t.episodes, 600);
    EXPECT_GT(t.fast, t.steps / 4) << "the fast path is exercised";
  }
}

}  // namespace
}  // namespace stormer::sim::trace
