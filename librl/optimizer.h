// Weight-update rules for librl nets, operating on a flat parameter vector and its gradient
// dE/dw (see Net::params()):
// - Rprop without weight-backtracking, exactly as METHODS.md section 2.1 / n++ [Riedmiller &
//   Braun 1993]: per-weight step sizes that grow by 1.2 while the gradient sign is kept, and on a
//   sign flip shrink by 0.5, make no step and forget the sign.
// - Plain backpropagation / gradient descent with learning rate, momentum and weight decay:
//   delta_w = -lr * dE/dw + momentum * delta_w_prev - wd * w (METHODS.md section 2.1).
// - Adam [Kingma & Ba, ICLR 2015] (optional alternative for batch fits).
// Every optimizer's full state can be saved and restored (checkpoints), so resumed training is
// bit-identical.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "librl/binary_io.h"

namespace stormer::rl {

// Rprop settings (defaults of METHODS.md section 2.1).
struct RpropSettings {
  double delta0 = 0.1;        // Initial step size Delta of every weight.
  double delta_max = 50.0;    // Upper bound of Delta.
  double delta_min = 1e-6;    // Lower bound of Delta after a decrease.
  double eta_plus = 1.2;      // Delta factor while the gradient sign is kept.
  double eta_minus = 0.5;     // Delta factor on a sign flip.
  double weight_decay = 0.0;  // wd in g = dE/dw + wd * w.
};

// Rprop without weight-backtracking. One Step() per epoch with the gradient summed over all
// patterns.
class Rprop {
 public:
  // State for *num_params* weights: all Delta = delta0, no previous sign.
  Rprop(int num_params, const RpropSettings& settings);

  // One epoch's update of *params* from the batch gradient *grad* (same size). With
  // g = grad + wd * w and the previous sign s (0 after a flip or at the start):
  //   g*s > 0: Delta = min(eta_plus*Delta, delta_max); w -= sign(g)*Delta; s = sign(g)
  //   g*s < 0: Delta = max(eta_minus*Delta, delta_min); no step;          s = 0
  //   else   :                                          w -= sign(g)*Delta; s = sign(g)
  void Step(const Eigen::Ref<const Eigen::VectorXd>& grad, Eigen::Ref<Eigen::VectorXd> params);

  // Back to the initial state (all Delta = delta0, no previous sign).
  void Reset();

  int num_params() const { return static_cast<int>(delta_.size()); }
  const RpropSettings& settings() const { return settings_; }
  // Current per-weight step sizes Delta.
  const Eigen::VectorXd& step_sizes() const { return delta_; }
  // Sign of g remembered from the previous epoch (-1, 0, +1).
  const std::vector<int8_t>& previous_signs() const { return sign_; }

  // Serialises the state (settings included) / restores it; Load throws FileError (through the
  // reader) if the stored size or settings differ from this object's.
  void Save(ByteWriter* out) const;
  void Load(ByteReader* in);

 private:
  RpropSettings settings_;
  Eigen::VectorXd delta_;
  std::vector<int8_t> sign_;
};

// Backpropagation (gradient descent) settings; 2000-era online RTDP used lr 0.1-0.3, momentum 0.
struct BackpropSettings {
  double learning_rate = 0.1;  // lr.
  double momentum = 0.0;       // Fraction of the previous weight change added to this one.
  double weight_decay = 0.0;   // wd: delta_w gets -wd * w.
};

// Gradient descent with momentum and weight decay: delta_w = -lr*g + momentum*delta_w_prev - wd*w.
class Backprop {
 public:
  Backprop(int num_params, const BackpropSettings& settings);
  // Applies one update with gradient *grad* to *params*.
  void Step(const Eigen::Ref<const Eigen::VectorXd>& grad, Eigen::Ref<Eigen::VectorXd> params);
  // Forgets the previous weight change.
  void Reset();
  int num_params() const { return static_cast<int>(previous_.size()); }
  const BackpropSettings& settings() const { return settings_; }
  // The previous weight change delta_w_prev.
  const Eigen::VectorXd& previous_step() const { return previous_; }
  void Save(ByteWriter* out) const;
  void Load(ByteReader* in);

 private:
  BackpropSettings settings_;
  Eigen::VectorXd previous_;
};

// Adam settings (paper defaults).
struct AdamSettings {
  double learning_rate = 1e-3;  // alpha.
  double beta1 = 0.9;           // Decay of the first-moment estimate.
  double beta2 = 0.999;         // Decay of the second-moment estimate.
  double epsilon = 1e-8;        // Added to sqrt(v_hat).
  double weight_decay = 0.0;    // Added to the gradient as wd * w (L2, not decoupled).
};

// Adam: m = b1 m + (1-b1) g; v = b2 v + (1-b2) g^2; w -= lr * m_hat / (sqrt(v_hat) + eps).
class Adam {
 public:
  Adam(int num_params, const AdamSettings& settings);
  void Step(const Eigen::Ref<const Eigen::VectorXd>& grad, Eigen::Ref<Eigen::VectorXd> params);
  void Reset();
  int num_params() const { return static_cast<int>(m_.size()); }
  const AdamSettings& settings() const { return settings_; }
  // Number of steps taken so far (t in the bias corrections).
  int64_t steps() const { return t_; }
  void Save(ByteWriter* out) const;
  void Load(ByteReader* in);

 private:
  AdamSettings settings_;
  Eigen::VectorXd m_;
  Eigen::VectorXd v_;
  int64_t t_ = 0;
};

// Appends every field of a settings struct to *out* (for settings fingerprints).
void WriteSettings(const RpropSettings& settings, ByteWriter* out);
void WriteSettings(const BackpropSettings& settings, ByteWriter* out);
void WriteSettings(const AdamSettings& settings, ByteWriter* out);

}  // namespace stormer::rl
