// Training a move's value nets (METHODS.md 2 and 5): one settings struct for every move, one
// settings table per move that drives its printed settings, flags, resume keys, net-file metadata
// and resume command (rl::SettingsTable), and TrainMove, which runs RTDP (online backprop, the
// paper's procedure) or model-based fitted value iteration (Rprop on re-initialised nets, the
// Brainstormers' own code) through rl::RunTraining: after every cycle the greedy learned policy
// (LookaheadPolicy, the move's shortcut on) is evaluated on the held-out progress set
// (rl::HeldOutStarts set 0), a curve point and a checkpoint are written, Ctrl-C stops cleanly,
// and the net file, curve CSV and SVG are written at the end.
//
// Determinism: training randomness comes only from the seed (net initialisation from
// rl::Rng(seed), trials / sampled states from DeriveSeed(seed, cycle, i)), evaluation uses its own
// fixed seeds and copies of the nets, and timings are only recorded, so the weights are identical
// for any thread count and a resumed run ends with the weights of an uninterrupted one.
#pragma once

#include <omp.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "librl/checkpoint.h"
#include "librl/eval.h"
#include "librl/fit.h"
#include "librl/fitted_value_iteration.h"
#include "librl/net.h"
#include "librl/net_file.h"
#include "librl/rtdp.h"
#include "librl/settings_table.h"
#include "librl/text.h"
#include "librl/training_run.h"
#include "libsim/params.h"
#include "skills/common/move_eval.h"
#include "skills/common/move_mdp.h"
#include "skills/common/move_policy.h"
#include "skills/common/skill_nets.h"

#ifndef STORMER_VERSION
#define STORMER_VERSION "unknown"
#endif

namespace stormer::skills {

/// Settings of one training run of a move. [resume] fields must match the checkpoint's.
struct SkillTrainSettings {
  std::string skill;           // [resume] the move: "kick", "intercept", ...
  std::string variant;         // [resume] the move's variant ("2.5" for a kick speed class), or ""
  std::string preset = "v19";  // [resume: by ParamsHash] preset name or conf path
  uint64_t seed = 1;           // [resume] training seed: net init and trials / sampled states
  int threads = 0;             // OpenMP threads, 0 = all; same results for any count
  std::string trainer = "rtdp";  // [resume] "rtdp" (online RTDP) or "fvi" (fitted V iteration)
  int cycles = 30;               // learning cycles (RTDP) or loops (FVI) to complete
  int trials_per_cycle = 2000;   // [resume] RTDP trials per cycle / FVI states per loop
  double learning_rate = 0.3;    // [resume] RTDP online backprop rate
  int epochs = 50;               // [resume] FVI Rprop epochs per loop
  double target_max = 0.9;       // [resume] FVI target cap (keeps targets in the logistic range)
  bool horizon_cap = true;       // [resume] FVI: cap targets at (loop + 1) * c_step
  std::string hidden = "20";     // [resume] hidden layer sizes, e.g. "20" or "30,30" (tanh)
  double init_range = 0.5;       // [resume] initial weights uniform in [-r, r]
  double timeout_target = 1.0;   // [resume] RTDP target of the state a trial is cut in (< 0 off)
  int eval_states = 300;         // [resume] progress-set episodes per cycle (held-out set 0)
  std::string encoding;          // [resume] a move's state encoding (kick: K5 or K4), or ""
  bool keep_best = false;        // [resume] write the nets of the best progress-set cycle
  int warm_start_episodes = 0;   // [resume] first fit fresh nets to the baseline's Monte-Carlo
                                 // cost-to-go over this many training episodes (0 = off)
  int warm_start_epochs = 200;   // [resume] Rprop epochs of that fit
  std::string out;               // net file; "" = <task>-<preset label>.net
  std::string checkpoint;        // checkpoint; "" = out + ".ckpt"
  std::string curve_csv;         // learning-curve CSV; "" = out minus ".net" plus ".csv"
  std::string curve_svg;         // learning-curve SVG; "" = out minus ".net" plus ".svg"
  bool resume = false;           // continue from `checkpoint`
};

/// What a move adds to a training run.
struct MoveTrainInfo {
  std::string task;                    // "kick-2.5", "intercept" (file names, metadata)
  std::vector<std::string> variants;   // allowed variants ("" only: none)
  std::vector<std::string> encodings;  // allowed encodings ("" only: none)
  std::string mdp_description;         // every MDP setting as text (resume + net metadata)
  std::string secondary_name;          // e.g. "observed": curve columns successes_/rate_<name>
  std::vector<rl::ReferenceLine> references;  // reference lines of the curve plot
  rl::Metadata net_metadata;                  // extra net-file metadata (e.g. target_speed)
};

/// The settings table shared by every move (the entries of SkillTrainSettings). `info` decides
/// which variants and encodings are accepted (and whether those entries exist at all);
/// `variant_flag` names the variant's flags (e.g. "--class,--variant" for the kick).
rl::SettingsTable<SkillTrainSettings> SkillTrainTable(
    const MoveTrainInfo& info, const std::string& variant_flag = "--variant");

/// The hidden layer sizes of "20" or "30,30"; throws rl::SettingError for anything else.
std::vector<int> ParseHidden(const std::string& text);

/// The settings with defaults filled in (paths derived from `out`, named after `task`); throws
/// SkillError for inconsistent values (equal output paths, a trainer other than rtdp / fvi).
SkillTrainSettings ResolveSkillTrainSettings(const SkillTrainSettings& settings,
                                             const std::string& task);

/// What a run produced.
struct SkillTrainResult {
  SkillTrainSettings settings;  // effective settings (paths resolved)
  rl::TrainingRunResult run;    // stopped, resumed, cycles, updates, curve, seconds
  std::vector<rl::Net> nets;    // the trained value nets
};

/// The RTDP settings of a run: online backprop at learning_rate (momentum 0), the run's seed,
/// trials and timeout target, everything else at its default (eps = 0, no pre-training).
rl::RtdpSettings SkillRtdpSettings(const SkillTrainSettings& s);
/// The fitted-value-iteration settings of a run: the run's seed, states per loop, epochs, caps.
rl::FviSettings SkillFviSettings(const SkillTrainSettings& s);

/// DeriveSeed tags of the warm start's episodes (start states, noise).
inline constexpr uint64_t kWarmStartTag = 0x5741524D;       // "WARM"
inline constexpr uint64_t kWarmStartNoiseTag = 0x574E4F49;  // "WNOI"

/// The warm start: runs `teacher` (a clone of it) for `episodes` noisy episodes from training
/// starts mdp.Reset(DeriveSeed(seed, kWarmStartTag, e)) (noise from DeriveSeed(seed,
/// kWarmStartNoiseTag, e)), labels every visited non-terminal state with its Monte-Carlo
/// cost-to-go (0 into S+, 1 into S- or at a timeout, plus c_step per step before; capped at
/// 0.95, inside the logistic range) and fits each net to its states (rl::NetIndexOf) with
/// `epochs` of Rprop. Deterministic: a pure function of its arguments.
template <MoveMdp M>
void WarmStartNets(const M& mdp, const MovePolicy<typename M::State>& teacher, int episodes,
                   int epochs, uint64_t seed, std::vector<rl::Net>* nets) {
  const std::unique_ptr<MovePolicy<typename M::State>> policy = teacher.Clone();
  const int features = mdp.NumFeatures();
  std::vector<std::vector<double>> inputs(nets->size());
  std::vector<std::vector<double>> targets(nets->size());
  std::vector<double> x(static_cast<size_t>(features));
  for (int e = 0; e < episodes; ++e) {
    typename M::State s = mdp.Reset(rl::DeriveSeed(seed, kWarmStartTag, e));
    typename M::State next;
    rl::Rng noise(rl::DeriveSeed(seed, kWarmStartNoiseTag, e));
    std::vector<typename M::State> visited;
    rl::Terminal end = mdp.Classify(s);
    for (int t = 0; t < mdp.MaxSteps() && end == rl::Terminal::kNone; ++t) {
      visited.push_back(s);
      mdp.Apply(s, policy->Act(s), true, noise.NextU64(), &next);
      s = next;
      end = mdp.Classify(s);
    }
    double g = end == rl::Terminal::kSuccess ? 0.0 : 1.0;
    for (auto it = visited.rbegin(); it != visited.rend(); ++it) {
      const int k = rl::NetIndexOf(mdp, *it);
      mdp.Features(*it, x.data());
      inputs[k].insert(inputs[k].end(), x.begin(), x.end());
      targets[k].push_back(std::min(0.95, g));
      g += mdp.StepCost();
    }
  }
  rl::BatchGradient engine;
  for (size_t k = 0; k < nets->size(); ++k) {
    const int n = static_cast<int>(targets[k].size());
    if (n == 0) continue;
    rl::Dataset data;
    data.inputs = Eigen::Map<const Eigen::MatrixXd>(inputs[k].data(), features, n);
    data.targets = Eigen::Map<const Eigen::MatrixXd>(targets[k].data(), 1, n);
    rl::Rprop rprop((*nets)[k].num_params(), rl::RpropSettings{});
    rl::FitRprop(data, epochs, &(*nets)[k], &rprop, &engine);
  }
}

/// Trains (or resumes) the value nets of `mdp` (built for the run's variant and encoding) with
/// the resolved settings `s`; see the file comment. `secondary` (optional) marks successes that
/// also pass the move's secondary test (info.secondary_name). `train_mdp` (optional) is the MDP
/// the trainer learns on when it differs from the evaluated one (e.g. a curriculum of start
/// states; same features). `warm_policy` (a policy acting on train_mdp states; needed when
/// s.warm_start_episodes > 0) is the teacher of the warm start (WarmStartNets). A fresh run
/// (s.resume false) whose checkpoint exists, or outputs that cannot be claimed (the same file
/// twice, a folder, a device, a missing folder, locked by another run), are refused with
/// rl::FileError before any work.
/// Throws what rl::RunTraining throws and rl::SettingError for a checkpoint of other settings.
template <MoveMdp M>
SkillTrainResult TrainMove(const M& mdp, const SkillTrainSettings& s,
                           const rl::SettingsTable<SkillTrainSettings>& table,
                           const MoveTrainInfo& info, const rl::TrainingCallbacks& callbacks = {},
                           const std::function<bool(const typename M::State&)>& secondary = {},
                           const M* train_mdp = nullptr,
                           const MovePolicy<typename M::State>* warm_policy = nullptr) {
  const M& trained = train_mdp != nullptr ? *train_mdp : mdp;
  if (s.threads > 0) omp_set_num_threads(s.threads);
  const uint64_t params_hash = sim::ParamsHash(mdp.params());
  rl::TrainingRunSpec spec;
  spec.cycles = s.cycles;
  spec.out = s.out;
  spec.checkpoint = s.checkpoint;
  spec.curve_csv = s.curve_csv;
  spec.curve_svg = s.curve_svg;
  spec.resume = s.resume;
  spec.kind = "skill_trainer";
  spec.params_hash = params_hash;
  spec.params_label = s.preset;
  spec.resume_metadata = {{"task", info.task}, {"preset", s.preset}};
  for (auto& kv : rl::SettingsMetadata(table, s, rl::kSettingResume)) {
    spec.resume_metadata.push_back(std::move(kv));
  }
  spec.resume_metadata.emplace_back("mdp_settings", info.mdp_description);
  spec.check_resume = [&](const rl::Metadata& stored, const std::string& file) {
    for (const auto& [key, value] : spec.resume_metadata) {
      if (key == "preset") continue;  // checked by the params hash
      const std::string got = rl::MetadataValue(stored, key, "<none>");
      if (got != value) {
        throw rl::SettingError(file + ": written with " + key + " = " + rl::Clip(got) +
                               ", this run has " + key + " = " + rl::Clip(value) +
                               "; refusing to resume with other settings");
      }
    }
  };
  if (!info.secondary_name.empty()) {
    spec.extra_columns = {"successes_" + info.secondary_name, "rate_" + info.secondary_name};
  }
  spec.plot.title = info.task + " (" + PresetLabel(s.preset) + "): success on held-out starts vs " +
                    (s.trainer == "fvi" ? "fitted patterns" : "updates");
  spec.plot.x_label =
      s.trainer == "fvi" ? "fitted patterns (states x loops)" : "updates (backed-up states)";
  spec.plot.references = info.references;
  spec.keep_best = s.keep_best;
  spec.inputs = {{"--preset", sim::PresetPath(s.preset)}};
  // Claimed and refused before any work (the warm start, the held-out starts) rather than in
  // RunTraining.
  const io::OutputClaim claim = rl::ClaimTrainingFiles(spec);
  spec.claim = &claim;
  if (!s.resume) rl::RefuseExistingCheckpoint(s.checkpoint);

  const std::vector<typename M::State> starts = rl::HeldOutStarts(mdp, 0, s.eval_states);
  const auto evaluate = [&](const std::vector<rl::Net>& nets) {
    // The policy copies the nets; evaluation draws only from its own fixed seeds.
    const LookaheadPolicy<M> policy(&mdp, nets, /*shortcut=*/true);
    const MoveEvalResult r = EvaluateMovePolicy<M>(mdp, policy, starts, secondary);
    rl::ProgressEvaluation e;
    e.summary = r.summary;
    if (!info.secondary_name.empty()) {
      e.extra = {static_cast<double>(r.secondary),
                 r.summary.n > 0 ? static_cast<double>(r.secondary) / r.summary.n : 0.0};
    }
    return e;
  };
  const auto net_file = [&](const std::vector<rl::Net>& nets,
                            const std::vector<rl::CurvePoint>& curve, const rl::CurvePoint& last,
                            bool complete) {
    rl::NetFile file;
    file.nets = nets;
    file.feature_names = mdp.FeatureNames();
    file.params_hash = params_hash;
    char ci[64];
    std::snprintf(ci, sizeof ci, "[%.4f, %.4f]", last.progress.ci95.lo, last.progress.ci95.hi);
    file.metadata = {{"task", info.task}};
    for (const auto& kv : info.net_metadata) file.metadata.push_back(kv);
    for (auto& kv : rl::SettingsMetadata(table, s, rl::kSettingNetFile)) {
      file.metadata.push_back(std::move(kv));
    }
    file.metadata.insert(file.metadata.end(),
                         {{"status", complete ? "complete" : "interrupted"},
                          {"cycles_done", std::to_string(curve.empty() ? 0 : curve.back().cycle)},
                          {"selected_cycle", std::to_string(last.cycle)},
                          {"updates", std::to_string(last.updates)},
                          {"final_progress_success", rl::ExactText(last.progress.rate)},
                          {"final_progress_ci95", ci},
                          {"final_progress_mean_steps", rl::ExactText(last.progress.mean_steps)},
                          {"wall_seconds", rl::ExactText(last.seconds)},
                          {"mdp_settings", info.mdp_description},
                          {"stormer_version", STORMER_VERSION}});
    return file;
  };

  SkillTrainResult result;
  result.settings = s;
  std::vector<rl::Net> nets = MakeValueNets(mdp, ParseHidden(s.hidden), s.init_range, s.seed);
  if (s.warm_start_episodes > 0 && !s.resume) {  // (a resumed run restores its nets)
    if (warm_policy == nullptr) throw SkillError(info.task + ": no warm-start teacher");
    const auto start = std::chrono::steady_clock::now();
    WarmStartNets(trained, *warm_policy, s.warm_start_episodes, s.warm_start_epochs, s.seed, &nets);
    spec.setup_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  if (s.trainer == "fvi") {
    rl::FittedValueIteration<M> fvi(&trained, std::move(nets), SkillFviSettings(s));
    result.run = rl::RunTraining(&fvi, spec, evaluate, net_file, callbacks);
  } else {
    rl::Rtdp<M> rtdp(&trained, std::move(nets), SkillRtdpSettings(s));
    result.run = rl::RunTraining(&rtdp, spec, evaluate, net_file, callbacks);
  }
  result.nets = result.run.nets;
  return result;
}

}  // namespace stormer::skills
