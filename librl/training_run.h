// The training run shared by every trainer (METHODS.md 2, 5, 7): learning cycles of an RTDP or
// fitted-value-iteration trainer, each followed by the greedy policy's evaluation on the held-out
// progress set, a learning-curve point, an atomic checkpoint (trainer state, the run's settings
// and the curve), a progress report and a poll of the stop flag (Ctrl-C); at the end (or on a
// stop) the net file, the curve CSV and the curve SVG, all written atomically.
//
// A fresh run refuses to start when its checkpoint file exists (rl::RefuseExistingCheckpoint):
// it would overwrite an earlier run's state; resume it or remove the file.
//
// Resuming loads the checkpoint, refuses one of another kind, other physics (params hash) or
// other settings (the caller's check, normally rl::CheckSettingsMatch over its settings table),
// restores the trainer and the curve, and continues: training randomness depends only on
// (seed, cycle, trial) and evaluation only on its fixed seeds, so a resumed run ends with exactly
// the weights of an uninterrupted one.
//
// A trainer whose cycles are long may stop inside one: its RunTrainerCycle polls the stop flag and
// returns a report with `partial` set; the run then writes a checkpoint of the unfinished cycle
// (no curve point; the cycle's time so far kept in the checkpoint) and stops. Resumed, the
// trainer continues that cycle from its own checkpoint state and the cycle's time adds up.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "libio/output_claim.h"
#include "librl/binary_io.h"
#include "librl/checkpoint.h"
#include "librl/eval.h"
#include "librl/fitted_value_iteration.h"
#include "librl/learning_curve.h"
#include "librl/net.h"
#include "librl/net_file.h"
#include "librl/rtdp.h"
#include "librl/settings_table.h"

namespace stormer::rl {

// One learning cycle's report, whatever the trainer.
struct TrainerCycleReport {
  int64_t updates = 0;         // States backed up / patterns fitted in this cycle.
  double train_success = 0.0;  // Fraction of the cycle's training trials ending in S+ (RTDP).
  bool partial = false;        // Stopped inside the cycle (by the stop flag), which is unfinished.
};

// The trainer adapters: run one cycle (a trainer may poll `stop` inside it; RTDP and fitted
// value iteration run whole cycles), count completed cycles.
template <Mdp M>
TrainerCycleReport RunTrainerCycle(Rtdp<M>* rtdp, const std::atomic<bool>* /*stop*/) {
  const RtdpCycleStats stats = rtdp->RunCycle();
  return {stats.updates,
          stats.trials > 0 ? static_cast<double>(stats.successes) / stats.trials : 0.0};
}
template <Mdp M>
int64_t TrainerCycles(const Rtdp<M>& rtdp) {
  return rtdp.cycle();
}
template <Mdp M>
TrainerCycleReport RunTrainerCycle(FittedValueIteration<M>* fvi,
                                   const std::atomic<bool>* /*stop*/) {
  const FviLoopStats stats = fvi->RunLoop();
  return {stats.patterns, 0.0};
}
template <Mdp M>
int64_t TrainerCycles(const FittedValueIteration<M>& fvi) {
  return fvi.loop();
}

// The evaluation of the current nets on the progress set.
struct ProgressEvaluation {
  SuccessSummary summary;
  std::vector<double> extra;  // Values of the curve's extra columns.
};

// What a training run needs besides the trainer.
struct TrainingRunSpec {
  int cycles = 1;                  // Learning cycles to complete (a resumed run continues).
  std::string out;                 // Net file path.
  std::string checkpoint;          // Checkpoint path (written after every cycle).
  std::string curve_csv;           // Learning-curve CSV path.
  std::string curve_svg;           // Learning-curve SVG path.
  bool resume = false;             // Continue from `checkpoint`.
  std::string kind = "trainer";    // Checkpoint metadata key marking this run's kind.
  std::string kind_version = "1";  // Its value (layout version).
  uint64_t params_hash = 0;        // The physics the run trains under (opaque).
  std::string params_label;        // How to name that physics in messages (a preset).
  Metadata resume_metadata;        // Stored in the checkpoint (the run's settings).
  // Checks a checkpoint's metadata against this run's settings; throws (naming the file) if it
  // may not be resumed. Default: every resume_metadata pair must match.
  std::function<void(const Metadata&, const std::string& file)> check_resume;
  std::vector<std::string> extra_columns;  // Extra curve columns (ProgressEvaluation::extra).
  // Keep the best cycle: the net file holds the nets of the cycle with the highest progress-set
  // rate (the earliest of equals) instead of the last one's; the progress set then serves as a
  // validation set, so figures must come from another held-out set.
  bool keep_best = false;
  // Wall time spent before the trainer's first cycle (e.g. a warm start), s: counted in the
  // first cycle's time, so that the curve's seconds are the whole cost of learning.
  double setup_seconds = 0.0;
  CurvePlot plot;  // SVG title, axis label, reference lines.
  // Files the run reads (a conf file, ...), refused as outputs; those that do not exist are
  // ignored.
  std::vector<io::RunFile> inputs;
  // The caller's claim on the run's files (ClaimTrainingFiles), taken before its own set-up
  // work; when null, RunTraining takes it itself.
  const io::OutputClaim* claim = nullptr;
};

// Claims the run's net file, checkpoint and curves (as --out, --checkpoint, --curve-csv and
// --curve-svg) against spec.inputs; see the file comment. Throws FileError.
inline io::OutputClaim ClaimTrainingFiles(const TrainingRunSpec& spec) {
  return io::OutputClaim::Claim({{"--out", spec.out},
                                 {"--checkpoint", spec.checkpoint},
                                 {"--curve-csv", spec.curve_csv},
                                 {"--curve-svg", spec.curve_svg}},
                                spec.inputs);
}

// Hooks into a run. Both optional.
struct TrainingCallbacks {
  // Called after every learning cycle, once its checkpoint is written.
  std::function<void(const CurvePoint&)> progress;
  // Polled after every cycle (after the checkpoint): when true the run stops there, writes the
  // net file and the curve, and returns with stopped = true. Safe to set from a signal handler.
  const std::atomic<bool>* stop = nullptr;
};

// What a run did.
struct TrainingRunResult {
  bool stopped = false;           // Ended by the stop flag before `cycles`.
  bool resumed = false;           // Started from a checkpoint.
  int64_t cycles_done = 0;        // Learning cycles completed (including resumed ones).
  int64_t updates = 0;            // Updates so far (including resumed ones).
  std::vector<CurvePoint> curve;  // One point per completed cycle.
  double wall_seconds = 0.0;      // Wall time, across resumes, s.
  int selected_cycle = 0;         // The cycle whose nets were written (keep_best), else the last.
  std::vector<Net> nets;          // Those nets.
};

// A mismatched checkpoint or an inconsistent one (what() names the file).
class TrainingRunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Runs (or resumes) the training; see the file comment. `evaluate` values the nets on the progress
// set; `net_file` builds the net file from the nets to write, the curve, the curve point of the
// cycle those nets come from (the last, or the best with keep_best) and whether the run
// completed.
// Throws FileError (unreadable or corrupt checkpoint, an existing checkpoint on a fresh run,
// unwritable output), TrainingRunError or what check_resume throws.
template <typename Trainer>
TrainingRunResult RunTraining(
    Trainer* trainer, const TrainingRunSpec& spec,
    const std::function<ProgressEvaluation(const std::vector<Net>&)>& evaluate,
    const std::function<NetFile(const std::vector<Net>&, const std::vector<CurvePoint>&,
                                const CurvePoint& selected, bool complete)>& net_file,
    const TrainingCallbacks& callbacks = {}) {
  using Clock = std::chrono::steady_clock;
  TrainingRunResult result;
  std::vector<CurvePoint>& curve = result.curve;
  // keep_best: the best cycle so far and its nets (in the checkpoint as an encoded net file).
  int best_cycle = 0;
  double best_rate = -1.0;
  std::vector<Net> best_nets;
  Metadata resume_checkpoint_metadata;
  io::OutputClaim own_claim;
  if (spec.claim == nullptr) own_claim = ClaimTrainingFiles(spec);
  if (!spec.resume) RefuseExistingCheckpoint(spec.checkpoint);
  if (spec.resume) {
    const TrainerCheckpoint ckpt = LoadCheckpoint(spec.checkpoint);
    const std::string& file = spec.checkpoint;
    if (MetadataValue(ckpt.metadata, spec.kind) != spec.kind_version) {
      throw TrainingRunError(file + ": not a " + spec.kind + " checkpoint (no '" + spec.kind +
                             "' metadata); refusing to resume");
    }
    if (ckpt.params_hash != spec.params_hash) {
      throw TrainingRunError(file + ": written under other physics (preset '" +
                             MetadataValue(ckpt.metadata, "preset", "?") + "', params hash " +
                             HexText(ckpt.params_hash) + "), this run uses '" + spec.params_label +
                             "' (params hash " + HexText(spec.params_hash) +
                             "); refusing to resume");
    }
    if (spec.check_resume) {
      spec.check_resume(ckpt.metadata, file);
    } else {
      for (const auto& [key, value] : spec.resume_metadata) {
        const std::string stored = MetadataValue(ckpt.metadata, key, "<none>");
        if (stored != value) {
          throw TrainingRunError(file + ": written with " + key + " = " + Clip(stored) +
                                 ", this run has " + key + " = " + Clip(value) +
                                 "; refusing to resume with other settings");
        }
      }
    }
    trainer->RestoreCheckpoint(ckpt);
    resume_checkpoint_metadata = ckpt.metadata;
    if (spec.keep_best && !MetadataValue(ckpt.metadata, "best_nets").empty()) {
      try {
        best_cycle = ParseSettingNumber<int>(MetadataValue(ckpt.metadata, "best_cycle"), 1,
                                             static_cast<int>(TrainerCycles(*trainer)));
        best_rate = ParseSettingNumber<double>(MetadataValue(ckpt.metadata, "best_rate"), 0.0, 1.0);
      } catch (const SettingError& e) {
        throw TrainingRunError(file + ": bad best-cycle record: " + e.what());
      }
      best_nets =
          DecodeNetFile(MetadataValue(ckpt.metadata, "best_nets"), file + " (best nets)").nets;
    }
    curve =
        ParseCurveCsv(MetadataValue(ckpt.metadata, "curve"), spec.extra_columns, file + " (curve)");
    if (static_cast<int64_t>(curve.size()) != TrainerCycles(*trainer)) {
      throw TrainingRunError(file + ": learning curve has " + std::to_string(curve.size()) +
                             " points for " + std::to_string(TrainerCycles(*trainer)) + " cycles");
    }
    result.resumed = true;
  }

  double seconds_before = curve.empty() ? 0.0 : curve.back().seconds;
  double pending_setup = curve.empty() ? spec.setup_seconds : 0.0;
  // The time already spent in an unfinished cycle (a checkpoint written inside it).
  double partial_before = 0.0;
  if (result.resumed) {
    const std::string partial = MetadataValue(resume_checkpoint_metadata, "partial_seconds");
    if (!partial.empty()) {
      try {
        partial_before = ParseSettingNumber<double>(partial, 0.0, 1e12);
      } catch (const SettingError& e) {
        throw TrainingRunError(spec.checkpoint + ": bad partial_seconds: " + e.what());
      }
    }
    seconds_before += partial_before;
  }
  const Clock::time_point run_start = Clock::now();
  while (TrainerCycles(*trainer) < spec.cycles) {
    const Clock::time_point cycle_start = Clock::now();
    const TrainerCycleReport report = RunTrainerCycle(trainer, callbacks.stop);
    if (report.partial) {
      // Stopped inside the cycle: the same checkpoint as after the last cycle, plus the
      // unfinished cycle's trainer state and its time so far.
      Metadata metadata = {{spec.kind, spec.kind_version}};
      for (const auto& kv : spec.resume_metadata) metadata.push_back(kv);
      metadata.emplace_back("curve", CurveCsv(curve, spec.extra_columns, /*exact=*/true));
      if (spec.keep_best && !best_nets.empty()) {
        NetFile best;
        best.nets = best_nets;
        metadata.emplace_back("best_nets", EncodeNetFile(best));
        metadata.emplace_back("best_cycle", std::to_string(best_cycle));
        metadata.emplace_back("best_rate", ExactText(best_rate));
      }
      const double spent = partial_before + pending_setup +
                           std::chrono::duration<double>(Clock::now() - cycle_start).count();
      metadata.emplace_back("partial_seconds", ExactText(spent));
      trainer->SaveCheckpointFile(spec.checkpoint, spec.params_hash, std::move(metadata));
      result.stopped = true;
      break;
    }
    pending_setup += partial_before;
    partial_before = 0.0;
    for (const Net& net : trainer->nets()) {
      if (!net.params().allFinite()) {
        throw TrainingRunError(spec.checkpoint + ": not written: training diverged in cycle " +
                               std::to_string(TrainerCycles(*trainer)) +
                               " (a weight is not finite; lower the learning rate); the last "
                               "checkpoint holds the previous cycle");
      }
    }
    const ProgressEvaluation eval = evaluate(trainer->nets());
    CurvePoint p;
    p.cycle = static_cast<int>(TrainerCycles(*trainer));
    p.updates = (curve.empty() ? 0 : curve.back().updates) + report.updates;
    p.progress = eval.summary;
    p.extra = eval.extra;
    p.train_success = report.train_success;
    const Clock::time_point now = Clock::now();
    p.cycle_seconds = pending_setup + std::chrono::duration<double>(now - cycle_start).count();
    p.seconds = seconds_before + spec.setup_seconds * (result.resumed ? 0.0 : 1.0) +
                std::chrono::duration<double>(now - run_start).count();
    pending_setup = 0.0;
    curve.push_back(p);
    if (spec.keep_best && p.progress.rate > best_rate) {
      best_rate = p.progress.rate;
      best_cycle = p.cycle;
      best_nets = trainer->nets();
    }
    Metadata metadata = {{spec.kind, spec.kind_version}};
    for (const auto& kv : spec.resume_metadata) metadata.push_back(kv);
    metadata.emplace_back("curve", CurveCsv(curve, spec.extra_columns, /*exact=*/true));
    if (spec.keep_best) {
      NetFile best;
      best.nets = best_nets;
      metadata.emplace_back("best_nets", EncodeNetFile(best));
      metadata.emplace_back("best_cycle", std::to_string(best_cycle));
      metadata.emplace_back("best_rate", ExactText(best_rate));
    }
    trainer->SaveCheckpointFile(spec.checkpoint, spec.params_hash, std::move(metadata));
    if (callbacks.progress) callbacks.progress(p);
    if (callbacks.stop != nullptr && callbacks.stop->load() &&
        TrainerCycles(*trainer) < spec.cycles) {
      result.stopped = true;
      break;
    }
  }

  result.nets = trainer->nets();
  result.selected_cycle = static_cast<int>(TrainerCycles(*trainer));
  if (spec.keep_best && !best_nets.empty()) {
    result.nets = best_nets;
    result.selected_cycle = best_cycle;
  }
  const CurvePoint selected =
      result.selected_cycle >= 1 && result.selected_cycle <= static_cast<int>(curve.size())
          ? curve[static_cast<size_t>(result.selected_cycle - 1)]
          : CurvePoint{};
  SaveNetFile(spec.out, net_file(result.nets, curve, selected, !result.stopped));
  WriteFileAtomic(spec.curve_csv, CurveCsv(curve, spec.extra_columns));
  WriteFileAtomic(spec.curve_svg, CurveSvg(curve, spec.plot));
  result.cycles_done = TrainerCycles(*trainer);
  result.updates = curve.empty() ? 0 : curve.back().updates;
  result.wall_seconds = curve.empty() ? 0.0 : curve.back().seconds;
  return result;
}

}  // namespace stormer::rl
