// Implementation of Rprop, backprop and Adam updates (see optimizer.h).
#include "librl/optimizer.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

namespace stormer::rl {
namespace {

int8_t Sign(double x) { return x > 0.0 ? 1 : (x < 0.0 ? -1 : 0); }

void SaveVector(ByteWriter* out, const Eigen::VectorXd& v) {
  out->U32(static_cast<uint32_t>(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) out->F64(v[i]);
}

void LoadVector(ByteReader* in, Eigen::VectorXd* v, const char* what) {
  const uint32_t n = in->Count(8, 1u << 30, what);
  if (static_cast<Eigen::Index>(n) != v->size()) {
    in->Fail(std::string(what) + ": stored for " + std::to_string(n) + " weights, expected " +
             std::to_string(v->size()));
  }
  for (uint32_t i = 0; i < n; ++i) (*v)[i] = in->FiniteF64(what);
}

void ExpectSetting(ByteReader* in, double expected, const char* what) {
  const double stored = in->F64();
  if (!(stored == expected) && !(std::isnan(stored) && std::isnan(expected))) {
    in->Fail(std::string("optimizer setting ") + what + " differs (stored " +
             std::to_string(stored) + ", current " + std::to_string(expected) + ")");
  }
}

}  // namespace

Rprop::Rprop(int num_params, const RpropSettings& settings)
    : settings_(settings),
      delta_(Eigen::VectorXd::Constant(num_params, settings.delta0)),
      sign_(static_cast<size_t>(num_params), 0) {}

void Rprop::Step(const Eigen::Ref<const Eigen::VectorXd>& grad,
                 Eigen::Ref<Eigen::VectorXd> params) {
  assert(grad.size() == delta_.size() && params.size() == delta_.size());
  const RpropSettings& s = settings_;
  for (Eigen::Index i = 0; i < delta_.size(); ++i) {
    const double g = grad[i] + s.weight_decay * params[i];
    const int8_t sg = Sign(g);
    const int prod = sg * sign_[i];
    if (prod > 0) {
      delta_[i] = std::min(delta_[i] * s.eta_plus, s.delta_max);
      params[i] -= sg * delta_[i];
      sign_[i] = sg;
    } else if (prod < 0) {
      delta_[i] = std::max(delta_[i] * s.eta_minus, s.delta_min);
      sign_[i] = 0;
    } else {
      params[i] -= sg * delta_[i];
      sign_[i] = sg;
    }
  }
}

void Rprop::Reset() {
  delta_.setConstant(settings_.delta0);
  std::fill(sign_.begin(), sign_.end(), 0);
}

void Rprop::Save(ByteWriter* out) const {
  out->String("rprop");
  WriteSettings(settings_, out);
  SaveVector(out, delta_);
  out->U32(static_cast<uint32_t>(sign_.size()));
  for (int8_t s : sign_) out->U8(static_cast<uint8_t>(s));
}

void Rprop::Load(ByteReader* in) {
  if (in->String() != "rprop") in->Fail("expected an Rprop state");
  ExpectSetting(in, settings_.delta0, "delta0");
  ExpectSetting(in, settings_.delta_max, "delta_max");
  ExpectSetting(in, settings_.delta_min, "delta_min");
  ExpectSetting(in, settings_.eta_plus, "eta_plus");
  ExpectSetting(in, settings_.eta_minus, "eta_minus");
  ExpectSetting(in, settings_.weight_decay, "weight_decay");
  Eigen::VectorXd delta(delta_.size());
  LoadVector(in, &delta, "Rprop step sizes");
  const uint32_t n = in->Count(1, 1u << 30, "Rprop signs");
  if (n != sign_.size()) in->Fail("Rprop signs: wrong count");
  std::vector<int8_t> sign(n);
  for (uint32_t i = 0; i < n; ++i) {
    const int8_t s = static_cast<int8_t>(in->U8());
    if (s < -1 || s > 1) in->Fail("Rprop sign out of range");
    sign[i] = s;
  }
  delta_ = delta;
  sign_ = sign;
}

Backprop::Backprop(int num_params, const BackpropSettings& settings)
    : settings_(settings), previous_(Eigen::VectorXd::Zero(num_params)) {}

void Backprop::Step(const Eigen::Ref<const Eigen::VectorXd>& grad,
                    Eigen::Ref<Eigen::VectorXd> params) {
  assert(grad.size() == previous_.size() && params.size() == previous_.size());
  const BackpropSettings& s = settings_;
  for (Eigen::Index i = 0; i < previous_.size(); ++i) {
    const double step =
        -s.learning_rate * grad[i] + s.momentum * previous_[i] - s.weight_decay * params[i];
    params[i] += step;
    previous_[i] = step;
  }
}

void Backprop::Reset() { previous_.setZero(); }

void Backprop::Save(ByteWriter* out) const {
  out->String("backprop");
  WriteSettings(settings_, out);
  SaveVector(out, previous_);
}

void Backprop::Load(ByteReader* in) {
  if (in->String() != "backprop") in->Fail("expected a backprop state");
  ExpectSetting(in, settings_.learning_rate, "learning_rate");
  ExpectSetting(in, settings_.momentum, "momentum");
  ExpectSetting(in, settings_.weight_decay, "weight_decay");
  Eigen::VectorXd previous(previous_.size());
  LoadVector(in, &previous, "backprop previous step");
  previous_ = previous;
}

Adam::Adam(int num_params, const AdamSettings& settings)
    : settings_(settings),
      m_(Eigen::VectorXd::Zero(num_params)),
      v_(Eigen::VectorXd::Zero(num_params)) {}

void Adam::Step(const Eigen::Ref<const Eigen::VectorXd>& grad, Eigen::Ref<Eigen::VectorXd> params) {
  assert(grad.size() == m_.size() && params.size() == m_.size());
  const AdamSettings& s = settings_;
  ++t_;
  const double c1 = 1.0 - std::pow(s.beta1, static_cast<double>(t_));
  const double c2 = 1.0 - std::pow(s.beta2, static_cast<double>(t_));
  for (Eigen::Index i = 0; i < m_.size(); ++i) {
    const double g = grad[i] + s.weight_decay * params[i];
    m_[i] = s.beta1 * m_[i] + (1.0 - s.beta1) * g;
    v_[i] = s.beta2 * v_[i] + (1.0 - s.beta2) * g * g;
    const double m_hat = m_[i] / c1;
    const double v_hat = v_[i] / c2;
    params[i] -= s.learning_rate * m_hat / (std::sqrt(v_hat) + s.epsilon);
  }
}

void Adam::Reset() {
  m_.setZero();
  v_.setZero();
  t_ = 0;
}

void Adam::Save(ByteWriter* out) const {
  out->String("adam");
  WriteSettings(settings_, out);
  out->I64(t_);
  SaveVector(out, m_);
  SaveVector(out, v_);
}

void Adam::Load(ByteReader* in) {
  if (in->String() != "adam") in->Fail("expected an Adam state");
  ExpectSetting(in, settings_.learning_rate, "learning_rate");
  ExpectSetting(in, settings_.beta1, "beta1");
  ExpectSetting(in, settings_.beta2, "beta2");
  ExpectSetting(in, settings_.epsilon, "epsilon");
  ExpectSetting(in, settings_.weight_decay, "weight_decay");
  const int64_t t = in->I64();
  if (t < 0) in->Fail("negative Adam step count");
  Eigen::VectorXd m(m_.size());
  Eigen::VectorXd v(v_.size());
  LoadVector(in, &m, "Adam first moments");
  LoadVector(in, &v, "Adam second moments");
  t_ = t;
  m_ = m;
  v_ = v;
}

void WriteSettings(const RpropSettings& settings, ByteWriter* out) {
  out->F64(settings.delta0);
  out->F64(settings.delta_max);
  out->F64(settings.delta_min);
  out->F64(settings.eta_plus);
  out->F64(settings.eta_minus);
  out->F64(settings.weight_decay);
}

void WriteSettings(const BackpropSettings& settings, ByteWriter* out) {
  out->F64(settings.learning_rate);
  out->F64(settings.momentum);
  out->F64(settings.weight_decay);
}

void WriteSettings(const AdamSettings& settings, ByteWriter* out) {
  out->F64(settings.learning_rate);
  out->F64(settings.beta1);
  out->F64(settings.beta2);
  out->F64(settings.epsilon);
  out->F64(settings.weight_decay);
}

}  // namespace stormer::rl
