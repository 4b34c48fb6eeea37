// One-step lookahead through the model (METHODS.md sections 1.1 and 2): for a state s and every
// action a, q_a = c(s, a, s'_a) + J(s'_a) with s'_a = M(s, a) the noise-free successor, J = 0 on
// S+, 1 on S-, and the value net's output otherwise (c = 0 into S+, 1 into S-, c_step otherwise,
// so q_a = 0 / 1 / c_step + net). The greedy action is argmin_a q_a, ties broken towards the
// lowest action index. Option: average q over K noisy successor samples instead of the model.
// MDPs that price their model successors refine this (mdp.h): a terminal successor costs
// TerminalCost (e.g. the kick's 1 - P(S+ under kick noise)), J is capped by ValueBound, and a
// non-terminal successor with FailureRisk r costs r * 1 + (1 - r) * (c_step + J).
//
// This is the hot path of RTDP, fitted value iteration, evaluation and the learned skills (the
// kick has 536 actions). Successors (batched by the MDP when it offers Successors, see
// rl::BatchSuccessorMdp), classifications and features are computed in parallel over actions
// (each thread writes its own slots), then each value net evaluates all its candidates in one
// batched forward pass, then a serial argmin. Results are bit-identical for any thread count,
// and Evaluate allocates nothing after the first call.
#pragma once

#include <omp.h>

#include <Eigen/Core>
#include <algorithm>
#include <cassert>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "librl/binary_io.h"
#include "librl/mdp.h"
#include "librl/net.h"
#include "librl/rng.h"

namespace stormer::rl {

// Settings of the one-step lookahead.
struct LookaheadSettings {
  // K: 0 uses the noise-free model successor M(s, a) (METHODS.md 2, default); K > 0 averages q
  // over K noisy samples Step(s, a) (the "expected successor" option, K = 5 in METHODS.md 2).
  int noisy_samples = 0;
  // false: q = 0 / 1 for successors in S+ / S- (METHODS.md 1.1). true: q = c_step + 0 / 1, the
  // Brainstormers-code convention written in METHODS.md section 5 (terminal transitions also pay
  // the step cost).
  bool charge_step_on_terminal = false;
  // Compute successors in parallel when there are at least this many candidates (actions x
  // samples) and we are not already inside a parallel region. Forking a thread team costs a few
  // microseconds (much more on a loaded machine), so this pays only for expensive successors
  // (a simulator step); lower it for those, raise it for cheap models. Never changes results.
  int min_parallel_candidates = 256;
};

// Appends the lookahead settings to *out* (for settings fingerprints).
inline void WriteSettings(const LookaheadSettings& settings, ByteWriter* out) {
  out->U32(static_cast<uint32_t>(settings.noisy_samples));
  out->U8(settings.charge_step_on_terminal ? 1 : 0);
  // min_parallel_candidates changes scheduling only, never results: not part of the fingerprint.
}

// Stream id of the Rng used for noisy lookahead samples.
inline constexpr uint64_t kLookaheadSampleStream = 0x4C4F4F4B;  // "LOOK"

// The backed-up cost of reaching a successor classified *terminal* whose net value is *value*
// (ignored for terminal successors), with step cost *step_cost*.
inline double BackedUpCost(Terminal terminal, double value, double step_cost,
                           const LookaheadSettings& settings) {
  // For a terminal successor, *value* is its terminal cost (TerminalCostOf).
  if (terminal != Terminal::kNone) {
    return value + (settings.charge_step_on_terminal ? step_cost : 0.0);
  }
  return step_cost + value;
}

// Checks that *nets* can serve as the value nets of *mdp*: NumNetsOf(mdp) nets, each with
// NumFeatures() inputs and exactly one output. Throws std::invalid_argument otherwise.
template <Mdp M>
void CheckValueNets(const M& mdp, const std::vector<Net>& nets) {
  if (static_cast<int>(nets.size()) != NumNetsOf(mdp)) {
    throw std::invalid_argument("value nets: the MDP uses " + std::to_string(NumNetsOf(mdp)) +
                                " nets, got " + std::to_string(nets.size()));
  }
  for (size_t i = 0; i < nets.size(); ++i) {
    if (nets[i].num_inputs() != mdp.NumFeatures() || nets[i].num_outputs() != 1) {
      throw std::invalid_argument(
          "value net " + std::to_string(i) + " has " + std::to_string(nets[i].num_inputs()) +
          " inputs and " + std::to_string(nets[i].num_outputs()) + " outputs; the MDP needs " +
          std::to_string(mdp.NumFeatures()) + " inputs and 1 output");
    }
  }
}

// Lookahead evaluator for an MDP. Holds the per-candidate buffers; use one object per thread.
template <Mdp M>
class Lookahead {
 public:
  using State = typename M::State;

  // *mdp* must outlive this object.
  Lookahead(const M* mdp, const LookaheadSettings& settings) : mdp_(mdp), settings_(settings) {}

  // Evaluates every action in *s* with the value nets *nets* (indexed by NetIndexOf; they must
  // pass CheckValueNets, which is not repeated here) and returns the greedy action. *sample_seed*
  // seeds the noisy samples (only used when noisy_samples > 0; pass a value unique to this
  // decision, e.g. DeriveSeed(episode_seed, step)).
  int Evaluate(const std::vector<Net>& nets, const State& s, uint64_t sample_seed = 0) {
    const int actions = mdp_->NumActions();
    const int k = settings_.noisy_samples > 0 ? settings_.noisy_samples : 1;
    const int candidates = actions * k;
    Reserve(actions, candidates, static_cast<int>(nets.size()));
    const bool noisy = settings_.noisy_samples > 0;
    const bool parallel = candidates >= settings_.min_parallel_candidates && !omp_in_parallel();
    // Model successors of an MDP that batches them: one call per thread over a contiguous
    // range of actions (the same ranges as the static schedule below). Without parallelism no
    // OpenMP region is entered at all (even a one-thread region costs a team start).
    bool batched = false;
    if constexpr (BatchSuccessorMdp<M>) {
      if (!noisy) {
        batched = true;
        if (parallel) {
#pragma omp parallel
          {
            const int threads = omp_get_num_threads();
            const int id = omp_get_thread_num();
            const int begin = static_cast<int>(static_cast<int64_t>(actions) * id / threads);
            const int end = static_cast<int>(static_cast<int64_t>(actions) * (id + 1) / threads);
            if (end > begin) mdp_->Successors(s, begin, end - begin, successors_.data() + begin);
          }
        } else {
          mdp_->Successors(s, 0, actions, successors_.data());
        }
      }
    }
    auto candidate = [&](int c) {
      const int a = c / k;
      State& out = successors_[c];
      if (noisy) {
        Rng rng(DeriveSeed(sample_seed, static_cast<uint64_t>(a), static_cast<uint64_t>(c % k)),
                kLookaheadSampleStream);
        mdp_->Step(s, a, &rng, &out);
      } else if (!batched) {
        mdp_->Successor(s, a, &out);
      }
      terminal_[c] = mdp_->Classify(out);
      if (terminal_[c] == Terminal::kNone) {
        net_index_[c] = NetIndexOf(*mdp_, out);
        mdp_->Features(out, features_.col(c).data());
        bound_[c] = ValueBoundOf(*mdp_, out);
        // Noisy samples are real transitions: their failures are already in terminal_.
        risk_[c] = noisy ? 0.0 : FailureRiskOf(*mdp_, out);
      } else {
        net_index_[c] = -1;
        value_[c] = TerminalCostOf(*mdp_, out, terminal_[c]);
      }
    };
    if (parallel) {
#pragma omp parallel for schedule(static)
      for (int c = 0; c < candidates; ++c) candidate(c);
    } else {
      for (int c = 0; c < candidates; ++c) candidate(c);
    }
    model_calls_ += candidates;
    // One batched forward pass per net over its candidates, in candidate order.
    for (int n = 0; n < static_cast<int>(nets.size()); ++n) {
      int m = 0;
      for (int c = 0; c < candidates; ++c) {
        if (net_index_[c] != n) continue;
        gathered_.col(m) = features_.col(c);
        slot_[m] = c;
        ++m;
      }
      if (m == 0) continue;
      nets[n].Forward(gathered_.leftCols(m), outputs_.leftCols(m), &ws_);
      for (int i = 0; i < m; ++i) value_[slot_[i]] = std::min(outputs_(0, i), bound_[slot_[i]]);
    }
    // q values and the serial argmin (strict <: lowest index wins ties).
    const double step_cost = mdp_->StepCost();
    best_action_ = 0;
    best_q_ = std::numeric_limits<double>::infinity();
    for (int a = 0; a < actions; ++a) {
      double q = 0.0;
      for (int j = 0; j < k; ++j) {
        const int c = a * k + j;
        assert(terminal_[c] != Terminal::kNone ||
               (net_index_[c] >= 0 && net_index_[c] < static_cast<int>(nets.size())));
        const double backed = BackedUpCost(terminal_[c], value_[c], step_cost, settings_);
        if (terminal_[c] == Terminal::kNone && risk_[c] > 0.0) {
          const double fail = BackedUpCost(Terminal::kFailure, kFailureValue, step_cost, settings_);
          q += risk_[c] * fail + (1.0 - risk_[c]) * backed;
        } else {
          q += backed;
        }
      }
      q_[a] = noisy ? q / k : q;
      if (q_[a] < best_q_) {
        best_q_ = q_[a];
        best_action_ = a;
      }
    }
    return best_action_;
  }

  // J(s): the terminal cost on S+ / S- (0 / 1 unless the MDP prices them), otherwise the output
  // of the net selected by NetIndexOf.
  double Value(const std::vector<Net>& nets, const State& s) {
    const Terminal terminal = mdp_->Classify(s);
    if (terminal != Terminal::kNone) return TerminalCostOf(*mdp_, s, terminal);
    Reserve(mdp_->NumActions(), 1, static_cast<int>(nets.size()));
    mdp_->Features(s, features_.col(0).data());
    return std::min(nets[NetIndexOf(*mdp_, s)].Value(features_.col(0), &ws_),
                    ValueBoundOf(*mdp_, s));
  }

  // q_a of every action from the last Evaluate.
  const Eigen::VectorXd& q() const { return q_; }
  // min_a q_a and the greedy action of the last Evaluate.
  double best_q() const { return best_q_; }
  int best_action() const { return best_action_; }
  // The successor of action a (sample j) computed by the last Evaluate.
  const State& successor(int action, int sample = 0) const {
    const int k = settings_.noisy_samples > 0 ? settings_.noisy_samples : 1;
    return successors_[action * k + sample];
  }
  // Number of model successors (or noisy samples) computed so far.
  int64_t model_calls() const { return model_calls_; }
  const LookaheadSettings& settings() const { return settings_; }
  // Points the evaluator at another MDP object of the same type (e.g. one whose goal parameter
  // changed); buffers are kept and resized on the next call if needed.
  void set_mdp(const M* mdp) { mdp_ = mdp; }

 private:
  void Reserve(int actions, int candidates, int nets) {
    (void)nets;
    if (static_cast<int>(successors_.size()) < candidates) {
      successors_.resize(candidates);
      terminal_.resize(candidates);
      net_index_.resize(candidates);
      slot_.resize(candidates);
      value_.resize(candidates);
      bound_.resize(candidates);
      risk_.resize(candidates);
    }
    const int features = mdp_->NumFeatures();
    if (features_.rows() != features || features_.cols() < candidates) {
      features_ = Eigen::MatrixXd::Zero(features, candidates);
      gathered_ = Eigen::MatrixXd::Zero(features, candidates);
      outputs_ = Eigen::MatrixXd::Zero(1, candidates);
    }
    if (q_.size() < actions) q_ = Eigen::VectorXd::Zero(actions);
  }

  const M* mdp_;
  LookaheadSettings settings_;
  std::vector<State> successors_;
  std::vector<Terminal> terminal_;
  std::vector<double> bound_;  // ValueBoundOf for non-terminal candidates
  std::vector<double> risk_;   // FailureRiskOf for non-terminal model candidates
  std::vector<int> net_index_;
  std::vector<int> slot_;
  std::vector<double> value_;
  Eigen::MatrixXd features_;  // NumFeatures x candidates, column c = features of candidate c.
  Eigen::MatrixXd gathered_;  // candidates of one net, packed.
  Eigen::MatrixXd outputs_;   // 1 x candidates.
  Eigen::VectorXd q_;
  NetWorkspace ws_;
  int best_action_ = 0;
  double best_q_ = 0.0;
  int64_t model_calls_ = 0;
};

}  // namespace stormer::rl
