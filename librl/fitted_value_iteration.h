// Model-based fitted value iteration for moves (METHODS.md section 5, the Brainstormers' own
// learning code for intercept and go-to-position):
//
//   for loop = 1 .. L:
//     S <- N states (sampled from Reset, or a fixed list given by SetStates)
//     y(s) <- 0 if s in S+, 1 if s in S-, else min_a [c(s, a, M(s, a)) + J_old(M(s, a))]
//             optionally y <- min(y, (loop + 1) * c_step) and y <- min(y, target_max)
//     J_new <- re-initialised nets (uniform +-init_range), Rprop `epochs` epochs on {(s, y)}
//
// The lookahead is the one of lookahead.h, so the backup convention is the same as in RTDP
// (c = 0 into S+; set LookaheadSettings::charge_step_on_terminal for the literal section-5
// formula c_step + min_a J_old). Targets are computed in parallel over states (bit-identical for
// any thread count); re-initialisation draws from DeriveSeed(seed, loop, net). Terminal states
// among the samples enter the training set with their fixed values when include_terminal_states
// is set (then MDP::Features must accept terminal states).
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

// Fitted value iteration settings (METHODS.md section 5 defaults where given).
struct FviSettings {
  uint64_t seed = 1;                    // Root seed: sampled states and net re-initialisation.
  int num_states = 10000;               // N sampled states per loop (ignored after SetStates).
  bool resample_each_loop = false;      // Fresh states every loop instead of one fixed sample.
  bool include_terminal_states = true;  // Train on sampled S+ / S- states with targets 0 / 1.
  int epochs = 50;                      // Rprop epochs per loop (50 in the Brainstormers' code).
  RpropSettings rprop;                  // Rprop settings (fresh Rprop state every loop).
  bool reinit_each_loop = true;         // Re-initialise the nets every loop (false: warm start);
                                        // a net without patterns in a loop is left unchanged.
  double init_range = 0.5;              // Re-initialisation range r: uniform in [-r, r].
  bool horizon_cap = false;             // Cap non-terminal targets at (loop + 1) * c_step.
  double target_max = std::numeric_limits<double>::infinity();  // Cap, e.g. 0.9.
  LookaheadSettings lookahead;  // Lookahead settings (terminal convention, noisy samples).
};

// Fingerprint of every result-relevant setting (stored in checkpoints).
uint64_t SettingsHash(const FviSettings& settings);

// DeriveSeed tags of sampled states and re-initialisation.
inline constexpr uint64_t kFviStatesTag = 0x46535441;  // "FSTA"
inline constexpr uint64_t kFviInitTag = 0x46494E49;    // "FINI"

// What happened in one loop.
struct FviLoopStats {
  int64_t loop = 0;         // 1-based loop number.
  int patterns = 0;         // Training patterns (states used).
  int terminal_states = 0;  // Sampled states that were terminal.
  double mean_target = 0;   // Mean target.
  double train_error = 0;   // E / patterns after fitting.
};

// The fitted value iteration trainer for an MDP type M.
template <Mdp M>
class FittedValueIteration {
 public:
  using State = typename M::State;

  // *mdp* must outlive this object; *nets* must pass CheckValueNets (they are J_old of loop 1).
  FittedValueIteration(const M* mdp, std::vector<Net> nets, const FviSettings& settings)
      : mdp_(mdp), nets_(std::move(nets)), settings_(settings) {
    CheckValueNets(*mdp_, nets_);
    if (settings_.num_states < 1 || settings_.epochs < 0 || settings_.lookahead.noisy_samples < 0) {
      throw std::invalid_argument("FittedValueIteration: bad counts in settings");
    }
  }

  // Uses *states* (e.g. a regular grid) instead of sampling, from the next loop on. Checkpoints
  // record a fingerprint of them; a resumed trainer must be given the same states.
  void SetStates(std::vector<State> states) {
    if (states.empty()) throw std::invalid_argument("FittedValueIteration: no states");
    fixed_states_ = std::move(states);
    have_fixed_states_ = true;
  }

  // Runs one loop: targets with the current nets, then the fit.
  FviLoopStats RunLoop() {
    const int64_t loop = loop_ + 1;
    const std::vector<State>& states = StatesForLoop();
    const int n = static_cast<int>(states.size());
    const int features = mdp_->NumFeatures();
    const int threads = omp_in_parallel() ? 1 : std::max(1, omp_get_max_threads());
    while (static_cast<int>(lookaheads_.size()) < threads) {
      lookaheads_.push_back(std::make_unique<Lookahead<M>>(mdp_, settings_.lookahead));
    }
    features_.resize(features, n);
    targets_.resize(n);
    net_of_.resize(static_cast<size_t>(n));
    terminal_of_.resize(static_cast<size_t>(n));
    std::vector<int64_t> calls(static_cast<size_t>(threads), 0);
    const double step_cost = mdp_->StepCost();
    const double horizon = static_cast<double>(loop + 1) * step_cost;
    LoopErrors errors;  // rethrown after the region (an exception may not leave it)
#pragma omp parallel for schedule(dynamic, 16) if (threads > 1)
    for (int i = 0; i < n; ++i) {
      try {
        BackUpState(states, i, loop, horizon, &calls);
      } catch (...) {
        errors.Capture(i);
      }
    }
    errors.Rethrow();
    for (int64_t c : calls) model_calls_ += c;
    // Per-net pattern sets in state order.
    FviLoopStats stats;
    stats.loop = loop;
    const int num_nets = static_cast<int>(nets_.size());
    std::vector<int> counts(static_cast<size_t>(num_nets), 0);
    double target_sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const bool terminal = terminal_of_[static_cast<size_t>(i)] != Terminal::kNone;
      if (terminal) ++stats.terminal_states;
      if (terminal && !settings_.include_terminal_states) continue;
      ++counts[static_cast<size_t>(net_of_[static_cast<size_t>(i)])];
      target_sum += targets_[i];
      ++stats.patterns;
    }
    datasets_.resize(static_cast<size_t>(num_nets));
    for (int k = 0; k < num_nets; ++k) {
      datasets_[k].inputs.resize(features, counts[k]);
      datasets_[k].targets.resize(1, counts[k]);
      datasets_[k].weights.resize(0);
    }
    std::vector<int> fill(static_cast<size_t>(num_nets), 0);
    for (int i = 0; i < n; ++i) {
      if (terminal_of_[static_cast<size_t>(i)] != Terminal::kNone &&
          !settings_.include_terminal_states) {
        continue;
      }
      const int k = net_of_[static_cast<size_t>(i)];
      const int j = fill[static_cast<size_t>(k)]++;
      datasets_[k].inputs.col(j) = features_.col(i);
      datasets_[k].targets(0, j) = targets_[i];
    }
    // Fit J_new.
    double error = 0.0;
    for (int k = 0; k < num_nets; ++k) {
      if (counts[k] == 0) continue;  // no pattern for this net: keep it as it is
      if (settings_.reinit_each_loop) {
        Rng rng(DeriveSeed(settings_.seed, kFviInitTag, static_cast<uint64_t>(loop),
                           static_cast<uint64_t>(k)));
        nets_[k].InitUniform(settings_.init_range, &rng);
      }
      Rprop rprop(nets_[k].num_params(), settings_.rprop);
      error += FitRprop(datasets_[k], settings_.epochs, &nets_[k], &rprop, &engine_);
    }
    stats.mean_target = stats.patterns > 0 ? target_sum / stats.patterns : 0.0;
    stats.train_error = stats.patterns > 0 ? error / stats.patterns : 0.0;
    loop_ = loop;
    return stats;
  }

  // Completed loops.
  int64_t loop() const { return loop_; }
  // Model successors (or noisy samples) evaluated so far.
  int64_t model_calls() const { return model_calls_; }
  const std::vector<Net>& nets() const { return nets_; }
  const FviSettings& settings() const { return settings_; }
  // The pattern set of net k built by the last loop (inputs, targets).
  const Dataset& last_dataset(int k) const { return datasets_[static_cast<size_t>(k)]; }

  // A snapshot from which RestoreCheckpoint resumes bit-identically.
  TrainerCheckpoint MakeCheckpoint() const {
    TrainerCheckpoint checkpoint;
    checkpoint.trainer = "fvi";
    checkpoint.settings_hash = SettingsHash(settings_);
    checkpoint.nets = nets_;
    ByteWriter out;
    out.I64(loop_);
    out.I64(model_calls_);
    out.U8(have_fixed_states_ ? 1 : 0);
    out.U64(have_fixed_states_ ? StatesFingerprint(fixed_states_) : 0);
    checkpoint.state = out.Take();
    return checkpoint;
  }

  // Restores a snapshot of a trainer with the same settings, net topologies and (if SetStates
  // was used) the same states; throws FileError otherwise.
  void RestoreCheckpoint(const TrainerCheckpoint& checkpoint) {
    CheckCheckpointCompatible(checkpoint, "fvi", SettingsHash(settings_), nets_);
    ByteReader in(checkpoint.state, checkpoint.source);
    const int64_t loop = in.I64();
    const int64_t model_calls = in.I64();
    const bool fixed = in.U8() != 0;
    const uint64_t fingerprint = in.U64();
    in.ExpectEnd();
    if (loop < 0 || model_calls < 0) in.Fail("negative counter");
    if (fixed != have_fixed_states_ || (fixed && fingerprint != StatesFingerprint(fixed_states_))) {
      in.Fail("the checkpoint was trained on other states (call SetStates with the same states)");
    }
    loop_ = loop;
    model_calls_ = model_calls;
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
  // One state's backup of a loop (features, net, target), the body of its parallel loop.
  void BackUpState(const std::vector<State>& states, int i, int64_t loop, double horizon,
                   std::vector<int64_t>* calls) {
    const State& s = states[static_cast<size_t>(i)];
    const Terminal terminal = mdp_->Classify(s);
    terminal_of_[static_cast<size_t>(i)] = terminal;
    if (terminal != Terminal::kNone && !settings_.include_terminal_states) return;
    net_of_[static_cast<size_t>(i)] = NetIndexOf(*mdp_, s);
    mdp_->Features(s, features_.col(i).data());
    if (terminal == Terminal::kSuccess) {
      targets_[i] = kSuccessValue;
    } else if (terminal == Terminal::kFailure) {
      targets_[i] = kFailureValue;
    } else {
      const int t = omp_in_parallel() ? omp_get_thread_num() : 0;
      Lookahead<M>& look = *lookaheads_[static_cast<size_t>(t)];
      const int64_t before = look.model_calls();
      look.Evaluate(
          nets_, s,
          DeriveSeed(settings_.seed, static_cast<uint64_t>(loop), static_cast<uint64_t>(i)));
      (*calls)[static_cast<size_t>(t)] += look.model_calls() - before;
      double y = look.best_q();
      if (settings_.horizon_cap) y = std::min(y, horizon);
      targets_[i] = std::min(y, settings_.target_max);
    }
  }

  const std::vector<State>& StatesForLoop() {
    if (have_fixed_states_) return fixed_states_;
    const uint64_t round = settings_.resample_each_loop ? static_cast<uint64_t>(loop_ + 1) : 0;
    if (!sampled_valid_ || sampled_round_ != round) {
      sampled_.resize(static_cast<size_t>(settings_.num_states));
      for (int i = 0; i < settings_.num_states; ++i) {
        sampled_[static_cast<size_t>(i)] =
            mdp_->Reset(DeriveSeed(settings_.seed, kFviStatesTag, round, static_cast<uint64_t>(i)));
      }
      sampled_round_ = round;
      sampled_valid_ = true;
    }
    return sampled_;
  }

  // FNV-1a over the classification and features of the states.
  uint64_t StatesFingerprint(const std::vector<State>& states) const {
    ByteWriter out;
    std::vector<double> x(static_cast<size_t>(mdp_->NumFeatures()));
    for (const State& s : states) {
      const Terminal t = mdp_->Classify(s);
      out.U8(static_cast<uint8_t>(t));
      if (t != Terminal::kNone && !settings_.include_terminal_states) continue;
      mdp_->Features(s, x.data());
      for (double v : x) out.F64(v);
    }
    return Fnv1a64(out.bytes());
  }

  const M* mdp_;
  std::vector<Net> nets_;
  FviSettings settings_;
  int64_t loop_ = 0;
  int64_t model_calls_ = 0;
  std::vector<State> fixed_states_;
  bool have_fixed_states_ = false;
  // Scratch (not part of the trainer state).
  std::vector<State> sampled_;
  uint64_t sampled_round_ = 0;
  bool sampled_valid_ = false;
  std::vector<std::unique_ptr<Lookahead<M>>> lookaheads_;
  Eigen::MatrixXd features_;
  Eigen::VectorXd targets_;
  std::vector<int> net_of_;
  std::vector<Terminal> terminal_of_;
  std::vector<Dataset> datasets_;
  BatchGradient engine_;
};

}  // namespace stormer::rl
