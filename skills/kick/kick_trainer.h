// Training the kick value nets with RTDP (METHODS.md §1.2, §2, §7): the paper's learning
// procedure for one speed class, with a learning curve, checkpoints and bit-identical resume.
//
// One run: build the kick MDP for the class (v* = the class maximum), one fresh value net per
// MDP net (inputs -> `hidden` tanh units -> 1 logistic output, weights uniform in
// [-init_range, init_range] from rl::Rng(seed)), and run online RTDP (one backprop step per
// backed-up state). After every learning cycle: evaluate the greedy learned policy (quick win
// on) on the held-out progress set (KickTestStarts set 0), append a point to the learning curve,
// write the checkpoint atomically (the Rtdp state plus this trainer's settings and the curve in
// its metadata), report progress, and stop cleanly if asked to. At the end (or on a stop) write
// the net file, the curve CSV and the curve SVG, all atomically.
//
// Input scaling (n++ input_scale, METHODS.md §2.1): positions x1 (m), velocities x0.5
// (m/cycle; a kickable ball moves at most ~3 m/cycle), the K5 angle |phi| x 1/pi (rad -> [0,1]).
// So every input is roughly within [-1.1, 1.1].
//
// Determinism: training randomness comes only from (seed, cycle, trial) (rl::Rtdp), evaluation
// uses its own fixed seeds and copies of the nets, and the timing columns are only recorded, so
// the weights are identical for any thread count, with or without evaluation, and a run resumed
// from its checkpoint ends with exactly the weights of an uninterrupted run.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "librl/net.h"
#include "librl/rtdp.h"
#include "libsim/params.h"
#include "skills/kick/kick_mdp.h"
#include "skills/kick/learning_curve.h"

namespace stormer::skills {

/// Settings of one kick training run. Fields marked [resume] must match the checkpoint's.
struct KickTrainSettings {
  int speed_class = 2;          // [resume] index into kKickSpeedClasses: v* 1.0/2.0/2.5/3.0 m/cycle
  std::string preset = "v19";   // [resume: by ParamsHash] preset name ("v19", "paper") or conf path
  uint64_t seed = 1;            // [resume] training seed: net init and RTDP trials
  int threads = 0;              // OpenMP threads (omp_set_num_threads), 0 = all; same results
  int cycles = 30;              // learning cycles to complete (a resumed run continues up to it)
  int trials_per_cycle = 2000;  // [resume] trials (start states) per learning cycle [P]
  double learning_rate = 0.3;   // [resume] online backprop rate (METHODS.md §2: 0.3 for 2.5)
  int hidden = 20;              // [resume] hidden tanh units [P]
  double init_range = 0.5;      // [resume] initial weights uniform in [-r, r] (METHODS.md §2.1)
  int eval_states = 300;        // [resume] progress-set episodes per cycle (KickTestStarts set 0)
  KickEncoding encoding = KickEncoding::kK5;  // [resume] state encoding of the value nets
  // [resume] target of the state a trial is cut in at t_max (rl::RtdpSettings::timeout_target):
  // < 0 = off (METHODS.md 2: just cut), 1 = a timeout is a failure, as the evaluation counts it
  // (the default: without it a policy that dawdles while its net promises a cheap success never
  // learns otherwise; measured on v19 3.0, seed 2: 70% timeouts after 15 cycles without it).
  double timeout_target = 1.0;
  std::string out;         // net file path; "" = DefaultKickNetName(speed_class, preset)
  std::string checkpoint;  // checkpoint path; "" = out + ".ckpt"
  std::string curve_csv;   // learning-curve CSV; "" = out minus ".net" plus ".csv"
  std::string curve_svg;   // learning-curve SVG; "" = out minus ".net" plus ".svg"
  bool resume = false;     // continue from `checkpoint` instead of starting afresh
};

/// A bad setting, an incompatible checkpoint or an infeasible class. what() is one line; for a
/// checkpoint it starts with the checkpoint's path.
class KickTrainError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Hooks into a run. Both optional.
struct KickTrainCallbacks {
  // Called after every learning cycle, once its checkpoint is written.
  std::function<void(const KickCurvePoint&)> progress;
  // Polled after every cycle (after the checkpoint): when true the run stops there, writes the
  // net file and the curve, and returns with stopped = true. Safe to set from a signal handler.
  const std::atomic<bool>* stop = nullptr;
};

/// What a run produced.
struct KickTrainResult {
  KickTrainSettings settings;         // the effective settings (paths resolved)
  bool stopped = false;               // ended by the stop flag before settings.cycles
  bool resumed = false;               // started from a checkpoint
  int64_t cycles_done = 0;            // learning cycles completed (including resumed ones)
  int64_t updates = 0;                // states backed up (including resumed ones)
  std::vector<KickCurvePoint> curve;  // one point per completed cycle
  std::vector<rl::Net> nets;          // the trained value nets
  double wall_seconds = 0.0;          // wall time, across resumes, s
};

/// "kick-2.5-v19.net": the task name and the preset's label (its name, or a conf file's stem).
std::string DefaultKickNetName(int speed_class, const std::string& preset);

/// The preset's label: the name itself, or for a conf path ("x/old.conf") its stem ("old").
std::string PresetLabel(const std::string& preset);

/// Parses a speed class: "1.0", "2.0", "2.5", "3.0" (any spelling of those numbers, e.g. "2.50";
/// text with a '.') or an index "0".."3". nullopt for anything else.
std::optional<int> ParseKickSpeedClass(std::string_view text);

/// The settings with defaults filled in (paths derived from `out`). Throws KickTrainError for
/// out-of-range values (class, cycles >= 1, trials >= 1, lr > 0, hidden >= 1, init_range >= 0,
/// eval_states >= 1, threads >= 0, distinct paths).
KickTrainSettings ResolveKickTrainSettings(const KickTrainSettings& settings);

/// The effective settings, one "name value" line each (for apps to print).
std::string DescribeKickTrainSettings(const KickTrainSettings& settings);

/// The kick MDP settings of a run: the defaults with target_speed = kKickSpeedClasses[class]
/// and the run's encoding.
KickMdpSettings KickTrainMdpSettings(const KickTrainSettings& settings);

/// Every KickMdpSettings field as "name=value" text (stored in checkpoints and net files; a
/// checkpoint from other MDP settings is refused).
std::string DescribeKickMdpSettings(const KickMdpSettings& settings);

/// The RTDP settings of a run: online backprop at learning_rate, the run's seed and trials, the
/// other RtdpSettings at their defaults (eps = 0, no pre-training).
rl::RtdpSettings KickTrainRtdpSettings(const KickTrainSettings& settings);

/// The input scale factor per feature of `mdp` (see the file comment), by feature name.
std::vector<double> KickInputScales(const KickMdp& mdp);

/// Fresh value nets for `mdp`: NumNets() nets Mlp(NumFeatures(), {hidden}, 1, tanh, logistic)
/// with KickInputScales, initialised in order from one rl::Rng(seed).
std::vector<rl::Net> MakeKickNets(const KickMdp& mdp, int hidden, double init_range, uint64_t seed);

/// True if class c can reach S+ under `params` (v* - speed_tolerance <= ball_speed_max); the
/// 3.0 class cannot under the paper preset (ball_speed_max 2.7).
bool KickClassFeasible(const sim::Params& params, int speed_class);

/// Runs (or resumes) a training run; see the file comment. Throws sim::ParamsError (bad preset
/// or conf, "file:line: ..."), rl::FileError (unreadable or corrupt checkpoint, unwritable
/// output; names the file) or KickTrainError (bad settings, infeasible class, a checkpoint from
/// other settings or physics; names the checkpoint).
KickTrainResult TrainKick(const KickTrainSettings& settings,
                          const KickTrainCallbacks& callbacks = {});

}  // namespace stormer::skills
