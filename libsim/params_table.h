// The parameter table: every rcssserver v19 server parameter (server.conf, `server::` names)
// and player parameter (player.conf, `player::` names), listed once with its kind, its v19
// built-in default, its unit and what it does. This table drives Params' fields, their
// defaults, conf-file parsing, printing (also the .rcg parameter lines) and hashing.
//
// Defaults: the server_param / player_param messages rcssserver 19.0.0 sent on connect
// (shared/traces/server_params.json, run C: noise at its defaults) with the recording's command
// line options undone (synch_mode, coach, fullstate, half_time, use_offside, the log names).
// Parameters whose doc says "not used by the physics" are kept so that a real server.conf
// loads and so that .rcg files carry the full set; stormer's Step never reads them.
//
// X(KIND, name, default, unit, doc, range) with KIND in Real, Int, Bool, String. `range` is the
// parameter's valid range, enforced whenever Params are loaded (ApplyConf, presets, SetParam,
// trace files) or validated (ValidateParams): Closed(lo, hi) [lo, hi], or kAnyValue (any finite
// value of the kind). STORMER_PARAM_ORDER lists the pairs (min, max) with min <= max required.
//
// The rule: every parameter that enters the physics, a stormer loop or an allocation has a
// closed, finite range (a test enforces it), chosen physically generous (well beyond any
// server.conf) but small enough that every square, sum and product of parameters the code forms
// stays finite and every loop whose length depends on them stays bounded (the pitch is
// 105 x 68 m). The bounds and why:
//   * sizes (ball_size, player_size) [0.001, 10] m: touching and kickable distances and their
//     squares stay small; player_size divides the dash's leg rotation;
//   * kickable_margin [0.01, 10] m: it divides the kick rate; >= 1 cm leaves the kick's start
//     sampler a ring to draw from;
//   * reaches, areas and margins on the pitch (ball_stuck_area, catchable_area_l/_w, ckick_margin,
//     control_radius, tackle_dist, tackle_back_dist, tackle_width) [0, 150] m, beyond the pitch's
//     125 m diagonal (>= 0.01 where a divisor or an area); goal_width [0.01, 68] m, the pitch's
//     width at most;
//   * speed caps (ball_speed_max, player_speed_max) [0.01, 100] m/cycle (100 crosses the pitch
//     in a cycle; ball_speed_max divides the kick noise); other speeds [0, 100]; acceleration
//     caps [0.01, 100] m/cycle^2;
//   * power rates (dash, kick, tackle) [0, 1] m/cycle^2 per power unit; powers [-1000, 1000],
//     10 x the server's +-100 (maxpower >= 1: it divides the kick noise; tackle powers >= 0);
//   * decays [0.01, 1]: ball_decay and player_decay divide the kick noise and the moves' noise
//     radii;
//   * motion noise (ball_rand, player_rand and its team factors) [0, 1]: a polar noise radius of
//     at most |v| does not grow a coasting object's speed on average (Jensen's formula), so even a
//     decay of 1 keeps long runs finite; other noise factors [0, 10] (kick and tackle noise is
//     capped with the acceleration);
//   * rates, efficiencies, probabilities, effort/recovery values, their steps and the stamina
//     thresholds (fractions of stamina_max) [0, 1]; exponents [0.01, 100]; inertia_moment
//     [0, 100]; dash_angle_step [0, 360] deg; angles and moments [-180, 180] deg; wind_dir and
//     wind_ang [-360, 360] deg;
//   * stamina: stamina_max [1, 1e6] (it scales the thresholds), extra_stamina and
//     stamina_inc_max [0, 1e6], stamina_capacity [-1e9, 1e9] (negative = unlimited);
//   * wind: wind_force [0, 100] (the random wind's largest force), wind_rand [0, 10], weights
//     [0.1, 1e6]: the wind's push w |v| / (weight 1e4) stays below 0.12 |v| per cycle;
//   * counts of cycles [0, 1e6] (a game is 6000; half_time -1 = none), simulator_step [1, 1e6] ms;
//   * player_types [1, 32767]: the server sends it as an Int16, and the .rcg writer writes one
//     player_type line per type;
//   * the server's hetero-type generation (the *_delta_* rows, not used by stormer's physics:
//     stormer generates no types) [-1e6, 1e6], so that default + delta x factor stays finite;
//     catchable_area_l_stretch_min/_max [0, 2] (the catch area spans l s to l (2 - s)), and
//     foul_detect_probability [0, 1] (type 0's value, a probability).
// Booleans, strings and the other rows not used by the physics take any value. A PlayerType read
// from a file is held to the ranges of its fields' rows (ValidatePlayerType, params.h).
#pragma once

#define STORMER_SERVER_PARAMS(X)                                                                   \
  X(Int, audio_cut_dist, 50, "", "not used by the physics (kept for server.conf and .rcg)",        \
    kAnyValue)                                                                                     \
  X(Bool, auto_mode, false, "", "not used by the physics (kept for server.conf and .rcg)",         \
    kAnyValue)                                                                                     \
  X(Real, back_dash_rate, 0.7, "1", "dash efficiency at 180 deg", Closed(0, 1))                    \
  X(Bool, back_passes, true, "", "not used by the physics (kept for server.conf and .rcg)",        \
    kAnyValue)                                                                                     \
  X(Real, ball_accel_max, 2.7, "m/cycle^2", "ball acceleration cap", Closed(0.01, 100))            \
  X(Real, ball_decay, 0.94, "1/cycle", "ball velocity decay per cycle", Closed(0.01, 1))           \
  X(Real, ball_rand, 0.05, "1", "ball motion noise: radius up to ball_rand*|v|", Closed(0, 1))     \
  X(Real, ball_size, 0.085, "m", "ball radius", Closed(0.001, 10))                                 \
  X(Real, ball_speed_max, 3.0, "m/cycle", "ball speed cap after an acceleration",                  \
    Closed(0.01, 100))                                                                             \
  X(Real, ball_stuck_area, 3.0, "m", "ball-stuck radius", Closed(0, 150))                          \
  X(Real, ball_weight, 0.2, "1", "ball weight (wind only)", Closed(0.1, 1e6))                      \
  X(Int, catch_ban_cycle, 5, "cycles", "catch ban after a catch", Closed(0, 1e6))                  \
  X(Real, catch_probability, 1.0, "1", "catch success probability", Closed(0, 1))                  \
  X(Real, catchable_area_l, 1.2, "m", "catch rectangle length", Closed(0.01, 150))                 \
  X(Real, catchable_area_w, 1.0, "m", "catch rectangle width", Closed(0.01, 150))                  \
  X(Real, ckick_margin, 1.0, "m", "corner kick placement margin", Closed(0, 150))                  \
  X(Int, clang_advice_win, 1, "", "not used by the physics (kept for server.conf and .rcg)",       \
    kAnyValue)                                                                                     \
  X(Int, clang_define_win, 1, "", "not used by the physics (kept for server.conf and .rcg)",       \
    kAnyValue)                                                                                     \
  X(Int, clang_del_win, 1, "", "not used by the physics (kept for server.conf and .rcg)",          \
    kAnyValue)                                                                                     \
  X(Int, clang_info_win, 1, "", "not used by the physics (kept for server.conf and .rcg)",         \
    kAnyValue)                                                                                     \
  X(Int, clang_mess_delay, 50, "", "not used by the physics (kept for server.conf and .rcg)",      \
    kAnyValue)                                                                                     \
  X(Int, clang_mess_per_cycle, 1, "", "not used by the physics (kept for server.conf and .rcg)",   \
    kAnyValue)                                                                                     \
  X(Int, clang_meta_win, 1, "", "not used by the physics (kept for server.conf and .rcg)",         \
    kAnyValue)                                                                                     \
  X(Int, clang_rule_win, 1, "", "not used by the physics (kept for server.conf and .rcg)",         \
    kAnyValue)                                                                                     \
  X(Int, clang_win_size, 300, "", "not used by the physics (kept for server.conf and .rcg)",       \
    kAnyValue)                                                                                     \
  X(Bool, coach, false, "bool", "coach (trainer) mode: no referee unless coach_w_referee",         \
    kAnyValue)                                                                                     \
  X(Int, coach_port, 6001, "", "not used by the physics (kept for server.conf and .rcg)",          \
    kAnyValue)                                                                                     \
  X(Bool, coach_w_referee, false, "bool", "referee active in coach mode", kAnyValue)               \
  X(Int, connect_wait, 300, "", "not used by the physics (kept for server.conf and .rcg)",         \
    kAnyValue)                                                                                     \
  X(Real, control_radius, 2.0, "m", "goalie control radius", Closed(0, 150))                       \
  X(Real, dash_angle_step, 1.0, "deg", "dash direction rounding step", Closed(0, 360))             \
  X(Real, dash_power_rate, 0.006, "m/cycle^2 per power",                                           \
    "dash acceleration per power unit (type 0)", Closed(0, 1))                                     \
  X(Real, dist_noise_rate, 0.0125, "", "not used by the physics (kept for server.conf and .rcg)",  \
    kAnyValue)                                                                                     \
  X(Int, drop_ball_time, 100, "cycles", "restart not taken -> drop ball", Closed(0, 1e6))          \
  X(Real, effort_dec, 0.005, "1/cycle", "effort decrement", Closed(0, 1))                          \
  X(Real, effort_dec_thr, 0.3, "fraction of stamina_max", "effort decrease threshold",             \
    Closed(0, 1))                                                                                  \
  X(Real, effort_inc, 0.01, "1/cycle", "effort increment", Closed(0, 1))                           \
  X(Real, effort_inc_thr, 0.6, "fraction of stamina_max", "effort increase threshold",             \
    Closed(0, 1))                                                                                  \
  X(Real, effort_init, 1.0, "1", "initial effort", Closed(0, 1))                                   \
  X(Real, effort_min, 0.6, "1", "effort floor (type 0)", Closed(0, 1))                             \
  X(Int, extra_half_time, 100, "", "not used by the physics (kept for server.conf and .rcg)",      \
    kAnyValue)                                                                                     \
  X(Real, extra_stamina, 50.0, "stamina", "usable stamina below zero (type 0)", Closed(0, 1e6))    \
  X(String, fixed_teamname_l, "", "", "not used by the physics (kept for server.conf and .rcg)",   \
    kAnyValue)                                                                                     \
  X(String, fixed_teamname_r, "", "", "not used by the physics (kept for server.conf and .rcg)",   \
    kAnyValue)                                                                                     \
  X(Real, focus_dist_noise_rate, 0.0125, "",                                                       \
    "not used by the physics (kept for server.conf and .rcg)", kAnyValue)                          \
  X(Bool, forbid_kick_off_offside, true, "bool", "kick-off placement into own half", kAnyValue)    \
  X(Int, foul_cycles, 5, "cycles", "foul lock", Closed(0, 1e6))                                    \
  X(Real, foul_detect_probability, 0.5, "",                                                        \
    "not used by the physics (kept for server.conf and .rcg)", Closed(0, 1))                       \
  X(Real, foul_exponent, 10.0, "1", "foul failure exponent", Closed(0.01, 100))                    \
  X(Bool, free_kick_faults, true, "", "not used by the physics (kept for server.conf and .rcg)",   \
    kAnyValue)                                                                                     \
  X(Int, freeform_send_period, 20, "", "not used by the physics (kept for server.conf and .rcg)",  \
    kAnyValue)                                                                                     \
  X(Int, freeform_wait_period, 600, "", "not used by the physics (kept for server.conf and .rcg)", \
    kAnyValue)                                                                                     \
  X(Bool, fullstate_l, false, "", "not used by the physics (kept for server.conf and .rcg)",       \
    kAnyValue)                                                                                     \
  X(Bool, fullstate_r, false, "", "not used by the physics (kept for server.conf and .rcg)",       \
    kAnyValue)                                                                                     \
  X(Int, game_log_compression, 0, "", "not used by the physics (kept for server.conf and .rcg)",   \
    kAnyValue)                                                                                     \
  X(Bool, game_log_dated, true, "", "not used by the physics (kept for server.conf and .rcg)",     \
    kAnyValue)                                                                                     \
  X(String, game_log_dir, "./", "", "not used by the physics (kept for server.conf and .rcg)",     \
    kAnyValue)                                                                                     \
  X(Bool, game_log_fixed, false, "", "not used by the physics (kept for server.conf and .rcg)",    \
    kAnyValue)                                                                                     \
  X(String, game_log_fixed_name, "rcssserver", "",                                                 \
    "not used by the physics (kept for server.conf and .rcg)", kAnyValue)                          \
  X(Int, game_log_version, 6, "", "not used by the physics (kept for server.conf and .rcg)",       \
    kAnyValue)                                                                                     \
  X(Bool, game_logging, true, "", "not used by the physics (kept for server.conf and .rcg)",       \
    kAnyValue)                                                                                     \
  X(Int, game_over_wait, 100, "", "not used by the physics (kept for server.conf and .rcg)",       \
    kAnyValue)                                                                                     \
  X(Real, goal_width, 14.02, "m", "goal mouth width", Closed(0.01, 68))                            \
  X(Int, goalie_max_moves, 2, "1", "goalie moves while holding", Closed(0, 1e6))                   \
  X(Bool, golden_goal, false, "", "not used by the physics (kept for server.conf and .rcg)",       \
    kAnyValue)                                                                                     \
  X(Int, half_time, 300, "s", "half length (x10 cycles); -1 = none", Closed(-1, 1e6))              \
  X(Int, hear_decay, 1, "", "not used by the physics (kept for server.conf and .rcg)", kAnyValue)  \
  X(Int, hear_inc, 1, "", "not used by the physics (kept for server.conf and .rcg)", kAnyValue)    \
  X(Int, hear_max, 1, "", "not used by the physics (kept for server.conf and .rcg)", kAnyValue)    \
  X(Real, illegal_defense_dist_x, 16.5, "",                                                        \
    "not used by the physics (kept for server.conf and .rcg)", kAnyValue)                          \
  X(Int, illegal_defense_duration, 20, "",                                                         \
    "not used by the physics (kept for server.conf and .rcg)", kAnyValue)                          \
  X(Int, illegal_defense_number, 0, "", "not used by the physics (kept for server.conf and .rcg)", \
    kAnyValue)                                                                                     \
  X(Real, illegal_defense_width, 40.32, "",                                                        \
    "not used by the physics (kept for server.conf and .rcg)", kAnyValue)                          \
  X(Real, inertia_moment, 5.0, "1", "turn inertia (type 0)", Closed(0, 100))                       \
  X(Bool, keepaway, false, "", "not used by the physics (kept for server.conf and .rcg)",          \
    kAnyValue)                                                                                     \
  X(Real, keepaway_length, 20.0, "", "not used by the physics (kept for server.conf and .rcg)",    \
    kAnyValue)                                                                                     \
  X(Bool, keepaway_log_dated, true, "", "not used by the physics (kept for server.conf and .rcg)", \
    kAnyValue)                                                                                     \
  X(String, keepaway_log_dir, "./", "", "not used by the physics (kept for server.conf and .rcg)", \
    kAnyValue)                                                                                     \
  X(Bool, keepaway_log_fixed, false, "",                                                           \
    "not used by the physics (kept for server.conf and .rcg)", kAnyValue)                          \
  X(String, keepaway_log_fixed_name, "rcssserver", "",                                             \
    "not used by the physics (kept for server.conf and .rcg)", kAnyValue)                          \
  X(Bool, keepaway_logging, true, "", "not used by the physics (kept for server.conf and .rcg)",   \
    kAnyValue)                                                                                     \
  X(Int, keepaway_start, -1, "", "not used by the physics (kept for server.conf and .rcg)",        \
    kAnyValue)                                                                                     \
  X(Real, keepaway_width, 20.0, "", "not used by the physics (kept for server.conf and .rcg)",     \
    kAnyValue)                                                                                     \
  X(Int, kick_off_wait, 100, "", "not used by the physics (kept for server.conf and .rcg)",        \
    kAnyValue)                                                                                     \
  X(Real, kick_power_rate, 0.027, "m/cycle^2 per power",                                           \
    "kick acceleration per power unit (type 0)", Closed(0, 1))                                     \
  X(Real, kick_rand, 0.1, "1", "kick noise factor (type 0)", Closed(0, 10))                        \
  X(Real, kick_rand_factor_l, 1.0, "1", "kick_rand factor, left", Closed(0, 10))                   \
  X(Real, kick_rand_factor_r, 1.0, "1", "kick_rand factor, right", Closed(0, 10))                  \
  X(Real, kickable_margin, 0.7, "m", "kickable distance beyond the touching distance (type 0)",    \
    Closed(0.01, 10))                                                                              \
  X(Real, land_dist_noise_rate, 0.00125, "",                                                       \
    "not used by the physics (kept for server.conf and .rcg)", kAnyValue)                          \
  X(Real, land_focus_dist_noise_rate, 0.00125, "",                                                 \
    "not used by the physics (kept for server.conf and .rcg)", kAnyValue)                          \
  X(String, landmark_file, "~/.rcssserver-landmark.xml", "",                                       \
    "not used by the physics (kept for server.conf and .rcg)", kAnyValue)                          \
  X(String, log_date_format, "%Y%m%d%H%M%S-", "",                                                  \
    "not used by the physics (kept for server.conf and .rcg)", kAnyValue)                          \
  X(Bool, log_times, false, "", "not used by the physics (kept for server.conf and .rcg)",         \
    kAnyValue)                                                                                     \
  X(Real, max_back_tackle_power, 0.0, "power", "tackle power backward", Closed(0, 1000))           \
  X(Real, max_catch_angle, 90.0, "deg", "catch direction maximum", Closed(-180, 180))              \
  X(Real, max_dash_angle, 180.0, "deg", "dash direction maximum", Closed(-180, 180))               \
  X(Real, max_dash_power, 100.0, "power", "dash power maximum", Closed(-1000, 1000))               \
  X(Int, max_goal_kicks, 3, "", "not used by the physics (kept for server.conf and .rcg)",         \
    kAnyValue)                                                                                     \
  X(Real, max_tackle_power, 100.0, "power", "tackle power forward", Closed(0, 1000))               \
  X(Real, maxmoment, 180.0, "deg", "turn/kick direction maximum", Closed(-180, 180))               \
  X(Real, maxneckang, 90.0, "deg", "neck angle maximum", Closed(-180, 180))                        \
  X(Real, maxneckmoment, 180.0, "deg", "turn_neck maximum", Closed(-180, 180))                     \
  X(Real, maxpower, 100.0, "power", "kick power maximum", Closed(1, 1000))                         \
  X(Real, min_catch_angle, -90.0, "deg", "catch direction minimum", Closed(-180, 180))             \
  X(Real, min_dash_angle, -180.0, "deg", "dash direction minimum", Closed(-180, 180))              \
  X(Real, min_dash_power, 0.0, "power", "dash power minimum", Closed(-1000, 1000))                 \
  X(Real, minmoment, -180.0, "deg", "turn/kick direction minimum", Closed(-180, 180))              \
  X(Real, minneckang, -90.0, "deg", "neck angle minimum", Closed(-180, 180))                       \
  X(Real, minneckmoment, -180.0, "deg", "turn_neck minimum", Closed(-180, 180))                    \
  X(Real, minpower, -100.0, "power", "kick power minimum", Closed(-1000, 1000))                    \
  X(Int, nr_extra_halfs, 2, "", "not used by the physics (kept for server.conf and .rcg)",         \
    kAnyValue)                                                                                     \
  X(Int, nr_normal_halfs, 2, "", "not used by the physics (kept for server.conf and .rcg)",        \
    kAnyValue)                                                                                     \
  X(Real, offside_active_area_size, 2.5, "",                                                       \
    "not used by the physics (kept for server.conf and .rcg)", kAnyValue)                          \
  X(Real, offside_kick_margin, 9.15, "",                                                           \
    "not used by the physics (kept for server.conf and .rcg)", kAnyValue)                          \
  X(Int, olcoach_port, 6002, "", "not used by the physics (kept for server.conf and .rcg)",        \
    kAnyValue)                                                                                     \
  X(Bool, old_coach_hear, false, "", "not used by the physics (kept for server.conf and .rcg)",    \
    kAnyValue)                                                                                     \
  X(Bool, pen_allow_mult_kicks, true, "",                                                          \
    "not used by the physics (kept for server.conf and .rcg)", kAnyValue)                          \
  X(Int, pen_before_setup_wait, 10, "", "not used by the physics (kept for server.conf and .rcg)", \
    kAnyValue)                                                                                     \
  X(Bool, pen_coach_moves_players, true, "",                                                       \
    "not used by the physics (kept for server.conf and .rcg)", kAnyValue)                          \
  X(Real, pen_dist_x, 42.5, "", "not used by the physics (kept for server.conf and .rcg)",         \
    kAnyValue)                                                                                     \
  X(Int, pen_max_extra_kicks, 5, "", "not used by the physics (kept for server.conf and .rcg)",    \
    kAnyValue)                                                                                     \
  X(Real, pen_max_goalie_dist_x, 14.0, "",                                                         \
    "not used by the physics (kept for server.conf and .rcg)", kAnyValue)                          \
  X(Int, pen_nr_kicks, 5, "", "not used by the physics (kept for server.conf and .rcg)",           \
    kAnyValue)                                                                                     \
  X(Bool, pen_random_winner, false, "", "not used by the physics (kept for server.conf and .rcg)", \
    kAnyValue)                                                                                     \
  X(Int, pen_ready_wait, 10, "", "not used by the physics (kept for server.conf and .rcg)",        \
    kAnyValue)                                                                                     \
  X(Int, pen_setup_wait, 70, "", "not used by the physics (kept for server.conf and .rcg)",        \
    kAnyValue)                                                                                     \
  X(Int, pen_taken_wait, 150, "", "not used by the physics (kept for server.conf and .rcg)",       \
    kAnyValue)                                                                                     \
  X(Bool, penalty_shoot_outs, true, "", "not used by the physics (kept for server.conf and .rcg)", \
    kAnyValue)                                                                                     \
  X(Real, player_accel_max, 1.0, "m/cycle^2", "player acceleration cap", Closed(0.01, 100))        \
  X(Real, player_decay, 0.4, "1/cycle", "player velocity decay (type 0)", Closed(0.01, 1))         \
  X(Real, player_rand, 0.1, "1", "player motion and turn noise factor", Closed(0, 1))              \
  X(Real, player_size, 0.3, "m", "player radius (type 0)", Closed(0.001, 10))                      \
  X(Real, player_speed_max, 1.05, "m/cycle", "player speed cap (type 0)", Closed(0.01, 100))       \
  X(Real, player_speed_max_min, 0.75, "m/cycle", "lower speed bound for hetero types",             \
    Closed(0, 100))                                                                                \
  X(Real, player_weight, 60.0, "1", "player weight (wind only)", Closed(0.1, 1e6))                 \
  X(Int, point_to_ban, 5, "", "not used by the physics (kept for server.conf and .rcg)",           \
    kAnyValue)                                                                                     \
  X(Int, point_to_duration, 20, "", "not used by the physics (kept for server.conf and .rcg)",     \
    kAnyValue)                                                                                     \
  X(Int, port, 6000, "", "not used by the physics (kept for server.conf and .rcg)", kAnyValue)     \
  X(Real, prand_factor_l, 1.0, "1", "player_rand factor, left", Closed(0, 1))                      \
  X(Real, prand_factor_r, 1.0, "1", "player_rand factor, right", Closed(0, 1))                     \
  X(Bool, profile, false, "", "not used by the physics (kept for server.conf and .rcg)",           \
    kAnyValue)                                                                                     \
  X(Bool, proper_goal_kicks, false, "", "not used by the physics (kept for server.conf and .rcg)", \
    kAnyValue)                                                                                     \
  X(Real, quantize_step, 0.1, "", "not used by the physics (kept for server.conf and .rcg)",       \
    kAnyValue)                                                                                     \
  X(Real, quantize_step_l, 0.01, "", "not used by the physics (kept for server.conf and .rcg)",    \
    kAnyValue)                                                                                     \
  X(Bool, record_messages, false, "", "not used by the physics (kept for server.conf and .rcg)",   \
    kAnyValue)                                                                                     \
  X(Real, recover_dec, 0.002, "1/cycle", "recovery decrement", Closed(0, 1))                       \
  X(Real, recover_dec_thr, 0.3, "fraction of stamina_max", "recovery decrease threshold",          \
    Closed(0, 1))                                                                                  \
  X(Real, recover_init, 1.0, "1", "initial recovery", Closed(0, 1))                                \
  X(Real, recover_min, 0.5, "1", "recovery floor", Closed(0, 1))                                   \
  X(Int, recv_step, 10, "", "not used by the physics (kept for server.conf and .rcg)", kAnyValue)  \
  X(Real, red_card_probability, 0.0, "",                                                           \
    "not used by the physics (kept for server.conf and .rcg)", kAnyValue)                          \
  X(Int, say_coach_cnt_max, 128, "", "not used by the physics (kept for server.conf and .rcg)",    \
    kAnyValue)                                                                                     \
  X(Int, say_coach_msg_size, 128, "", "not used by the physics (kept for server.conf and .rcg)",   \
    kAnyValue)                                                                                     \
  X(Int, say_msg_size, 10, "", "not used by the physics (kept for server.conf and .rcg)",          \
    kAnyValue)                                                                                     \
  X(Bool, send_comms, false, "", "not used by the physics (kept for server.conf and .rcg)",        \
    kAnyValue)                                                                                     \
  X(Int, send_step, 150, "", "not used by the physics (kept for server.conf and .rcg)", kAnyValue) \
  X(Int, send_vi_step, 100, "", "not used by the physics (kept for server.conf and .rcg)",         \
    kAnyValue)                                                                                     \
  X(Int, sense_body_step, 100, "", "not used by the physics (kept for server.conf and .rcg)",      \
    kAnyValue)                                                                                     \
  X(Real, side_dash_rate, 0.4, "1", "dash efficiency at 90 deg", Closed(0, 1))                     \
  X(Int, simulator_step, 100, "ms", "cycle length", Closed(1, 1e6))                                \
  X(Int, slow_down_factor, 1, "", "not used by the physics (kept for server.conf and .rcg)",       \
    kAnyValue)                                                                                     \
  X(Real, slowness_on_top_for_left_team, 1.0, "1", "dash slowdown for y<0, left team",             \
    Closed(0.01, 10))                                                                              \
  X(Real, slowness_on_top_for_right_team, 1.0, "1", "dash slowdown for y<0, right team",           \
    Closed(0.01, 10))                                                                              \
  X(Real, stamina_capacity, 130600.0, "stamina",                                                   \
    "recoverable stamina per half; negative = unlimited", Closed(-1e9, 1e9))                       \
  X(Real, stamina_inc_max, 45.0, "stamina/cycle", "stamina recovery per cycle at R=1 (type 0)",    \
    Closed(0, 1e6))                                                                                \
  X(Real, stamina_max, 8000.0, "stamina", "stamina maximum", Closed(1, 1e6))                       \
  X(Int, start_goal_l, 0, "", "not used by the physics (kept for server.conf and .rcg)",           \
    kAnyValue)                                                                                     \
  X(Int, start_goal_r, 0, "", "not used by the physics (kept for server.conf and .rcg)",           \
    kAnyValue)                                                                                     \
  X(Real, stopped_ball_vel, 0.01, "m/cycle", "stopped-ball threshold (free kicks)",                \
    Closed(0, 100))                                                                                \
  X(Int, synch_micro_sleep, 1, "", "not used by the physics (kept for server.conf and .rcg)",      \
    kAnyValue)                                                                                     \
  X(Bool, synch_mode, false, "", "not used by the physics (kept for server.conf and .rcg)",        \
    kAnyValue)                                                                                     \
  X(Int, synch_offset, 60, "", "not used by the physics (kept for server.conf and .rcg)",          \
    kAnyValue)                                                                                     \
  X(Int, synch_see_offset, 0, "", "not used by the physics (kept for server.conf and .rcg)",       \
    kAnyValue)                                                                                     \
  X(Real, tackle_back_dist, 0.0, "m", "tackle reach backwards", Closed(0, 150))                    \
  X(Int, tackle_cycles, 10, "cycles", "lock after a tackle", Closed(0, 1e6))                       \
  X(Real, tackle_dist, 2.0, "m", "tackle reach forwards", Closed(0, 150))                          \
  X(Real, tackle_exponent, 6.0, "1", "tackle failure exponent", Closed(0.01, 100))                 \
  X(Real, tackle_power_rate, 0.027, "m/cycle^2 per power", "tackle acceleration per power",        \
    Closed(0, 1))                                                                                  \
  X(Real, tackle_rand_factor, 2.0, "1", "tackle noise factor", Closed(0, 10))                      \
  X(Real, tackle_width, 1.25, "m", "tackle half-width", Closed(0.01, 150))                         \
  X(Bool, team_actuator_noise, false, "bool", "per-team noise factors", kAnyValue)                 \
  X(String, team_l_start, "", "", "not used by the physics (kept for server.conf and .rcg)",       \
    kAnyValue)                                                                                     \
  X(String, team_r_start, "", "", "not used by the physics (kept for server.conf and .rcg)",       \
    kAnyValue)                                                                                     \
  X(Int, text_log_compression, 0, "", "not used by the physics (kept for server.conf and .rcg)",   \
    kAnyValue)                                                                                     \
  X(Bool, text_log_dated, true, "", "not used by the physics (kept for server.conf and .rcg)",     \
    kAnyValue)                                                                                     \
  X(String, text_log_dir, "./", "", "not used by the physics (kept for server.conf and .rcg)",     \
    kAnyValue)                                                                                     \
  X(Bool, text_log_fixed, false, "", "not used by the physics (kept for server.conf and .rcg)",    \
    kAnyValue)                                                                                     \
  X(String, text_log_fixed_name, "rcssserver", "",                                                 \
    "not used by the physics (kept for server.conf and .rcg)", kAnyValue)                          \
  X(Bool, text_logging, true, "", "not used by the physics (kept for server.conf and .rcg)",       \
    kAnyValue)                                                                                     \
  X(Bool, use_offside, true, "bool", "offside rule", kAnyValue)                                    \
  X(Bool, verbose, false, "", "not used by the physics (kept for server.conf and .rcg)",           \
    kAnyValue)                                                                                     \
  X(Real, visible_angle, 90.0, "", "not used by the physics (kept for server.conf and .rcg)",      \
    kAnyValue)                                                                                     \
  X(Real, visible_distance, 3.0, "", "not used by the physics (kept for server.conf and .rcg)",    \
    kAnyValue)                                                                                     \
  X(Real, wind_ang, 0.0, "deg", "reported only", Closed(-360, 360))                                \
  X(Real, wind_dir, 0.0, "deg", "wind direction", Closed(-360, 360))                               \
  X(Real, wind_force, 0.0, "1", "wind force", Closed(0, 100))                                      \
  X(Bool, wind_none, false, "bool", "no wind at all", kAnyValue)                                   \
  X(Real, wind_rand, 0.0, "1", "wind noise", Closed(0, 10))                                        \
  X(Bool, wind_random, false, "bool", "random wind", kAnyValue)

#define STORMER_PLAYER_PARAMS(X)                                                              \
  X(Bool, allow_mult_default_type, false, "",                                                 \
    "not used by the physics (kept for server.conf and .rcg)", kAnyValue)                     \
  X(Real, catchable_area_l_stretch_max, 1.3, "",                                              \
    "not used by the physics (kept for server.conf and .rcg)", Closed(0, 2))                  \
  X(Real, catchable_area_l_stretch_min, 1.0, "",                                              \
    "not used by the physics (kept for server.conf and .rcg)", Closed(0, 2))                  \
  X(Real, dash_power_rate_delta_max, 0.0, "",                                                 \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Real, dash_power_rate_delta_min, 0.0, "",                                                 \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Real, effort_max_delta_factor, -0.004, "",                                                \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Real, effort_min_delta_factor, -0.004, "",                                                \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Real, extra_stamina_delta_max, 50.0, "",                                                  \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Real, extra_stamina_delta_min, 0.0, "",                                                   \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Real, foul_detect_probability_delta_factor, 0.0, "",                                      \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Real, inertia_moment_delta_factor, 25.0, "",                                              \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Real, kick_power_rate_delta_max, 0.0, "",                                                 \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Real, kick_power_rate_delta_min, 0.0, "",                                                 \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Real, kick_rand_delta_factor, 1.0, "",                                                    \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Real, kickable_margin_delta_max, 0.1, "",                                                 \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Real, kickable_margin_delta_min, -0.1, "",                                                \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Real, new_dash_power_rate_delta_max, 0.0008, "",                                          \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Real, new_dash_power_rate_delta_min, -0.0012, "",                                         \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Real, new_stamina_inc_max_delta_factor, -6000.0, "",                                      \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Real, player_decay_delta_max, 0.1, "",                                                    \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Real, player_decay_delta_min, -0.1, "",                                                   \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Real, player_size_delta_factor, -100.0, "",                                               \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Real, player_speed_max_delta_max, 0.0, "",                                                \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Real, player_speed_max_delta_min, 0.0, "",                                                \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Int, player_types, 18, "", "not used by the physics (kept for server.conf and .rcg)",     \
    Closed(1, 32767))                                                                         \
  X(Int, pt_max, 1, "", "not used by the physics (kept for server.conf and .rcg)", kAnyValue) \
  X(Int, random_seed, -1, "", "not used by the physics (kept for server.conf and .rcg)",      \
    kAnyValue)                                                                                \
  X(Real, stamina_inc_max_delta_factor, 0.0, "",                                              \
    "not used by the physics (kept for server.conf and .rcg)", Closed(-1e6, 1e6))             \
  X(Int, subs_max, 3, "", "not used by the physics (kept for server.conf and .rcg)", kAnyValue)

// Pairs (lower, upper) of parameters that bound one range: lower <= upper is required.
#define STORMER_PARAM_ORDER(X)        \
  X(min_catch_angle, max_catch_angle) \
  X(min_dash_angle, max_dash_angle)   \
  X(min_dash_power, max_dash_power)   \
  X(minmoment, maxmoment)             \
  X(minneckang, maxneckang)           \
  X(minneckmoment, maxneckmoment)     \
  X(minpower, maxpower)               \
  X(effort_min, effort_init)          \
  X(recover_min, recover_init)
