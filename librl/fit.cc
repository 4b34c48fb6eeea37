// Implementation of deterministic parallel batch gradients and the Rprop / Adam epoch loops.
#include "librl/fit.h"

#include <omp.h>

#include <algorithm>
#include <cassert>
#include <stdexcept>

namespace stormer::rl {
namespace {

// Below this many chunks the work does not pay for an OpenMP team.
constexpr int kMinParallelChunks = 4;

int NumChunks(int patterns) { return (patterns + kGradientChunk - 1) / kGradientChunk; }

void CheckShapes(const Net& net, const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                 const Eigen::Ref<const Eigen::MatrixXd>& targets,
                 const Eigen::Ref<const Eigen::VectorXd>& weights) {
  if (inputs.rows() != net.num_inputs() || targets.rows() != net.num_outputs() ||
      targets.cols() != inputs.cols() || (weights.size() != 0 && weights.size() != inputs.cols())) {
    throw std::invalid_argument("BatchGradient: pattern shapes do not match the net");
  }
}

}  // namespace

void BatchGradient::Prepare(const Net& net, int patterns, bool with_gradient) {
  const int threads = std::max(1, omp_get_max_threads());
  if (static_cast<int>(workspaces_.size()) < threads) workspaces_.resize(threads);
  for (NetWorkspace& ws : workspaces_) ws.Reserve(net, kGradientChunk);
  const int chunks = std::max(1, NumChunks(patterns));
  if (with_gradient && (chunk_grads_.rows() != net.num_params() || chunk_grads_.cols() < chunks)) {
    chunk_grads_.resize(net.num_params(), chunks);
  }
  if (chunk_errors_.size() < chunks) chunk_errors_.resize(chunks);
  if (!with_gradient &&
      (chunk_outputs_.rows() != net.num_outputs() ||
       chunk_outputs_.cols() < static_cast<Eigen::Index>(kGradientChunk) *
                                   static_cast<Eigen::Index>(workspaces_.size()))) {
    chunk_outputs_.resize(net.num_outputs(), static_cast<Eigen::Index>(kGradientChunk) *
                                                 static_cast<Eigen::Index>(workspaces_.size()));
  }
}

double BatchGradient::Compute(const Net& net, const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                              const Eigen::Ref<const Eigen::MatrixXd>& targets,
                              const Eigen::Ref<const Eigen::VectorXd>& weights,
                              Eigen::Ref<Eigen::VectorXd> grad) {
  CheckShapes(net, inputs, targets, weights);
  assert(grad.size() == net.num_params());
  const int patterns = static_cast<int>(inputs.cols());
  grad.setZero();
  if (patterns == 0) return 0.0;
  Prepare(net, patterns, true);
  const int chunks = NumChunks(patterns);
  const bool weighted = weights.size() != 0;
#pragma omp parallel for schedule(static) if (chunks >= kMinParallelChunks && !omp_in_parallel())
  for (int c = 0; c < chunks; ++c) {
    NetWorkspace* ws = &workspaces_[omp_in_parallel() ? omp_get_thread_num() : 0];
    const int begin = c * kGradientChunk;
    const int n = std::min(kGradientChunk, patterns - begin);
    Eigen::Ref<Eigen::VectorXd> g = chunk_grads_.col(c);
    g.setZero();
    if (weighted) {
      chunk_errors_[c] =
          net.AccumulateGradient(inputs.middleCols(begin, n), targets.middleCols(begin, n),
                                 weights.segment(begin, n), g, ws);
    } else {
      chunk_errors_[c] =
          net.AccumulateGradient(inputs.middleCols(begin, n), targets.middleCols(begin, n), g, ws);
    }
  }
  // Serial reduction in chunk order.
  double error = 0.0;
  for (int c = 0; c < chunks; ++c) {
    grad += chunk_grads_.col(c);
    error += chunk_errors_[c];
  }
  return error;
}

double BatchGradient::Error(const Net& net, const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                            const Eigen::Ref<const Eigen::MatrixXd>& targets,
                            const Eigen::Ref<const Eigen::VectorXd>& weights) {
  CheckShapes(net, inputs, targets, weights);
  const int patterns = static_cast<int>(inputs.cols());
  if (patterns == 0) return 0.0;
  Prepare(net, patterns, false);
  const int chunks = NumChunks(patterns);
  const bool weighted = weights.size() != 0;
#pragma omp parallel for schedule(static) if (chunks >= kMinParallelChunks && !omp_in_parallel())
  for (int c = 0; c < chunks; ++c) {
    const int t = omp_in_parallel() ? omp_get_thread_num() : 0;
    NetWorkspace* ws = &workspaces_[t];
    const int begin = c * kGradientChunk;
    const int n = std::min(kGradientChunk, patterns - begin);
    Eigen::Ref<Eigen::MatrixXd> out = chunk_outputs_.middleCols(t * kGradientChunk, n);
    net.Forward(inputs.middleCols(begin, n), out, ws);
    double e = 0.0;
    for (int j = 0; j < n; ++j) {
      double ej = 0.0;
      for (int i = 0; i < net.num_outputs(); ++i) {
        const double d = out(i, j) - targets(i, begin + j);
        ej += d * d;
      }
      e += (weighted ? weights[begin + j] : 1.0) * ej * 0.5;
    }
    chunk_errors_[c] = e;
  }
  double error = 0.0;
  for (int c = 0; c < chunks; ++c) error += chunk_errors_[c];
  return error;
}

double FitRprop(const Dataset& data, int epochs, Net* net, Rprop* rprop, BatchGradient* engine) {
  Eigen::VectorXd grad(net->num_params());
  for (int e = 0; e < epochs; ++e) {
    engine->Compute(*net, data.inputs, data.targets, data.weights, grad);
    rprop->Step(grad, net->mutable_params());
  }
  return engine->Error(*net, data.inputs, data.targets, data.weights);
}

double FitAdam(const Dataset& data, int epochs, Net* net, Adam* adam, BatchGradient* engine) {
  Eigen::VectorXd grad(net->num_params());
  for (int e = 0; e < epochs; ++e) {
    engine->Compute(*net, data.inputs, data.targets, data.weights, grad);
    adam->Step(grad, net->mutable_params());
  }
  return engine->Error(*net, data.inputs, data.targets, data.weights);
}

double DatasetError(const Net& net, const Dataset& data, BatchGradient* engine) {
  return engine->Error(net, data.inputs, data.targets, data.weights);
}

}  // namespace stormer::rl
