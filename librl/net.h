// Fully connected feedforward network (multi-layer perceptron) on Eigen, in double precision,
// with the semantics of Riedmiller's n++ library as described in METHODS.md section 2.1:
// - any number of layers; every non-input unit has a bias weight;
// - per-layer activation: tanh ("symmetric"; net input clipped to +-7), logistic (net input
//   clipped to +-16, output in (0,1)), or linear (no clipping);
// - per-input linear scaling before the first layer (n++ input_scale type 0): y = pos * x for
//   x > 0, y = neg * x otherwise;
// - weights initialised uniform in [-r, r] from our Rng;
// - squared error E = sum_p w_p * sum_o (o - t)^2 / 2, gradients dE/dw by backpropagation. As in
//   n++ the activation derivative is taken from the unit's output (tanh: 1 - o^2, logistic:
//   o (1 - o)), so a unit whose net input was clipped still passes the derivative it has at the
//   clip point instead of zero.
//
// Determinism: forward and backward are written as fixed-order column updates (no Eigen matrix
// products, whose kernel and blocking depend on the matrix sizes), so a column's output is
// bit-identical whether it is computed alone or inside a batch of any size, and the results do
// not depend on the number of threads. The forward pass runs tiles of 8 columns with the
// columns in SIMD lanes (AVX-512, AVX2 or baseline code, chosen at run time): every lane does
// the column's operations in the column's order, so this changes no bit either. Nothing here
// allocates once a NetWorkspace is large enough; a forward pass never throws (shape errors are
// debug assertions).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "librl/rng.h"

namespace stormer::rl {

// Unit activation function of a layer. The numeric values are stored in net files; never reorder.
enum class Activation : uint8_t {
  kLinear = 0,    // f(z) = z, no clipping.
  kTanh = 1,      // f(z) = tanh(clip(z, -7, 7)).
  kLogistic = 2,  // f(z) = 1 / (1 + exp(-clip(z, -16, 16))).
};

// Net-input clip limits of n++.
inline constexpr double kTanhClip = 7.0;
inline constexpr double kLogisticClip = 16.0;

// Human-readable activation name ("linear", "tanh", "logistic").
const char* ActivationName(Activation activation);

// f(z) for one unit, clipping included.
double Activate(Activation activation, double z);

// f'(z) expressed through the output o = f(z) (n++ semantics, see file comment).
double ActivationDerivative(Activation activation, double output);

class Net;

// Scratch memory for forward and backward passes over up to `capacity` patterns (columns). One
// workspace per thread; reuse it to keep the hot path allocation-free.
class NetWorkspace {
 public:
  NetWorkspace() = default;
  // Makes room for *columns* patterns of *net* (allocates only if the topology changed or the
  // capacity is too small).
  void Reserve(const Net& net, int columns);
  // Number of columns currently available.
  int capacity() const { return capacity_; }

 private:
  friend class Net;
  std::vector<int> sizes_;
  int capacity_ = 0;
  std::vector<Eigen::MatrixXd> act_;    // act_[l]: sizes[l] x capacity; act_[0] = scaled inputs.
  std::vector<Eigen::MatrixXd> delta_;  // delta_[l]: dE/dnet of layer l (l >= 1).
};

// A feedforward net. A value type: copy it to snapshot the weights.
class Net {
 public:
  // An empty net (no layers); only useful as a placeholder to assign to.
  Net() = default;

  // Net with units per layer *sizes* (inputs first, outputs last; at least two entries, all
  // >= 1) and one activation per non-input layer (activations.size() == sizes.size() - 1).
  // Weights start at zero, input scaling at 1. Throws std::invalid_argument on a bad topology.
  Net(const std::vector<int>& sizes, const std::vector<Activation>& activations);

  // Convenience: inputs -> hidden layers (all *hidden_activation*) -> outputs
  // (*output_activation*).
  static Net Mlp(int inputs, const std::vector<int>& hidden, int outputs,
                 Activation hidden_activation, Activation output_activation);

  // Number of input units.
  int num_inputs() const { return sizes_.empty() ? 0 : sizes_.front(); }
  // Number of output units.
  int num_outputs() const { return sizes_.empty() ? 0 : sizes_.back(); }
  // Number of weight layers (= sizes().size() - 1).
  int num_layers() const { return static_cast<int>(activations_.size()); }
  // Units per layer, inputs first.
  const std::vector<int>& sizes() const { return sizes_; }
  // Activation of weight layer l (the layer producing units of sizes()[l + 1]).
  const std::vector<Activation>& activations() const { return activations_; }
  // Total number of trainable parameters (weights and biases).
  int num_params() const { return static_cast<int>(params_.size()); }

  // All parameters as one flat vector: for each weight layer l, its weight matrix
  // (sizes[l+1] x sizes[l], column-major) followed by its bias vector (sizes[l+1]).
  const Eigen::VectorXd& params() const { return params_; }
  // Writable view of the flat parameters (the size cannot change).
  Eigen::Ref<Eigen::VectorXd> mutable_params() { return params_; }
  // Replaces all parameters; throws std::invalid_argument if the size differs.
  void set_params(const Eigen::Ref<const Eigen::VectorXd>& params);

  // Weight matrix of layer l (rows: units of layer l+1, columns: units of layer l).
  Eigen::Map<const Eigen::MatrixXd> weights(int layer) const;
  Eigen::Map<Eigen::MatrixXd> mutable_weights(int layer);
  // Bias vector of layer l (one per unit of layer l+1).
  Eigen::Map<const Eigen::VectorXd> bias(int layer) const;
  Eigen::Map<Eigen::VectorXd> mutable_bias(int layer);

  // Input scale factors for positive (pos) and non-positive (neg) input values.
  const Eigen::VectorXd& input_scale_pos() const { return scale_pos_; }
  const Eigen::VectorXd& input_scale_neg() const { return scale_neg_; }
  // Sets the scaling of one input: y = pos * x if x > 0, else neg * x. Throws
  // std::out_of_range for a bad index.
  void SetInputScale(int input, double pos, double neg);
  // Same factor on both sides (the usual case).
  void SetInputScale(int input, double factor) { SetInputScale(input, factor, factor); }

  // Draws every parameter uniform in [-range, range] from *rng*, in flat order.
  void InitUniform(double range, Rng* rng);

  // Forward pass for a batch: inputs is num_inputs() x n (one pattern per column), outputs must
  // be num_outputs() x n. Column j of the result is bit-identical to a forward pass of column j
  // alone. Allocation-free when ws already has capacity >= n for this topology.
  void Forward(const Eigen::Ref<const Eigen::MatrixXd>& inputs, Eigen::Ref<Eigen::MatrixXd> outputs,
               NetWorkspace* ws) const;

  // Forward pass of one pattern; returns the first output (the value of a value net).
  double Value(const Eigen::Ref<const Eigen::VectorXd>& input, NetWorkspace* ws) const;

  // Forward and backward pass over a batch: adds dE/dw to *grad* (size num_params(), not
  // cleared) for E = sum_j sum_o (o_oj - t_oj)^2 / 2 and returns E. targets is
  // num_outputs() x n. Patterns are accumulated in column order.
  double AccumulateGradient(const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                            const Eigen::Ref<const Eigen::MatrixXd>& targets,
                            Eigen::Ref<Eigen::VectorXd> grad, NetWorkspace* ws) const;

  // As above with a weight per pattern: E = sum_j w_j sum_o (o - t)^2 / 2.
  double AccumulateGradient(const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                            const Eigen::Ref<const Eigen::MatrixXd>& targets,
                            const Eigen::Ref<const Eigen::VectorXd>& pattern_weights,
                            Eigen::Ref<Eigen::VectorXd> grad, NetWorkspace* ws) const;

  // True if sizes and activations agree.
  bool SameTopology(const Net& other) const;

  // Exact equality of topology, input scaling and every parameter (==, bit for bit on non-NaN).
  friend bool operator==(const Net& a, const Net& b);

 private:
  // Runs the forward pass of n columns into ws->act_: every layer's activations when `hidden`
  // (what Backward needs), else only the input's and the output layer's.
  void ForwardInto(const Eigen::Ref<const Eigen::MatrixXd>& inputs, int n, NetWorkspace* ws,
                   bool hidden = true) const;
  double Backward(const Eigen::Ref<const Eigen::MatrixXd>& targets, const double* pattern_weights,
                  int n, Eigen::Ref<Eigen::VectorXd> grad, NetWorkspace* ws) const;

  std::vector<int> sizes_;
  std::vector<Activation> activations_;
  std::vector<int> weight_offset_;  // offset of layer l's weight matrix in params_.
  std::vector<int> bias_offset_;    // offset of layer l's bias vector in params_.
  Eigen::VectorXd params_;
  Eigen::VectorXd scale_pos_;
  Eigen::VectorXd scale_neg_;
};

}  // namespace stormer::rl
