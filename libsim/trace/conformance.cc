// Replaying traces and comparing the simulator with them (noise-free record by record, noisy
// as two samples); see conformance.h and PHYSICS.md §16.
#include "libsim/trace/conformance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "libsim/step.h"

namespace stormer::sim::trace {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string PlayerLabel(Side side, int unum) {
  return std::string(side == Side::kLeft ? "l" : "r") + std::to_string(unum);
}

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

// Angle in degrees normalised to (-180, 180], as the server prints it.
double NormalizeDeg(double deg) {
  double a = std::remainder(deg, 360.0);
  if (a <= -180.0) a += 360.0;
  return a;
}

// Compares one replayed episode record by record.
class EpisodeComparer {
 public:
  EpisodeComparer(const TraceEpisode& ep, const CheckSettings& settings, EpisodeResult* result)
      : ep_(ep), settings_(settings), result_(result) {}

  void CompareRecord(int t, const WorldState& s) {
    const TraceStep& rec = ep_.steps[t - 1];
    ++result_->records;

    // Discrete values first: a wrong mode or time explains the numbers that follow.
    Discrete(t, "pmode", rec.pmode, std::string(PlayModeName(s.mode)));
    Discrete(t, "server_time", std::to_string(rec.server_time), std::to_string(s.time));
    Discrete(t, "score", std::to_string(rec.score_l) + ":" + std::to_string(rec.score_r),
             std::to_string(s.score_l) + ":" + std::to_string(s.score_r));

    Number(t, Quantity::kBallPos, "ball.pos.x", rec.ball.pos.x, s.ball.pos.x);
    Number(t, Quantity::kBallPos, "ball.pos.y", rec.ball.pos.y, s.ball.pos.y);
    Number(t, Quantity::kBallVel, "ball.vel.x", rec.ball.vel.x, s.ball.vel.x);
    Number(t, Quantity::kBallVel, "ball.vel.y", rec.ball.vel.y, s.ball.vel.y);

    for (const TracePlayer& rp : rec.players) {
      const Player* p = nullptr;
      for (int i = 0; i < s.num_players; ++i) {
        if (s.players[i].side == rp.side && s.players[i].unum == rp.unum) p = &s.players[i];
      }
      const std::string who = PlayerLabel(rp.side, rp.unum);
      if (p == nullptr) {  // cannot happen for validated episodes
        Discrete(t, who, "present", "missing");
        continue;
      }
      Number(t, Quantity::kPlayerPos, who + ".pos.x", rp.pos.x, p->pos.x);
      Number(t, Quantity::kPlayerPos, who + ".pos.y", rp.pos.y, p->pos.y);
      Number(t, Quantity::kPlayerVel, who + ".vel.x", rp.vel.x, p->vel.x);
      Number(t, Quantity::kPlayerVel, who + ".vel.y", rp.vel.y, p->vel.y);
      Number(t, Quantity::kBody, who + ".body", rp.body, Rad2Deg(p->body), /*angle=*/true);
      Number(t, Quantity::kNeck, who + ".neck", rp.neck, Rad2Deg(p->neck), /*angle=*/true);
      Number(t, Quantity::kStamina, who + ".stamina", rp.stamina, p->stamina);
      Number(t, Quantity::kEffort, who + ".effort", rp.effort, p->effort);
      Number(t, Quantity::kRecovery, who + ".recovery", rp.recovery, p->recovery);
      Number(t, Quantity::kCapacity, who + ".capacity", rp.capacity, p->capacity);
      if (settings_.check_state_bits && rp.state) {
        Discrete(t, who + ".state", Hex(*rp.state), Hex(p->state_bits));
      }
    }
  }

 private:
  static std::string Hex(uint32_t bits) {
    char buf[16];
    std::snprintf(buf, sizeof(buf), "0x%x", bits);
    return buf;
  }

  void Fail(const ValueReport& v) {
    ++result_->failed_values;
    result_->passed = false;
    if (!result_->first_failure) result_->first_failure = v;
  }

  void Discrete(int t, const std::string& what, const std::string& expected,
                const std::string& got) {
    if (expected == got) return;
    ++result_->discrete_failed;
    Fail(ValueReport{t, what, expected, got, 0.0, 0.0, 0.0});
  }

  void Number(int t, Quantity q, const std::string& what, double expected, double got,
              bool angle = false) {
    double diff = got - expected;
    if (angle) diff = NormalizeDeg(diff);
    double err = std::fabs(diff);
    if (std::isnan(err)) err = kInf;
    // The effective print unit: the value's 6th significant digit, at least the floor that
    // printed residue such as 3e-17 (an exact 0) needs.
    const double unit = std::max(PrintUnit(expected), settings_.abs_floor);
    const double units = unit > 0.0 ? err / unit : (err == 0.0 ? 0.0 : kInf);
    const double tol = settings_.tolerance_units * unit;

    QuantityStats& st = result_->stats[static_cast<int>(q)];
    ++st.values;
    st.max_abs_error = std::max(st.max_abs_error, err);
    st.max_units = std::max(st.max_units, units);
    const bool ok = err <= tol;
    if (!ok) ++st.failed;
    if (!ok || units > result_->worst_units || !result_->worst) {
      const double shown = angle ? NormalizeDeg(got) : got;
      ValueReport v{t, what, Fmt("%.6g", expected), Fmt("%.9g", shown), err, units, tol};
      if (units > result_->worst_units || !result_->worst) {
        result_->worst_units = std::max(result_->worst_units, units);
        result_->worst = v;
      }
      if (!ok) Fail(v);
    }
  }

  const TraceEpisode& ep_;
  const CheckSettings& settings_;
  EpisodeResult* result_;
};

void Accumulate(const std::array<QuantityStats, kNumQuantities>& from,
                std::array<QuantityStats, kNumQuantities>* to) {
  for (int i = 0; i < kNumQuantities; ++i) {
    (*to)[i].max_abs_error = std::max((*to)[i].max_abs_error, from[i].max_abs_error);
    (*to)[i].max_units = std::max((*to)[i].max_units, from[i].max_units);
    (*to)[i].values += from[i].values;
    (*to)[i].failed += from[i].failed;
  }
}

uint64_t SplitMix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

uint64_t Fnv1a(std::string_view s) {
  uint64_t h = 0xCBF29CE484222325ULL;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001B3ULL;
  return h;
}

// The seed of repeat r of a scenario: a fixed mix of (seed, scenario name, r).
uint64_t RepeatSeed(uint64_t seed, std::string_view scenario, int repeat) {
  return SplitMix64(SplitMix64(seed ^ Fnv1a(scenario)) + static_cast<uint64_t>(repeat));
}

struct Sample {
  double mean = 0.0;
  double std = 0.0;  // sample standard deviation (n - 1)
  int n = 0;
};

Sample Stats(const std::vector<double>& xs) {
  Sample s;
  s.n = static_cast<int>(xs.size());
  if (s.n == 0) return s;
  double sum = 0.0;
  for (double x : xs) sum += x;
  s.mean = sum / s.n;
  if (s.n > 1) {
    double ss = 0.0;
    for (double x : xs) ss += (x - s.mean) * (x - s.mean);
    s.std = std::sqrt(ss / (s.n - 1));
  }
  return s;
}

double ZOf(double diff, double se) {
  if (se > 0.0) return diff / se;
  if (diff == 0.0) return 0.0;
  return diff > 0.0 ? kInf : -kInf;
}

// An object of a scenario whose end position is compared: the ball (player < 0) or a player.
struct Tracked {
  std::string label;
  int player = -1;  // simulator / initial index; -1 = ball
};

Vec2 SimPos(const WorldState& s, const Tracked& o) {
  return o.player < 0 ? s.ball.pos : s.players[o.player].pos;
}

Vec2 RecordPos(const TraceEpisode& ep, const TraceStep& rec, const Tracked& o) {
  if (o.player < 0) return rec.ball.pos;
  const TracePlayer& ip = ep.initial_players[o.player];
  for (const TracePlayer& p : rec.players) {
    if (p.side == ip.side && p.unum == ip.unum) return p.pos;
  }
  return Vec2{std::nan(""), std::nan("")};  // unreachable for validated episodes
}

}  // namespace

std::string_view QuantityName(Quantity q) {
  switch (q) {
    case Quantity::kBallPos:
      return "ball_pos";
    case Quantity::kBallVel:
      return "ball_vel";
    case Quantity::kPlayerPos:
      return "pl_pos";
    case Quantity::kPlayerVel:
      return "pl_vel";
    case Quantity::kBody:
      return "body";
    case Quantity::kNeck:
      return "neck";
    case Quantity::kStamina:
      return "stamina";
    case Quantity::kEffort:
      return "effort";
    case Quantity::kRecovery:
      return "recovery";
    case Quantity::kCapacity:
      return "capacity";
  }
  return "?";
}

double PrintUnit(double v) {
  const double a = std::fabs(v);
  if (a == 0.0 || !std::isfinite(a)) return 0.0;
  return std::pow(10.0, std::floor(std::log10(a)) - 5.0);
}

void Replay(const TraceEpisode& episode, const Params& params, bool noise, uint64_t seed,
            const std::function<void(int t, const WorldState& state)>& on_record) {
  WorldState state = InitialState(episode, params, seed);
  StepOptions options;
  options.noise = noise;
  options.referee = RefereeOn(params);
  for (const TraceStep& step : episode.steps) {
    const std::vector<Command> commands = CommandsFor(episode, step);
    Step(params, &state, commands, options);
    on_record(step.t, state);
  }
}

bool InitialOverlap(const TraceEpisode& episode, const Params& params) {
  const WorldState s = InitialState(episode, params, 1);
  for (int i = 0; i < s.num_players; ++i) {
    const Player& a = s.players[i];
    const double rb = a.type.player_size + params.ball_size;
    if ((a.pos - s.ball.pos).R2() < rb * rb) return true;
    for (int j = i + 1; j < s.num_players; ++j) {
      const Player& b = s.players[j];
      const double rp = a.type.player_size + b.type.player_size;
      if ((a.pos - b.pos).R2() < rp * rp) return true;
    }
  }
  return false;
}

EpisodeResult CheckEpisode(const TraceEpisode& episode, const CheckSettings& settings) {
  EpisodeResult result;
  result.name = episode.name;
  result.category = episode.category;
  result.line = episode.line;
  const Params params = ParamsFor(episode);
  result.referee = RefereeOn(params);
  result.initial_overlap = InitialOverlap(episode, params);
  EpisodeComparer comparer(episode, settings, &result);
  Replay(episode, params, /*noise=*/false, /*seed=*/1,
         [&](int t, const WorldState& s) { comparer.CompareRecord(t, s); });
  return result;
}

ConformanceReport CheckTraces(const std::vector<TraceEpisode>& episodes,
                              const CheckSettings& settings, const std::string& file) {
  ConformanceReport report;
  report.file = file;
  report.settings = settings;
  std::map<std::string, size_t> category_index;
  for (const TraceEpisode& ep : episodes) {
    if (ep.noise) {
      ++report.skipped_noisy;
      continue;
    }
    EpisodeResult r = CheckEpisode(ep, settings);
    ++report.episodes;
    if (!r.passed) ++report.failed;
    report.max_position_error = std::max(
        {report.max_position_error, r.stats[static_cast<int>(Quantity::kBallPos)].max_abs_error,
         r.stats[static_cast<int>(Quantity::kPlayerPos)].max_abs_error});
    auto [it, inserted] = category_index.try_emplace(ep.category, report.categories.size());
    if (inserted) report.categories.push_back(CategoryResult{ep.category});
    CategoryResult& c = report.categories[it->second];
    ++c.episodes;
    if (!r.passed) ++c.failed;
    c.records += r.records;
    c.discrete_failed += r.discrete_failed;
    c.worst_units = std::max(c.worst_units, r.worst_units);
    Accumulate(r.stats, &c.stats);
    report.results.push_back(std::move(r));
  }
  return report;
}

double MeanZ(double m1, double s1, int n1, double m2, double s2, int n2, double* se) {
  const double e = std::sqrt(s1 * s1 / n1 + s2 * s2 / n2);
  if (se) *se = e;
  return ZOf(m2 - m1, e);
}

double StdZ(double s1, int n1, double s2, int n2, double* se) {
  const double e = std::sqrt(s1 * s1 / (2.0 * (n1 - 1)) + s2 * s2 / (2.0 * (n2 - 1)));
  if (se) *se = e;
  return ZOf(s2 - s1, e);
}

NoisyReport CheckNoisy(const std::vector<TraceEpisode>& episodes, const NoisySettings& settings,
                       const std::string& file) {
  NoisyReport report;
  report.file = file;
  report.settings = settings;

  // Scenarios: noisy episodes grouped by name, in order of first appearance.
  std::vector<std::string> names;
  std::map<std::string, std::vector<const TraceEpisode*>> groups;
  for (const TraceEpisode& ep : episodes) {
    if (!ep.noise) {
      ++report.skipped_noise_free;
      continue;
    }
    auto& g = groups[ep.name];
    if (g.empty()) names.push_back(ep.name);
    g.push_back(&ep);
  }
  if (names.empty()) {
    throw TraceError((file.empty() ? std::string("traces") : file) +
                     ": no noisy episodes (\"noise\": true) to compare");
  }

  for (const std::string& name : names) {
    const std::vector<const TraceEpisode*>& reps = groups[name];
    const TraceEpisode& first = *reps.front();
    for (const TraceEpisode* ep : reps) {
      bool same_players = ep->initial_players.size() == first.initial_players.size();
      for (size_t i = 0; same_players && i < first.initial_players.size(); ++i) {
        same_players = ep->initial_players[i].side == first.initial_players[i].side &&
                       ep->initial_players[i].unum == first.initial_players[i].unum;
      }
      if (!same_players || ep->steps.size() != first.steps.size()) {
        throw TraceError(ep->Where() + ": episode '" + io::Clip(name) + "': repeat " +
                         std::to_string(ep->repeat) + " differs from the first repeat (line " +
                         std::to_string(first.line) + ") in its players or number of records");
      }
    }

    NoisyScenarioResult sc;
    sc.name = name;
    sc.category = first.category;
    sc.repeats = static_cast<int>(reps.size());
    sc.final_t = first.steps.back().t;

    // The compared objects: those that move in the noise-free replay of the first repeat.
    const Params first_params = ParamsFor(first);
    WorldState noise_free;
    Replay(first, first_params, /*noise=*/false, /*seed=*/1,
           [&](int, const WorldState& s) { noise_free = s; });
    const WorldState start = InitialState(first, first_params, 1);
    std::vector<Tracked> tracked;
    auto consider = [&](const Tracked& o) {
      const Vec2 d = SimPos(noise_free, o) - SimPos(start, o);
      if (d.R() > settings.move_threshold) {
        tracked.push_back(o);
        sc.moving.push_back(o.label);
        sc.noise_free.push_back(SimPos(noise_free, o).x);
        sc.noise_free.push_back(SimPos(noise_free, o).y);
      }
    };
    consider(Tracked{"ball", -1});
    for (size_t i = 0; i < first.initial_players.size(); ++i) {
      const TracePlayer& p = first.initial_players[i];
      consider(Tracked{PlayerLabel(p.side, p.unum), static_cast<int>(i)});
    }

    // Both samples: the server's end records and ours, one noisy replay per server repeat.
    std::vector<std::vector<double>> server(2 * tracked.size()), sim(2 * tracked.size());
    for (size_t r = 0; r < reps.size(); ++r) {
      const TraceEpisode& ep = *reps[r];
      for (size_t j = 0; j < tracked.size(); ++j) {
        const Vec2 p = RecordPos(ep, ep.steps.back(), tracked[j]);
        server[2 * j].push_back(p.x);
        server[2 * j + 1].push_back(p.y);
      }
      const Params params = ParamsFor(ep);
      WorldState end;
      Replay(ep, params, /*noise=*/true, RepeatSeed(settings.seed, name, static_cast<int>(r)),
             [&](int, const WorldState& s) { end = s; });
      for (size_t j = 0; j < tracked.size(); ++j) {
        const Vec2 p = SimPos(end, tracked[j]);
        sim[2 * j].push_back(p.x);
        sim[2 * j + 1].push_back(p.y);
      }
    }

    for (size_t q = 0; q < server.size(); ++q) {
      const std::string quantity = tracked[q / 2].label + (q % 2 == 0 ? ".x" : ".y");
      const Sample a = Stats(server[q]);
      const Sample b = Stats(sim[q]);
      NoisyNumber mean{quantity, "mean", a.n, b.n, a.mean, b.mean};
      mean.z = MeanZ(a.mean, a.std, a.n, b.mean, b.std, b.n, &mean.se);
      NoisyNumber sd{quantity, "std", a.n, b.n, a.std, b.std};
      sd.z = StdZ(a.std, a.n, b.std, b.n, &sd.se);
      for (NoisyNumber* n : {&mean, &sd}) {
        n->passed = std::fabs(n->z) < settings.z_max;
        ++report.numbers;
        if (!n->passed) {
          ++report.failed_numbers;
          sc.passed = false;
        }
        sc.numbers.push_back(*n);
      }
    }
    if (!sc.passed) ++report.failed_scenarios;
    report.scenarios.push_back(std::move(sc));
  }
  return report;
}

}  // namespace stormer::sim::trace
