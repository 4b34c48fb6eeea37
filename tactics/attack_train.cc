// Training the attack's independent learners (attack_train.h).
#include "tactics/attack_train.h"

#include <omp.h>

#include <chrono>
#include <exception>
#include <limits>
#include <memory>
#include <stdexcept>

#include "libio/output_claim.h"
#include "librl/binary_io.h"
#include "librl/checkpoint.h"
#include "librl/rng.h"
#include "librl/text.h"
#include "skills/common/skill_nets.h"
#include "skills/common/skill_train.h"
#include "tactics/attack_observation.h"

namespace stormer::tactics {
namespace {

using S = AttackTrainSettings;
constexpr unsigned kAll = rl::kSettingAll;
constexpr unsigned kShownCommand = rl::kSettingShown | rl::kSettingCommand;
constexpr unsigned kShownCommandNet = rl::kSettingShown | rl::kSettingCommand | rl::kSettingNetFile;
constexpr uint64_t kExploreStream = 0xE4B1;
constexpr uint64_t kInitStream = 0x1A17;
constexpr const char* kCheckpointKind = "tactics";
const std::vector<std::string> kExtraColumns = {"transitions", "epsilon"};

std::string WithExtension(const std::string& path, const std::string& ext) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) {
    return path.substr(0, dot) + ext;
  }
  return path + ext;
}

double Epsilon(const S& s, int64_t episode) {
  if (s.episodes <= 1) return s.epsilon_end;
  const double f = static_cast<double>(episode) / static_cast<double>(s.episodes - 1);
  return s.epsilon_start + (s.epsilon_end - s.epsilon_start) * std::min(1.0, f);
}

// Writes both agents' nets with the run's metadata.
rl::NetFile MakeNetFile(const S& s, const AttackEnv& env, const AttackFeatureMap& map,
                        const std::vector<rl::QNets>& nets, const AttackTrainResult& r,
                        const std::string& status) {
  rl::NetFile f;
  for (const rl::QNets& q : nets) {
    for (const rl::Net& n : q.nets()) f.nets.push_back(n);
  }
  f.feature_names = map.FeatureNames(-1);
  f.params_hash = sim::ParamsHash(env.params);
  f.metadata = rl::SettingsMetadata(AttackTrainTable(), s, rl::kSettingNetFile);
  f.metadata.emplace_back("kind", "tactic");
  f.metadata.emplace_back("moves", std::to_string(map.NumActions()));
  f.metadata.emplace_back("agents", std::to_string(env.num_attackers()));
  f.metadata.emplace_back("attack_settings", DescribeAttackSettings(env.settings));
  f.metadata.emplace_back("episodes_done", std::to_string(r.episodes_done));
  f.metadata.emplace_back("status", status);
  if (!r.curve.empty()) {
    const bool best = s.keep_best && r.best_rate >= 0.0;
    f.metadata.emplace_back("progress_rate",
                            rl::ExactText(best ? r.best_rate : r.curve.back().progress.rate));
    f.metadata.emplace_back("nets_from_episodes",
                            std::to_string(best ? r.best_episodes : r.episodes_done));
  }
  return f;
}

void WriteCurves(const S& s, const AttackEnv& env, const AttackTrainResult& r) {
  rl::WriteFileAtomic(s.curve_csv, rl::CurveCsv(r.curve, kExtraColumns));
  rl::CurvePlot plot;
  plot.title = s.task + " attack, " + s.learner + " (seed " + std::to_string(s.seed) +
               "): scoring rate on the progress set";
  plot.x_label = "training episodes";
  plot.references = {{std::max(1e-3, r.greedy_progress_rate), "greedy (ours)"}};
  if (env.task.paper_learned_rate >= 0.0) {
    plot.references.insert(plot.references.begin(), {env.task.paper_learned_rate, "paper RL"});
  }
  if (env.task.paper_greedy_rate >= 0.0) {
    plot.references.push_back({env.task.paper_greedy_rate, "paper greedy"});
  }
  rl::WriteFileAtomic(s.curve_svg, rl::CurveSvg(r.curve, plot));
}

}  // namespace

rl::SettingsTable<S> AttackTrainTable() {
  rl::SettingsTable<S> t;
  {
    std::vector<std::string> names;
    for (const AttackTask& task : AttackTasks()) names.push_back(task.name);
    t.push_back(rl::TextSetting<S>("task", "--task", "attack task: " + AttackTaskNames(), kAll,
                                   &S::task, names));
  }
  t.push_back(rl::TextSetting<S>("learner", "--learner", "iql, optimistic or nfq", kAll,
                                 &S::learner, {"iql", "optimistic", "nfq"}));
  t.push_back(rl::TextSetting<S>("preset", "--preset", "parameter preset (physics, skills' nets)",
                                 kAll, &S::preset, {}, true));
  t.push_back(rl::TextSetting<S>("nets_dir", "--nets-dir", "the skills' nets (default data/nets)",
                                 kShownCommand, &S::nets_dir));
  t.push_back(rl::NumberSetting<S, uint64_t>("seed", "--seed", "training seed", kAll, &S::seed, 0,
                                             std::numeric_limits<int64_t>::max()));
  {
    rl::Setting<S> e = rl::NumberSetting<S, int>("threads", "--threads",
                                                 "OpenMP threads (0 = all cores); same results",
                                                 kShownCommand, &S::threads, 0, 256);
    e.show = [](const S& s) {
      return std::to_string(s.threads) + (s.threads == 0 ? " (all cores)" : "");
    };
    t.push_back(std::move(e));
  }
  t.push_back(rl::NumberSetting<S, int64_t>("episodes", "--episodes", "training episodes",
                                            kShownCommandNet, &S::episodes, 1, 100000000));
  t.push_back(rl::NumberSetting<S, int>("batch", "--batch",
                                        "episodes per round, played with frozen nets", kAll,
                                        &S::batch, 1, 100000));
  t.push_back(rl::NumberSetting<S, double>("epsilon_start", "--epsilon-start",
                                           "exploration at the first episode", kAll,
                                           &S::epsilon_start, 0.0, 1.0));
  t.push_back(rl::NumberSetting<S, double>("epsilon_end", "--epsilon-end",
                                           "exploration at the last episode", kAll, &S::epsilon_end,
                                           0.0, 1.0));
  t.push_back(rl::NumberSetting<S, double>(
      "lr", "--lr", "online step (optimistic: when the target lowers Q)", kAll, &S::lr, 0.0, 10.0));
  t.push_back(rl::NumberSetting<S, double>(
      "lr_up", "--lr-up", "optimistic: step when the target raises Q", kAll, &S::lr_up, 0.0, 10.0));
  t.push_back(rl::NumberSetting<S, double>("tolerance", "--tolerance",
                                           "optimistic: keep the previous move within this of min",
                                           kAll, &S::tolerance, 0.0, 1.0));
  {
    rl::Setting<S> e = rl::TextSetting<S>("hidden", "--hidden", "hidden layer sizes, e.g. 16", kAll,
                                          &S::hidden, {}, true);
    auto set = e.set;
    e.set = [set](S* s, const std::string& text) {
      skills::ParseHidden(text);
      set(s, text);
    };
    t.push_back(std::move(e));
  }
  t.push_back(rl::NumberSetting<S, double>("init_range", "--init-range",
                                           "initial weights uniform in [-this, this]", kAll,
                                           &S::init_range, 1e-6, 10.0));
  t.push_back(rl::NumberSetting<S, int>("nfq_every", "--nfq-every", "nfq: episodes between fits",
                                        kAll, &S::nfq_every, 1, 10000000));
  t.push_back(rl::NumberSetting<S, int>("nfq_iterations", "--nfq-iterations",
                                        "nfq: iterations per fit", kAll, &S::nfq_iterations, 1,
                                        1000));
  t.push_back(rl::NumberSetting<S, int>("nfq_epochs", "--nfq-epochs",
                                        "nfq: Rprop epochs per iteration", kAll, &S::nfq_epochs, 1,
                                        100000));
  t.push_back(rl::SwitchSetting<S>("nfq_reinit", "--nfq-reinit",
                                   "nfq: fresh nets per iteration (1) or warm start (0)", kAll,
                                   &S::nfq_reinit));
  t.back().is_switch = false;  // takes a value: 0 or 1
  t.push_back(rl::NumberSetting<S, int>("eval_every", "--eval-every",
                                        "episodes between learning-curve points", kAll,
                                        &S::eval_every, 1, 100000000));
  t.push_back(rl::NumberSetting<S, int>("eval_episodes", "--eval-episodes",
                                        "progress-set episodes per point", kAll, &S::eval_episodes,
                                        1, 1000000));
  t.push_back(rl::TextSetting<S>("out", "--out", "net file to write", kShownCommand, &S::out));
  t.push_back(rl::TextSetting<S>("curve_csv", "--curve-csv", "learning curve CSV", kShownCommand,
                                 &S::curve_csv));
  t.push_back(rl::TextSetting<S>("curve_svg", "--curve-svg", "learning curve SVG", kShownCommand,
                                 &S::curve_svg));
  t.push_back(rl::TextSetting<S>("checkpoint", "--checkpoint", "checkpoint file", kShownCommand,
                                 &S::checkpoint));
  t.push_back(rl::SwitchSetting<S>("keep_best", "--keep-best",
                                   "write the best curve point's nets (1) or the last (0)", kAll,
                                   &S::keep_best));
  t.back().is_switch = false;  // takes a value: 0 or 1
  t.push_back(rl::SwitchSetting<S>("resume", "--resume", "continue from the checkpoint",
                                   rl::kSettingShown, &S::resume));
  return t;
}

AttackTrainSettings ResolveAttackTrainSettings(const AttackTrainSettings& in) {
  S s = in;
  skills::ParseHidden(s.hidden);
  try {
    FindAttackTask(s.task);
  } catch (const std::invalid_argument&) {
    throw rl::SettingError("task: one of " + AttackTaskNames());
  }
  if (s.out.empty()) {
    s.out = "tactic-" + s.task + "-" + s.learner + "-" + skills::PresetLabel(s.preset) + "-seed" +
            std::to_string(s.seed) + ".net";
  }
  if (s.curve_csv.empty()) s.curve_csv = WithExtension(s.out, ".csv");
  if (s.curve_svg.empty()) s.curve_svg = WithExtension(s.out, ".svg");
  if (s.checkpoint.empty()) s.checkpoint = WithExtension(s.out, ".ckpt");
  return s;
}

AttackTrainResult TrainAttack(const AttackTrainSettings& settings,
                              const AttackTrainCallbacks& callbacks) {
  const auto t_start = std::chrono::steady_clock::now();
  const S s = ResolveAttackTrainSettings(settings);
  // The run's files are claimed (writable, four different files, not the preset, locked
  // against a second run), and a fresh run that would overwrite an earlier run's checkpoint is
  // refused, before any work.
  const io::OutputClaim claim = io::OutputClaim::Claim({{"--out", s.out},
                                                        {"--checkpoint", s.checkpoint},
                                                        {"--curve-csv", s.curve_csv},
                                                        {"--curve-svg", s.curve_svg}},
                                                       {{"--preset", sim::PresetPath(s.preset)}});
  if (!s.resume) rl::RefuseExistingCheckpoint(s.checkpoint);
  const rl::SettingsTable<S> table = AttackTrainTable();
  const AttackEnv env = MakeAttackEnv(s.task, s.preset, s.nets_dir);
  const AttackFeatureMap map(env.params, env.settings, env.rules);
  const std::vector<int> hidden = skills::ParseHidden(s.hidden);
  const bool nfq = s.learner == "nfq";
  const bool optimistic = s.learner == "optimistic";
  const double tolerance = optimistic ? s.tolerance : 0.0;
  const uint64_t params_hash = sim::ParamsHash(env.params);
  const rl::Metadata resume_keys = rl::SettingsMetadata(table, s, rl::kSettingResume);
  std::string key_text;
  for (const auto& [k, v] : resume_keys) key_text += k + "=" + v + ";";
  const uint64_t settings_hash = rl::Fnv1a64(key_text);

  AttackTrainResult r;
  r.settings = s;
  const int na = env.num_attackers();
  const int nm = map.NumActions();
  std::vector<rl::QNets> nets(static_cast<size_t>(na));
  std::vector<rl::Net> best_nets;  // keep_best: both agents' nets of the best curve point
  rl::NfqSettings nfq_settings;
  nfq_settings.epochs = s.nfq_epochs;
  nfq_settings.hidden = hidden;
  nfq_settings.init_range = s.init_range;
  nfq_settings.reinit = s.nfq_reinit;
  std::vector<std::unique_ptr<rl::NfqLearner>> learners;
  for (int i = 0; i < na; ++i) {
    rl::Rng init(rl::DeriveSeed(s.seed, static_cast<uint64_t>(i), kInitStream));
    nets[i] = rl::QNets::Make(&map, hidden, s.init_range, &init);
    if (nfq) {
      learners.push_back(std::make_unique<rl::NfqLearner>(
          &map, nfq_settings, rl::DeriveSeed(s.seed, static_cast<uint64_t>(i), kInitStream + 1)));
    }
  }
  double seconds_before = 0.0;
  int64_t point_goals = 0, point_episodes = 0;  // training goals since the last curve point
  if (s.resume) {
    const rl::TrainerCheckpoint ck = rl::LoadCheckpoint(s.checkpoint);
    if (ck.trainer != kCheckpointKind) {
      throw rl::FileError(s.checkpoint,
                          "not a tactics checkpoint (written by '" + rl::Clip(ck.trainer) + "')");
    }
    rl::CheckSettingsMatch(table, s, ck.metadata, s.checkpoint);
    if (ck.params_hash != params_hash || ck.settings_hash != settings_hash) {
      throw rl::FileError(s.checkpoint, "written under other physics or settings");
    }
    const size_t per_run = static_cast<size_t>(nm * na);
    if (ck.nets.size() != per_run && ck.nets.size() != 2 * per_run) {
      throw rl::FileError(s.checkpoint, "holds the wrong number of nets");
    }
    // The current nets, then (keep_best, after the first curve point) the best point's.
    if (ck.nets.size() == 2 * per_run) {
      best_nets.assign(ck.nets.begin() + static_cast<std::ptrdiff_t>(per_run), ck.nets.end());
      for (int i = 0; i < na; ++i) {
        try {
          rl::QNets check(&map, std::vector<rl::Net>(best_nets.begin() + i * nm,
                                                     best_nets.begin() + (i + 1) * nm));
        } catch (const std::invalid_argument& e) {
          throw rl::FileError(s.checkpoint, e.what());
        }
      }
    }
    for (int i = 0; i < na; ++i) {
      std::vector<rl::Net> agent(ck.nets.begin() + i * nm, ck.nets.begin() + (i + 1) * nm);
      try {
        nets[i] = rl::QNets(&map, std::move(agent));
      } catch (const std::invalid_argument& e) {
        throw rl::FileError(s.checkpoint, e.what());
      }
    }
    rl::ByteReader in(ck.state, s.checkpoint);
    r.episodes_done = in.I64();
    seconds_before = in.FiniteF64("the elapsed time");
    r.greedy_progress_rate = in.FiniteF64("greedy's progress-set rate");
    r.transitions = in.I64();
    r.best_episodes = in.I64();
    r.best_rate = in.FiniteF64("the best progress-set rate");
    point_goals = in.I64();
    point_episodes = in.I64();
    if (seconds_before < 0.0) in.Fail("negative elapsed time");
    if (!(r.greedy_progress_rate >= 0.0 && r.greedy_progress_rate <= 1.0)) {
      in.Fail("greedy's progress-set rate outside [0, 1]");
    }
    if (!(r.best_rate >= -1.0 && r.best_rate <= 1.0)) in.Fail("best rate outside [-1, 1]");
    if (r.transitions < 0 || r.best_episodes < 0 || r.best_episodes > s.episodes ||
        point_goals < 0 || point_episodes < point_goals) {
      in.Fail("a count out of range");
    }
    for (auto& l : learners) l->Load(&in);
    in.ExpectEnd();
    r.curve = rl::ParseCurveCsv(rl::MetadataValue(ck.metadata, "curve"), kExtraColumns,
                                s.checkpoint + " (curve)");
    if (r.episodes_done < 0 || r.episodes_done > s.episodes) {
      throw rl::FileError(s.checkpoint, "episode count out of range");
    }
    r.resumed = true;
  } else {
    // Greedy's progress-set rate: the curve's reference line.
    const PolicyFactory greedy =
        EachAttacker(na, [&env](int) { return std::make_unique<GreedyPolicy>(env); });
    AttackEvalSettings e;
    e.set = 0;
    e.episodes = s.eval_episodes;
    e.threads = s.threads;
    r.greedy_progress_rate = EvaluateAttack(env, greedy, e).summary.rate;
  }

  const int threads = s.threads > 0 ? s.threads : omp_get_max_threads();
  std::vector<std::unique_ptr<AttackSkills>> skills(static_cast<size_t>(threads));
  for (auto& sk : skills) sk = env.MakeSkills();
  std::vector<std::unique_ptr<rl::QEvaluator>> evaluators(static_cast<size_t>(na));
  for (int i = 0; i < na; ++i) evaluators[i] = std::make_unique<rl::QEvaluator>(&nets[i]);
  rl::OnlineQSettings online;
  online.lr_down = s.lr;
  online.lr_up = optimistic ? s.lr_up : s.lr;

  auto elapsed = [&]() {
    return seconds_before +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  };
  auto save_checkpoint = [&]() {
    rl::TrainerCheckpoint ck;
    ck.trainer = kCheckpointKind;
    ck.settings_hash = settings_hash;
    ck.params_hash = params_hash;
    for (const rl::QNets& q : nets) {
      for (const rl::Net& n : q.nets()) ck.nets.push_back(n);
    }
    for (const rl::Net& n : best_nets) ck.nets.push_back(n);
    rl::ByteWriter out;
    out.I64(r.episodes_done);
    out.F64(elapsed());
    out.F64(r.greedy_progress_rate);
    out.I64(r.transitions);
    out.I64(r.best_episodes);
    out.F64(r.best_rate);
    out.I64(point_goals);
    out.I64(point_episodes);
    for (const auto& l : learners) l->Save(&out);
    ck.state = out.Take();
    ck.metadata = resume_keys;
    ck.metadata.emplace_back("curve", rl::CurveCsv(r.curve, kExtraColumns, /*exact=*/true));
    rl::SaveCheckpoint(s.checkpoint, ck);
  };

  double point_start = elapsed();
  std::vector<AttackEpisodeResult> round;
  while (r.episodes_done < s.episodes) {
    const int64_t next_point = (r.episodes_done / s.eval_every + 1) * s.eval_every;
    const int64_t end = std::min({r.episodes_done + s.batch, next_point, s.episodes});
    const int n = static_cast<int>(end - r.episodes_done);
    round.assign(static_cast<size_t>(n), AttackEpisodeResult{});
    std::exception_ptr error;
    const int64_t first = r.episodes_done;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
    for (int k = 0; k < n; ++k) {
      try {
        const int64_t e = first + k;
        const double eps = Epsilon(s, e);
        std::vector<QPolicy> policies;
        std::vector<AttackPolicy*> pointers;
        policies.reserve(static_cast<size_t>(na));
        for (int i = 0; i < na; ++i) policies.emplace_back(&nets[i], eps, tolerance);
        for (QPolicy& p : policies) pointers.push_back(&p);
        rl::Rng explore(rl::DeriveSeed(s.seed, static_cast<uint64_t>(e), kExploreStream));
        EpisodeOptions options;
        options.record = true;
        options.explore = &explore;
        round[k] = RunAttackEpisode(env, skills[omp_get_thread_num()].get(),
                                    TrainingAttackStart(env, s.seed, e), pointers, options);
      } catch (...) {
#pragma omp critical(stormer_attack_train_error)
        if (!error) error = std::current_exception();
      }
    }
    if (error) std::rethrow_exception(error);
    // Learn from the round, in episode order.
    for (const AttackEpisodeResult& ep : round) {
      point_goals += ep.outcome == AttackOutcome::kGoal ? 1 : 0;
      ++point_episodes;
      for (int i = 0; i < na; ++i) {
        r.transitions += static_cast<int64_t>(ep.transitions[i].size());
        if (nfq) {
          learners[i]->Add(ep.transitions[i]);
        } else {
          for (const rl::SmdpTransition& t : ep.transitions[i]) {
            rl::OnlineQUpdate(online, t, &nets[i], evaluators[i].get());
          }
        }
      }
    }
    r.episodes_done = end;
    if (nfq && (r.episodes_done % s.nfq_every == 0 || r.episodes_done == s.episodes)) {
      for (int i = 0; i < na; ++i) {
        const int saved = omp_get_max_threads();
        omp_set_num_threads(threads);
        learners[i]->Iterate(s.nfq_iterations, &nets[i]);
        omp_set_num_threads(saved);
      }
    }
    const bool point = r.episodes_done == next_point || r.episodes_done == s.episodes;
    if (point) {
      const PolicyFactory learned = EachAttacker(na, [&nets, tolerance](int i) {
        return std::make_unique<QPolicy>(&nets[static_cast<size_t>(i)], 0.0, tolerance);
      });
      AttackEvalSettings e;
      e.set = 0;
      e.episodes = s.eval_episodes;
      e.threads = threads;
      const AttackEvalResult eval = EvaluateAttack(env, learned, e);
      rl::CurvePoint cp;
      cp.cycle = static_cast<int>(r.curve.size()) + 1;
      cp.updates = r.episodes_done;
      cp.progress = eval.summary;
      cp.train_success =
          point_episodes > 0 ? static_cast<double>(point_goals) / point_episodes : 0.0;
      cp.extra = {static_cast<double>(r.transitions), Epsilon(s, r.episodes_done - 1)};
      cp.seconds = elapsed();
      cp.cycle_seconds = cp.seconds - point_start;
      r.curve.push_back(cp);
      if (s.keep_best && cp.progress.rate > r.best_rate) {
        r.best_rate = cp.progress.rate;
        r.best_episodes = r.episodes_done;
        best_nets.clear();
        for (const rl::QNets& q : nets) {
          for (const rl::Net& n : q.nets()) best_nets.push_back(n);
        }
      }
      point_goals = point_episodes = 0;
      point_start = cp.seconds;
      save_checkpoint();
      if (callbacks.progress) callbacks.progress(cp);
    }
    if (callbacks.stop && callbacks.stop->load() && r.episodes_done < s.episodes) {
      if (!point) save_checkpoint();
      r.stopped = true;
      break;
    }
  }
  r.wall_seconds = elapsed();
  const std::string status = r.stopped ? "interrupted" : "done";
  std::vector<rl::QNets> written = nets;
  if (s.keep_best && !best_nets.empty()) {
    for (int i = 0; i < na; ++i) {
      written[i] = rl::QNets(
          &map, std::vector<rl::Net>(best_nets.begin() + i * nm, best_nets.begin() + (i + 1) * nm));
    }
  }
  rl::SaveNetFile(s.out, MakeNetFile(s, env, map, written, r, status));
  WriteCurves(s, env, r);
  return r;
}

}  // namespace stormer::tactics
