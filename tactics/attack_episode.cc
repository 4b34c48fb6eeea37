// The attack episode loop (attack_episode.h).
#include "tactics/attack_episode.h"

#include <stdexcept>

#include "libsim/step.h"
#include "tactics/attack_observation.h"

namespace stormer::tactics {

AttackEpisodeResult RunAttackEpisode(const AttackEnv& env, AttackSkills* skills,
                                     sim::WorldState world, std::span<AttackPolicy* const> policies,
                                     const EpisodeOptions& options) {
  const sim::Params& params = env.params;
  const AttackSettings& settings = env.settings;
  const MoveContext context = env.move_context();
  const int na = settings.num_attackers;
  if (static_cast<int>(policies.size()) != na) {
    throw std::invalid_argument("attack episode: " + std::to_string(policies.size()) +
                                " policies for " + std::to_string(na) + " attackers");
  }
  const bool record = options.record;
  const EpisodeHooks* hooks = options.hooks;
  AttackEpisodeResult result;
  result.transitions.resize(static_cast<size_t>(na));
  result.decision_worlds.resize(static_cast<size_t>(na));
  if (hooks && hooks->on_cycle) hooks->on_cycle(world);
  if (options.engine) options.engine->Begin(world);
  RunningMove running[kMaxAttackers];
  struct Pending {
    bool active = false;
    Eigen::VectorXd obs;
    int move = 0;
    int start_cycle = 0;
  };
  Pending pending[kMaxAttackers];
  int previous[kMaxAttackers];
  for (int& p : previous) p = -1;
  int last_holder = BallHolder(params, world);
  sim::Command commands[sim::WorldState::kMaxPlayers];
  const int start_cycle = world.cycle;
  for (;;) {
    for (int i = 0; i < na; ++i) {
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
      const int move = policies[i]->Choose(decision, options.explore);
      if (move < 0 || move >= env.moves.size() || MoveSet::IsBallMove(move) != obs.has_ball) {
        throw std::logic_error("attack policy chose an illegal move " + env.moves.Name(move));
      }
      const int field_move = obs.mirrored ? env.moves.Mirror(move) : move;
      running[i] = StartMove(context, world, i, field_move);
      if (hooks && hooks->on_decision) hooks->on_decision(world, i, field_move);
      if (record) {
        pending[i] = {true, obs.v, move, world.cycle};
        result.decision_worlds[i].push_back(world);
      }
      previous[i] = move;
      ++result.decisions;
      if (env.moves.Kind(move) == MoveKind::kPass) ++result.passes;
    }
    for (int i = 0; i < na; ++i) commands[i] = MoveCommand(context, world, i, running[i], skills);
    for (int d = na; d < world.num_players; ++d) {
      commands[d] = DefenderCommand(params, settings, world, d, env.defenders);
    }
    const std::span<const sim::Command> step_commands(commands, world.num_players);
    const sim::StepEvents events = options.engine ? options.engine->Step(&world, step_commands)
                                                  : sim::Step(params, &world, step_commands);
    result.random_separations += events.random_separations;
    if (hooks && hooks->on_cycle) hooks->on_cycle(world);
    const AttackOutcome outcome = ClassifyCycle(params, settings, world, events);
    if (outcome != AttackOutcome::kRunning) {
      result.outcome = outcome;
      result.cycles = world.cycle - start_cycle;
      const bool goal = outcome == AttackOutcome::kGoal;
      result.cost = settings.step_cost * result.cycles + (goal ? 0.0 : 1.0);
      if (record) {
        for (int i = 0; i < na; ++i) {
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
      for (int i = 0; i < na; ++i) running[i].move = -1;
      continue;
    }
    for (int i = 0; i < na; ++i) {
      if (MoveEnded(context, world, i, running[i])) running[i].move = -1;
    }
  }
}

}  // namespace stormer::tactics
