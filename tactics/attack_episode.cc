// The attack episode loop (attack_episode.h).
#include "tactics/attack_episode.h"

#include <span>
#include <stdexcept>

#include "libsim/step.h"
#include "tactics/attack_observation.h"

namespace stormer::tactics {

AttackEpisodeResult RunAttackEpisode(const sim::Params& params, const AttackSettings& settings,
                                     const MoveRules& rules, AttackSkills* skills,
                                     sim::WorldState world,
                                     const std::array<AttackPolicy*, kNumAttackers>& policies,
                                     bool record, rl::Rng* explore, const EpisodeHooks* hooks) {
  AttackEpisodeResult result;
  if (hooks && hooks->on_cycle) hooks->on_cycle(world);
  std::array<RunningMove, kNumAttackers> running;
  struct Pending {
    bool active = false;
    Eigen::VectorXd obs;
    int move = 0;
    int start_cycle = 0;
  };
  std::array<Pending, kNumAttackers> pending;
  std::array<int, kNumAttackers> previous = {-1, -1};
  int last_holder = BallHolder(params, world);
  sim::Command commands[sim::WorldState::kMaxPlayers];
  const int start_cycle = world.cycle;
  for (;;) {
    for (int i = 0; i < kNumAttackers; ++i) {
      if (running[i].move >= 0) continue;
      const AttackObservation obs = Observe(params, settings, world, i);
      if (record && pending[i].active) {
        rl::SmdpTransition t;
        t.obs = std::move(pending[i].obs);
        t.action = pending[i].move;
        t.cost = settings.step_cost * (world.cycle - pending[i].start_cycle);
        t.outcome = rl::SmdpOutcome::kContinue;
        t.next_obs = obs.v;
        result.transitions[i].push_back(std::move(t));
      }
      const AttackDecision decision{&world, i, &obs, previous[i]};
      const int move = policies[i]->Choose(decision, explore);
      if (move < 0 || move >= kNumMoves || IsBallMove(move) != obs.has_ball) {
        throw std::logic_error("attack policy chose an illegal move " + MoveName(move));
      }
      const int field_move = obs.mirrored ? MirrorMove(move) : move;
      running[i] = StartMove(params, rules, world, i, field_move);
      if (hooks && hooks->on_decision) hooks->on_decision(world, i, field_move);
      if (record) pending[i] = {true, obs.v, move, world.cycle};
      previous[i] = move;
      ++result.decisions;
      if (move == kPass) ++result.passes;
    }
    for (int i = 0; i < kNumAttackers; ++i) {
      commands[i] = MoveCommand(params, rules, world, i, running[i], skills);
    }
    for (int d = kFirstDefender; d < world.num_players; ++d) {
      commands[d] = DefenderCommand(params, settings, world, d);
    }
    const sim::StepEvents events =
        sim::Step(params, &world, std::span<const sim::Command>(commands, world.num_players));
    if (hooks && hooks->on_cycle) hooks->on_cycle(world);
    const AttackOutcome outcome = ClassifyCycle(params, settings, world, events);
    if (outcome != AttackOutcome::kRunning) {
      result.outcome = outcome;
      result.cycles = world.cycle - start_cycle;
      const bool goal = outcome == AttackOutcome::kGoal;
      result.cost = settings.step_cost * result.cycles + (goal ? 0.0 : 1.0);
      if (record) {
        for (int i = 0; i < kNumAttackers; ++i) {
          if (!pending[i].active) continue;
          rl::SmdpTransition t;
          t.obs = std::move(pending[i].obs);
          t.action = pending[i].move;
          t.cost = settings.step_cost * (world.cycle - pending[i].start_cycle);
          t.outcome = goal ? rl::SmdpOutcome::kGoal : rl::SmdpOutcome::kFailure;
          result.transitions[i].push_back(std::move(t));
        }
      }
      return result;
    }
    const int holder = BallHolder(params, world);
    if (holder >= 0 && holder != last_holder) {
      last_holder = holder;
      for (RunningMove& r : running) r.move = -1;
      continue;
    }
    for (int i = 0; i < kNumAttackers; ++i) {
      if (MoveEnded(params, rules, world, i, running[i])) running[i].move = -1;
    }
  }
}

}  // namespace stormer::tactics
