// The rollout learner (attack_learner.h): fitted policy improvement over a base policy by
// Monte-Carlo rollouts (approximate policy iteration; Bertsekas & Tsitsiklis' rollout algorithm
// with the rollouts' values fitted by nets, as in Lagoudakis & Parr's rollout classification).
//
// The states are the run's own: the decisions its agent made in the training episodes (every
// ball_every-th with the ball, every off_ball_every-th without). After each round, from each new
// state every legal move is played `rollouts` times in the true simulator, the move first and
// then every attacker playing `base` (a baseline, rules by default, or with `rollout_nets` the
// greedy policy of a tactic net file, e.g. an earlier rollout run's: the next iteration of policy
// improvement) to the episode's end; the move's sample is the mean cost of its rollouts
// (step_cost x cycles, + 1 unless a goal; clipped to [0, 1]). Rollout k of every move of a state
// draws the same noise stream, seeded from (run seed, agent, state index, k): common random
// numbers, so that the moves' samples differ by the moves more than by the noise.
//
// With `advantage` (the default) the fitted target is the move's advantage, 0.5 + (its sample -
// the mean of the state's samples over its legal moves) / 2: the state's own value, which varies
// far more from state to state than the moves differ, cancels, and each net learns only how its
// move compares (the greedy choice is the same argmin). Each target is kept as a terminal
// transition (observation, move, target); every fit_every episodes (and at the run's end) each
// move's net is fitted by `epochs` Rprop epochs to all targets so far (librl's NFQ fit, warm
// started). The greedy policy over the nets is then one step of policy improvement over `base`,
// on the states the improved policy itself visits (the trainer plays its episodes with the nets
// being fitted; with a teacher, at first with the base's moves).
//
// States are taken in episode order and rolled out within their round, so the run is identical
// for any thread count and across a resume (a checkpoint holds the targets and the counters).
#include <omp.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <vector>

#include "librl/loop_errors.h"
#include "librl/rng.h"
#include "tactics/attack_learner.h"
#include "tactics/rollout.h"

namespace stormer::tactics {
namespace {

constexpr uint64_t kRolloutStream = 0x3A11;
constexpr uint64_t kFitStream = 0x3A12;
constexpr const char* kStateTag = "rollout-learner-1";

struct RolloutKnobs {
  std::string base = "rules";  // the policy after the move
  std::string nets;            // or: the greedy policy of this tactic net file
  int rollouts = 2;            // rollouts per state and move
  int ball_every = 1;          // keep every n-th with-ball decision
  int off_ball_every = 4;      // keep every n-th decision without the ball
  int fit_every = 500;         // episodes between fits
  int epochs = 300;            // Rprop epochs per fit
  bool advantage = true;       // fit each move's cost less the state's mean over its moves
};

rl::SettingsTable<RolloutKnobs> RolloutTable() {
  using K = RolloutKnobs;
  rl::SettingsTable<K> t;
  std::vector<std::string> bases;
  for (const AttackBaselineDef& b : AttackBaselines()) bases.push_back(b.name);
  t.push_back(rl::TextSetting<K>("rollout_base", "--rollout-base",
                                 "rollout: the baseline every attacker plays after the move",
                                 rl::kSettingAll, &K::base, bases));
  t.push_back(rl::TextSetting<K>(
      "rollout_nets", "--rollout-nets",
      "rollout: a tactic net file of the task whose greedy policy every attacker plays after the "
      "move, instead of rollout_base (the next iteration of policy improvement)",
      rl::kSettingAll, &K::nets));
  t.push_back(rl::NumberSetting<K, int>("rollouts", "--rollouts",
                                        "rollout: rollouts per state and move", rl::kSettingAll,
                                        &K::rollouts, 1, 1000));
  t.push_back(rl::NumberSetting<K, int>("ball_every", "--ball-every",
                                        "rollout: keep every n-th decision with the ball",
                                        rl::kSettingAll, &K::ball_every, 1, 1000000));
  t.push_back(rl::NumberSetting<K, int>("off_ball_every", "--off-ball-every",
                                        "rollout: keep every n-th decision without the ball",
                                        rl::kSettingAll, &K::off_ball_every, 1, 1000000));
  t.push_back(rl::NumberSetting<K, int>("fit_every", "--fit-every",
                                        "rollout: episodes between fits", rl::kSettingAll,
                                        &K::fit_every, 1, 10000000));
  t.push_back(rl::NumberSetting<K, int>("fit_epochs", "--fit-epochs",
                                        "rollout: Rprop epochs per fit", rl::kSettingAll,
                                        &K::epochs, 1, 100000));
  t.push_back(rl::SwitchSetting<K>(
      "advantage", "--advantage",
      "rollout: fit 0.5 + (cost - the state's mean over its moves) / 2 (1) or the cost (0)",
      rl::kSettingAll, &K::advantage));
  t.back().is_switch = false;  // takes a value: 0 or 1
  return t;
}

class RolloutLearner : public AttackLearner {
 public:
  RolloutLearner(const RolloutKnobs& knobs, const LearnerContext& c)
      : knobs_(knobs),
        env_(c.env),
        agent_(c.agent),
        base_(FindAttackBaseline(knobs.base)),
        threads_(std::max(1, c.threads)),
        seed_(rl::DeriveSeed(c.seed, static_cast<uint64_t>(c.agent), kRolloutStream)),
        fit_(c.map, Settings(knobs, c),
             rl::DeriveSeed(c.seed, static_cast<uint64_t>(c.agent), kFitStream)) {
    if (env_ == nullptr) throw std::invalid_argument("rollout learner: no environment");
    if (base_ == nullptr) throw std::invalid_argument("rollout learner: no baseline " + knobs.base);
    if (!knobs.nets.empty()) {
      base_nets_ = std::make_shared<LearnedNets>(LoadLearnedNets(knobs.nets, *env_, c.map));
    }
    skills_.resize(static_cast<size_t>(threads_));
    for (auto& s : skills_) s = env_->MakeSkills();
  }

  void Learn(const std::vector<rl::SmdpTransition>& transitions,
             std::span<const sim::WorldState> worlds, rl::QNets*) override {
    if (worlds.size() != transitions.size()) {
      throw std::logic_error("rollout learner: one world per transition expected");
    }
    for (size_t k = 0; k < transitions.size(); ++k) {
      const bool ball = MoveSet::IsBallMove(transitions[k].action);
      int64_t& seen = ball ? ball_seen_ : off_ball_seen_;
      if (seen++ % (ball ? knobs_.ball_every : knobs_.off_ball_every) != 0) continue;
      pending_.push_back({worlds[k], transitions[k].obs, ball});
    }
  }

  void EndRound(int64_t episodes_done, int64_t episodes, rl::QNets* nets) override {
    RollOutPending();
    if (episodes_done % knobs_.fit_every != 0 && episodes_done != episodes) return;
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads_);
    fit_.Iterate(1, nets);
    omp_set_num_threads(saved);
  }

  void Save(rl::ByteWriter* out) const override {
    out->String(kStateTag);
    out->I64(ball_seen_);
    out->I64(off_ball_seen_);
    out->I64(states_);
    fit_.Save(out);
  }

  void Load(rl::ByteReader* in) override {
    if (in->String() != kStateTag) in->Fail("expected a rollout learner state");
    const int64_t ball = in->I64(), off_ball = in->I64(), states = in->I64();
    if (ball < 0 || off_ball < 0 || states < 0 || states > ball + off_ball) {
      in->Fail("a rollout learner count out of range");
    }
    fit_.Load(in);
    ball_seen_ = ball;
    off_ball_seen_ = off_ball;
    states_ = states;
  }

 private:
  struct State {
    sim::WorldState world;
    Eigen::VectorXd obs;
    bool ball = false;
  };

  static rl::NfqSettings Settings(const RolloutKnobs& k, const LearnerContext& c) {
    rl::NfqSettings s;
    s.epochs = k.epochs;
    s.hidden = c.hidden;
    s.init_range = c.init_range;
    s.reinit = false;
    return s;
  }

  // Fresh base policies, one per attacker.
  AttackPolicies Base() const {
    AttackPolicies p;
    for (int a = 0; a < env_->num_attackers(); ++a) {
      p.push_back(base_nets_ ? base_nets_->Policy(a) : base_->make(*env_));
    }
    return p;
  }

  // Every legal move of every pending state, rolled out in parallel; the samples are added in
  // state and move order.
  void RollOutPending() {
    if (pending_.empty()) return;
    const int nm = env_->moves.size();
    const int n = static_cast<int>(pending_.size());
    std::vector<double> cost(static_cast<size_t>(n) * static_cast<size_t>(nm), 0.0);
    rl::LoopErrors errors;
#pragma omp parallel for num_threads(threads_) schedule(dynamic, 1)
    for (int job = 0; job < n * nm; ++job) {
      try {
        const int i = job / nm, m = job % nm;
        const State& st = pending_[static_cast<size_t>(i)];
        if (MoveSet::IsBallMove(m) != st.ball) continue;
        const uint64_t key = rl::DeriveSeed(seed_, static_cast<uint64_t>(states_ + i));
        double sum = 0.0;
        for (int k = 0; k < knobs_.rollouts; ++k) {
          const AttackEpisodeResult r =
              Rollout(*env_, skills_[static_cast<size_t>(omp_get_thread_num())].get(), st.world,
                      agent_, m, Base(), rl::DeriveSeed(key, static_cast<uint64_t>(k)));
          sum += std::min(1.0, r.cost);
        }
        cost[static_cast<size_t>(job)] = sum / knobs_.rollouts;
      } catch (...) {
        errors.Capture(job);
      }
    }
    errors.Rethrow();
    std::vector<rl::SmdpTransition> samples;
    for (int i = 0; i < n; ++i) {
      const State& st = pending_[static_cast<size_t>(i)];
      const double* c = cost.data() + static_cast<size_t>(i) * static_cast<size_t>(nm);
      double mean = 0.0;
      int legal = 0;
      for (int m = 0; m < nm; ++m) {
        if (MoveSet::IsBallMove(m) != st.ball) continue;
        mean += c[m];
        ++legal;
      }
      mean /= legal;
      for (int m = 0; m < nm; ++m) {
        if (MoveSet::IsBallMove(m) != st.ball) continue;
        rl::SmdpTransition t;
        t.obs = st.obs;
        t.action = m;
        t.cost = knobs_.advantage ? 0.5 + 0.5 * (c[m] - mean) : c[m];
        t.outcome = rl::SmdpOutcome::kGoal;  // terminal: the target is the cost itself
        samples.push_back(std::move(t));
      }
    }
    fit_.Add(samples);
    states_ += n;
    pending_.clear();
  }

  RolloutKnobs knobs_;
  const AttackEnv* env_;
  int agent_;
  const AttackBaselineDef* base_;
  std::shared_ptr<const LearnedNets> base_nets_;  // when rollout_nets is given
  int threads_;
  uint64_t seed_;
  rl::NfqLearner fit_;
  std::vector<std::unique_ptr<AttackSkills>> skills_;
  std::vector<State> pending_;                 // kept this round, not yet rolled out
  int64_t ball_seen_ = 0, off_ball_seen_ = 0;  // decisions seen of each kind
  int64_t states_ = 0;                         // states rolled out so far
};

}  // namespace

AttackLearnerDef RolloutLearnerDef() {
  AttackLearnerDef d;
  d.name = "rollout";
  d.summary =
      "fitted rollouts: each move's net fitted to the cost of rollouts (the move, then "
      "rollout_base) from the run's own decisions";
  const rl::SettingsTable<RolloutKnobs> typed = RolloutTable();
  d.knobs = KnobTable(typed, RolloutKnobs{});
  d.tolerance = [](const LearnerKnobs&) { return 0.0; };
  d.make = [typed](const LearnerKnobs& knobs, const LearnerContext& c) {
    return std::make_unique<RolloutLearner>(ParseKnobs(typed, RolloutKnobs{}, knobs), c);
  };
  return d;
}

}  // namespace stormer::tactics
