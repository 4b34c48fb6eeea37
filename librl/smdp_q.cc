// Implementation of SMDP Q-learning with one net per action (see smdp_q.h): the Q nets and their
// evaluator (greedy / epsilon-greedy choice, targets, single-pattern gradients), the online
// update, the growing-batch NFQ learner and the binary encoding of transitions.
//
// NFQ targets are computed over fixed chunks of kTargetChunk transitions: per chunk and action b,
// the next-state features of the chunk's continuing transitions with b legal are gathered into
// one matrix and evaluated with a single batched Net::Forward, whose columns are bit-identical to
// single-pattern evaluations. Each target depends only on its own transition, so the result does
// not depend on the chunking, the schedule or the number of threads.
#include "librl/smdp_q.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace stormer::rl {
namespace {

// Transitions per target chunk (fixes nothing numerically; only the batch size of Forward).
constexpr int kTargetChunk = 256;

// Tags of the serialised formats.
constexpr const char* kTransitionsTag = "smdp-transitions-v1";
constexpr const char* kNfqTag = "nfq-learner-v1";

// Stream of the learner's weight-initialisation generator.
constexpr uint64_t kNfqInitStream = 0x4E4651;  // "NFQ"

// Largest observation size ReadTransitions accepts (keeps the per-item byte count in range).
constexpr uint32_t kMaxObservationSize = 1u << 24;

// Bytes of a serialised transition without its observation vectors.
constexpr uint32_t kTransitionFixedBytes = 4 + 8 + 1 + 1;

bool ValidOutcome(SmdpOutcome outcome) {
  return outcome == SmdpOutcome::kContinue || outcome == SmdpOutcome::kGoal ||
         outcome == SmdpOutcome::kFailure;
}

// Checks a transition against the map; returns nullptr if it is fine, else what is wrong.
const char* TransitionError(const QFeatureMap& map, const SmdpTransition& t) {
  if (t.obs.size() != map.ObservationSize()) return "observation of the wrong size";
  if (t.action < 0 || t.action >= map.NumActions()) return "action out of range";
  if (!std::isfinite(t.cost) || t.cost < 0.0) return "cost negative or not finite";
  if (!ValidOutcome(t.outcome)) return "unknown outcome";
  if (t.next_obs.size() != 0 && t.next_obs.size() != map.ObservationSize()) {
    return "next observation of the wrong size";
  }
  if (t.outcome == SmdpOutcome::kContinue) {
    if (t.next_obs.size() == 0) return "kContinue without a next observation";
    bool any = false;
    for (int b = 0; b < map.NumActions() && !any; ++b) any = map.Legal(t.next_obs, b);
    if (!any) return "kContinue into a next observation without legal actions";
  }
  return nullptr;
}

// Clipped SMDP target from the cost, the outcome and (kContinue) min_b Q_b(next_obs).
double ClippedTarget(double cost, SmdpOutcome outcome, double min_next_q) {
  double y = cost;
  if (outcome == SmdpOutcome::kFailure) {
    y += 1.0;
  } else if (outcome == SmdpOutcome::kContinue) {
    y += min_next_q;
  }
  return std::clamp(y, 0.0, 1.0);
}

// A net of the shape QNets::Make builds.
Net MakeQNet(int inputs, const std::vector<int>& hidden) {
  return Net::Mlp(inputs, hidden, 1, Activation::kTanh, Activation::kLogistic);
}

// Per-thread scratch of the NFQ target computation.
struct TargetScratch {
  std::vector<Eigen::MatrixXd> x;  // per action: next-state features, NumInputs(b) x chunk
  std::vector<NetWorkspace> ws;    // per action
  Eigen::MatrixXd out;             // 1 x chunk
  std::vector<int> which;          // column -> transition offset in the chunk
  std::vector<double> min_q;       // per transition of the chunk
};

}  // namespace

// ---------------------------------------------------------------------------------------------
// QNets

QNets::QNets(const QFeatureMap* map, std::vector<Net> nets) : map_(map), nets_(std::move(nets)) {
  if (map_ == nullptr) throw std::invalid_argument("QNets: null feature map");
  const int actions = map_->NumActions();
  if (static_cast<int>(nets_.size()) != actions) {
    throw std::invalid_argument("QNets: " + std::to_string(nets_.size()) + " nets for " +
                                std::to_string(actions) + " actions");
  }
  for (int a = 0; a < actions; ++a) {
    const Net& net = nets_[static_cast<size_t>(a)];
    if (net.num_inputs() != map_->NumInputs(a) || net.num_outputs() != 1) {
      throw std::invalid_argument("QNets: net of action " + std::to_string(a) + " has " +
                                  std::to_string(net.num_inputs()) + " inputs and " +
                                  std::to_string(net.num_outputs()) + " outputs, expected " +
                                  std::to_string(map_->NumInputs(a)) + " and 1");
    }
  }
}

QNets QNets::Make(const QFeatureMap* map, const std::vector<int>& hidden, double init_range,
                  Rng* rng) {
  if (map == nullptr || rng == nullptr) throw std::invalid_argument("QNets::Make: null argument");
  std::vector<Net> nets;
  nets.reserve(static_cast<size_t>(map->NumActions()));
  for (int a = 0; a < map->NumActions(); ++a) {
    nets.push_back(MakeQNet(map->NumInputs(a), hidden));
    nets.back().InitUniform(init_range, rng);
  }
  return QNets(map, std::move(nets));
}

// ---------------------------------------------------------------------------------------------
// QEvaluator

QEvaluator::QEvaluator(const QNets* nets) : nets_(nets) {
  if (nets_ == nullptr || nets_->map() == nullptr) {
    throw std::invalid_argument("QEvaluator: nets without a feature map");
  }
  const QFeatureMap& map = *nets_->map();
  const int actions = nets_->num_actions();
  features_.resize(static_cast<size_t>(actions));
  ws_.resize(static_cast<size_t>(actions));
  for (int a = 0; a < actions; ++a) {
    features_[static_cast<size_t>(a)].setZero(map.NumInputs(a));
    ws_[static_cast<size_t>(a)].Reserve(nets_->nets()[static_cast<size_t>(a)], 1);
  }
}

void QEvaluator::CheckObservation(const Eigen::VectorXd& obs) const {
  if (obs.size() != nets_->map()->ObservationSize()) {
    throw std::invalid_argument("QEvaluator: observation of size " + std::to_string(obs.size()) +
                                ", expected " + std::to_string(nets_->map()->ObservationSize()));
  }
}

void QEvaluator::CheckAction(int action) const {
  if (action < 0 || action >= nets_->num_actions()) {
    throw std::out_of_range("QEvaluator: action " + std::to_string(action) + " out of range");
  }
}

double QEvaluator::QUnchecked(const Eigen::VectorXd& obs, int action) {
  const size_t a = static_cast<size_t>(action);
  nets_->map()->Features(obs, action, features_[a]);
  return nets_->nets()[a].Value(features_[a], &ws_[a]);
}

double QEvaluator::Q(const Eigen::VectorXd& obs, int action) {
  CheckObservation(obs);
  CheckAction(action);
  return QUnchecked(obs, action);
}

int QEvaluator::Greedy(const Eigen::VectorXd& obs, double* value, int preferred, double tolerance) {
  CheckObservation(obs);
  const QFeatureMap& map = *nets_->map();
  int best = -1;
  double best_q = 0.0;
  bool preferred_legal = false;
  double preferred_q = 0.0;
  for (int a = 0; a < nets_->num_actions(); ++a) {
    if (!map.Legal(obs, a)) continue;
    const double q = QUnchecked(obs, a);
    if (best < 0 || q < best_q) {
      best = a;
      best_q = q;
    }
    if (a == preferred) {
      preferred_legal = true;
      preferred_q = q;
    }
  }
  if (best < 0) throw std::logic_error("QEvaluator::Greedy: no legal action");
  if (preferred_legal && preferred_q - best_q <= tolerance) {
    best = preferred;
    best_q = preferred_q;
  }
  if (value != nullptr) *value = best_q;
  return best;
}

double QEvaluator::MinQ(const Eigen::VectorXd& obs) {
  double value = 0.0;
  Greedy(obs, &value);
  return value;
}

int QEvaluator::EpsilonGreedy(const Eigen::VectorXd& obs, double epsilon, Rng* rng, int preferred,
                              double tolerance) {
  CheckObservation(obs);
  if (rng->Bernoulli(epsilon)) {
    const QFeatureMap& map = *nets_->map();
    int legal = 0;
    for (int a = 0; a < nets_->num_actions(); ++a) legal += map.Legal(obs, a) ? 1 : 0;
    if (legal == 0) throw std::logic_error("QEvaluator::EpsilonGreedy: no legal action");
    int k = rng->UniformInt(legal);
    for (int a = 0; a < nets_->num_actions(); ++a) {
      if (map.Legal(obs, a) && k-- == 0) return a;
    }
  }
  return Greedy(obs, nullptr, preferred, tolerance);
}

double QEvaluator::Target(const SmdpTransition& t) {
  if (!ValidOutcome(t.outcome)) throw std::invalid_argument("QEvaluator::Target: bad outcome");
  const double min_next_q = t.outcome == SmdpOutcome::kContinue ? MinQ(t.next_obs) : 0.0;
  return ClippedTarget(t.cost, t.outcome, min_next_q);
}

const Eigen::VectorXd& QEvaluator::Gradient(const Eigen::VectorXd& obs, int action, double target,
                                            double* q) {
  CheckObservation(obs);
  CheckAction(action);
  const size_t a = static_cast<size_t>(action);
  const Net& net = nets_->nets()[a];
  const double value = QUnchecked(obs, action);  // also fills features_[a]
  if (q != nullptr) *q = value;
  if (grad_.size() != net.num_params()) grad_.resize(net.num_params());
  grad_.setZero();
  const Eigen::Map<const Eigen::MatrixXd> input(features_[a].data(), features_[a].size(), 1);
  const Eigen::Map<const Eigen::MatrixXd> y(&target, 1, 1);
  net.AccumulateGradient(input, y, grad_, &ws_[a]);
  return grad_;
}

// ---------------------------------------------------------------------------------------------
// Online update

double OnlineQUpdate(const OnlineQSettings& settings, const SmdpTransition& t, QNets* nets,
                     QEvaluator* evaluator) {
  if (nets == nullptr || evaluator == nullptr || evaluator->nets() != nets) {
    throw std::invalid_argument("OnlineQUpdate: the evaluator must read the updated nets");
  }
  const double y = evaluator->Target(t);
  double q = 0.0;
  const Eigen::VectorXd& grad = evaluator->Gradient(t.obs, t.action, y, &q);
  const double lr = y < q ? settings.lr_down : (y > q ? settings.lr_up : 0.0);
  if (lr != 0.0) {
    Eigen::Ref<Eigen::VectorXd> params =
        nets->mutable_nets()[static_cast<size_t>(t.action)].mutable_params();
    params -= lr * grad;
  }
  return y;
}

// ---------------------------------------------------------------------------------------------
// NFQ

uint64_t SettingsHash(const NfqSettings& settings) {
  ByteWriter out;
  out.String("nfq-settings-v1");
  out.U32(static_cast<uint32_t>(settings.epochs));
  WriteSettings(settings.rprop, &out);
  out.U8(settings.reinit ? 1 : 0);
  out.F64(settings.init_range);
  out.U32(static_cast<uint32_t>(settings.hidden.size()));
  for (int h : settings.hidden) out.U32(static_cast<uint32_t>(h));
  out.U8(settings.optimistic ? 1 : 0);
  return Fnv1a64(out.bytes());
}

NfqLearner::NfqLearner(const QFeatureMap* map, const NfqSettings& settings, uint64_t seed)
    : map_(map), settings_(settings), rng_(seed, kNfqInitStream) {
  if (map_ == nullptr) throw std::invalid_argument("NfqLearner: null feature map");
  if (settings_.epochs < 0) throw std::invalid_argument("NfqLearner: epochs < 0");
  if (!(settings_.init_range >= 0.0)) throw std::invalid_argument("NfqLearner: init_range < 0");
  for (int h : settings_.hidden) {
    if (h < 1) throw std::invalid_argument("NfqLearner: a hidden layer needs >= 1 unit");
  }
}

void NfqLearner::Add(const std::vector<SmdpTransition>& transitions) {
  for (size_t i = 0; i < transitions.size(); ++i) {
    if (const char* error = TransitionError(*map_, transitions[i])) {
      throw std::invalid_argument("NfqLearner::Add: transition " + std::to_string(i) + ": " +
                                  error);
    }
  }
  transitions_.insert(transitions_.end(), transitions.begin(), transitions.end());
  previous_targets_.resize(transitions_.size(), std::numeric_limits<double>::quiet_NaN());
}

void NfqLearner::SyncCache() {
  const int actions = map_->NumActions();
  if (static_cast<int>(data_.size()) != actions) {
    data_.assign(static_cast<size_t>(actions), Dataset{});
    for (int a = 0; a < actions; ++a) {
      data_[static_cast<size_t>(a)].inputs.resize(map_->NumInputs(a), 0);
      data_[static_cast<size_t>(a)].targets.resize(1, 0);
    }
    column_.clear();
    cached_ = 0;
  }
  if (static_cast<int>(engines_.size()) != actions) engines_.resize(static_cast<size_t>(actions));
  const int64_t n = size();
  if (cached_ == n) return;
  // Columns of the new transitions, in order.
  std::vector<int> count(static_cast<size_t>(actions));
  for (int a = 0; a < actions; ++a) count[static_cast<size_t>(a)] = data_[a].size();
  column_.resize(static_cast<size_t>(n));
  for (int64_t i = cached_; i < n; ++i) {
    column_[static_cast<size_t>(i)] = count[static_cast<size_t>(transitions_[i].action)]++;
  }
  for (int a = 0; a < actions; ++a) {
    Dataset& d = data_[static_cast<size_t>(a)];
    d.inputs.conservativeResize(Eigen::NoChange, count[static_cast<size_t>(a)]);
    d.targets.conservativeResize(Eigen::NoChange, count[static_cast<size_t>(a)]);
  }
  const int64_t begin = cached_;
#pragma omp parallel for schedule(static) if (n - begin >= 4 * kTargetChunk && !omp_in_parallel())
  for (int64_t i = begin; i < n; ++i) {
    const SmdpTransition& t = transitions_[static_cast<size_t>(i)];
    map_->Features(t.obs, t.action, data_[static_cast<size_t>(t.action)].inputs.col(column_[i]));
  }
  cached_ = n;
}

void NfqLearner::ComputeTargets(const QNets& nets, std::vector<double>* targets) const {
  const int actions = map_->NumActions();
  const int64_t n = size();
  const int64_t chunks = (n + kTargetChunk - 1) / kTargetChunk;
  const int threads = omp_in_parallel() ? 1 : std::max(1, omp_get_max_threads());
  std::vector<TargetScratch> scratch(static_cast<size_t>(threads));
  targets->resize(static_cast<size_t>(n));
#pragma omp parallel for schedule(dynamic, 1) if (threads > 1 && chunks > 1)
  for (int64_t c = 0; c < chunks; ++c) {
    TargetScratch& s = scratch[static_cast<size_t>(omp_in_parallel() ? omp_get_thread_num() : 0)];
    if (s.x.empty()) {
      s.x.resize(static_cast<size_t>(actions));
      s.ws.resize(static_cast<size_t>(actions));
      for (int b = 0; b < actions; ++b) s.x[b].resize(map_->NumInputs(b), kTargetChunk);
      s.out.resize(1, kTargetChunk);
      s.which.resize(kTargetChunk);
      s.min_q.resize(kTargetChunk);
    }
    const int64_t begin = c * kTargetChunk;
    const int m = static_cast<int>(std::min<int64_t>(kTargetChunk, n - begin));
    std::fill(s.min_q.begin(), s.min_q.begin() + m, std::numeric_limits<double>::infinity());
    for (int b = 0; b < actions; ++b) {
      int cols = 0;
      for (int k = 0; k < m; ++k) {
        const SmdpTransition& t = transitions_[static_cast<size_t>(begin + k)];
        if (t.outcome != SmdpOutcome::kContinue || !map_->Legal(t.next_obs, b)) continue;
        map_->Features(t.next_obs, b, s.x[b].col(cols));
        s.which[cols++] = k;
      }
      if (cols == 0) continue;
      nets.nets()[static_cast<size_t>(b)].Forward(s.x[b].leftCols(cols), s.out.leftCols(cols),
                                                  &s.ws[b]);
      for (int j = 0; j < cols; ++j) {
        double& q = s.min_q[static_cast<size_t>(s.which[j])];
        q = std::min(q, s.out(0, j));
      }
    }
    for (int k = 0; k < m; ++k) {
      const SmdpTransition& t = transitions_[static_cast<size_t>(begin + k)];
      (*targets)[static_cast<size_t>(begin + k)] = ClippedTarget(t.cost, t.outcome, s.min_q[k]);
    }
  }
}

double NfqLearner::Iterate(int iterations, QNets* nets) {
  if (nets == nullptr || nets->map() != map_) {
    throw std::invalid_argument("NfqLearner::Iterate: the nets must use the learner's map");
  }
  if (iterations < 0) throw std::invalid_argument("NfqLearner::Iterate: iterations < 0");
  const int64_t n = size();
  if (iterations == 0 || n == 0) return 0.0;
  SyncCache();
  const int actions = map_->NumActions();
  std::vector<double> fresh;
  double error = 0.0;
  for (int it = 0; it < iterations; ++it) {
    // Targets with the nets as they are now.
    ComputeTargets(*nets, &fresh);
    for (int64_t i = 0; i < n; ++i) {
      double y = fresh[static_cast<size_t>(i)];
      const double previous = previous_targets_[static_cast<size_t>(i)];
      if (settings_.optimistic && !std::isnan(previous)) y = std::min(previous, y);
      previous_targets_[static_cast<size_t>(i)] = y;
      const SmdpTransition& t = transitions_[static_cast<size_t>(i)];
      data_[static_cast<size_t>(t.action)].targets(0, column_[static_cast<size_t>(i)]) = y;
    }
    // Fits, action by action.
    error = 0.0;
    for (int a = 0; a < actions; ++a) {
      const Dataset& d = data_[static_cast<size_t>(a)];
      if (d.size() == 0) continue;
      Net& net = nets->mutable_nets()[static_cast<size_t>(a)];
      if (settings_.reinit) {
        Net fresh_net = MakeQNet(map_->NumInputs(a), settings_.hidden);
        for (int i = 0; i < net.num_inputs(); ++i) {
          fresh_net.SetInputScale(i, net.input_scale_pos()[i], net.input_scale_neg()[i]);
        }
        fresh_net.InitUniform(settings_.init_range, &rng_);
        net = std::move(fresh_net);
      }
      Rprop rprop(net.num_params(), settings_.rprop);
      error += FitRprop(d, settings_.epochs, &net, &rprop, &engines_[static_cast<size_t>(a)]);
    }
  }
  return 2.0 * error / static_cast<double>(n);
}

void NfqLearner::Save(ByteWriter* out) const {
  out->String(kNfqTag);
  out->U64(SettingsHash(settings_));
  const int actions = map_->NumActions();
  out->U32(static_cast<uint32_t>(actions));
  out->U32(static_cast<uint32_t>(map_->ObservationSize()));
  for (int a = 0; a < actions; ++a) out->U32(static_cast<uint32_t>(map_->NumInputs(a)));
  for (uint64_t word : rng_.state()) out->U64(word);
  WriteTransitions(transitions_, out);
  out->U32(static_cast<uint32_t>(previous_targets_.size()));
  for (double y : previous_targets_) out->F64(y);
}

void NfqLearner::Load(ByteReader* in) {
  if (in->String() != kNfqTag) in->Fail("expected an NFQ learner state");
  if (in->U64() != SettingsHash(settings_)) {
    in->Fail("the NFQ learner was saved with other settings");
  }
  const int actions = map_->NumActions();
  if (in->U32() != static_cast<uint32_t>(actions)) in->Fail("number of actions differs");
  if (in->U32() != static_cast<uint32_t>(map_->ObservationSize())) {
    in->Fail("observation size differs");
  }
  for (int a = 0; a < actions; ++a) {
    if (in->U32() != static_cast<uint32_t>(map_->NumInputs(a))) {
      in->Fail("number of inputs of action " + std::to_string(a) + " differs");
    }
  }
  Rng::StateWords state;
  for (uint64_t& word : state) word = in->U64();
  if (state[0] == 0 && state[1] == 0 && state[2] == 0 && state[3] == 0) {
    in->Fail("all-zero RNG state");
  }
  std::vector<SmdpTransition> transitions = ReadTransitions(in);
  for (size_t i = 0; i < transitions.size(); ++i) {
    if (const char* error = TransitionError(*map_, transitions[i])) {
      in->Fail("transition " + std::to_string(i) + ": " + error);
    }
  }
  const uint32_t count = in->Count(8, std::numeric_limits<uint32_t>::max(), "target");
  if (count != transitions.size()) in->Fail("number of targets differs from the transitions'");
  std::vector<double> targets(count);
  for (double& y : targets) {
    y = in->F64();
    if (!std::isnan(y) && !(y >= 0.0 && y <= 1.0)) in->Fail("target outside [0, 1]");
  }
  transitions_ = std::move(transitions);
  previous_targets_ = std::move(targets);
  rng_.set_state(state);
  data_.clear();
  column_.clear();
  cached_ = 0;
}

// ---------------------------------------------------------------------------------------------
// Transitions

void WriteTransitions(const std::vector<SmdpTransition>& transitions, ByteWriter* out) {
  const Eigen::Index obs_size = transitions.empty() ? 0 : transitions.front().obs.size();
  for (const SmdpTransition& t : transitions) {
    if (t.obs.size() != obs_size || (t.next_obs.size() != 0 && t.next_obs.size() != obs_size)) {
      throw std::invalid_argument("WriteTransitions: observations of different sizes");
    }
    if (t.action < 0) throw std::invalid_argument("WriteTransitions: negative action");
  }
  out->String(kTransitionsTag);
  out->U32(static_cast<uint32_t>(obs_size));
  out->U32(static_cast<uint32_t>(transitions.size()));
  for (const SmdpTransition& t : transitions) {
    out->U32(static_cast<uint32_t>(t.action));
    out->F64(t.cost);
    out->U8(static_cast<uint8_t>(t.outcome));
    out->U8(t.next_obs.size() != 0 ? 1 : 0);
    for (Eigen::Index i = 0; i < obs_size; ++i) out->F64(t.obs[i]);
    for (Eigen::Index i = 0; i < t.next_obs.size(); ++i) out->F64(t.next_obs[i]);
  }
}

std::vector<SmdpTransition> ReadTransitions(ByteReader* in) {
  if (in->String() != kTransitionsTag) in->Fail("expected SMDP transitions");
  const uint32_t obs_size = in->U32();
  if (obs_size > kMaxObservationSize) in->Fail("implausible observation size");
  const uint32_t count = in->Count(kTransitionFixedBytes + 8 * obs_size,
                                   std::numeric_limits<uint32_t>::max(), "transition");
  std::vector<SmdpTransition> transitions(count);
  for (SmdpTransition& t : transitions) {
    const uint32_t action = in->U32();
    if (action > static_cast<uint32_t>(std::numeric_limits<int>::max())) {
      in->Fail("action id out of range");
    }
    t.action = static_cast<int>(action);
    t.cost = in->F64();
    if (!std::isfinite(t.cost) || t.cost < 0.0) in->Fail("cost negative or not finite");
    const uint8_t outcome = in->U8();
    if (outcome > static_cast<uint8_t>(SmdpOutcome::kFailure)) in->Fail("unknown outcome");
    t.outcome = static_cast<SmdpOutcome>(outcome);
    const uint8_t has_next = in->U8();
    if (has_next > 1) in->Fail("bad next-observation flag");
    if (t.outcome == SmdpOutcome::kContinue && has_next == 0) {
      in->Fail("kContinue without a next observation");
    }
    t.obs.resize(obs_size);
    for (uint32_t i = 0; i < obs_size; ++i) t.obs[i] = in->FiniteF64("an observation value");
    if (has_next != 0) {
      if (in->remaining() < 8ull * obs_size) in->Fail("data ends inside a next observation");
      t.next_obs.resize(obs_size);
      for (uint32_t i = 0; i < obs_size; ++i) {
        t.next_obs[i] = in->FiniteF64("a next-observation value");
      }
    }
  }
  return transitions;
}

}  // namespace stormer::rl
