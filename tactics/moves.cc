// The tactical moves and their execution by the skills (moves.h): one table row per kind of move
// (name, how many, mirror, start, command, end rule, skill).
#include "tactics/moves.h"

#include <cmath>
#include <stdexcept>

#include "skills/common/skill_nets.h"

namespace stormer::tactics {
namespace {

using Context = MoveContext;

// Direction k mirrored at the x axis.
int MirrorDirection(int k) { return (kNumDirections - k) % kNumDirections; }

sim::Command TurnToBall(const sim::WorldState& w, int attacker) {
  const sim::Player& p = w.players[attacker];
  const double error = sim::NormalizeAngle((w.ball.pos - p.pos).Th() - p.body);
  if (std::fabs(error) < sim::Deg2Rad(1.0)) return sim::Command::None();
  return sim::Command::Turn(sim::Rad2Deg(error) * (1.0 + p.type.inertia_moment * p.vel.R()));
}

// A kick (pass or shot) towards the fixed direction and speed, while the ball is kickable.
sim::Command KickCommand(const Context& c, const sim::WorldState& w, int attacker,
                         const RunningMove& r, AttackSkills* skills) {
  if (!sim::Kickable(*c.params, w, attacker)) return sim::Command::None();
  return skills->kick.Command(w, attacker, r.direction, r.speed);
}

bool KickEnded(const Context& c, const sim::WorldState& w, int attacker, const RunningMove& r) {
  return !sim::Kickable(*c.params, w, attacker) ||
         w.cycle - r.start_cycle >= c.rules->kick_max_cycles;
}

// One kind of move.
struct KindRow {
  MoveKind kind;
  const char* name;
  // Fills what the move fixes at its start (the id, kind and start cycle are set already).
  void (*start)(const Context&, const sim::WorldState&, int attacker, int index, RunningMove*);
  sim::Command (*command)(const Context&, const sim::WorldState&, int attacker, const RunningMove&,
                          AttackSkills*);
  bool (*ended)(const Context&, const sim::WorldState&, int attacker, const RunningMove&);
};

// In MoveKind order.
const KindRow kKinds[] = {
    {MoveKind::kIntercept, "intercept",
     [](const Context&, const sim::WorldState&, int, int, RunningMove*) {},
     [](const Context&, const sim::WorldState& w, int a, const RunningMove&, AttackSkills* s) {
       return s->intercept->Command(w, a);
     },
     [](const Context& c, const sim::WorldState& w, int a, const RunningMove& r) {
       return sim::Kickable(*c.params, w, a) ||
              w.cycle - r.start_cycle >= c.rules->intercept_max_cycles;
     }},
    {MoveKind::kGo, "go",
     [](const Context& c, const sim::WorldState& w, int a, int k, RunningMove* r) {
       r->direction = DirectionAngle(k);
       r->target = w.players[a].pos + sim::Vec2::Polar(c.rules->go_distance, r->direction);
     },
     [](const Context&, const sim::WorldState& w, int a, const RunningMove& r, AttackSkills* s) {
       return s->go->Command(w, a, r.target, NearestDefender(w, w.players[a].pos));
     },
     [](const Context& c, const sim::WorldState& w, int a, const RunningMove& r) {
       return (w.players[a].pos - r.target).R() <= c.rules->go_tolerance ||
              w.cycle - r.start_cycle >= c.rules->go_max_cycles;
     }},
    {MoveKind::kWait, "wait", [](const Context&, const sim::WorldState&, int, int, RunningMove*) {},
     [](const Context&, const sim::WorldState& w, int a, const RunningMove&, AttackSkills*) {
       return TurnToBall(w, a);
     },
     [](const Context& c, const sim::WorldState& w, int, const RunningMove& r) {
       return w.cycle - r.start_cycle >= c.rules->wait_cycles;
     }},
    {MoveKind::kPass, "pass",
     [](const Context& c, const sim::WorldState& w, int a, int j, RunningMove* r) {
       int mates[kMaxAttackers];
       SortedTeammates(w, c.num_attackers, a, mates);
       const sim::Vec2 mate = w.players[mates[j]].pos;
       const double d = (mate - w.ball.pos).R();
       r->target = mate;
       r->direction = (mate - w.ball.pos).Th();
       r->speed = PassSpeed(*c.params, *c.rules, d);
     },
     KickCommand, KickEnded},
    {MoveKind::kShoot, "shoot",
     [](const Context& c, const sim::WorldState& w, int, int shot, RunningMove* r) {
       r->target = {sim::kPitchHalfLength, ShotAimY(*c.params, *c.rules, shot)};
       r->direction = (r->target - w.ball.pos).Th();
       r->speed = c.rules->kick_speed_max;
     },
     KickCommand, KickEnded},
    {MoveKind::kDribble, "dribble",
     [](const Context& c, const sim::WorldState& w, int a, int k, RunningMove* r) {
       r->direction = DirectionAngle(k);
       r->target = w.players[a].pos + sim::Vec2::Polar(c.rules->dribble_distance, r->direction);
     },
     [](const Context&, const sim::WorldState& w, int a, const RunningMove& r, AttackSkills* s) {
       return s->dribble->Command(w, a, r.direction);
     },
     [](const Context& c, const sim::WorldState& w, int a, const RunningMove& r) {
       const sim::Player& p = w.players[a];
       return w.cycle - r.start_cycle >= c.rules->dribble_max_cycles ||
              (w.ball.pos - p.pos).R() > c.rules->dribble_lost_distance ||
              (p.pos - r.target).R() <= c.rules->dribble_tolerance;
     }},
    {MoveKind::kHold, "hold", [](const Context&, const sim::WorldState&, int, int, RunningMove*) {},
     [](const Context& c, const sim::WorldState& w, int a, const RunningMove& r, AttackSkills* s) {
       const int opponent = NearestDefender(w, w.players[a].pos);
       if (opponent < 0 || !sim::Kickable(*c.params, w, a)) return sim::Command::None();
       return s->hold->Command(w, a, opponent, w.cycle - r.start_cycle);
     },
     [](const Context& c, const sim::WorldState& w, int a, const RunningMove& r) {
       return w.cycle - r.start_cycle >= c.rules->hold_cycles || !sim::Kickable(*c.params, w, a);
     }},
};

const KindRow& Row(MoveKind kind) { return kKinds[static_cast<int>(kind)]; }

}  // namespace

MoveSet::MoveSet(int num_attackers) : num_attackers_(num_attackers) {
  if (num_attackers < 2 || num_attackers > kMaxAttackers) {
    throw std::invalid_argument("moves: num_attackers must be in 2.." +
                                std::to_string(kMaxAttackers));
  }
  auto add = [this](MoveKind kind, int count) {
    first_[static_cast<size_t>(kind)] = size();
    for (int i = 0; i < count; ++i) specs_.push_back({kind, i});
  };
  add(MoveKind::kIntercept, 1);
  add(MoveKind::kGo, kNumDirections);
  add(MoveKind::kWait, 1);
  add(MoveKind::kPass, num_attackers - 1);
  add(MoveKind::kShoot, kNumShots);
  add(MoveKind::kDribble, kNumDirections);
  add(MoveKind::kHold, 1);
}

int MoveSet::Id(MoveKind kind, int index) const {
  return first_[static_cast<size_t>(kind)] + index;
}

std::string MoveSet::Name(int id) const {
  if (id < 0 || id >= size()) return "move-" + std::to_string(id);
  const MoveSpec& m = specs_[static_cast<size_t>(id)];
  const std::string name = Row(m.kind).name;
  switch (m.kind) {
    case MoveKind::kGo:
    case MoveKind::kDribble:
      return name + "-" + std::to_string(m.index);
    case MoveKind::kPass:
      return num_attackers_ == 2 ? name : name + "-" + std::to_string(m.index + 1);
    case MoveKind::kShoot:
      return name + (m.index == 0 ? "-left" : m.index == 1 ? "-middle" : "-right");
    default:
      return name;
  }
}

int MoveSet::Mirror(int id) const {
  if (id < 0 || id >= size()) return id;
  const MoveSpec& m = specs_[static_cast<size_t>(id)];
  switch (m.kind) {
    case MoveKind::kGo:
    case MoveKind::kDribble:
      return Id(m.kind, MirrorDirection(m.index));
    case MoveKind::kShoot:
      return Id(m.kind, kNumShots - 1 - m.index);
    default:
      return id;
  }
}

double DirectionAngle(int k) { return sim::NormalizeAngle(k * (sim::kPi / 4.0)); }

double PassSpeed(const sim::Params& params, const MoveRules& rules, double distance) {
  return std::fmin(rules.kick_speed_max,
                   rules.pass_arrival_speed + distance * (1.0 - params.ball_decay));
}

double ShotAimY(const sim::Params& params, const MoveRules& rules, int shot) {
  const double y = 0.5 * params.goal_width - rules.shot_post_offset;
  return shot == 0 ? y : shot == 2 ? -y : 0.0;
}

std::shared_ptr<const AttackSkillNets> AttackSkillNets::Load(const sim::Params& params,
                                                             const std::string& preset,
                                                             const std::string& nets_dir) {
  const std::string label = skills::PresetLabel(preset);
  auto n = std::make_shared<AttackSkillNets>();
  n->kick = skills::KickSkill::LoadNets(params, label, nets_dir);
  auto load = [&](const std::string& task, const auto& mdp) {
    const std::string path = skills::SkillNetPath(nets_dir, task, label);
    rl::NetFile file = skills::LoadSkillNetFile(path, params, task);
    skills::CheckSkillNets(file, mdp, path);
    return std::move(file.nets);
  };
  n->intercept = load("intercept", skills::InterceptMdp(params));
  n->go = load("go-to-position", skills::GoToPositionMdp(params));
  n->dribble = load("dribble", skills::DribbleMdp(params, skills::DribbleMdpSettings{}));
  n->hold = load("hold-ball", skills::HoldBallMdp(params, skills::HoldBallMdpSettings{}));
  return n;
}

std::unique_ptr<AttackSkills> AttackSkills::Make(const sim::Params& params,
                                                 const AttackSkillNets& nets) {
  std::unique_ptr<AttackSkills> s(
      new AttackSkills(skills::KickSkill(params, nets.kick.nets, nets.kick.encodings)));
  s->intercept = std::make_unique<skills::InterceptSkill>(params, nets.intercept);
  s->go = std::make_unique<skills::GoToPositionSkill>(params, nets.go);
  s->dribble =
      std::make_unique<skills::DribbleSkill>(params, skills::DribbleMdpSettings{}, nets.dribble);
  s->hold =
      std::make_unique<skills::HoldBallSkill>(params, skills::HoldBallMdpSettings{}, nets.hold);
  return s;
}

RunningMove StartMove(const MoveContext& c, const sim::WorldState& w, int attacker, int move) {
  RunningMove r;
  r.move = move;
  r.start_cycle = w.cycle;
  const MoveSpec& spec = (*c.moves)[move];
  r.kind = spec.kind;
  Row(spec.kind).start(c, w, attacker, spec.index, &r);
  return r;
}

sim::Command MoveCommand(const MoveContext& c, const sim::WorldState& w, int attacker,
                         const RunningMove& r, AttackSkills* skills) {
  if (r.move < 0) return sim::Command::None();
  return Row(r.kind).command(c, w, attacker, r, skills);
}

bool MoveEnded(const MoveContext& c, const sim::WorldState& w, int attacker, const RunningMove& r) {
  if (r.move < 0) return true;
  return Row(r.kind).ended(c, w, attacker, r);
}

}  // namespace stormer::tactics
