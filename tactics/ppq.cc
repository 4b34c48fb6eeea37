// The PPQ tactic and the training of its success nets (ppq.h).
#include "tactics/ppq.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>

#include "libio/output_claim.h"
#include "librl/fit.h"
#include "librl/optimizer.h"
#include "librl/rng.h"
#include "librl/text.h"
#include "libsim/step.h"
#include "skills/common/skill_nets.h"
#include "tactics/attack_train.h"

namespace stormer::tactics {
namespace {

constexpr uint64_t kSituationStream = 0x99A1;
constexpr uint64_t kExploreStream = 0x99A2;
constexpr uint64_t kInitStream = 0x99A3;
const double kThresholds[] = {0.8, 0.85, 0.9, 0.95, 0.98};

// Greedy, with a random legal move with probability `explore` (situation episodes).
class ExplorePolicy : public AttackPolicy {
 public:
  ExplorePolicy(const AttackEnv& env, double explore)
      : greedy_(env.params, env.settings, env.rules), explore_(explore) {}
  int Choose(const AttackDecision& d, rl::Rng* rng) override {
    if (rng->Uniform() < explore_) {
      return d.obs->has_ball ? kPass + rng->UniformInt(kNumBallMoves) : rng->UniformInt(kPass);
    }
    return greedy_.Choose(d, rng);
  }

 private:
  GreedyPolicy greedy_;
  double explore_;
};

struct Situation {
  sim::WorldState world;
  int holder = 0;
};

// Executes field-frame with-ball move `move` of `holder` alone and labels it (see ppq.h).
bool LabelMove(const AttackEnv& env, AttackSkills* skills, sim::WorldState w, int holder, int move,
               int max_cycles) {
  const sim::Params& p = env.params;
  const int mate = holder == 0 ? 1 : 0;
  RunningMove running = StartMove(p, env.rules, w, holder, move);
  RunningMove mate_move;
  bool ended = false;
  sim::Command commands[sim::WorldState::kMaxPlayers];
  const bool pass = move == kPass;
  const bool shot = move >= kShootLeft && move <= kShootRight;
  for (int t = 0; t < max_cycles; ++t) {
    commands[holder] =
        ended ? sim::Command::None() : MoveCommand(p, env.rules, w, holder, running, skills);
    commands[mate] = mate_move.move == kIntercept
                         ? MoveCommand(p, env.rules, w, mate, mate_move, skills)
                         : sim::Command::None();
    for (int d = kFirstDefender; d < w.num_players; ++d) {
      commands[d] = DefenderCommand(p, env.settings, w, d);
    }
    const sim::StepEvents ev =
        sim::Step(p, &w, std::span<const sim::Command>(commands, w.num_players));
    const AttackOutcome outcome = ClassifyCycle(p, env.settings, w, ev);
    if (outcome == AttackOutcome::kGoal) return true;
    if (outcome != AttackOutcome::kRunning) return false;
    const int now = BallHolder(p, w);
    if (pass && now == mate) return true;
    if (!ended && (MoveEnded(p, env.rules, w, holder, running) || (now >= 0 && now != holder))) {
      ended = true;
      if (pass) {
        mate_move = StartMove(p, env.rules, w, mate, kIntercept);
      } else if (!shot) {
        // A dribble or hold: kept if the ball is still the holder's.
        return now == holder || (now < 0 && (w.ball.pos - w.players[holder].pos).R() <=
                                                env.rules.dribble_lost_distance);
      }
    }
  }
  return false;
}

PpqNets FitNets(const AttackFeatureMap& map, const std::vector<Eigen::MatrixXd>& inputs,
                const std::vector<Eigen::VectorXd>& labels, const PpqTrainSettings& s) {
  PpqNets out;
  for (int m = 0; m < kNumBallMoves; ++m) {
    const int n_in = map.NumInputs(kPass + m);
    rl::Net net({n_in, s.hidden, 1}, {rl::Activation::kTanh, rl::Activation::kLogistic});
    rl::Rng init(rl::DeriveSeed(s.seed, static_cast<uint64_t>(m), kInitStream));
    net.InitUniform(0.5, &init);
    rl::Dataset data;
    data.inputs = inputs[m];
    data.targets = labels[m].transpose();
    rl::Rprop rprop(net.num_params(), rl::RpropSettings{});
    rl::BatchGradient engine;
    rl::FitRprop(data, s.epochs, &net, &rprop, &engine);
    out.nets.push_back(std::move(net));
  }
  return out;
}

}  // namespace

PpqPolicy::PpqPolicy(const AttackEnv& env, const PpqNets* nets, double go_goal_distance)
    : map_(env.params, env.settings, env.rules),
      nets_(nets),
      go_goal_distance_(go_goal_distance),
      num_defenders_(env.settings.num_defenders),
      features_(map_.NumInputs(kPass)) {}

double PpqPolicy::Probability(const Eigen::VectorXd& obs, int move) {
  map_.Features(obs, move, features_);
  return nets_->nets[move - kPass].Value(features_, &ws_);
}

int PpqPolicy::Choose(const AttackDecision& d, rl::Rng*) {
  const Eigen::VectorXd& v = d.obs->v;
  const int tail = ObsTail(num_defenders_);
  const sim::Vec2 self{v[kObsSelf], v[kObsSelf + 1]};
  if (!d.obs->has_ball) {
    const double me = v[tail + 3], mate = v[tail + 4];
    if (me < mate || (me == mate && d.attacker == 0)) return kIntercept;
    if (self.R() > go_goal_distance_) return kGo0 + DirectionTowardsGoal(self);
    return kWait;
  }
  double p[kNumBallMoves];
  for (int m = 0; m < kNumBallMoves; ++m) p[m] = Probability(v, kPass + m);
  auto prob = [&](int move) { return p[move - kPass]; };
  std::vector<int> order;
  int best_shot = kShootLeft;
  for (int m : {kShootMiddle, kShootRight}) {
    if (prob(m) > prob(best_shot)) best_shot = m;
  }
  order.push_back(best_shot);
  const sim::Vec2 ball{v[kObsBall], v[kObsBall + 1]};
  const sim::Vec2 mate{v[kObsMate], v[kObsMate + 1]};
  if (mate.R() < ball.R()) order.push_back(kPass);
  const int towards = kDribble0 + DirectionTowardsGoal(self);
  order.push_back(towards);
  std::vector<int> others;
  for (int k = 0; k < kNumDirections; ++k) {
    if (kDribble0 + k != towards) others.push_back(kDribble0 + k);
  }
  std::stable_sort(others.begin(), others.end(), [&](int a, int b) { return prob(a) > prob(b); });
  order.insert(order.end(), others.begin(), others.end());
  order.push_back(kHold);
  for (int m : order) {
    if (prob(m) >= nets_->threshold) return m;
  }
  int best = kPass;
  for (int m = kPass + 1; m < kNumMoves; ++m) {
    if (prob(m) > prob(best)) best = m;
  }
  return best;
}

PpqTrainResult TrainPpq(const PpqTrainSettings& in,
                        const std::function<void(const std::string&)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  PpqTrainResult r;
  PpqTrainSettings& s = r.settings;
  s = in;
  if (s.situations < 10 || s.situations > 10000000) {
    throw std::invalid_argument("situations must be in 10..10000000");
  }
  if (!(s.explore >= 0.0 && s.explore <= 1.0)) throw std::invalid_argument("explore in [0, 1]");
  if (s.out.empty()) {
    s.out = "ppq-" + s.task + "-" + skills::PresetLabel(s.preset) + "-seed" +
            std::to_string(s.seed) + ".net";
  }
  // The net file is claimed before any work: writable, not the preset, not another run's.
  const io::OutputClaim claim =
      io::OutputClaim::Claim({{"--out", s.out}}, {{"--preset", sim::PresetPath(s.preset)}});
  const AttackEnv env = MakeAttackEnv(s.task, s.preset, s.nets_dir);
  const AttackFeatureMap map(env.params, env.settings, env.rules);
  const int threads = s.threads > 0 ? s.threads : omp_get_max_threads();

  // 1. Situations: with-ball decision points of exploring episodes on training seeds.
  std::vector<Situation> situations;
  {
    std::unique_ptr<AttackSkills> skills = env.LoadSkills();
    ExplorePolicy p0(env, s.explore), p1(env, s.explore);
    const uint64_t seed = rl::DeriveSeed(s.seed, 0, kSituationStream);
    for (int64_t e = 0; static_cast<int>(situations.size()) < s.situations; ++e) {
      rl::Rng explore(rl::DeriveSeed(s.seed, static_cast<uint64_t>(e), kExploreStream));
      EpisodeHooks hooks;
      hooks.on_decision = [&](const sim::WorldState& w, int attacker, int move) {
        if (IsBallMove(move) && static_cast<int>(situations.size()) < s.situations) {
          situations.push_back({w, attacker});
        }
      };
      RunAttackEpisode(env.params, env.settings, env.rules, skills.get(),
                       TrainingAttackStart(env, seed, e), {&p0, &p1}, false, &explore, &hooks);
    }
  }
  if (progress) progress(std::to_string(situations.size()) + " situations collected");

  // 2. Labels, in parallel over situations (moves in the observation frame).
  const int n = static_cast<int>(situations.size());
  std::vector<Eigen::MatrixXd> inputs(kNumBallMoves, Eigen::MatrixXd(map.NumInputs(kPass), n));
  std::vector<Eigen::VectorXd> labels(kNumBallMoves, Eigen::VectorXd(n));
  std::exception_ptr error;
#pragma omp parallel num_threads(threads)
  {
    std::unique_ptr<AttackSkills> skills;
    try {
      skills = env.LoadSkills();
    } catch (...) {
#pragma omp critical(stormer_ppq_error)
      if (!error) error = std::current_exception();
    }
    Eigen::VectorXd f(map.NumInputs(kPass));
#pragma omp for schedule(dynamic, 8)
    for (int i = 0; i < n; ++i) {
      if (!skills) continue;
      const Situation& sit = situations[i];
      const AttackObservation obs = Observe(env.params, env.settings, sit.world, sit.holder);
      for (int m = 0; m < kNumBallMoves; ++m) {
        const int move = kPass + m;
        const int field = obs.mirrored ? MirrorMove(move) : move;
        map.Features(obs.v, move, f);
        inputs[m].col(i) = f;
        labels[m][i] =
            LabelMove(env, skills.get(), sit.world, sit.holder, field, s.label_max_cycles) ? 1.0
                                                                                           : 0.0;
      }
    }
  }
  if (error) std::rethrow_exception(error);
  for (int m = 0; m < kNumBallMoves; ++m) r.positive_rate.push_back(labels[m].mean());
  if (progress) progress("labelled " + std::to_string(n) + " situations x 13 moves");

  // 3. Fit, 4. sweep the threshold on the progress set.
  r.nets = FitNets(map, inputs, labels, s);
  double best_rate = -1.0;
  double best_threshold = kThresholds[0];
  for (double threshold : kThresholds) {
    PpqNets nets = r.nets;
    nets.threshold = threshold;
    const PolicyFactory factory = [&env, &nets]() {
      AttackPolicies p;
      for (auto& q : p) q = std::make_unique<PpqPolicy>(env, &nets);
      return p;
    };
    AttackEvalSettings e;
    e.set = 0;
    e.episodes = s.eval_episodes;
    e.threads = threads;
    const rl::SuccessSummary summary = EvaluateAttack(env, factory, e).summary;
    r.sweep.emplace_back(threshold, summary);
    if (progress) {
      progress("threshold " + rl::ExactText(threshold) + ": progress-set scoring " +
               rl::ExactText(summary.rate));
    }
    if (summary.rate > best_rate) {
      best_rate = summary.rate;
      best_threshold = threshold;
    }
  }
  r.nets.threshold = best_threshold;

  rl::NetFile file;
  file.nets = r.nets.nets;
  file.feature_names = map.FeatureNames(-1);
  file.params_hash = sim::ParamsHash(env.params);
  file.metadata = {{"kind", "ppq"},
                   {"task", s.task},
                   {"preset", s.preset},
                   {"seed", std::to_string(s.seed)},
                   {"situations", std::to_string(n)},
                   {"explore", rl::ExactText(s.explore)},
                   {"epochs", std::to_string(s.epochs)},
                   {"hidden", std::to_string(s.hidden)},
                   {"threshold", rl::ExactText(best_threshold)},
                   {"progress_rate", rl::ExactText(best_rate)},
                   {"attack_settings", DescribeAttackSettings(env.settings)}};
  rl::SaveNetFile(s.out, file);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

PpqNets LoadPpqNets(const std::string& path, const AttackEnv& env) {
  const rl::NetFile f = rl::LoadNetFile(path);
  auto fail = [&](const std::string& what) { throw rl::FileError(path, what); };
  if (f.Metadata("kind") != "ppq")
    fail("not a PPQ net file (kind '" + rl::Clip(f.Metadata("kind")) + "')");
  const std::string task = AttackTaskName(env.settings);
  if (f.Metadata("task") != task) fail("nets of task '" + rl::Clip(f.Metadata("task")) + "'");
  if (f.params_hash != sim::ParamsHash(env.params)) fail("trained under other physics");
  if (f.Metadata("attack_settings") != DescribeAttackSettings(env.settings)) {
    fail("trained on another attack task");
  }
  const AttackFeatureMap map(env.params, env.settings, env.rules);
  if (static_cast<int>(f.nets.size()) != kNumBallMoves) fail("expected 13 nets");
  for (const rl::Net& net : f.nets) {
    if (net.num_inputs() != map.NumInputs(kPass) || net.num_outputs() != 1) {
      fail("a net does not fit the task's features");
    }
  }
  PpqNets out;
  out.nets = f.nets;
  try {
    out.threshold = rl::ParseSettingNumber<double>(f.Metadata("threshold"), 0.0, 1.0);
  } catch (const std::exception& e) {
    fail(std::string("threshold: ") + e.what());
  }
  return out;
}

}  // namespace stormer::tactics
