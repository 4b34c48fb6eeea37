// Implementation of the n++-style feedforward net (see net.h for semantics and determinism).
#include "librl/net.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "librl/det_math.h"

namespace stormer::rl {

const char* ActivationName(Activation activation) {
  switch (activation) {
    case Activation::kLinear:
      return "linear";
    case Activation::kTanh:
      return "tanh";
    case Activation::kLogistic:
      return "logistic";
  }
  return "unknown";
}

double Activate(Activation activation, double z) {
  switch (activation) {
    case Activation::kLinear:
      return z;
    case Activation::kTanh:
      return DetTanh(std::clamp(z, -kTanhClip, kTanhClip));
    case Activation::kLogistic:
      return DetLogistic(std::clamp(z, -kLogisticClip, kLogisticClip));
  }
  return z;
}

double ActivationDerivative(Activation activation, double output) {
  switch (activation) {
    case Activation::kLinear:
      return 1.0;
    case Activation::kTanh:
      return 1.0 - output * output;
    case Activation::kLogistic:
      return output * (1.0 - output);
  }
  return 1.0;
}

void NetWorkspace::Reserve(const Net& net, int columns) {
  if (sizes_ == net.sizes() && capacity_ >= columns) return;
  const int capacity = (sizes_ == net.sizes()) ? std::max(columns, capacity_) : columns;
  sizes_ = net.sizes();
  capacity_ = capacity;
  act_.resize(sizes_.size());
  delta_.resize(sizes_.size());
  for (size_t l = 0; l < sizes_.size(); ++l) {
    act_[l].resize(sizes_[l], capacity);
    delta_[l].resize(l == 0 ? 0 : sizes_[l], l == 0 ? 0 : capacity);
  }
}

Net::Net(const std::vector<int>& sizes, const std::vector<Activation>& activations)
    : sizes_(sizes), activations_(activations) {
  if (sizes_.size() < 2)
    throw std::invalid_argument("Net: need at least an input and an output layer");
  if (activations_.size() != sizes_.size() - 1) {
    throw std::invalid_argument("Net: need one activation per non-input layer (" +
                                std::to_string(sizes_.size() - 1) + "), got " +
                                std::to_string(activations_.size()));
  }
  for (int s : sizes_) {
    if (s < 1) throw std::invalid_argument("Net: every layer needs at least one unit");
  }
  for (Activation a : activations_) {
    if (a != Activation::kLinear && a != Activation::kTanh && a != Activation::kLogistic) {
      throw std::invalid_argument("Net: unknown activation id");
    }
  }
  int offset = 0;
  for (size_t l = 0; l + 1 < sizes_.size(); ++l) {
    weight_offset_.push_back(offset);
    offset += sizes_[l + 1] * sizes_[l];
    bias_offset_.push_back(offset);
    offset += sizes_[l + 1];
  }
  params_ = Eigen::VectorXd::Zero(offset);
  scale_pos_ = Eigen::VectorXd::Ones(sizes_.front());
  scale_neg_ = Eigen::VectorXd::Ones(sizes_.front());
}

Net Net::Mlp(int inputs, const std::vector<int>& hidden, int outputs, Activation hidden_activation,
             Activation output_activation) {
  std::vector<int> sizes{inputs};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(outputs);
  std::vector<Activation> activations(hidden.size(), hidden_activation);
  activations.push_back(output_activation);
  return Net(sizes, activations);
}

void Net::set_params(const Eigen::Ref<const Eigen::VectorXd>& params) {
  if (params.size() != params_.size()) {
    throw std::invalid_argument("Net::set_params: size " + std::to_string(params.size()) +
                                " != " + std::to_string(params_.size()));
  }
  params_ = params;
}

Eigen::Map<const Eigen::MatrixXd> Net::weights(int layer) const {
  return Eigen::Map<const Eigen::MatrixXd>(params_.data() + weight_offset_[layer],
                                           sizes_[layer + 1], sizes_[layer]);
}
Eigen::Map<Eigen::MatrixXd> Net::mutable_weights(int layer) {
  return Eigen::Map<Eigen::MatrixXd>(params_.data() + weight_offset_[layer], sizes_[layer + 1],
                                     sizes_[layer]);
}
Eigen::Map<const Eigen::VectorXd> Net::bias(int layer) const {
  return Eigen::Map<const Eigen::VectorXd>(params_.data() + bias_offset_[layer], sizes_[layer + 1]);
}
Eigen::Map<Eigen::VectorXd> Net::mutable_bias(int layer) {
  return Eigen::Map<Eigen::VectorXd>(params_.data() + bias_offset_[layer], sizes_[layer + 1]);
}

void Net::SetInputScale(int input, double pos, double neg) {
  if (input < 0 || input >= num_inputs()) {
    throw std::out_of_range("Net::SetInputScale: input " + std::to_string(input) +
                            " out of range [0, " + std::to_string(num_inputs()) + ")");
  }
  scale_pos_[input] = pos;
  scale_neg_[input] = neg;
}

void Net::InitUniform(double range, Rng* rng) {
  for (Eigen::Index i = 0; i < params_.size(); ++i) params_[i] = rng->Uniform(-range, range);
}

namespace {

// Columns per tile of the tiled forward pass.
constexpr int kForwardTile = 8;

// Largest layer the tiled pass keeps on the stack; wider nets use the column pass.
constexpr int kMaxTileUnits = 128;

// One layer over one column: z = b + sum_k W(:,k) * a(k), accumulated in k order, then the
// activation.
void ColumnLayer(const double* w, const double* b, int n_in, int n_out, Activation act,
                 const double* a, double* z) {
  for (int i = 0; i < n_out; ++i) z[i] = b[i];
  for (int k = 0; k < n_in; ++k) {
    const double ak = a[k];
    const double* wk = w + static_cast<Eigen::Index>(k) * n_out;
    for (int i = 0; i < n_out; ++i) z[i] += ak * wk[i];
  }
  for (int i = 0; i < n_out; ++i) z[i] = Activate(act, z[i]);
}

// One layer over a tile of kForwardTile columns held unit-major (a[k * kForwardTile + j] is
// unit k of column j): the same operations in the same order per column as ColumnLayer, with
// the columns in the SIMD lanes. Compiled for AVX-512, AVX2 and the baseline, chosen at run time;
// lanes never interact and nothing is contracted (-ffp-contract=off), so all give the same
// bits.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(__SANITIZE_ADDRESS__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void TileLayer(const double* __restrict w, const double* __restrict b, int n_in, int n_out,
               Activation act, const double* __restrict a, double* __restrict z) {
  constexpr int T = kForwardTile;
  // Unit by unit, the tile's sums in a GCC vector of its columns (lowered to the clone's widest
  // registers): b + a_0 w_0 + a_1 w_1 + ... in input order, the order of ColumnLayer.
  using Lanes = double __attribute__((vector_size(T * sizeof(double))));
  for (int i = 0; i < n_out; ++i) {
    Lanes acc;
    for (int j = 0; j < T; ++j) acc[j] = b[i];  // a broadcast (keeps a bias of -0 exact)
    for (int k = 0; k < n_in; ++k) {
      Lanes ak;
      std::memcpy(&ak, a + k * T, sizeof ak);
      acc += ak * w[static_cast<Eigen::Index>(k) * n_out + i];
    }
    std::memcpy(z + i * T, &acc, sizeof acc);
  }
  const int m = n_out * T;
  switch (act) {
    case Activation::kLinear:
      break;
    case Activation::kTanh: {
      // Local copies of the clip limits: clamping against the namespace constants keeps GCC
      // from turning the clamp into a min/max, and the loop would stay scalar.
      constexpr double c = kTanhClip;
      for (int i = 0; i < m; ++i) z[i] = DetTanh(std::clamp(z[i], -c, c));
      break;
    }
    case Activation::kLogistic: {
      constexpr double c = kLogisticClip;
      for (int i = 0; i < m; ++i) z[i] = DetLogistic(std::clamp(z[i], -c, c));
      break;
    }
  }
}

}  // namespace

void Net::ForwardInto(const Eigen::Ref<const Eigen::MatrixXd>& inputs, int n, NetWorkspace* ws,
                      bool hidden) const {
  assert(inputs.rows() == num_inputs() && inputs.cols() >= n);
  ws->Reserve(*this, n);
  // Input scaling.
  Eigen::MatrixXd& a0 = ws->act_[0];
  const int n_inputs = sizes_[0];
  const double* pos = scale_pos_.data();
  const double* neg = scale_neg_.data();
  for (int j = 0; j < n; ++j) {
    const double* x = inputs.data() + static_cast<Eigen::Index>(j) * inputs.outerStride();
    double* y = a0.data() + static_cast<Eigen::Index>(j) * n_inputs;
    for (int i = 0; i < n_inputs; ++i) y[i] = x[i] > 0.0 ? pos[i] * x[i] : neg[i] * x[i];
  }
  // Tiles of kForwardTile columns go through the tiled pass (columns in SIMD lanes; a last,
  // partial tile of at least two columns is padded with zero columns whose results are
  // dropped), a single remaining column through the column pass. Both do the same operations
  // per column, so a column's output does not depend on the batch it is in.
  const int widest = *std::max_element(sizes_.begin(), sizes_.end());
  constexpr int T = kForwardTile;
  const int tiled = widest > kMaxTileUnits ? 0 : (n % T >= 2 ? n : n - n % T);
  alignas(64) double tile_in[kMaxTileUnits * T];
  alignas(64) double tile_out[kMaxTileUnits * T];
  for (int j0 = 0; j0 < tiled; j0 += T) {
    const int cols = std::min(T, tiled - j0);
    for (int k = 0; k < n_inputs; ++k) {
      for (int j = 0; j < T; ++j) tile_in[k * T + j] = j < cols ? a0(k, j0 + j) : 0.0;
    }
    for (int l = 0; l < num_layers(); ++l) {
      const int n_out = sizes_[l + 1];
      TileLayer(params_.data() + weight_offset_[l], params_.data() + bias_offset_[l], sizes_[l],
                n_out, activations_[l], tile_in, tile_out);
      if (hidden || l + 1 == num_layers()) {
        Eigen::MatrixXd& act = ws->act_[l + 1];
        for (int j = 0; j < cols; ++j) {
          for (int i = 0; i < n_out; ++i) act(i, j0 + j) = tile_out[i * T + j];
        }
      }
      std::copy(tile_out, tile_out + n_out * T, tile_in);
    }
  }
  for (int l = 0; l < num_layers(); ++l) {
    const double* w = params_.data() + weight_offset_[l];
    const double* b = params_.data() + bias_offset_[l];
    const int n_in = sizes_[l];
    const int n_out = sizes_[l + 1];
    const double* in = ws->act_[l].data();
    double* out = ws->act_[l + 1].data();
    for (int j = tiled; j < n; ++j) {
      ColumnLayer(w, b, n_in, n_out, activations_[l], in + static_cast<Eigen::Index>(j) * n_in,
                  out + static_cast<Eigen::Index>(j) * n_out);
    }
  }
}

void Net::Forward(const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                  Eigen::Ref<Eigen::MatrixXd> outputs, NetWorkspace* ws) const {
  const int n = static_cast<int>(inputs.cols());
  assert(outputs.rows() == num_outputs() && outputs.cols() == n);
  ForwardInto(inputs, n, ws, /*hidden=*/false);
  outputs = ws->act_.back().leftCols(n);
}

double Net::Value(const Eigen::Ref<const Eigen::VectorXd>& input, NetWorkspace* ws) const {
  const Eigen::Map<const Eigen::MatrixXd> column(input.data(), input.size(), 1);
  ForwardInto(column, 1, ws);
  return ws->act_.back()(0, 0);
}

double Net::Backward(const Eigen::Ref<const Eigen::MatrixXd>& targets,
                     const double* pattern_weights, int n, Eigen::Ref<Eigen::VectorXd> grad,
                     NetWorkspace* ws) const {
  assert(targets.rows() == num_outputs() && targets.cols() >= n);
  assert(grad.size() == num_params());
  const int top = num_layers();
  double error = 0.0;
  // Output deltas: dE/dnet = w_j (o - t) f'(o).
  {
    const int n_out = sizes_[top];
    const double* out = ws->act_[top].data();
    double* delta = ws->delta_[top].data();
    const Activation act = activations_[top - 1];
    for (int j = 0; j < n; ++j) {
      const double pw = pattern_weights ? pattern_weights[j] : 1.0;
      const double* o = out + static_cast<Eigen::Index>(j) * n_out;
      double* d = delta + static_cast<Eigen::Index>(j) * n_out;
      double e = 0.0;
      for (int i = 0; i < n_out; ++i) {
        const double diff = o[i] - targets(i, j);
        e += diff * diff;
        d[i] = pw * diff * ActivationDerivative(act, o[i]);
      }
      error += pw * e * 0.5;
    }
  }
  // Layers top-down: gradient of layer l from delta_[l + 1], then delta_[l] = (W^T d) f'(a).
  for (int l = top - 1; l >= 0; --l) {
    const int n_in = sizes_[l];
    const int n_out = sizes_[l + 1];
    const double* in = ws->act_[l].data();
    const double* delta = ws->delta_[l + 1].data();
    double* gw = grad.data() + weight_offset_[l];
    double* gb = grad.data() + bias_offset_[l];
    for (int j = 0; j < n; ++j) {
      const double* a = in + static_cast<Eigen::Index>(j) * n_in;
      const double* d = delta + static_cast<Eigen::Index>(j) * n_out;
      for (int k = 0; k < n_in; ++k) {
        const double ak = a[k];
        double* g = gw + static_cast<Eigen::Index>(k) * n_out;
        for (int i = 0; i < n_out; ++i) g[i] += ak * d[i];
      }
      for (int i = 0; i < n_out; ++i) gb[i] += d[i];
    }
    if (l == 0) break;
    // W^T d for each column: back_k = sum_i W(i,k) d_i, summed in i order.
    const double* w = params_.data() + weight_offset_[l];
    double* below = ws->delta_[l].data();
    const Activation act = activations_[l - 1];
    for (int j = 0; j < n; ++j) {
      const double* a = in + static_cast<Eigen::Index>(j) * n_in;
      const double* d = delta + static_cast<Eigen::Index>(j) * n_out;
      double* bl = below + static_cast<Eigen::Index>(j) * n_in;
      for (int k = 0; k < n_in; ++k) {
        const double* wk = w + static_cast<Eigen::Index>(k) * n_out;
        double sum = 0.0;
        for (int i = 0; i < n_out; ++i) sum += wk[i] * d[i];
        bl[k] = sum * ActivationDerivative(act, a[k]);
      }
    }
  }
  return error;
}

double Net::AccumulateGradient(const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                               const Eigen::Ref<const Eigen::MatrixXd>& targets,
                               Eigen::Ref<Eigen::VectorXd> grad, NetWorkspace* ws) const {
  const int n = static_cast<int>(inputs.cols());
  ForwardInto(inputs, n, ws);
  return Backward(targets, nullptr, n, grad, ws);
}

double Net::AccumulateGradient(const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                               const Eigen::Ref<const Eigen::MatrixXd>& targets,
                               const Eigen::Ref<const Eigen::VectorXd>& pattern_weights,
                               Eigen::Ref<Eigen::VectorXd> grad, NetWorkspace* ws) const {
  const int n = static_cast<int>(inputs.cols());
  assert(pattern_weights.size() == n);
  ForwardInto(inputs, n, ws);
  return Backward(targets, pattern_weights.data(), n, grad, ws);
}

bool Net::SameTopology(const Net& other) const {
  return sizes_ == other.sizes_ && activations_ == other.activations_;
}

bool operator==(const Net& a, const Net& b) {
  return a.SameTopology(b) && a.params_.size() == b.params_.size() &&
         (a.params_.array() == b.params_.array()).all() &&
         (a.scale_pos_.array() == b.scale_pos_.array()).all() &&
         (a.scale_neg_.array() == b.scale_neg_.array()).all();
}

}  // namespace stormer::rl
