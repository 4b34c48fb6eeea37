// Training the PPQ success nets (ppq_train.h).
#include "tactics/ppq_train.h"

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
#include "tactics/attack_eval.h"

namespace stormer::tactics {
namespace {

constexpr uint64_t kSituationStream = 0x99A1;
constexpr uint64_t kExploreStream = 0x99A2;
constexpr uint64_t kInitStream = 0x99A3;
const double kThresholds[] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95, 0.98};

// Greedy, with a random legal move with probability `explore` (situation episodes).
class ExplorePolicy : public AttackPolicy {
 public:
  ExplorePolicy(const AttackEnv& env, double explore)
      : greedy_(env), num_ball_moves_(env.moves.num_ball_moves()), explore_(explore) {}
  int Choose(const AttackDecision& d, rl::Rng* rng) override {
    if (rng->Uniform() < explore_) {
      return d.obs->has_ball ? kPass + rng->UniformInt(num_ball_moves_) : rng->UniformInt(kPass);
    }
    return greedy_.Choose(d, rng);
  }

 private:
  GreedyPolicy greedy_;
  int num_ball_moves_;
  double explore_;
};

struct Situation {
  sim::WorldState world;
  int holder = 0;
};

// Executes field-frame with-ball move `move` of `holder` alone and labels it (see ppq_policy.h).
bool LabelMove(const AttackEnv& env, AttackSkills* skills, sim::WorldState w, int holder, int move,
               int max_cycles) {
  const sim::Params& p = env.params;
  const MoveContext context = env.move_context();
  const int na = env.num_attackers();
  const MoveSpec spec = env.moves[move];
  const bool pass = spec.kind == MoveKind::kPass;
  const bool shot = spec.kind == MoveKind::kShoot;
  // A pass's receiver: the teammate it aims at (the others only wait).
  int mates[kMaxAttackers];
  SortedTeammates(w, na, holder, mates);
  const int mate = pass ? mates[spec.index] : -1;
  RunningMove running = StartMove(context, w, holder, move);
  RunningMove mate_move;
  bool ended = false;
  sim::Command commands[sim::WorldState::kMaxPlayers];
  for (int t = 0; t < max_cycles; ++t) {
    for (int i = 0; i < na; ++i) commands[i] = sim::Command::None();
    if (!ended) commands[holder] = MoveCommand(context, w, holder, running, skills);
    if (mate >= 0 && mate_move.move == kIntercept) {
      commands[mate] = MoveCommand(context, w, mate, mate_move, skills);
    }
    for (int d = na; d < w.num_players; ++d) {
      commands[d] = DefenderCommand(p, env.settings, w, d, env.defenders);
    }
    const sim::StepEvents ev =
        sim::Step(p, &w, std::span<const sim::Command>(commands, w.num_players));
    const AttackOutcome outcome = ClassifyCycle(p, env.settings, w, ev);
    if (outcome == AttackOutcome::kGoal) return true;
    if (outcome != AttackOutcome::kRunning) return false;
    const int now = BallHolder(p, w);
    if (pass && now == mate) return true;
    if (!ended && (MoveEnded(context, w, holder, running) || (now >= 0 && now != holder))) {
      ended = true;
      if (pass) {
        mate_move = StartMove(context, w, mate, kIntercept);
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
  for (int m = 0; m < map.moves().num_ball_moves(); ++m) {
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
  const int num_ball_moves = env.moves.num_ball_moves();
  const int threads = s.threads > 0 ? s.threads : omp_get_max_threads();

  // 1. Situations: with-ball decision points of exploring episodes on training seeds.
  std::vector<Situation> situations;
  {
    std::unique_ptr<AttackSkills> skills = env.MakeSkills();
    std::vector<ExplorePolicy> policies(static_cast<size_t>(env.num_attackers()),
                                        ExplorePolicy(env, s.explore));
    std::vector<AttackPolicy*> pointers;
    for (ExplorePolicy& p : policies) pointers.push_back(&p);
    const uint64_t seed = rl::DeriveSeed(s.seed, 0, kSituationStream);
    for (int64_t e = 0; static_cast<int>(situations.size()) < s.situations; ++e) {
      rl::Rng explore(rl::DeriveSeed(s.seed, static_cast<uint64_t>(e), kExploreStream));
      EpisodeHooks hooks;
      hooks.on_decision = [&](const sim::WorldState& w, int attacker, int move) {
        if (MoveSet::IsBallMove(move) && static_cast<int>(situations.size()) < s.situations) {
          situations.push_back({w, attacker});
        }
      };
      EpisodeOptions options;
      options.explore = &explore;
      options.hooks = &hooks;
      RunAttackEpisode(env, skills.get(), TrainingAttackStart(env, seed, e), pointers, options);
    }
  }
  if (progress) progress(std::to_string(situations.size()) + " situations collected");

  // 2. Labels, in parallel over situations (moves in the observation frame).
  const int n = static_cast<int>(situations.size());
  std::vector<Eigen::MatrixXd> inputs(num_ball_moves, Eigen::MatrixXd(map.NumInputs(kPass), n));
  std::vector<Eigen::VectorXd> labels(num_ball_moves, Eigen::VectorXd(n));
  std::exception_ptr error;
#pragma omp parallel num_threads(threads)
  {
    std::unique_ptr<AttackSkills> skills;
    try {
      skills = env.MakeSkills();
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
      for (int m = 0; m < num_ball_moves; ++m) {
        const int move = kPass + m;
        const int field = obs.mirrored ? env.moves.Mirror(move) : move;
        map.Features(obs.v, move, f);
        inputs[m].col(i) = f;
        labels[m][i] =
            LabelMove(env, skills.get(), sit.world, sit.holder, field, s.label_max_cycles) ? 1.0
                                                                                           : 0.0;
      }
    }
  }
  if (error) std::rethrow_exception(error);
  for (int m = 0; m < num_ball_moves; ++m) r.positive_rate.push_back(labels[m].mean());
  if (progress) {
    progress("labelled " + std::to_string(n) + " situations x " + std::to_string(num_ball_moves) +
             " moves");
  }

  // 3. Fit, 4. sweep the threshold on the progress set.
  r.nets = FitNets(map, inputs, labels, s);
  double best_rate = -1.0;
  double best_threshold = kThresholds[0];
  for (double threshold : kThresholds) {
    PpqNets nets = r.nets;
    nets.threshold = threshold;
    const PolicyFactory factory = EachAttacker(env.num_attackers(), [&env, &nets](int) {
      return std::make_unique<PpqPolicy>(env, &nets);
    });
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

}  // namespace stormer::tactics
