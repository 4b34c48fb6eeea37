// Training the attack's independent learners on librl's training run (attack_train.h).
#include "tactics/attack_train.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <limits>
#include <memory>
#include <stdexcept>

#include "libio/files.h"
#include "librl/binary_io.h"
#include "librl/checkpoint.h"
#include "librl/loop_errors.h"
#include "librl/rng.h"
#include "librl/text.h"
#include "librl/training_run.h"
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

// Linear from `start` at the first episode to `end` at the last.
double Schedule(const S& s, int64_t episode, double start, double end) {
  if (s.episodes <= 1) return end;
  const double f = static_cast<double>(episode) / static_cast<double>(s.episodes - 1);
  return start + (end - start) * std::min(1.0, f);
}

double Epsilon(const S& s, int64_t episode) {
  return Schedule(s, episode, s.epsilon_start, s.epsilon_end);
}

// The behaviour of a training episode: the teacher's move with probability `share` (one draw
// from the exploration stream per decision, none without a teacher), else the learner's own.
class TeacherMix : public AttackPolicy {
 public:
  TeacherMix(AttackPolicy* own, std::unique_ptr<AttackPolicy> teacher, double share)
      : own_(own), teacher_(std::move(teacher)), share_(share) {}
  int Choose(const AttackDecision& d, rl::Rng* rng) override {
    if (teacher_ && rng->Uniform() < share_) return teacher_->Choose(d, rng);
    return own_->Choose(d, rng);
  }

 private:
  AttackPolicy* own_;
  std::unique_ptr<AttackPolicy> teacher_;
  double share_;
};

// Refuses a teacher that is not "" or a baseline.
void CheckTeacher(const std::string& teacher) {
  if (teacher.empty() || FindAttackBaseline(teacher) != nullptr) return;
  std::string names;
  for (const AttackBaselineDef& b : AttackBaselines())
    names += (names.empty() ? "" : ", ") + b.name;
  throw rl::SettingError("teacher '" + rl::Clip(teacher) + "': \"\" or one of " + names);
}

// The knob `key` of the run's learner, or null if that learner has none.
const rl::Setting<LearnerKnobs>* KnobOf(const std::string& learner, const std::string& key) {
  for (const AttackLearnerDef& d : AttackLearners()) {
    if (d.name != learner) continue;
    for (const rl::Setting<LearnerKnobs>& k : d.knobs) {
      if (k.key == key) return &k;
    }
  }
  return nullptr;
}

// Every learner's knobs as settings of the run (a key shared by learners once): each applies to
// runs of the learners that have it, and is validated by the run's learner's own setting.
void AddLearnerKnobs(rl::SettingsTable<S>* t) {
  std::vector<std::string> keys;
  for (const AttackLearnerDef& d : AttackLearners()) {
    for (const rl::Setting<LearnerKnobs>& k : d.knobs) {
      if (std::find(keys.begin(), keys.end(), k.key) != keys.end()) continue;
      keys.push_back(k.key);
      rl::Setting<S> e;
      e.key = k.key;
      e.flag = k.flag;
      e.help = k.help + " (default " + k.get(LearnerKnobs{}) + ")";
      e.roles = k.roles;
      const std::string key = k.key;
      const rl::Setting<LearnerKnobs> first = k;
      e.get = [key](const S& s) {
        const rl::Setting<LearnerKnobs>* own = KnobOf(s.learner, key);
        return own ? own->get(s.knobs) : std::string();
      };
      e.set = [key, first](S* s, const std::string& text) {
        const rl::Setting<LearnerKnobs>* own = KnobOf(s->learner, key);
        (own ? *own : first).set(&s->knobs, text);
      };
      e.applies = [key](const S& s) { return KnobOf(s.learner, key) != nullptr; };
      t->push_back(std::move(e));
    }
  }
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
  {
    std::vector<std::string> names;
    for (const AttackLearnerDef& d : AttackLearners()) names.push_back(d.name);
    t.push_back(rl::TextSetting<S>("learner", "--learner", "learner: " + AttackLearnerNames(), kAll,
                                   &S::learner, names));
  }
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
  {
    rl::Setting<S> e = rl::TextSetting<S>(
        "teacher", "--teacher", "baseline whose moves training episodes mix in (\"\": none)", kAll,
        &S::teacher, {}, true);
    auto set = e.set;
    e.set = [set](S* s, const std::string& text) {
      CheckTeacher(text);
      set(s, text);
    };
    t.push_back(std::move(e));
  }
  t.push_back(rl::NumberSetting<S, double>("teacher_start", "--teacher-start",
                                           "teacher's share of the moves at the first episode",
                                           kAll, &S::teacher_start, 0.0, 1.0));
  t.push_back(rl::NumberSetting<S, double>("teacher_end", "--teacher-end",
                                           "teacher's share of the moves at the last episode", kAll,
                                           &S::teacher_end, 0.0, 1.0));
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
  AddLearnerKnobs(&t);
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
  CheckTeacher(s.teacher);
  try {
    FindAttackTask(s.task);
  } catch (const std::invalid_argument&) {
    throw rl::SettingError("task: one of " + AttackTaskNames());
  }
  const AttackLearnerDef* def = nullptr;
  try {
    def = &FindAttackLearner(s.learner);
  } catch (const std::invalid_argument&) {
    throw rl::SettingError("learner: one of " + AttackLearnerNames());
  }
  // Every knob given must be one of this learner's, with a value it takes.
  const rl::Metadata given = s.knobs.values;
  for (const auto& [key, value] : given) {
    const rl::Setting<LearnerKnobs>* own = KnobOf(s.learner, key);
    if (own == nullptr) {
      throw rl::SettingError(key + " is not a setting of learner " + def->name);
    }
    own->set(&s.knobs, value);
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

namespace {

// The attack trainer as librl's training run drives it: one learning cycle per curve point
// (eval_every episodes, the last one shorter), played in rounds of `batch` episodes.
class AttackTrainer {
 public:
  AttackTrainer(const S& s, const AttackEnv& env, const AttackFeatureMap& map,
                const AttackLearnerDef& def, uint64_t settings_hash, int threads)
      : s_(s), env_(env), map_(map), settings_hash_(settings_hash), threads_(threads) {
    const int na = env.num_attackers();
    const std::vector<int> hidden = skills::ParseHidden(s.hidden);
    for (int i = 0; i < na; ++i) {
      rl::Rng init(rl::DeriveSeed(s.seed, static_cast<uint64_t>(i), kInitStream));
      nets_.push_back(rl::QNets::Make(&map, hidden, s.init_range, &init));
      LearnerContext c;
      c.env = &env;
      c.map = &map;
      c.hidden = hidden;
      c.init_range = s.init_range;
      c.seed = s.seed;
      c.agent = i;
      c.threads = threads;
      learners_.push_back(def.make(s.knobs, c));
    }
    tolerance_ = def.tolerance(s.knobs);
    skills_.resize(static_cast<size_t>(threads));
    for (auto& sk : skills_) sk = env.MakeSkills();
  }

  int64_t cycles() const { return cycles_; }
  int64_t episodes_done() const { return episodes_done_; }
  int64_t transitions() const { return transitions_; }
  double tolerance() const { return tolerance_; }
  const std::vector<rl::QNets>& agents() const { return nets_; }

  // Every agent's nets, agent 0's first.
  std::vector<rl::Net> nets() const {
    std::vector<rl::Net> out;
    for (const rl::QNets& q : nets_) {
      for (const rl::Net& n : q.nets()) out.push_back(n);
    }
    return out;
  }

  rl::TrainerCycleReport RunCycle(const std::atomic<bool>* stop) {
    const int na = env_.num_attackers();
    const int64_t cycle_end = std::min((cycles_ + 1) * s_.eval_every, s_.episodes);
    std::vector<AttackEpisodeResult> round;
    while (episodes_done_ < cycle_end) {
      const int64_t end = std::min(episodes_done_ + s_.batch, cycle_end);
      const int n = static_cast<int>(end - episodes_done_);
      round.assign(static_cast<size_t>(n), AttackEpisodeResult{});
      rl::LoopErrors errors;  // an exception may not leave the parallel region
      const int64_t first = episodes_done_;
#pragma omp parallel for num_threads(threads_) schedule(dynamic, 1)
      for (int k = 0; k < n; ++k) {
        try {
          const int64_t e = first + k;
          const double eps = Epsilon(s_, e);
          std::vector<QPolicy> policies;
          std::vector<AttackPolicy*> pointers;
          policies.reserve(static_cast<size_t>(na));
          for (int i = 0; i < na; ++i) policies.emplace_back(&nets_[i], eps, tolerance_);
          std::vector<TeacherMix> mixed;
          mixed.reserve(static_cast<size_t>(na));
          const AttackBaselineDef* teacher =
              s_.teacher.empty() ? nullptr : FindAttackBaseline(s_.teacher);
          const double share = Schedule(s_, e, s_.teacher_start, s_.teacher_end);
          for (QPolicy& p : policies) {
            if (teacher == nullptr) {
              pointers.push_back(&p);
            } else {
              mixed.emplace_back(&p, teacher->make(env_), share);
            }
          }
          for (TeacherMix& m : mixed) pointers.push_back(&m);
          rl::Rng explore(rl::DeriveSeed(s_.seed, static_cast<uint64_t>(e), kExploreStream));
          EpisodeOptions options;
          options.record = true;
          options.explore = &explore;
          round[k] = RunAttackEpisode(env_, skills_[omp_get_thread_num()].get(),
                                      TrainingAttackStart(env_, s_.seed, e), pointers, options);
        } catch (...) {
          errors.Capture(k);
        }
      }
      errors.Rethrow();
      // Learn from the round, in episode order.
      for (const AttackEpisodeResult& ep : round) {
        point_goals_ += ep.outcome == AttackOutcome::kGoal ? 1 : 0;
        ++point_episodes_;
        for (int i = 0; i < na; ++i) {
          transitions_ += static_cast<int64_t>(ep.transitions[i].size());
          learners_[i]->Learn(ep.transitions[i], ep.decision_worlds[i], &nets_[i]);
        }
      }
      episodes_done_ = end;
      for (int i = 0; i < na; ++i) learners_[i]->EndRound(episodes_done_, s_.episodes, &nets_[i]);
      if (episodes_done_ < cycle_end && stop != nullptr && stop->load()) {
        rl::TrainerCycleReport partial;
        partial.partial = true;
        return partial;
      }
    }
    ++cycles_;
    rl::TrainerCycleReport report;
    report.updates = episodes_done_ - (cycles_ - 1) * s_.eval_every;
    report.train_success =
        point_episodes_ > 0 ? static_cast<double>(point_goals_) / point_episodes_ : 0.0;
    point_goals_ = point_episodes_ = 0;
    return report;
  }

  void SaveCheckpointFile(const std::string& path, uint64_t params_hash,
                          rl::Metadata metadata) const {
    rl::TrainerCheckpoint ck;
    ck.trainer = kCheckpointKind;
    ck.settings_hash = settings_hash_;
    ck.params_hash = params_hash;
    ck.nets = nets();
    rl::ByteWriter out;
    out.I64(cycles_);
    out.I64(episodes_done_);
    out.I64(transitions_);
    out.I64(point_goals_);
    out.I64(point_episodes_);
    for (const auto& l : learners_) l->Save(&out);
    ck.state = out.Take();
    ck.metadata = std::move(metadata);
    rl::SaveCheckpoint(path, ck);
  }

  void RestoreCheckpoint(const rl::TrainerCheckpoint& ck) {
    const std::string& file = ck.source;
    if (ck.trainer != kCheckpointKind) {
      throw rl::FileError(file,
                          "not a tactics checkpoint (written by '" + io::Clip(ck.trainer) + "')");
    }
    if (ck.settings_hash != settings_hash_) {
      throw rl::FileError(file, "written under other settings");
    }
    const int na = env_.num_attackers();
    const int nm = map_.NumActions();
    if (ck.nets.size() != static_cast<size_t>(nm * na)) {
      throw rl::FileError(file, "holds the wrong number of nets");
    }
    for (int i = 0; i < na; ++i) {
      std::vector<rl::Net> agent(ck.nets.begin() + i * nm, ck.nets.begin() + (i + 1) * nm);
      try {
        nets_[i] = rl::QNets(&map_, std::move(agent));
      } catch (const std::invalid_argument& e) {
        throw rl::FileError(file, e.what());
      }
    }
    rl::ByteReader in(ck.state, file);
    cycles_ = in.I64();
    episodes_done_ = in.I64();
    transitions_ = in.I64();
    point_goals_ = in.I64();
    point_episodes_ = in.I64();
    const int64_t cycles_total = (s_.episodes + s_.eval_every - 1) / s_.eval_every;
    if (episodes_done_ < 0 || episodes_done_ > s_.episodes || cycles_ < 0 ||
        cycles_ > cycles_total || episodes_done_ < std::min(cycles_ * s_.eval_every, s_.episodes) ||
        episodes_done_ > std::min((cycles_ + 1) * s_.eval_every, s_.episodes) || transitions_ < 0 ||
        point_goals_ < 0 || point_episodes_ < point_goals_ || point_episodes_ > s_.eval_every) {
      in.Fail("a count out of range");
    }
    for (auto& l : learners_) l->Load(&in);
    in.ExpectEnd();
  }

 private:
  S s_;
  const AttackEnv& env_;
  const AttackFeatureMap& map_;
  uint64_t settings_hash_;
  int threads_;
  std::vector<rl::QNets> nets_;
  std::vector<std::unique_ptr<AttackLearner>> learners_;
  double tolerance_ = 0.0;
  std::vector<std::unique_ptr<AttackSkills>> skills_;
  int64_t cycles_ = 0;
  int64_t episodes_done_ = 0;
  int64_t transitions_ = 0;
  int64_t point_goals_ = 0, point_episodes_ = 0;  // training goals in the unfinished cycle
};

rl::TrainerCycleReport RunTrainerCycle(AttackTrainer* t, const std::atomic<bool>* stop) {
  return t->RunCycle(stop);
}
int64_t TrainerCycles(const AttackTrainer& t) { return t.cycles(); }

// Greedy's scoring rate on the progress set: the curve's reference line.
double GreedyProgressRate(const AttackEnv& env, const S& s) {
  AttackEvalSettings e;
  e.set = 0;
  e.episodes = s.eval_episodes;
  e.threads = s.threads;
  return EvaluateAttack(env,
                        EachAttacker(env.num_attackers(),
                                     [&env](int) { return std::make_unique<GreedyPolicy>(env); }),
                        e)
      .summary.rate;
}

}  // namespace

AttackTrainResult TrainAttack(const AttackTrainSettings& settings,
                              const AttackTrainCallbacks& callbacks) {
  const auto t_start = std::chrono::steady_clock::now();
  const S s = ResolveAttackTrainSettings(settings);
  const rl::SettingsTable<S> table = AttackTrainTable();
  rl::TrainingRunSpec spec;
  spec.cycles = static_cast<int>((s.episodes + s.eval_every - 1) / s.eval_every);
  spec.out = s.out;
  spec.checkpoint = s.checkpoint;
  spec.curve_csv = s.curve_csv;
  spec.curve_svg = s.curve_svg;
  spec.resume = s.resume;
  spec.kind = "attack_training";
  spec.kind_version = "2";
  spec.params_label = s.preset;
  spec.inputs = {{"--preset", sim::PresetPath(s.preset)}};
  // The run's files are claimed (writable, four different files, not the preset, locked against
  // a second run), and a fresh run that would overwrite an earlier run's checkpoint is refused,
  // before any work.
  const io::OutputClaim claim = rl::ClaimTrainingFiles(spec);
  spec.claim = &claim;
  if (!s.resume) rl::RefuseExistingCheckpoint(s.checkpoint);
  const AttackEnv env = MakeAttackEnv(s.task, s.preset, s.nets_dir);
  const AttackFeatureMap map(env.params, env.settings, env.rules);
  const AttackLearnerDef& def = FindAttackLearner(s.learner);
  spec.params_hash = sim::ParamsHash(env.params);
  spec.resume_metadata = rl::SettingsMetadata(table, s, rl::kSettingResume);
  std::string key_text;
  for (const auto& [k, v] : spec.resume_metadata) key_text += k + "=" + v + ";";
  const uint64_t settings_hash = rl::Fnv1a64(key_text);
  spec.check_resume = [&table, &s](const rl::Metadata& metadata, const std::string& file) {
    rl::CheckSettingsMatch(table, s, metadata, file);
  };
  spec.extra_columns = kExtraColumns;
  spec.keep_best = s.keep_best;

  AttackTrainResult r;
  r.settings = s;
  r.greedy_progress_rate = GreedyProgressRate(env, s);
  const int threads = s.threads > 0 ? s.threads : omp_get_max_threads();
  AttackTrainer trainer(s, env, map, def, settings_hash, threads);
  spec.plot.title = s.task + " attack, " + s.learner + " (seed " + std::to_string(s.seed) +
                    "): scoring rate on the progress set";
  spec.plot.x_label = "training episodes";
  spec.plot.references = {{std::max(1e-3, r.greedy_progress_rate), "greedy (ours)"}};
  if (env.task.paper_learned_rate >= 0.0) {
    spec.plot.references.insert(spec.plot.references.begin(),
                                {env.task.paper_learned_rate, "paper RL"});
  }
  if (env.task.paper_greedy_rate >= 0.0) {
    spec.plot.references.push_back({env.task.paper_greedy_rate, "paper greedy"});
  }
  spec.setup_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();

  const auto evaluate = [&](const std::vector<rl::Net>&) {
    const double tolerance = trainer.tolerance();
    const std::vector<rl::QNets>& agents = trainer.agents();
    const PolicyFactory learned = EachAttacker(env.num_attackers(), [&agents, tolerance](int i) {
      return std::make_unique<QPolicy>(&agents[static_cast<size_t>(i)], 0.0, tolerance);
    });
    AttackEvalSettings e;
    e.set = 0;
    e.episodes = s.eval_episodes;
    e.threads = threads;
    rl::ProgressEvaluation out;
    out.summary = EvaluateAttack(env, learned, e).summary;
    out.extra = {static_cast<double>(trainer.transitions()),
                 Epsilon(s, trainer.episodes_done() - 1)};
    return out;
  };
  const auto net_file = [&](const std::vector<rl::Net>& nets,
                            const std::vector<rl::CurvePoint>& curve,
                            const rl::CurvePoint& selected, bool complete) {
    rl::NetFile f;
    f.nets = nets;
    f.feature_names = map.FeatureNames(-1);
    f.params_hash = spec.params_hash;
    f.metadata = rl::SettingsMetadata(table, s, rl::kSettingNetFile);
    f.metadata.emplace_back("kind", "tactic");
    f.metadata.emplace_back("moves", std::to_string(map.NumActions()));
    f.metadata.emplace_back("agents", std::to_string(env.num_attackers()));
    f.metadata.emplace_back("attack_settings", DescribeAttackSettings(env.settings));
    f.metadata.emplace_back("episodes_done", std::to_string(trainer.episodes_done()));
    f.metadata.emplace_back("status", complete ? "done" : "interrupted");
    if (!curve.empty()) {
      f.metadata.emplace_back("progress_rate", rl::ExactText(selected.progress.rate));
      f.metadata.emplace_back("nets_from_episodes", std::to_string(selected.updates));
    }
    return f;
  };
  rl::TrainingCallbacks cb;
  cb.progress = callbacks.progress;
  cb.stop = callbacks.stop;
  const rl::TrainingRunResult run = rl::RunTraining(&trainer, spec, evaluate, net_file, cb);
  r.stopped = run.stopped;
  r.resumed = run.resumed;
  r.episodes_done = trainer.episodes_done();
  r.transitions = trainer.transitions();
  r.wall_seconds = run.wall_seconds;
  r.curve = run.curve;
  if (s.keep_best && run.selected_cycle >= 1) {
    const rl::CurvePoint& best = run.curve[static_cast<size_t>(run.selected_cycle - 1)];
    r.best_episodes = best.updates;
    r.best_rate = best.progress.rate;
  }
  return r;
}

}  // namespace stormer::tactics
