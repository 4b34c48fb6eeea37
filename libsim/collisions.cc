// Object-object collision resolver (PHYSICS.md §9), as rcssserver's Stadium::collisions does
// it: each pass reads the positions at its start, every overlapping pair proposes a target
// position for each of its objects, and each object then moves to the average of its targets.
#include "libsim/collisions.h"

namespace stormer::sim {
namespace {

constexpr int kMaxPasses = 10;

struct Targets {
  Vec2 sum[WorldState::kMaxPlayers + 1];
  int count[WorldState::kMaxPlayers + 1];
};

// Symmetric separation of objects a and b (centres pa, pb; radii ra, rb): both move away from
// the midpoint to (ra + rb)/2 + 1e-10 from it.
void Separate(Rng* rng, Vec2 pa, double ra, Vec2 pb, double rb, Vec2* ta, Vec2* tb, int* draws) {
  const Vec2 m = (pa + pb) * 0.5;
  const double half = (ra + rb) * 0.5 + 1e-10;
  Vec2 da = pa - m;
  Vec2 db = pb - m;
  const double la = da.R();
  const double lb = db.R();
  if (la < 1e-10 || lb < 1e-10) {
    double c, s;
    rng->UnitCircle(&c, &s);
    if (draws != nullptr) ++*draws;
    da = Vec2{c, s} * half;
    db = -da;
  } else {
    da *= half / la;
    db *= half / lb;
  }
  const double min_d2 = (ra + rb) * (ra + rb);
  for (int i = 0; i < 10 && ((m + da) - (m + db)).R2() < min_d2; ++i) {
    da *= 1.0001;
    db *= 1.0001;
  }
  *ta = m + da;
  *tb = m + db;
}

// True iff any two objects overlap (the first pass's test, without building targets).
bool AnyOverlap(const Params& p, const WorldState& s) {
  const int n = s.num_players;
  for (int i = 0; i < n; ++i) {
    const Player& a = s.players[i];
    const double rb = p.ball_size + a.type.player_size;
    if (i != s.referee.holder && (s.ball.pos - a.pos).R2() < rb * rb) return true;
    for (int j = i + 1; j < n; ++j) {
      const Player& b = s.players[j];
      const double r = a.type.player_size + b.type.player_size;
      if ((a.pos - b.pos).R2() < r * r) return true;
    }
  }
  return false;
}

}  // namespace

bool ResolveCollisions(const Params& p, WorldState* s, int* random_separations) {
  if (!AnyOverlap(p, *s)) return false;
  const int n = s->num_players;
  const int ball = n;  // index of the ball in the target arrays
  const bool play_on = s->mode == PlayMode::kPlayOn;
  bool collided[WorldState::kMaxPlayers + 1] = {};
  Targets t;
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    for (int i = 0; i <= n; ++i) {
      t.sum[i] = {};
      t.count[i] = 0;
    }
    bool any = false;
    const Vec2 pb = s->ball.pos;
    // Ball against every player not holding it.
    for (int i = 0; i < n; ++i) {
      if (i == s->referee.holder) continue;
      Player& pl = s->players[i];
      const double r = p.ball_size + pl.type.player_size;
      if ((pb - pl.pos).R2() >= r * r) continue;
      any = true;
      collided[ball] = collided[i] = true;
      pl.state_bits |= kBallToPlayer | kBallCollide;
      s->referee.last_toucher = i;
      Vec2 tb, tp;
      if (play_on) {
        Separate(&s->rng, pb, p.ball_size, pl.pos, pl.type.player_size, &tb, &tp,
                 random_separations);
      } else {
        tb = pb;
        Vec2 d = pl.pos - pb;
        const double l = d.R();
        if (l < 1e-10) {
          double c, sn;
          s->rng.UnitCircle(&c, &sn);
          if (random_separations != nullptr) ++*random_separations;
          d = {c, sn};
        } else {
          d = d / l;
        }
        tp = pb + d * (r + 1e-10);
      }
      t.sum[ball] += tb;
      t.count[ball]++;
      t.sum[i] += tp;
      t.count[i]++;
    }
    // Every pair of players.
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        Player& a = s->players[i];
        Player& b = s->players[j];
        const double r = a.type.player_size + b.type.player_size;
        if ((a.pos - b.pos).R2() >= r * r) continue;
        any = true;
        collided[i] = collided[j] = true;
        a.state_bits |= kPlayerCollide;
        b.state_bits |= kPlayerCollide;
        Vec2 ta, tb;
        Separate(&s->rng, a.pos, a.type.player_size, b.pos, b.type.player_size, &ta, &tb,
                 random_separations);
        t.sum[i] += ta;
        t.count[i]++;
        t.sum[j] += tb;
        t.count[j]++;
      }
    }
    if (!any) break;
    for (int i = 0; i < n; ++i) {
      if (t.count[i] > 0) s->players[i].pos = t.sum[i] / static_cast<double>(t.count[i]);
    }
    if (t.count[ball] > 0) s->ball.pos = t.sum[ball] / static_cast<double>(t.count[ball]);
  }
  for (int i = 0; i < n; ++i) {
    if (collided[i]) s->players[i].vel *= -0.1;
  }
  if (collided[ball]) s->ball.vel *= -0.1;
  return collided[ball];
}

}  // namespace stormer::sim
