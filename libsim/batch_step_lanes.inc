// The lane loops of StepBatch (batch_step.cc), for one vector width. batch_step.cc includes
// this file once per width, each time inside its own namespace and, for the wider ones, under
// the instruction set that has them, with STORMER_BATCH_LANES = 2, 4 or 8: everything defined
// here is then compiled for that instruction set from the start (a vector comparison compiled
// for a narrower one first would be split into scalar code).
//
// The vectors are the compilers' generic vector types (GCC and Clang vector extensions): L
// doubles, L 64-bit masks (all ones = true) and L 64-bit words, one world per lane. Every select
// is an explicit blend, so that no lane's branch becomes a jump and nothing depends on what an
// auto-vectoriser manages; only + - * / and sqrt touch the doubles, which IEEE rounds the same in
// a vector lane as in a scalar register.
//
// Not a header: no include guard, no includes; it uses what batch_step.cc declared before.

constexpr int L = STORMER_BATCH_LANES;
typedef double D __attribute__((vector_size(8 * L)));
typedef int64_t M __attribute__((vector_size(8 * L)));
typedef uint64_t U __attribute__((vector_size(8 * L)));

inline D LdD(const double* p) {
  D v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline M LdM(const int64_t* p) {
  M v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline U LdU(const uint64_t* p) {
  U v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void St(double* p, const D& v) { std::memcpy(p, &v, sizeof v); }
inline void St(int64_t* p, const M& v) { std::memcpy(p, &v, sizeof v); }
inline void St(uint64_t* p, const U& v) { std::memcpy(p, &v, sizeof v); }

inline D Splat(double v) {
  D r;
  for (int i = 0; i < L; ++i) r[i] = v;
  return r;
}

// The mask as an opaque value. GCC turns a blend back into "m != 0 ? a : b", and SSE2 without
// SSE4.1 has no 64-bit comparison for that "!= 0", so it would split the select into scalar
// moves; an empty asm that may "change" the mask stops the rewrite. No instruction, no value
// changes.
inline M Opaque(M m) {
#if STORMER_BATCH_LANES == 2 && defined(__x86_64__) && !defined(__SSE4_1__)
  asm("" : "+x"(m));
#endif
  return m;
}

// m ? a : b per lane, bit for bit.
inline D Sel(const M& mask, const D& a, const D& b) {
  const M m = Opaque(mask);
  return (D)(((M)a & m) | ((M)b & ~m));
}
inline U Sel(const M& mask, const U& a, const U& b) {
  const M m = Opaque(mask);
  return (U)(((M)a & m) | ((M)b & ~m));
}
inline M Sel(const M& mask, const M& a, const M& b) {
  const M m = Opaque(mask);
  return (a & m) | (b & ~m);
}

inline D Sqrt(const D& v) {
  D r;
  for (int i = 0; i < L; ++i) r[i] = std::sqrt(v[i]);
  return r;
}

// std::fabs: the sign bit cleared.
inline D Abs(const D& v) { return (D)((M)v & 0x7FFFFFFFFFFFFFFFLL); }

// std::min(a, b) and std::max(a, b): (b < a) ? b : a and (a < b) ? b : a.
inline D Min(const D& a, const D& b) { return Sel(b < a, b, a); }
inline D Max(const D& a, const D& b) { return Sel(a < b, b, a); }

// Whether any lane's mask is set.
inline bool Any(const M& m) {
  int64_t any = 0;
  for (int i = 0; i < L; ++i) any |= m[i];
  return any != 0;
}

inline U Rotl(const U& x, int k) { return (x << k) | (x >> (64 - k)); }

// One xoshiro256** output and state advance, as Rng::NextU64, in every lane. The
// multiplications by 5 and 9 are written as shifts and adds (the same numbers modulo 2^64):
// vector units before AVX-512 have no 64-bit multiply.
inline U NextU64(U& s0, U& s1, U& s2, U& s3) {
  const U m5 = (s1 << 2) + s1;
  const U r = Rotl(m5, 7);
  const U result = (r << 3) + r;
  const U t = s1 << 17;
  s2 ^= s0;
  s3 ^= s1;
  s1 ^= s2;
  s0 ^= s3;
  s2 ^= t;
  s3 = Rotl(s3, 45);
  return result;
}

// Rng::Uniform01 of 64 bits: static_cast<double>(bits >> 11) * 2^-53. The 53-bit integer is
// converted exactly in two halves through the 2^52 exponent trick (vector units before AVX-512
// cannot convert 64-bit integers); the sum is exact, and so is the scaling.
inline D Uniform01Of(const U& bits) {
  const U v = bits >> 11;
  const U hi = v >> 32;
  const U lo = v & 0xFFFFFFFFULL;
  const D dhi = (D)(hi | 0x4330000000000000ULL) - 0x1.0p52;
  const D dlo = (D)(lo | 0x4330000000000000ULL) - 0x1.0p52;
  return (dhi * 0x1.0p32 + dlo) * 0x1.0p-53;
}

// MoveObject up to its motion noise for one slot in every world: the accelerations (clamped),
// the speed clamp, the first two attempts of PolarNoise. A lane whose two attempts are both
// rejected is marked in retry; its velocity is then still the one before noise and noise_r holds
// the radius.
template <bool kNoise, bool kPlayer>
inline void MoveSlot(int ns, const Slot& s, const SlotModel& m, uint64_t* r0, uint64_t* r1,
                     uint64_t* r2, uint64_t* r3, int64_t* retry, double* noise_r, double* vaa_x,
                     double* vaa_y) {
  const D zero = Splat(0.0);
  const D one = Splat(1.0);
  for (int w = 0; w < ns; w += L) {
    D amax, smax, rand, radius;
    if constexpr (kPlayer) {
      const M l = LdM(s.left + w);
      const D slow = Sel(LdD(s.py + w) < 0.0, Sel(l, Splat(m.slow_l), Splat(m.slow_r)), one);
      amax = m.accel_max * slow;
      smax = LdD(s.speed_max + w) * slow;
      rand = Sel(l, Splat(m.rand_l), Splat(m.rand_r));
      radius = LdD(s.size + w);
    } else {
      amax = Splat(m.accel_max);
      smax = Splat(m.speed_max);
      rand = Splat(m.rand);
      radius = Splat(m.radius);
    }
    const D x0 = LdD(s.vx + w);
    const D y0 = LdD(s.vy + w);
    const D a_x = LdD(s.ax + w);
    const D a_y = LdD(s.ay + w);
    const M still = (x0 == 0.0) & (y0 == 0.0) & (a_x == 0.0) & (a_y == 0.0);
    St(s.rest + w, still & (Abs(LdD(s.px + w)) < kPostX - kGoalPostRadius - radius));
    // vel += accel (clamped to accel_max), then the speed clamp. A square root or division
    // that no lane of the group needs is skipped (the dividers are the bottleneck here).
    const M accel = (a_x != 0.0) | (a_y != 0.0);
    const D a2 = a_x * a_x + a_y * a_y;
    const M clamp = a2 > amax * amax;
    D dx = a_x;
    D dy = a_y;
    if (Any(clamp)) {
      const D scale = amax / Sqrt(a2);
      dx = Sel(clamp, a_x * scale, a_x);
      dy = Sel(clamp, a_y * scale, a_y);
    }
    const D x1 = Sel(accel, x0 + dx, x0);
    const D y1 = Sel(accel, y0 + dy, y0);
    D speed1 = zero;
    M over = accel & ~accel;
    D x2 = x1;
    D y2 = y1;
    if (Any(accel)) {
      speed1 = Sqrt(x1 * x1 + y1 * y1);
      over = accel & (speed1 > smax);
      if (Any(over)) {
        const D f = smax / speed1;
        x2 = Sel(over, x1 * f, x1);
        y2 = Sel(over, y1 * f, y1);
      }
    }
    if constexpr (!kPlayer) {
      St(vaa_x + w, x2);
      St(vaa_y + w, y2);
    }
    D x3 = x2;
    D y3 = y2;
    if constexpr (kNoise) {
      const M enter = (rand > 0.0) & ((x2 != 0.0) | (y2 != 0.0));
      // The speed MoveObject knows (after an unclamped acceleration) or computes.
      const M known = accel & ~over;
      D speed = speed1;
      if (Any(enter & ~known)) speed = Sel(known, speed1, Sqrt(x2 * x2 + y2 * y2));
      const D radius_n = Abs(rand * speed);
      const M draw = enter & ~(radius_n < 1e-10);
      // Two candidate pairs of draws: the first inside the unit disc is PolarNoise's point; a
      // lane with both outside continues in RetryNoise from the state after both.
      const U s0 = LdU(r0 + w), s1 = LdU(r1 + w), s2 = LdU(r2 + w), s3 = LdU(r3 + w);
      U t0 = s0, t1 = s1, t2 = s2, t3 = s3;
      const D u1 = Uniform01Of(NextU64(t0, t1, t2, t3));
      const D u2 = Uniform01Of(NextU64(t0, t1, t2, t3));
      U v0 = t0, v1 = t1, v2 = t2, v3 = t3;
      const D u3 = Uniform01Of(NextU64(v0, v1, v2, v3));
      const D u4 = Uniform01Of(NextU64(v0, v1, v2, v3));
      const D ax1 = 2.0 * u1 - 1.0;
      const D ay1 = 2.0 * u2 - 1.0;
      const D q1 = ax1 * ax1 + ay1 * ay1;
      const D ax2 = 2.0 * u3 - 1.0;
      const D ay2 = 2.0 * u4 - 1.0;
      const D q2b = ax2 * ax2 + ay2 * ay2;
      const M first = ~(q1 >= 1.0);
      const M second = ~(q2b >= 1.0);
      const M accept = first | second;
      const D qx = Sel(first, ax1, ax2);
      const D qy = Sel(first, ay1, ay2);
      const D q2 = Sel(first, q1, q2b);
      const D kq = radius_n * Sqrt(q2);
      // PolarNoise's {} for a radius below 1e-10 is still added (+0.0 turns -0.0 into +0.0).
      const M add = enter & (~draw | accept);
      x3 = Sel(add, x2 + Sel(draw, kq * qx, zero), x2);
      y3 = Sel(add, y2 + Sel(draw, kq * qy, zero), y2);
      St(retry + w, draw & ~accept);
      St(noise_r + w, radius_n);
      const M after_first = draw & first;
      const M after_both = draw & ~first;
      St(r0 + w, Sel(after_first, t0, Sel(after_both, v0, s0)));
      St(r1 + w, Sel(after_first, t1, Sel(after_both, v1, s1)));
      St(r2 + w, Sel(after_first, t2, Sel(after_both, v2, s2)));
      St(r3 + w, Sel(after_first, t3, Sel(after_both, v3, s3)));
    }
    St(s.out_vx + w, x3);
    St(s.out_vy + w, y3);
  }
}

// The end of MoveObject for one slot: position and decay, for objects that keep clear of the
// goal posts. A moving object whose step box (Step's NearPosts test) may touch a post fails the
// world; so does a NaN (every comparison with it is false).
template <bool kPlayer>
inline void FinishSlot(int ns, const Slot& s, const SlotModel& m, double post_y, int64_t* fail) {
  const D zero = Splat(0.0);
  for (int w = 0; w < ns; w += L) {
    D radius, decay;
    if constexpr (kPlayer) {
      radius = LdD(s.size + w);
      decay = LdD(s.decay + w);
    } else {
      radius = Splat(m.radius);
      decay = Splat(m.decay);
    }
    const M r = LdM(s.rest + w);
    const D x = LdD(s.px + w);
    const D y = LdD(s.py + w);
    const D ux = LdD(s.out_vx + w);
    const D uy = LdD(s.out_vy + w);
    const D R = kGoalPostRadius + radius;
    const D tx = x + ux;
    const D ty = y + uy;
    const D x_lo = Min(x, tx) - R;
    const D x_hi = Max(x, tx) + R;
    const D y_lo = Min(y, ty) - R;
    const D y_hi = Max(y, ty) + R;
    const M far_x = (x_hi < kPostX) & (x_lo > -kPostX);
    const M far_y = ((y_hi < post_y) | (y_lo > post_y)) & ((y_hi < -post_y) | (y_lo > -post_y));
    St(fail + w, LdM(fail + w) | (~r & ~(far_x | far_y)));
    St(s.out_px + w, Sel(r, x, tx));
    St(s.out_py + w, Sel(r, y, ty));
    St(s.out_vx + w, Sel(r, LdD(s.vx + w), ux * decay));
    St(s.out_vy + w, Sel(r, LdD(s.vy + w), uy * decay));
    St(s.ax + w, Sel(r, LdD(s.ax + w), zero));
    St(s.ay + w, Sel(r, LdD(s.ay + w), zero));
  }
}

// Step's AnyOverlap on the positions after motion: any overlap fails the world.
inline void CheckOverlaps(const WorldBatch::Impl& b, const Params& p, const Bank& x,
                          int64_t* fail) {
  const int ns = b.ns;
  const double ball_size = p.ball_size;
  for (int k = 0; k < b.np; ++k) {
    const size_t o = b.J(k, 0);
    for (int w = 0; w < ns; w += L) {
      const D rb = ball_size + LdD(b.size.data() + o + w);
      const D dx = LdD(x.bpx.data() + w) - LdD(x.px.data() + o + w);
      const D dy = LdD(x.bpy.data() + w) - LdD(x.py.data() + o + w);
      St(fail + w, LdM(fail + w) | (dx * dx + dy * dy < rb * rb));
    }
    for (int l = k + 1; l < b.np; ++l) {
      const size_t q = b.J(l, 0);
      for (int w = 0; w < ns; w += L) {
        const D r = LdD(b.size.data() + o + w) + LdD(b.size.data() + q + w);
        const D dx = LdD(x.px.data() + o + w) - LdD(x.px.data() + q + w);
        const D dy = LdD(x.py.data() + o + w) - LdD(x.py.data() + q + w);
        St(fail + w, LdM(fail + w) | (dx * dx + dy * dy < r * r));
      }
    }
  }
}

// The referees of a play_on cycle (ball stuck, touch, the free-kick referee's placing of the
// players in the field) for worlds where they only remember: a drop ball, a ball over a line or
// a player beyond the pitch and its margin fails the world.
inline void RefereeMemory(const WorldBatch::Impl& b, const Params& p, const Bank& c, Bank& x,
                          int64_t* fail) {
  const int ns = b.ns;
  const double max_x = kPitchHalfLength + kPitchMargin;
  const double max_y = kPitchHalfWidth + kPitchMargin;
  for (int k = 0; k < b.np; ++k) {
    const size_t o = b.J(k, 0);
    for (int w = 0; w < ns; w += L) {
      const D px = LdD(x.px.data() + o + w);
      const D py = LdD(x.py.data() + o + w);
      const M in_field = (Abs(px) <= max_x) & (Abs(py) <= max_y);
      St(fail + w, LdM(fail + w) | ~in_field);
    }
  }
  const double area2 = p.ball_stuck_area * p.ball_stuck_area;
  const double line_x = kPitchHalfLength + p.ball_size;
  const double line_y = kPitchHalfWidth + p.ball_size;
  const int64_t drop_time = p.drop_ball_time;
  for (int w = 0; w < ns; w += L) {
    const D bx = LdD(x.bpx.data() + w);
    const D by = LdD(x.bpy.data() + w);
    const D sx = LdD(c.stuck_x.data() + w);
    const D sy = LdD(c.stuck_y.data() + w);
    const D dx = bx - sx;
    const D dy = by - sy;
    const M moved = dx * dx + dy * dy > area2;
    const M cycles = LdM(c.stuck_cycles.data() + w) + 1;
    St(x.stuck_x.data() + w, Sel(moved, bx, sx));
    St(x.stuck_y.data() + w, Sel(moved, by, sy));
    St(x.stuck_cycles.data() + w, Sel(moved, M{}, cycles));
    const M drop = ~moved & (cycles >= drop_time);
    const M inside = (Abs(bx) <= line_x) & (Abs(by) <= line_y);
    St(fail + w, LdM(fail + w) | drop | ~inside);
    St(x.prev_x.data() + w, bx);
    St(x.prev_y.data() + w, by);
  }
}

// Step's phase B4 (UpdateStamina with its branches as selects, the catch ban) and the commit of
// the pending angles, for every player of every world.
inline void Stamina(const Params& p, const WorldBatch::Impl& b, const Bank& c, Bank& x) {
  const size_t m = static_cast<size_t>(b.ns) * b.np;
  const double rec_thr = p.recover_dec_thr * p.stamina_max;
  const double dec_thr = p.effort_dec_thr * p.stamina_max;
  const double inc_thr = p.effort_inc_thr * p.stamina_max;
  const D recover_min = Splat(p.recover_min);
  const double recover_dec = p.recover_dec;
  const double effort_dec = p.effort_dec;
  const double effort_inc = p.effort_inc;
  const D stamina_max = Splat(p.stamina_max);
  const bool capacity_on = p.stamina_capacity >= 0.0;
  const D zero = Splat(0.0);
  for (size_t j = 0; j < m; j += L) {
    const D st = LdD(x.stamina.data() + j);
    const D rec0 = LdD(c.recovery.data() + j);
    const D eff0 = LdD(c.effort.data() + j);
    const D cap = LdD(c.capacity.data() + j);
    const D lo = LdD(b.effort_min.data() + j);
    const D hi = LdD(b.effort_max.data() + j);
    const D rec_low = Max(Sel(rec0 > recover_min, rec0 - recover_dec, rec0), recover_min);
    const D rec = Sel(st <= rec_thr, rec_low, rec0);
    const D eff_low = Max(Sel(eff0 > lo, eff0 - effort_dec, eff0), lo);
    const D eff1 = Sel(st <= dec_thr, eff_low, eff0);
    const D eff = Sel((st >= inc_thr) & (eff1 < hi), Min(eff1 + effort_inc, hi), eff1);
    const D inc0 = Min(rec * LdD(b.stamina_inc_max.data() + j), stamina_max - st);
    const D inc = capacity_on ? Min(inc0, cap) : inc0;
    St(x.stamina.data() + j, Min(st + inc, stamina_max));
    St(x.recovery.data() + j, rec);
    St(x.effort.data() + j, eff);
    St(x.capacity.data() + j, capacity_on ? Max(zero, cap - inc) : cap);
  }
  for (size_t j = 0; j < m; ++j) {
    x.body[j] = x.body_pending[j];
    x.neck[j] = x.neck_pending[j];
    const int ban = c.catch_ban[j];
    x.catch_ban[j] = ban > 0 ? ban - 1 : ban;
  }
}

template <bool kNoise>
inline void Motion(const Params& p, WorldBatch::Impl& b, const Bank& c, Bank& x) {
  const int ns = b.ns;
  const double post_y = 0.5 * p.goal_width + kGoalPostRadius;
  SlotModel ball_model{};
  ball_model.accel_max = p.ball_accel_max;
  ball_model.speed_max = p.ball_speed_max;
  ball_model.rand = p.ball_rand;
  ball_model.radius = p.ball_size;
  ball_model.decay = p.ball_decay;
  SlotModel player_model{};
  player_model.accel_max = p.player_accel_max;
  player_model.rand_l = PlayerRand(p, true);
  player_model.rand_r = PlayerRand(p, false);
  player_model.slow_l = SlownessOnTop(p, true);
  player_model.slow_r = SlownessOnTop(p, false);
  uint64_t* r0 = x.r0.data();
  uint64_t* r1 = x.r1.data();
  uint64_t* r2 = x.r2.data();
  uint64_t* r3 = x.r3.data();

  // The draws in Step's order: the ball, then the players in index order.
  const Slot ball{c.bpx.data(),  c.bpy.data(), c.bvx.data(), c.bvy.data(), x.bax.data(),
                  x.bay.data(),  x.bvx.data(), x.bvy.data(), x.bpx.data(), x.bpy.data(),
                  b.rest.data(), nullptr,      nullptr,      nullptr,      nullptr};
  MoveSlot<kNoise, false>(ns, ball, ball_model, r0, r1, r2, r3, b.retry.data(), b.noise_r.data(),
                          b.vaa_x.data(), b.vaa_y.data());
  if (kNoise) {
    RetryNoise(ns, b.ok.data(), b.retry.data(), b.noise_r.data(), r0, r1, r2, r3, x.bvx.data(),
               x.bvy.data());
  }
  auto player_slot = [&](int k) {
    const size_t o = b.J(k, 0);
    return Slot{c.px.data() + o,        c.py.data() + o,        c.vx.data() + o,
                c.vy.data() + o,        x.ax.data() + o,        x.ay.data() + o,
                x.vx.data() + o,        x.vy.data() + o,        x.px.data() + o,
                x.py.data() + o,        b.rest.data() + o + ns, b.left.data() + o,
                b.speed_max.data() + o, b.size.data() + o,      b.decay.data() + o};
  };
  for (int k = 0; k < b.np; ++k) {
    const Slot s = player_slot(k);
    MoveSlot<kNoise, true>(ns, s, player_model, r0, r1, r2, r3, b.retry.data(), b.noise_r.data(),
                           nullptr, nullptr);
    if (kNoise) {
      RetryNoise(ns, b.ok.data(), b.retry.data(), b.noise_r.data(), r0, r1, r2, r3, s.out_vx,
                 s.out_vy);
    }
  }
  FinishSlot<false>(ns, ball, ball_model, post_y, b.fail.data());
  for (int k = 0; k < b.np; ++k) {
    FinishSlot<true>(ns, player_slot(k), player_model, post_y, b.fail.data());
  }
}

// Everything of a cycle after the intake, for all worlds at once (lanes of worlds not on the
// fast path compute garbage that the scalar steps overwrite).
void LanePhases(const Params& p, const StepOptions& opt, WorldBatch::Impl& b, const Bank& c,
                Bank& x) {
  if (opt.noise) {
    Motion<true>(p, b, c, x);
  } else {
    Motion<false>(p, b, c, x);
  }
  CheckOverlaps(b, p, x, b.fail.data());
  if (opt.referee) {
    RefereeMemory(b, p, c, x, b.fail.data());
  } else {
    for (int w = 0; w < b.ns; ++w) {
      x.prev_x[w] = c.prev_x[w];
      x.prev_y[w] = c.prev_y[w];
      x.stuck_x[w] = c.stuck_x[w];
      x.stuck_y[w] = c.stuck_y[w];
      x.stuck_cycles[w] = c.stuck_cycles[w];
    }
  }
  Stamina(p, b, c, x);
}
