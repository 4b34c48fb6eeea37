// Supervised batch fitting of a Net: the full-batch gradient over a pattern set, computed in
// parallel but bit-identically for any number of OpenMP threads, and epoch loops for Rprop
// (METHODS.md section 2.1: gradients summed over all patterns, one update per epoch) and Adam.
//
// Determinism: patterns are cut into fixed chunks of kGradientChunk columns (independent of the
// thread count); each chunk's gradient is accumulated in pattern order into its own buffer, and
// the chunk buffers are then summed serially in chunk order.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "librl/net.h"
#include "librl/optimizer.h"

namespace stormer::rl {

// Patterns per gradient chunk (fixes the floating-point summation order; never depends on threads).
inline constexpr int kGradientChunk = 256;

// A supervised pattern set: one column per pattern.
struct Dataset {
  Eigen::MatrixXd inputs;   // num_inputs x P (raw features; the net applies its input scaling).
  Eigen::MatrixXd targets;  // num_outputs x P.
  Eigen::VectorXd weights;  // P per-pattern weights ("stress"), or empty for all 1.
  // Number of patterns P.
  int size() const { return static_cast<int>(inputs.cols()); }
};

// Reusable engine for full-batch error and gradient; keeps per-thread workspaces and per-chunk
// buffers so that repeated epochs do not allocate.
class BatchGradient {
 public:
  // Sets *grad* (size net.num_params()) to dE/dw summed over all patterns and returns E =
  // sum_j w_j sum_o (o - t)^2 / 2. *weights* is empty (all 1) or has one entry per pattern.
  // Runs chunks in parallel unless called from inside a parallel region.
  double Compute(const Net& net, const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                 const Eigen::Ref<const Eigen::MatrixXd>& targets,
                 const Eigen::Ref<const Eigen::VectorXd>& weights,
                 Eigen::Ref<Eigen::VectorXd> grad);

  // The error E alone (forward passes only), with the same chunking.
  double Error(const Net& net, const Eigen::Ref<const Eigen::MatrixXd>& inputs,
               const Eigen::Ref<const Eigen::MatrixXd>& targets,
               const Eigen::Ref<const Eigen::VectorXd>& weights);

 private:
  void Prepare(const Net& net, int patterns, bool with_gradient);
  std::vector<NetWorkspace> workspaces_;  // one per thread.
  Eigen::MatrixXd chunk_grads_;           // num_params x num_chunks.
  Eigen::VectorXd chunk_errors_;          // num_chunks.
  Eigen::MatrixXd chunk_outputs_;         // num_outputs x (kGradientChunk * threads), Error only.
};

// Runs *epochs* full-batch Rprop epochs of *rprop* on *net* over *data* and returns the error E
// of the final weights. The Rprop state is used as it is (call rprop->Reset() for a fresh fit).
double FitRprop(const Dataset& data, int epochs, Net* net, Rprop* rprop, BatchGradient* engine);

// Same with full-batch Adam steps.
double FitAdam(const Dataset& data, int epochs, Net* net, Adam* adam, BatchGradient* engine);

// The error E of *net* on *data*.
double DatasetError(const Net& net, const Dataset& data, BatchGradient* engine);

}  // namespace stormer::rl
