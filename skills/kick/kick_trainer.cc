// Kick training with RTDP; see kick_trainer.h.
#include "skills/kick/kick_trainer.h"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <system_error>

#include "librl/binary_io.h"
#include "librl/checkpoint.h"
#include "librl/net_file.h"
#include "librl/rng.h"
#include "libsim/geometry.h"
#include "skills/kick/kick_eval.h"
#include "skills/kick/kick_policy.h"
#include "skills/kick/text.h"

#ifndef STORMER_VERSION
#define STORMER_VERSION "unknown"
#endif

namespace stormer::skills {
namespace {

using Metadata = std::vector<std::pair<std::string, std::string>>;

// Metadata key marking a kick-trainer checkpoint, and its layout version.
constexpr char kCheckpointKindKey[] = "kick_trainer";
constexpr char kCheckpointKindVersion[] = "1";

const char* EncodingName(KickEncoding e) { return e == KickEncoding::kK5 ? "K5" : "K4"; }

bool EndsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

std::string Lookup(const Metadata& metadata, std::string_view key) {
  for (const auto& [k, v] : metadata) {
    if (k == key) return v;
  }
  return "";
}

// The settings a checkpoint must share with the run resuming it, as (key, value) pairs.
Metadata CompatibilityKeys(const KickTrainSettings& s) {
  return {
      {"task", KickTaskName(s.speed_class)},
      {"seed", std::to_string(s.seed)},
      {"trials_per_cycle", std::to_string(s.trials_per_cycle)},
      {"learning_rate", ExactText(s.learning_rate)},
      {"hidden", std::to_string(s.hidden)},
      {"init_range", ExactText(s.init_range)},
      {"eval_states", std::to_string(s.eval_states)},
      {"encoding", EncodingName(s.encoding)},
      {"timeout_target", ExactText(s.timeout_target)},
      {"mdp_settings", DescribeKickMdpSettings(KickTrainMdpSettings(s))},
  };
}

Metadata CheckpointMetadata(const KickTrainSettings& s, const std::vector<KickCurvePoint>& curve) {
  Metadata m = {{kCheckpointKindKey, kCheckpointKindVersion}, {"preset", s.preset}};
  for (auto& kv : CompatibilityKeys(s)) m.push_back(std::move(kv));
  m.emplace_back("curve", KickCurveCsv(curve, /*exact=*/true));
  return m;
}

// Throws KickTrainError naming the checkpoint unless it was written by a run of these settings
// under these physics.
void CheckResumable(const rl::TrainerCheckpoint& ckpt, const KickTrainSettings& s,
                    uint64_t params_hash) {
  const std::string& file = s.checkpoint;
  if (Lookup(ckpt.metadata, kCheckpointKindKey) != kCheckpointKindVersion) {
    throw KickTrainError(file + ": not a kick-trainer checkpoint (no '" +
                         std::string(kCheckpointKindKey) + "' metadata); refusing to resume");
  }
  if (ckpt.params_hash != params_hash) {
    throw KickTrainError(file + ": written under other physics (preset '" +
                         Lookup(ckpt.metadata, "preset") + "', params hash " +
                         HexText(ckpt.params_hash) + "), this run uses preset '" + s.preset +
                         "' (params hash " + HexText(params_hash) + "); refusing to resume");
  }
  for (const auto& [key, value] : CompatibilityKeys(s)) {
    const std::string stored = Lookup(ckpt.metadata, key);
    if (stored != value) {
      throw KickTrainError(file + ": written with " + key + " = " + stored + ", this run has " +
                           key + " = " + value + "; refusing to resume with other settings");
    }
  }
}

rl::NetFile MakeNetFile(const KickTrainSettings& s, const KickMdp& mdp, uint64_t params_hash,
                        const rl::Rtdp<KickMdp>& rtdp, const std::vector<KickCurvePoint>& curve,
                        bool complete) {
  rl::NetFile file;
  file.nets = rtdp.nets();
  file.feature_names = mdp.FeatureNames();
  file.params_hash = params_hash;
  const KickCurvePoint last = curve.empty() ? KickCurvePoint{} : curve.back();
  char ci[64];
  std::snprintf(ci, sizeof ci, "[%.4f, %.4f]", last.ci_low, last.ci_high);
  file.metadata = {
      {"task", KickTaskName(s.speed_class)},
      {"target_speed", ExactText(kKickSpeedClasses[s.speed_class])},
      {"preset", s.preset},
      {"seed", std::to_string(s.seed)},
      {"trainer", "rtdp-online"},
      {"status", complete ? "complete" : "interrupted"},
      {"cycles", std::to_string(rtdp.cycle())},
      {"cycles_requested", std::to_string(s.cycles)},
      {"updates", std::to_string(rtdp.updates())},
      {"trials_per_cycle", std::to_string(s.trials_per_cycle)},
      {"learning_rate", ExactText(s.learning_rate)},
      {"hidden", std::to_string(s.hidden)},
      {"init_range", ExactText(s.init_range)},
      {"encoding", EncodingName(s.encoding)},
      {"timeout_target", ExactText(s.timeout_target)},
      {"eval_states", std::to_string(s.eval_states)},
      {"final_progress_success", ExactText(last.success_rate)},
      {"final_progress_ci95", ci},
      {"final_progress_mean_kicks", ExactText(last.mean_kicks)},
      {"wall_seconds", ExactText(last.seconds)},
      {"mdp_settings", DescribeKickMdpSettings(mdp.settings())},
      {"stormer_version", STORMER_VERSION},
  };
  return file;
}

}  // namespace

std::string PresetLabel(const std::string& preset) {
  if (preset.find('/') == std::string::npos && !EndsWith(preset, ".conf")) return preset;
  std::string stem = preset.substr(preset.find_last_of('/') + 1);  // npos + 1 == 0
  if (EndsWith(stem, ".conf")) stem.resize(stem.size() - 5);
  return stem.empty() ? "conf" : stem;
}

std::string DefaultKickNetName(int speed_class, const std::string& preset) {
  return KickTaskName(speed_class) + "-" + PresetLabel(preset) + ".net";
}

std::optional<int> ParseKickSpeedClass(std::string_view text) {
  if (text.empty()) return std::nullopt;
  const char* end = text.data() + text.size();
  if (text.find('.') != std::string_view::npos) {
    double v = 0.0;
    const std::from_chars_result r = std::from_chars(text.data(), end, v);
    if (r.ec != std::errc() || r.ptr != end) return std::nullopt;
    for (int c = 0; c < kNumKickSpeedClasses; ++c) {
      if (std::fabs(v - kKickSpeedClasses[c]) < 1e-9) return c;
    }
    return std::nullopt;
  }
  int index = -1;
  const std::from_chars_result r = std::from_chars(text.data(), end, index);
  if (r.ec != std::errc() || r.ptr != end || index < 0 || index >= kNumKickSpeedClasses) {
    return std::nullopt;
  }
  return index;
}

KickTrainSettings ResolveKickTrainSettings(const KickTrainSettings& in) {
  KickTrainSettings s = in;
  if (s.speed_class < 0 || s.speed_class >= kNumKickSpeedClasses) {
    throw KickTrainError("speed class " + std::to_string(s.speed_class) +
                         " out of range (0..3: 1.0, 2.0, 2.5, 3.0 m/cycle)");
  }
  if (s.preset.empty()) throw KickTrainError("empty preset name");
  if (s.cycles < 1) throw KickTrainError("cycles must be >= 1");
  if (s.trials_per_cycle < 1) throw KickTrainError("trials per cycle must be >= 1");
  if (!(s.learning_rate > 0.0) || !std::isfinite(s.learning_rate)) {
    throw KickTrainError("learning rate must be a positive number");
  }
  if (s.hidden < 1) throw KickTrainError("hidden units must be >= 1");
  if (!(s.init_range >= 0.0) || !std::isfinite(s.init_range)) {
    throw KickTrainError("init range must be >= 0");
  }
  if (s.eval_states < 1) throw KickTrainError("eval states must be >= 1");
  if (!std::isfinite(s.timeout_target) || s.timeout_target > 1.0) {
    throw KickTrainError("timeout target must be <= 1 (< 0 = off)");
  }
  if (s.threads < 0) throw KickTrainError("threads must be >= 0 (0 = all cores)");
  if (s.out.empty()) s.out = DefaultKickNetName(s.speed_class, s.preset);
  const std::string stem = EndsWith(s.out, ".net") ? s.out.substr(0, s.out.size() - 4) : s.out;
  if (s.checkpoint.empty()) s.checkpoint = s.out + ".ckpt";
  if (s.curve_csv.empty()) s.curve_csv = stem + ".csv";
  if (s.curve_svg.empty()) s.curve_svg = stem + ".svg";
  const std::string* paths[] = {&s.out, &s.checkpoint, &s.curve_csv, &s.curve_svg};
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      if (*paths[i] == *paths[j]) {
        throw KickTrainError("output paths must differ: '" + *paths[i] + "' is used twice");
      }
    }
  }
  return s;
}

std::string DescribeKickTrainSettings(const KickTrainSettings& s) {
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "task             %s (v* = %.1f m/cycle, class %d)\n"
                "preset           %s\n"
                "seed             %llu\n"
                "threads          %d%s\n"
                "cycles           %d\n"
                "trials/cycle     %d\n"
                "learning rate    %s (online backprop, momentum 0)\n"
                "timeout target   %s\n"
                "net              %s inputs -> %d tanh -> 1 logistic, init U[-%s, %s]\n"
                "progress set     %d held-out starts (set 0)\n"
                "net file         %s\n"
                "checkpoint       %s%s\n"
                "curve            %s, %s\n",
                KickTaskName(s.speed_class).c_str(), kKickSpeedClasses[s.speed_class],
                s.speed_class, s.preset.c_str(), static_cast<unsigned long long>(s.seed), s.threads,
                s.threads == 0 ? " (all cores)" : "", s.cycles, s.trials_per_cycle,
                ExactText(s.learning_rate).c_str(),
                s.timeout_target < 0.0 ? "off (a trial cut at t_max is not backed up)"
                                       : ExactText(s.timeout_target).c_str(),
                EncodingName(s.encoding), s.hidden, ExactText(s.init_range).c_str(),
                ExactText(s.init_range).c_str(), s.eval_states, s.out.c_str(), s.checkpoint.c_str(),
                s.resume ? " (resuming)" : "", s.curve_csv.c_str(), s.curve_svg.c_str());
  return buf;
}

KickMdpSettings KickTrainMdpSettings(const KickTrainSettings& s) {
  KickMdpSettings m;
  m.target_speed = kKickSpeedClasses[s.speed_class];
  m.encoding = s.encoding;
  return m;
}

std::string DescribeKickMdpSettings(const KickMdpSettings& m) {
  return "target_speed=" + ExactText(m.target_speed) +
         " speed_tolerance=" + ExactText(m.speed_tolerance) +
         " angle_tolerance_deg=" + ExactText(m.angle_tolerance_deg) +
         " clear_cycles=" + std::to_string(m.clear_cycles) +
         " clear_margin=" + ExactText(m.clear_margin) +
         " lost_rel_dist=" + ExactText(m.lost_rel_dist) +
         " body_rel_dist=" + ExactText(m.body_rel_dist) + " step_cost=" + ExactText(m.step_cost) +
         " max_steps=" + std::to_string(m.max_steps) +
         " start_ball_speed=" + ExactText(m.start_ball_speed) +
         " encoding=" + EncodingName(m.encoding) +
         " exact_final_kick=" + (m.exact_final_kick ? "1" : "0") +
         " exact_kick_bound=" + (m.exact_kick_bound ? "1" : "0") +
         " bound_with_kick_noise=" + (m.bound_with_kick_noise ? "1" : "0") +
         " bound_power_fraction=" + ExactText(m.bound_power_fraction) +
         " bound_max_rel_dist=" + ExactText(m.bound_max_rel_dist) +
         " failure_risk=" + (m.failure_risk ? "1" : "0");
}

rl::RtdpSettings KickTrainRtdpSettings(const KickTrainSettings& s) {
  rl::RtdpSettings r;
  r.seed = s.seed;
  r.trials_per_cycle = s.trials_per_cycle;
  r.update = rl::RtdpUpdate::kOnline;
  r.backprop.learning_rate = s.learning_rate;
  r.backprop.momentum = 0.0;
  r.timeout_target = s.timeout_target;
  return r;
}

std::vector<double> KickInputScales(const KickMdp& mdp) {
  std::vector<double> scales;
  for (const std::string& name : mdp.FeatureNames()) {
    if (name.find("_vx") != std::string::npos || name.find("_vy") != std::string::npos) {
      scales.push_back(0.5);  // velocity, m/cycle
    } else if (name.rfind("abs_", 0) == 0 || name.find("angle") != std::string::npos) {
      scales.push_back(1.0 / sim::kPi);  // angle in [0, pi] rad
    } else {
      scales.push_back(1.0);  // position, m
    }
  }
  return scales;
}

std::vector<rl::Net> MakeKickNets(const KickMdp& mdp, int hidden, double init_range,
                                  uint64_t seed) {
  const std::vector<double> scales = KickInputScales(mdp);
  rl::Rng rng(seed);
  std::vector<rl::Net> nets;
  for (int k = 0; k < mdp.NumNets(); ++k) {
    rl::Net net = rl::Net::Mlp(mdp.NumFeatures(), {hidden}, 1, rl::Activation::kTanh,
                               rl::Activation::kLogistic);
    for (int i = 0; i < mdp.NumFeatures(); ++i) net.SetInputScale(i, scales[i]);
    net.InitUniform(init_range, &rng);
    nets.push_back(std::move(net));
  }
  return nets;
}

bool KickClassFeasible(const sim::Params& params, int speed_class) {
  const KickMdpSettings defaults;
  return kKickSpeedClasses[speed_class] - defaults.speed_tolerance <= params.ball_speed_max + 1e-9;
}

KickTrainResult TrainKick(const KickTrainSettings& settings, const KickTrainCallbacks& callbacks) {
  using Clock = std::chrono::steady_clock;
  const KickTrainSettings s = ResolveKickTrainSettings(settings);
  const sim::Params params = sim::LoadPreset(s.preset);
  const uint64_t params_hash = sim::ParamsHash(params);
  if (!KickClassFeasible(params, s.speed_class)) {
    throw KickTrainError(KickTaskName(s.speed_class) + " is not reachable under preset '" +
                         s.preset + "' (ball_speed_max " + ExactText(params.ball_speed_max) +
                         " m/cycle)");
  }
  if (s.threads > 0) omp_set_num_threads(s.threads);

  const KickMdp mdp(params, KickTrainMdpSettings(s));
  rl::Rtdp<KickMdp> rtdp(&mdp, MakeKickNets(mdp, s.hidden, s.init_range, s.seed),
                         KickTrainRtdpSettings(s));
  KickTrainResult result;
  result.settings = s;
  std::vector<KickCurvePoint>& curve = result.curve;
  if (s.resume) {
    const rl::TrainerCheckpoint ckpt = rl::LoadCheckpoint(s.checkpoint);
    CheckResumable(ckpt, s, params_hash);
    rtdp.RestoreCheckpoint(ckpt);
    curve = ParseKickCurveCsv(Lookup(ckpt.metadata, "curve"), s.checkpoint + " (curve)");
    if (static_cast<int64_t>(curve.size()) != rtdp.cycle()) {
      throw KickTrainError(s.checkpoint + ": learning curve has " + std::to_string(curve.size()) +
                           " points for " + std::to_string(rtdp.cycle()) + " cycles");
    }
    result.resumed = true;
  }

  const std::vector<KickState> starts = rl::HeldOutStarts(mdp, 0, s.eval_states);
  const double seconds_before = curve.empty() ? 0.0 : curve.back().seconds;
  const Clock::time_point run_start = Clock::now();
  while (rtdp.cycle() < s.cycles) {
    const Clock::time_point cycle_start = Clock::now();
    const rl::RtdpCycleStats stats = rtdp.RunCycle();
    // The policy copies the nets; evaluation draws only from its own fixed seeds.
    const LearnedKickPolicy policy(&mdp, rtdp.nets(), /*quick_win=*/true);
    const MoveEvalResult eval = EvaluateKickPolicy(mdp, policy, starts);
    KickCurvePoint p;
    p.cycle = static_cast<int>(rtdp.cycle());
    p.updates = rtdp.updates();
    p.n = static_cast<int>(eval.summary.n);
    p.successes = static_cast<int>(eval.summary.successes);
    p.successes_observed = static_cast<int>(eval.secondary);
    p.success_rate = eval.summary.rate;
    p.ci_low = eval.summary.ci95.lo;
    p.ci_high = eval.summary.ci95.hi;
    p.mean_kicks = eval.summary.mean_steps;
    p.train_success = stats.trials > 0 ? static_cast<double>(stats.successes) / stats.trials : 0.0;
    const Clock::time_point now = Clock::now();
    p.cycle_seconds = std::chrono::duration<double>(now - cycle_start).count();
    p.seconds = seconds_before + std::chrono::duration<double>(now - run_start).count();
    curve.push_back(p);
    rtdp.SaveCheckpointFile(s.checkpoint, params_hash, CheckpointMetadata(s, curve));
    if (callbacks.progress) callbacks.progress(p);
    if (callbacks.stop != nullptr && callbacks.stop->load() && rtdp.cycle() < s.cycles) {
      result.stopped = true;
      break;
    }
  }

  rl::SaveNetFile(s.out, MakeNetFile(s, mdp, params_hash, rtdp, curve, !result.stopped));
  rl::WriteFileAtomic(s.curve_csv, KickCurveCsv(curve));
  const std::string title = KickTaskName(s.speed_class) + " (" + PresetLabel(s.preset) +
                            "): success on held-out starts vs updates";
  rl::WriteFileAtomic(s.curve_svg, KickCurveSvg(curve, title, s.speed_class == 2 ? 0.95 : 0.0));
  result.cycles_done = rtdp.cycle();
  result.updates = rtdp.updates();
  result.nets = rtdp.nets();
  result.wall_seconds = curve.empty() ? 0.0 : curve.back().seconds;
  return result;
}

}  // namespace stormer::skills
