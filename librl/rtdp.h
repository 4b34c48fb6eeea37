// RTDP with a neural value function and one-step model lookahead, the Brainstormers' 2000
// learning procedure (METHODS.md section 2; Barto, Bradtke & Singh 1995 for RTDP):
//
//   for each learning cycle, for each of trials_per_cycle trials:
//     s <- Reset(seed of (cycle, trial)); t <- 0
//     while s is not terminal and t < t_max:
//       q_a <- c(s, a, M(s, a)) + J(M(s, a)) for every action a   (Lookahead)
//       y <- min_a q_a;  UPDATE(J, s, y)                           (one "update")
//       a* <- argmin_a q_a, replaced by a random action with probability eps
//       s <- Step(s, a*) (noisy); t <- t + 1
//
// UPDATE is either online (one backprop step on E = (J(s) - y)^2 / 2 per visited state, the 2000
// default) or cycle-batch (collect every (s, y) of the cycle with the cycle's frozen nets, then E
// epochs of Rprop on that set). Timeouts just cut the trial (no terminal backup), unless
// timeout_target is set: then the state the trial was cut in is backed up with it. Optionally the
// fresh nets are first fitted to output c_step on random start states ("optimistic" initial J).
//
// Randomness and determinism: the start state of trial n in cycle c comes from
// Reset(DeriveSeed(seed, c, n)); its noise and exploration draw from Rngs seeded with that trial
// seed on fixed streams; noisy lookahead samples from DeriveSeed(trial seed, step). Online mode is
// sequential across trials and parallel inside each lookahead; cycle-batch mode runs the trials of
// a cycle in parallel, gathers their patterns in trial order and fits with the deterministic batch
// gradient of fit.h. Either way the weights are bit-identical for any number of OpenMP threads,
// and a run resumed from a checkpoint ends exactly where an uninterrupted run does.
#pragma once

#include <omp.h>

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "librl/binary_io.h"
#include "librl/checkpoint.h"
#include "librl/fit.h"
#include "librl/lookahead.h"
#include "librl/loop_errors.h"
#include "librl/mdp.h"
#include "librl/net.h"
#include "librl/optimizer.h"
#include "librl/rng.h"

namespace stormer::rl {

// How RTDP updates the value nets.
enum class RtdpUpdate : uint8_t {
  kOnline = 0,      // One backprop step per backed-up state, immediately (METHODS.md 2 default).
  kCycleBatch = 1,  // Collect the cycle's (features, target) patterns, then Rprop epochs.
};

// RTDP settings. Defaults follow METHODS.md section 2.
struct RtdpSettings {
  uint64_t seed = 1;            // Root seed: start states, noise, exploration.
  int trials_per_cycle = 2000;  // Trials (start states) per learning cycle [P].
  int max_steps = 0;            // Steps per trial (t_max); 0 takes mdp.MaxSteps().
  double epsilon = 0.0;         // Probability of replacing the greedy action by a random one.
  RtdpUpdate update = RtdpUpdate::kOnline;  // Update mode.
  BackpropSettings backprop;  // Online mode: lr 0.1 (slow kick) .. 0.3 (2.5 kick), momentum 0.
  RpropSettings rprop;        // Cycle-batch mode and pre-training: Rprop settings.
  int rprop_epochs = 50;      // Cycle-batch mode: Rprop epochs per cycle.
  bool reset_rprop_each_cycle = true;  // Cycle-batch: fresh Rprop step sizes every cycle.
  double target_max = std::numeric_limits<double>::infinity();  // Targets clipped to <= this.
  // Timeouts: < 0 just cuts the trial (METHODS.md 2). >= 0 also backs up the state the trial was
  // cut in with this target (e.g. 1, the failure value: evaluation counts a timeout as a
  // failure). Without it, a greedy policy that dawdles in a region the net values optimistically
  // never sees the cost of the timeout: its own targets c_step + J stay low.
  double timeout_target = -1.0;
  LookaheadSettings lookahead;    // Lookahead (model vs noisy samples, terminal convention).
  int pretrain_epochs = 0;        // Optimistic pre-training: Rprop epochs (0 = off).
  int pretrain_states = 2000;     // Optimistic pre-training: random start states used.
  double pretrain_target = -1.0;  // Optimistic pre-training target; < 0 means mdp.StepCost().
};

// Fingerprint of every result-relevant setting (stored in checkpoints).
uint64_t SettingsHash(const RtdpSettings& settings);

// What happened in one learning cycle.
struct RtdpCycleStats {
  int64_t cycle = 0;       // Index of the cycle (0-based).
  int trials = 0;          // Trials run.
  int successes = 0;       // Trials ending in S+ (noisy steps, exploration on).
  int failures = 0;        // Trials ending in S-.
  int timeouts = 0;        // Trials cut at max_steps.
  int64_t steps = 0;       // Real (noisy) steps taken.
  int64_t updates = 0;     // States backed up in this cycle.
  double mean_target = 0;  // Mean RTDP target y of this cycle.
  double train_error = 0;  // Cycle-batch: E / patterns after the Rprop epochs (0 online).
};

// Stream ids of the per-trial generators.
inline constexpr uint64_t kRtdpStepStream = 0x53544550;     // "STEP": noisy real steps.
inline constexpr uint64_t kRtdpExploreStream = 0x45585052;  // "EXPR": exploration.
// DeriveSeed tag of the optimistic pre-training start states.
inline constexpr uint64_t kRtdpPretrainTag = 0x50524554;  // "PRET"

// The RTDP trainer for an MDP type M (see the file comment).
template <Mdp M>
class Rtdp {
 public:
  using State = typename M::State;

  // Trains *nets* (CheckValueNets(mdp, nets) must hold) on *mdp*, which must outlive this object.
  // Throws std::invalid_argument on bad nets or settings.
  Rtdp(const M* mdp, std::vector<Net> nets, const RtdpSettings& settings)
      : mdp_(mdp), nets_(std::move(nets)), settings_(settings) {
    CheckValueNets(*mdp_, nets_);
    if (settings_.trials_per_cycle < 1) throw std::invalid_argument("Rtdp: trials_per_cycle < 1");
    if (settings_.max_steps < 0 || settings_.rprop_epochs < 0 || settings_.pretrain_epochs < 0 ||
        settings_.pretrain_states < 0 || settings_.lookahead.noisy_samples < 0) {
      throw std::invalid_argument("Rtdp: negative count in settings");
    }
    for (const Net& net : nets_) {
      backprop_.emplace_back(net.num_params(), settings_.backprop);
      rprop_.emplace_back(net.num_params(), settings_.rprop);
    }
  }

  // Runs the optimistic pre-training now if it is enabled and has not run yet (RunCycle calls
  // this first; call it yourself to inspect the pre-trained nets).
  void PretrainIfNeeded() {
    if (!pretrained_ && settings_.pretrain_epochs > 0) Pretrain();
    pretrained_ = true;
  }

  // Runs one learning cycle (optimistic pre-training first, once, if enabled).
  RtdpCycleStats RunCycle() {
    PretrainIfNeeded();
    RtdpCycleStats stats =
        settings_.update == RtdpUpdate::kOnline ? RunOnlineCycle() : RunBatchCycle();
    stats.cycle = cycle_;
    ++cycle_;
    return stats;
  }

  // Completed learning cycles.
  int64_t cycle() const { return cycle_; }
  // States backed up so far (the paper's "updates").
  int64_t updates() const { return updates_; }
  // Trials and real (noisy) steps run so far.
  int64_t trials() const { return trials_; }
  int64_t steps() const { return steps_; }
  // Model successors (or noisy lookahead samples) evaluated so far.
  int64_t model_calls() const { return model_calls_; }
  // The value nets.
  const std::vector<Net>& nets() const { return nets_; }
  const RtdpSettings& settings() const { return settings_; }

  // A snapshot from which RestoreCheckpoint resumes bit-identically.
  TrainerCheckpoint MakeCheckpoint() const {
    TrainerCheckpoint checkpoint;
    checkpoint.trainer = "rtdp";
    checkpoint.settings_hash = SettingsHash(settings_);
    checkpoint.nets = nets_;
    ByteWriter out;
    out.I64(cycle_);
    out.I64(updates_);
    out.I64(trials_);
    out.I64(steps_);
    out.I64(model_calls_);
    out.U8(pretrained_ ? 1 : 0);
    out.U32(static_cast<uint32_t>(nets_.size()));
    for (size_t i = 0; i < nets_.size(); ++i) {
      backprop_[i].Save(&out);
      rprop_[i].Save(&out);
    }
    checkpoint.state = out.Take();
    return checkpoint;
  }

  // Restores a snapshot made by MakeCheckpoint of a trainer with the same settings and net
  // topologies; throws FileError (naming checkpoint.source) otherwise. All or nothing.
  void RestoreCheckpoint(const TrainerCheckpoint& checkpoint) {
    CheckCheckpointCompatible(checkpoint, "rtdp", SettingsHash(settings_), nets_);
    ByteReader in(checkpoint.state, checkpoint.source);
    const int64_t cycle = in.I64();
    const int64_t updates = in.I64();
    const int64_t trials = in.I64();
    const int64_t steps = in.I64();
    const int64_t model_calls = in.I64();
    const bool pretrained = in.U8() != 0;
    if (in.U32() != nets_.size()) in.Fail("optimizer count differs from the net count");
    std::vector<Backprop> backprop = backprop_;
    std::vector<Rprop> rprop = rprop_;
    for (size_t i = 0; i < nets_.size(); ++i) {
      backprop[i].Load(&in);
      rprop[i].Load(&in);
    }
    in.ExpectEnd();
    if (cycle < 0 || updates < 0 || trials < 0 || steps < 0 || model_calls < 0) {
      in.Fail("negative counter");
    }
    cycle_ = cycle;
    updates_ = updates;
    trials_ = trials;
    steps_ = steps;
    model_calls_ = model_calls;
    pretrained_ = pretrained;
    backprop_ = std::move(backprop);
    rprop_ = std::move(rprop);
    nets_ = checkpoint.nets;
  }

  // MakeCheckpoint + SaveCheckpoint (atomic), with the caller's Params hash and metadata.
  void SaveCheckpointFile(const std::string& path, uint64_t params_hash = 0,
                          std::vector<std::pair<std::string, std::string>> metadata = {}) const {
    SaveTrainerCheckpoint(*this, path, params_hash, std::move(metadata));
  }

  // LoadCheckpoint + RestoreCheckpoint; returns the checkpoint (e.g. to check its params_hash).
  TrainerCheckpoint LoadCheckpointFile(const std::string& path) {
    return LoadTrainerCheckpoint(this, path);
  }

 private:
  // Per-thread scratch: a lookahead and buffers for one trial.
  struct Worker {
    Worker(const M* mdp, const LookaheadSettings& settings)
        : lookahead(mdp, settings), features(mdp->NumFeatures(), 1), target(1, 1) {}
    Lookahead<M> lookahead;
    Eigen::MatrixXd features;
    Eigen::MatrixXd target;
    Eigen::VectorXd grad;
    NetWorkspace ws;
  };

  // Patterns and outcome of one trial (cycle-batch mode).
  struct TrialRecord {
    std::vector<double> features;  // NumFeatures() per pattern, pattern after pattern.
    std::vector<double> targets;
    std::vector<int> nets;
    Terminal outcome = Terminal::kNone;
    int steps = 0;
    int64_t model_calls = 0;
  };

  int MaxSteps() const { return settings_.max_steps > 0 ? settings_.max_steps : mdp_->MaxSteps(); }

  void EnsureWorkers(int count) {
    while (static_cast<int>(workers_.size()) < count) {
      workers_.push_back(std::make_unique<Worker>(mdp_, settings_.lookahead));
    }
  }

  // Backs up state s with target y: online, one backprop step; otherwise a recorded pattern.
  void Backup(const State& s, double y, bool online, Worker* w, TrialRecord* record) {
    const int k = NetIndexOf(*mdp_, s);
    mdp_->Features(s, w->features.data());
    if (online) {
      Net& net = nets_[k];
      w->grad.setZero(net.num_params());
      w->target(0, 0) = y;
      net.AccumulateGradient(w->features, w->target, w->grad, &w->ws);
      backprop_[k].Step(w->grad, net.mutable_params());
      ++updates_;
    } else {
      record->features.insert(record->features.end(), w->features.data(),
                              w->features.data() + mdp_->NumFeatures());
    }
    record->targets.push_back(y);
    record->nets.push_back(k);
  }

  // Runs one trial. Online: updates the nets after every backup. Otherwise: records patterns.
  void RunTrial(uint64_t trial_seed, bool online, Worker* w, TrialRecord* record) {
    const int max_steps = MaxSteps();
    const int actions = mdp_->NumActions();
    Rng step_rng(trial_seed, kRtdpStepStream);
    Rng explore_rng(trial_seed, kRtdpExploreStream);
    State s = mdp_->Reset(trial_seed);
    State next;
    const int64_t calls_before = w->lookahead.model_calls();
    record->outcome = Terminal::kNone;
    record->steps = 0;
    for (int t = 0; t < max_steps; ++t) {
      const Terminal terminal = mdp_->Classify(s);
      if (terminal != Terminal::kNone) {
        record->outcome = terminal;
        break;
      }
      int action =
          w->lookahead.Evaluate(nets_, s, DeriveSeed(trial_seed, static_cast<uint64_t>(t)));
      Backup(s, std::min(w->lookahead.best_q(), settings_.target_max), online, w, record);
      if (settings_.epsilon > 0.0 && explore_rng.Bernoulli(settings_.epsilon)) {
        action = explore_rng.UniformInt(actions);
      }
      mdp_->Step(s, action, &step_rng, &next);
      std::swap(s, next);
      ++record->steps;
      if (t + 1 == max_steps) record->outcome = mdp_->Classify(s);
    }
    if (settings_.timeout_target >= 0.0 && record->steps == max_steps &&
        record->outcome == Terminal::kNone) {
      Backup(s, std::min(settings_.timeout_target, settings_.target_max), online, w, record);
    }
    record->model_calls = w->lookahead.model_calls() - calls_before;
  }

  // Adds a finished trial's outcome to the cycle statistics.
  static void Count(const TrialRecord& r, RtdpCycleStats* stats) {
    ++stats->trials;
    stats->steps += r.steps;
    if (r.outcome == Terminal::kSuccess) {
      ++stats->successes;
    } else if (r.outcome == Terminal::kFailure) {
      ++stats->failures;
    } else {
      ++stats->timeouts;
    }
  }

  RtdpCycleStats RunOnlineCycle() {
    EnsureWorkers(1);
    Worker* w = workers_[0].get();
    RtdpCycleStats stats;
    TrialRecord record;
    double target_sum = 0.0;
    int64_t patterns = 0;
    for (int n = 0; n < settings_.trials_per_cycle; ++n) {
      record.targets.clear();
      record.nets.clear();
      RunTrial(DeriveSeed(settings_.seed, static_cast<uint64_t>(cycle_), static_cast<uint64_t>(n)),
               /*online=*/true, w, &record);
      Count(record, &stats);
      for (double y : record.targets) target_sum += y;
      patterns += static_cast<int64_t>(record.targets.size());
      model_calls_ += record.model_calls;
    }
    stats.updates = patterns;
    stats.mean_target = patterns > 0 ? target_sum / static_cast<double>(patterns) : 0.0;
    trials_ += stats.trials;
    steps_ += stats.steps;
    return stats;
  }

  RtdpCycleStats RunBatchCycle() {
    const int trials = settings_.trials_per_cycle;
    const int threads = omp_in_parallel() ? 1 : std::max(1, omp_get_max_threads());
    EnsureWorkers(threads);
    records_.resize(static_cast<size_t>(trials));
    LoopErrors errors;  // e.g. a start sampler that gives up: rethrown after the region
#pragma omp parallel for schedule(dynamic, 1) if (threads > 1)
    for (int n = 0; n < trials; ++n) {
      try {
        TrialRecord& record = records_[static_cast<size_t>(n)];
        record.features.clear();
        record.targets.clear();
        record.nets.clear();
        Worker* w =
            workers_[static_cast<size_t>(omp_in_parallel() ? omp_get_thread_num() : 0)].get();
        RunTrial(
            DeriveSeed(settings_.seed, static_cast<uint64_t>(cycle_), static_cast<uint64_t>(n)),
            /*online=*/false, w, &record);
      } catch (...) {
        errors.Capture(n);
      }
    }
    errors.Rethrow();
    // Gather in trial order.
    RtdpCycleStats stats;
    const int features = mdp_->NumFeatures();
    const int num_nets = static_cast<int>(nets_.size());
    std::vector<int> counts(static_cast<size_t>(num_nets), 0);
    double target_sum = 0.0;
    int64_t patterns = 0;
    for (const TrialRecord& r : records_) {
      Count(r, &stats);
      for (int k : r.nets) ++counts[static_cast<size_t>(k)];
      for (double y : r.targets) target_sum += y;
      patterns += static_cast<int64_t>(r.targets.size());
      model_calls_ += r.model_calls;
    }
    datasets_.resize(static_cast<size_t>(num_nets));
    for (int k = 0; k < num_nets; ++k) {
      datasets_[k].inputs.resize(features, counts[k]);
      datasets_[k].targets.resize(1, counts[k]);
      datasets_[k].weights.resize(0);
    }
    std::vector<int> fill(static_cast<size_t>(num_nets), 0);
    for (const TrialRecord& r : records_) {
      for (size_t p = 0; p < r.targets.size(); ++p) {
        const int k = r.nets[p];
        Dataset& d = datasets_[static_cast<size_t>(k)];
        const int j = fill[static_cast<size_t>(k)]++;
        for (int f = 0; f < features; ++f) d.inputs(f, j) = r.features[p * features + f];
        d.targets(0, j) = r.targets[p];
      }
    }
    double error = 0.0;
    for (int k = 0; k < num_nets; ++k) {
      if (counts[k] == 0) continue;
      if (settings_.reset_rprop_each_cycle) rprop_[k].Reset();
      error += FitRprop(datasets_[k], settings_.rprop_epochs, &nets_[k], &rprop_[k], &engine_);
    }
    stats.updates = patterns;
    stats.mean_target = patterns > 0 ? target_sum / static_cast<double>(patterns) : 0.0;
    stats.train_error = patterns > 0 ? error / static_cast<double>(patterns) : 0.0;
    updates_ += patterns;
    trials_ += stats.trials;
    steps_ += stats.steps;
    return stats;
  }

  // Fits every fresh net to the optimistic target on random non-terminal start states.
  void Pretrain() {
    const double target =
        settings_.pretrain_target >= 0.0 ? settings_.pretrain_target : mdp_->StepCost();
    const int features = mdp_->NumFeatures();
    const int num_nets = static_cast<int>(nets_.size());
    std::vector<std::vector<double>> inputs(static_cast<size_t>(num_nets));
    std::vector<double> x(static_cast<size_t>(features));
    for (int i = 0; i < settings_.pretrain_states; ++i) {
      const State s =
          mdp_->Reset(DeriveSeed(settings_.seed, kRtdpPretrainTag, static_cast<uint64_t>(i)));
      if (mdp_->Classify(s) != Terminal::kNone) continue;
      mdp_->Features(s, x.data());
      std::vector<double>& in = inputs[static_cast<size_t>(NetIndexOf(*mdp_, s))];
      in.insert(in.end(), x.begin(), x.end());
    }
    for (int k = 0; k < num_nets; ++k) {
      const int n = static_cast<int>(inputs[k].size()) / std::max(1, features);
      if (n == 0) continue;
      Dataset d;
      d.inputs = Eigen::Map<const Eigen::MatrixXd>(inputs[k].data(), features, n);
      d.targets = Eigen::MatrixXd::Constant(1, n, target);
      Rprop rprop(nets_[k].num_params(), settings_.rprop);
      FitRprop(d, settings_.pretrain_epochs, &nets_[k], &rprop, &engine_);
    }
  }

  const M* mdp_;
  std::vector<Net> nets_;
  RtdpSettings settings_;
  std::vector<Backprop> backprop_;  // Online mode, one per net.
  std::vector<Rprop> rprop_;        // Cycle-batch mode, one per net.
  int64_t cycle_ = 0;
  int64_t updates_ = 0;
  int64_t trials_ = 0;
  int64_t steps_ = 0;
  int64_t model_calls_ = 0;
  bool pretrained_ = false;
  // Scratch (not part of the trainer state).
  std::vector<std::unique_ptr<Worker>> workers_;
  std::vector<TrialRecord> records_;
  std::vector<Dataset> datasets_;
  BatchGradient engine_;
};

}  // namespace stormer::rl
