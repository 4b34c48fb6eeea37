// The tactics benchmark (attack_bench.h).
#include "tactics/attack_bench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "libio/atomic_file.h"
#include "libio/output_claim.h"
#include "librl/settings_table.h"
#include "librl/text.h"
#include "libsim/rcg_writer.h"
#include "libview/replay.h"
#include "skills/common/skill_nets.h"
#include "tactics/attack_catalog.h"
#include "tactics/attack_env.h"
#include "tactics/attack_learner.h"
#include "tactics/attack_policy.h"

namespace stormer::tactics {
namespace {

using Candidate = AttackCandidate;

// The replay index of a run's logs (with html).
constexpr const char* kIndexName = "index.html";

// The name of the i-th logged episode of a policy.
std::string RcgLogName(const std::string& task, const std::string& policy, int i) {
  return task + "-" + policy + "-" + std::to_string(i) + ".rcg";
}

// The logs a run may write (every policy of every task), claimed before any evaluation: the
// folder is made if missing, each log must be replaceable, and the folder is locked.
io::OutputClaim ClaimLogs(const AttackBenchSettings& s) {
  if (s.rcg_dir.empty() || s.rcg_episodes <= 0) return {};
  std::error_code ec;
  std::filesystem::create_directories(s.rcg_dir, ec);
  if (ec) throw io::FileError(s.rcg_dir, "cannot make the --rcg-dir folder: " + ec.message());
  io::RunFolder logs{"--rcg-dir", s.rcg_dir, {}};
  std::vector<std::string> policies = {"ppq", "learned"};
  for (const AttackBaselineDef& b : AttackBaselines()) policies.push_back(b.name);
  for (const AttackLearnerDef& d : AttackLearners()) policies.push_back(d.name);
  for (const std::string& task : s.tasks) {
    for (const std::string& policy : policies) {
      for (int i = s.rcg_first; i < s.rcg_first + s.rcg_episodes && i < s.episodes; ++i) {
        logs.names.push_back(RcgLogName(task, policy, i));
        if (s.html) logs.names.push_back(view::ReplayPathFor(RcgLogName(task, policy, i)));
      }
    }
  }
  if (s.html) logs.names.push_back(kIndexName);
  return io::OutputClaim::Claim({}, {}, {logs});
}

// The log-board annotation of a cycle: each defender's earliest-reach point and cycles.
std::string ReachAnnotation(const AttackEnv& env, const sim::WorldState& w) {
  std::string text;
  char buf[96];
  for (int k = 0; k < env.settings.num_defenders; ++k) {
    const int d = env.num_attackers() + k;
    const Reach r = EarliestReach(env.params, w, d, env.params.maxpower,
                                  env.settings.turn_threshold_deg, env.settings.reach_horizon);
    const auto& p = w.players[d];
    std::snprintf(buf, sizeof buf, "(reach (%c %d) %.2f %.2f %d)",
                  p.side == sim::Side::kLeft ? 'l' : 'r', p.unum, r.point.x, r.point.y, r.cycles);
    text += buf;
  }
  return text;
}

void WriteLogs(const AttackEnv& env, const AttackBenchSettings& s, const std::string& task,
               const Candidate& c, std::vector<view::ReplayIndexEntry>* index,
               std::vector<std::string>* notes) {
  if (s.rcg_dir.empty() || s.rcg_episodes <= 0) return;
  std::unique_ptr<AttackSkills> skills = env.MakeSkills();
  const AttackPolicies policies = FactoryOf(env, c)();
  for (int i = s.rcg_first; i < s.rcg_first + s.rcg_episodes && i < s.episodes; ++i) {
    const std::string path = s.rcg_dir + "/" + RcgLogName(task, c.policy, i);
    sim::RcgSettings rs;
    rs.team_l = "attack_" + c.policy;
    rs.team_r = "defence";
    rs.start_date = "202612150000";
    sim::RcgWriter log(path, env.params, rs);
    EpisodeHooks hooks;
    hooks.on_cycle = [&log, &env](const sim::WorldState& w) {
      log.Message(w.time, ReachAnnotation(env, w), 2);
      log.Write(w);
    };
    hooks.on_decision = [&log, &env](const sim::WorldState& w, int attacker, int move) {
      log.Message(w.time, "A" + std::to_string(attacker + 1) + ": " + env.moves.Name(move));
    };
    EpisodeOptions options;
    options.hooks = &hooks;
    const AttackEpisodeResult r =
        RunAttackEpisode(env, skills.get(), HeldOutAttackStart(env, s.test_set, i),
                         PolicyPointers(policies), options);
    log.Close();
    notes->push_back("wrote " + path + " (" + AttackOutcomeName(r.outcome) + " after " +
                     std::to_string(r.cycles) + " cycles)");
    if (!s.html) continue;
    const std::string page = view::ReplayPathFor(path);
    view::WriteReplay(path, page,
                      task + " " + c.policy + ", episode " + std::to_string(i) + " of set " +
                          std::to_string(s.test_set) + ": " + AttackOutcomeName(r.outcome));
    index->push_back({task, c.policy, AttackOutcomeName(r.outcome), i, r.cycles,
                      std::filesystem::path(page).filename().string()});
  }
  if (!s.html) return;
  const std::string index_path = s.rcg_dir + "/" + kIndexName;
  io::WriteFileAtomic(
      index_path,
      view::ReplayIndexHtml("stormer benchmark replays",
                            "preset " + s.preset + ", held-out set " + std::to_string(s.test_set) +
                                ", defenders chase; " + std::to_string(index->size()) + " episodes",
                            *index));
}

// Refuses an empty task list, a task not in the table and a task named twice (its rows would be
// printed twice).
void CheckTaskList(const std::vector<std::string>& tasks) {
  if (tasks.empty()) throw std::invalid_argument("--tasks: no task given (e.g. 2v1,2v2)");
  for (size_t i = 0; i < tasks.size(); ++i) {
    try {
      FindAttackTask(tasks[i]);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--tasks: ") + e.what());
    }
    for (size_t j = 0; j < i; ++j) {
      if (tasks[i] == tasks[j]) {
        throw std::invalid_argument("--tasks: " + rl::Clip(tasks[i]) + " is given twice");
      }
    }
  }
}

}  // namespace

std::vector<AttackBenchRow> RunAttackBenchmark(const AttackBenchSettings& s,
                                               std::vector<std::string>* notes) {
  std::vector<AttackBenchRow> rows;
  CheckTaskList(s.tasks);
  if (s.planner_rollouts < 0) throw std::invalid_argument("--planner: rollouts must be >= 0");
  if (s.planner_rollouts > 0 && FindAttackBaseline(s.planner_base) == nullptr) {
    throw std::invalid_argument("planner base '" + rl::Clip(s.planner_base) + "': not a baseline");
  }
  if (s.defenders.empty()) throw std::invalid_argument("--defenders: no style given (e.g. chase)");
  for (const std::string& d : s.defenders) {
    try {
      ParseDefenderStyle(d);
    } catch (const std::invalid_argument& err) {
      throw std::invalid_argument(std::string("--defenders: ") + err.what());
    }
  }
  const io::OutputClaim logs = ClaimLogs(s);
  std::vector<view::ReplayIndexEntry> index;  // the replays written so far (with html)
  const std::string tactic_dir = s.tactic_nets_dir.empty() ? s.nets_dir : s.tactic_nets_dir;
  for (const std::string& task : s.tasks) {
    const AttackEnv env = MakeAttackEnv(task, s.preset, s.nets_dir);
    const AttackCatalog catalog =
        LoadAttackCatalog(env, tactic_dir, s.preset, s.allow_missing, notes);
    const std::vector<Candidate>& candidates = catalog.fixed;
    const std::vector<Candidate>& learners = catalog.learners;
    const Candidate* best = catalog.Best();
    AttackEvalSettings e;
    e.set = s.test_set;
    e.episodes = s.episodes;
    e.threads = s.threads;
    const AttackEngineBench* engine = s.engine;
    for (const std::string& style_name : s.defenders) {
      AttackEnv style_env = env;
      style_env.defenders = ParseDefenderStyle(style_name);
      if (s.physics) style_env.params = *s.physics;
      const bool main_rows = style_env.defenders == DefenderStyle::kChase;
      // Per engine of this block: greedy's goals and the baselines' (greedy, script, rules, ppq),
      // in row order.
      struct Block {
        std::vector<bool> greedy_goals;
        std::vector<std::pair<std::string, std::vector<bool>>> baseline_goals;
      };
      Block sim_block, engine_block;
      // A policy's episodes on the engine, and with agree and a reference engine the reference
      // run of the same episodes.
      struct EngineRun {
        AttackEvalResult on;
        std::optional<AttackEvalResult> reference;
      };
      // The engine's episodes of a policy (none once stopped or without an engine).
      auto on_engine = [&](const Candidate& c,
                           const std::string& name) -> std::optional<EngineRun> {
        if (engine == nullptr || engine->Stopped()) return std::nullopt;
        const std::string label = task + " " + name;
        EngineRun run;
        run.on =
            EvaluateAttackWith(style_env, FactoryOf(style_env, c), e, engine->engine, [&](int i) {
              if (engine->progress) engine->progress(label, i + 1, e.episodes);
              return !engine->Stopped();
            });
        if (engine->agree && engine->reference != nullptr) {
          AttackEvalSettings played = e;  // the episodes the engine played (all, unless stopped)
          played.episodes = static_cast<int>(run.on.episodes.size());
          run.reference =
              EvaluateAttackWith(style_env, FactoryOf(style_env, c), played, engine->reference);
        }
        return run;
      };
      // The episodes of `r` ending as in `other` (same outcome and cycle count), and of the others
      // those whose `other` run separated coincident objects at random.
      auto count_agree = [](const AttackEvalResult& r, const AttackEvalResult& other, int* agree,
                            int* random) {
        *agree = *random = 0;
        for (size_t i = 0; i < r.episodes.size(); ++i) {
          const AttackEpisodeRecord& o = other.episodes[i];
          const bool same = r.episodes[i].outcome == o.outcome && r.episodes[i].cycles == o.cycles;
          *agree += same;
          *random += !same && o.random_separation;
        }
      };
      auto add_row = [&](const Candidate& c, const AttackEvalResult& r, const std::string& name,
                         Block* block = nullptr, const AttackEvalResult* sim_result = nullptr,
                         const AttackEvalResult* reference = nullptr) {
        if (block == nullptr) block = &sim_block;
        std::vector<bool>& greedy_goals = block->greedy_goals;
        auto& baseline_goals = block->baseline_goals;
        AttackBenchRow row;
        row.task = task;
        row.defenders = style_name;
        row.policy = name;
        row.source = c.source;
        if (engine != nullptr) row.engine = sim_result ? engine->name : "libsim";
        if (sim_result != nullptr && engine->agree) {
          int agree = 0, random = 0;
          count_agree(r, reference != nullptr ? *reference : *sim_result, &agree, &random);
          row.agree = agree;
          row.random = random;
          if (reference != nullptr) {
            count_agree(r, *sim_result, &agree, &random);
            row.agree_exact = agree;
          }
        }
        row.summary = r.summary;
        row.lost = r.lost;
        row.out = r.out;
        row.timeouts = r.timeouts;
        row.mean_passes = r.mean_passes;
        row.seconds = r.seconds;
        const std::vector<bool> goals = r.Goals();
        const bool baseline = c.q == nullptr && c.planner_rollouts == 0;
        if (baseline) {
          baseline_goals.emplace_back(name, goals);
        } else if (c.q != nullptr) {
          int best_goals = -1;
          for (const auto& [b, g] : baseline_goals) {
            if (g.size() != goals.size()) continue;  // an interrupted engine row
            const rl::McNemarResult m = rl::McNemar(goals, g);
            row.p_baselines.emplace_back(b, m.p_value);
            const int n = static_cast<int>(std::count(g.begin(), g.end(), true));
            if (n > best_goals) {
              best_goals = n;
              row.best_baseline = b;
              row.p_best_baseline = m.p_value;
            }
          }
        }
        if (name == "greedy") {
          greedy_goals = goals;
          if (main_rows) row.paper_rate = env.task.paper_greedy_rate;
        } else if (greedy_goals.size() == goals.size()) {
          const rl::McNemarResult m = rl::McNemar(goals, greedy_goals);
          row.p_mcnemar = m.p_value;
          row.only_policy = static_cast<int>(m.only_a);
          row.only_greedy = static_cast<int>(m.only_b);
          if (name == "learned" && main_rows) row.paper_rate = env.task.paper_learned_rate;
        }
        rows.push_back(row);
      };
      // A policy's libsim row, then its engine row.
      auto add_rows = [&](const Candidate& c, const AttackEvalResult& r,
                          const std::optional<EngineRun>& on, const std::string& name) {
        add_row(c, r, name);
        if (on) {
          add_row(c, on->on, name, &engine_block, &r, on->reference ? &*on->reference : nullptr);
        }
      };
      for (const Candidate& c : candidates) {
        const AttackEvalResult r = EvaluateAttack(style_env, FactoryOf(style_env, c), e);
        add_rows(c, r, on_engine(c, c.policy), c.policy);
        if (main_rows) WriteLogs(style_env, s, task, c, &index, notes);
      }
      struct LearnerResult {
        const Candidate* c;
        AttackEvalResult sim;
        std::optional<EngineRun> on;
      };
      std::vector<LearnerResult> learner_results;
      for (const Candidate& c : learners) {
        AttackEvalResult r = EvaluateAttack(style_env, FactoryOf(style_env, c), e);
        learner_results.push_back({&c, std::move(r), on_engine(c, c.policy)});
      }
      if (s.planner_rollouts > 0) {
        Candidate planner;
        planner.policy = "planner";
        planner.source =
            "rollouts=" + std::to_string(s.planner_rollouts) + " base=" + s.planner_base;
        planner.planner_rollouts = s.planner_rollouts;
        planner.planner_base = s.planner_base;
        add_row(planner, EvaluateAttack(style_env, FactoryOf(style_env, planner), e), "planner");
      }
      if (best != nullptr) {
        for (const LearnerResult& l : learner_results) {
          if (l.c != best) continue;
          add_rows(*l.c, l.sim, l.on, "learned");
          Candidate named = *l.c;
          named.policy = "learned";
          if (main_rows) WriteLogs(style_env, s, task, named, &index, notes);
        }
      }
      for (const LearnerResult& l : learner_results) add_rows(*l.c, l.sim, l.on, l.c->policy);
    }
  }
  if (!index.empty()) {
    std::error_code ec;
    const std::filesystem::path page = std::filesystem::absolute(s.rcg_dir + "/" + kIndexName, ec);
    notes->push_back("replays of the logs in the browser: open file://" +
                     (ec ? s.rcg_dir + "/" + kIndexName : page.lexically_normal().string()));
  }
  return rows;
}

namespace {

nlohmann::ordered_json BaselinesJson(const AttackBenchRow& r) {
  if (r.best_baseline.empty()) return nullptr;
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [name, p] : r.p_baselines) j[name] = p;
  return j;
}

}  // namespace

report::Row ResultRow(const AttackBenchRow& r) {
  using report::Format;
  const bool greedy = r.policy == "greedy";
  const double pct = 100.0;
  report::Row row;
  row.Text("task", r.task, {"task", 5})
      .Text("defenders", r.defenders, {"defenders", 9})
      .Text("policy", r.policy, {"policy", 11});
  if (!r.engine.empty()) row.Text("engine", r.engine, {"engine", 10});
  row.Int("n", r.summary.n, {"n", 6});
  if (!r.engine.empty()) {
    if (r.agree) {
      row.Int("agree", *r.agree, {"agree", 6});
      row.Int("random", r.random.value_or(0), {"random", 6});
    } else {
      row.Shown("-", {"agree", 6}).Shown("-", {"random", 6});
    }
    if (r.agree_exact) {
      row.Int("agree_exact", *r.agree_exact, {"exact", 6});
    } else {
      row.Shown("-", {"exact", 6});
    }
  }
  row.Int("successes", r.summary.successes)
      .Real("rate", r.summary.rate, "%g")
      .Shown(Format("%6.1f", pct * r.summary.rate) + "%", {"scored", 7})
      .Interval("ci95", r.summary.ci95.lo, r.summary.ci95.hi, "%g")
      .Shown("[" + Format("%5.1f", pct * r.summary.ci95.lo) + ", " +
                 Format("%5.1f", pct * r.summary.ci95.hi) + "]",
             {"95% CI", 14, 17})
      .Real("mean_cycles", r.summary.mean_steps, "%.1f", {"cycles", 8})
      .OptionalReal("p_mcnemar", greedy ? std::nullopt : std::optional<double>(r.p_mcnemar), "%.2g",
                    {"p McNemar", 10})
      .OptionalReal(
          "p_best_baseline",
          r.best_baseline.empty() ? std::nullopt : std::optional<double>(r.p_best_baseline), "%.2g")
      .Shown(
          r.best_baseline.empty() ? "-" : Format("%.2g", r.p_best_baseline) + " " + r.best_baseline,
          {"p vs best", 16})
      .Int("only_policy", r.only_policy)
      .Int("only_greedy", r.only_greedy)
      .OptionalReal("paper_rate",
                    r.paper_rate < 0.0 ? std::nullopt : std::optional<double>(r.paper_rate), "%g")
      .Shown(r.paper_rate < 0.0 ? "-" : Format("%.0f", pct * r.paper_rate) + " %", {"paper", 7})
      .Int("lost", r.lost, {"lost", 5})
      .Int("out", r.out, {"out", 5})
      .Int("timeouts", r.timeouts, {"time", 5})
      .Real("mean_passes", r.mean_passes, "%.2f", {"passes", 7})
      .Json("best_baseline", r.best_baseline.empty() ? nlohmann::ordered_json(nullptr)
                                                     : nlohmann::ordered_json(r.best_baseline))
      .Json("p_baselines", BaselinesJson(r))
      .Text("nets", r.source)
      .Real("seconds", r.seconds, "%g");
  if (!r.engine.empty()) {
    row.OptionalReal(
        "episodes_per_s",
        r.seconds > 0.0 ? std::optional<double>(r.summary.n / r.seconds) : std::nullopt, "%.0f",
        {"episodes/s", 10}, /*omit_if_absent=*/true);
  }
  return row;
}

}  // namespace stormer::tactics
