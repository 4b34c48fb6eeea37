// Conformance checks for Mdp implementations, in the spirit of OpenSpiel's shared game tests:
// random rollouts verify that Reset, Successor and Step are pure functions of their inputs, that
// features are finite, net indices are in range, and that successors computed concurrently from
// several OpenMP threads agree with serial ones (the concurrency contract of mdp.h). Every skill's
// and tactic's MDP should pass CheckMdp in its tests.
//
// States are compared through everything lookahead reads of them (classification, terminal
// cost or feature bits, net index, value bound, failure risk), so State needs no operator==. An
// MDP with batched model successors (BatchSuccessorMdp) must give Successor's bits for every
// action of every visited state, whole range and sub-range.
#pragma once

#include <omp.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "librl/mdp.h"
#include "librl/rng.h"

namespace stormer::rl {

// What CheckMdp does.
struct MdpCheckSettings {
  int episodes = 20;              // Random rollouts.
  uint64_t seed = 12345;          // Seed of start states and random actions.
  int max_steps = 0;              // Steps per rollout; 0 takes mdp.MaxSteps().
  int successor_actions = 8;      // Random actions whose Successor/Step are checked per state.
  bool check_concurrency = true;  // Compare all successors of each start state computed in
                                  // parallel with serial ones.
};

namespace internal {

// Everything lookahead reads of a state: its classification, and the bits of its terminal cost
// (terminal) or of its features, net index, value bound and failure risk (non-terminal).
template <Mdp M>
std::vector<uint64_t> Signature(const M& mdp, const typename M::State& s) {
  auto bits = [](double v) {
    uint64_t b = 0;
    std::memcpy(&b, &v, sizeof b);
    return b;
  };
  const Terminal t = mdp.Classify(s);
  std::vector<uint64_t> sig{static_cast<uint64_t>(t)};
  if (t != Terminal::kNone) {
    sig.push_back(bits(TerminalCostOf(mdp, s, t)));
    return sig;
  }
  std::vector<double> x(static_cast<size_t>(mdp.NumFeatures()));
  mdp.Features(s, x.data());
  for (double v : x) sig.push_back(bits(v));
  sig.push_back(static_cast<uint64_t>(NetIndexOf(mdp, s)));
  sig.push_back(bits(ValueBoundOf(mdp, s)));
  sig.push_back(bits(FailureRiskOf(mdp, s)));
  return sig;
}

}  // namespace internal

// Runs the checks and returns one message per problem found (empty: the MDP conforms).
template <Mdp M>
std::vector<std::string> CheckMdp(const M& mdp, const MdpCheckSettings& settings = {}) {
  using State = typename M::State;
  std::vector<std::string> problems;
  auto report = [&](const std::string& where, const std::string& what) {
    if (problems.size() < 50) problems.push_back(where + ": " + what);
  };
  const int actions = mdp.NumActions();
  const int features = mdp.NumFeatures();
  const int nets = NumNetsOf(mdp);
  if (actions < 1) report("mdp", "NumActions() < 1");
  if (features < 1) report("mdp", "NumFeatures() < 1");
  if (nets < 1) report("mdp", "NumNets() < 1");
  if (!(mdp.StepCost() >= 0.0 && mdp.StepCost() <= 1.0)) report("mdp", "StepCost() outside [0, 1]");
  if (mdp.MaxSteps() < 1) report("mdp", "MaxSteps() < 1");
  if (!problems.empty()) return problems;
  const int max_steps = settings.max_steps > 0 ? settings.max_steps : mdp.MaxSteps();
  Rng chooser(settings.seed, 0x43484B);
  std::vector<double> x(static_cast<size_t>(features));
  for (int e = 0; e < settings.episodes; ++e) {
    const uint64_t seed = DeriveSeed(settings.seed, static_cast<uint64_t>(e));
    const std::string episode = "episode " + std::to_string(e);
    State s = mdp.Reset(seed);
    if (internal::Signature(mdp, s) != internal::Signature(mdp, mdp.Reset(seed))) {
      report(episode, "Reset(seed) is not deterministic");
    }
    if (settings.check_concurrency) {
      std::vector<State> serial(static_cast<size_t>(actions));
      std::vector<State> parallel(static_cast<size_t>(actions));
      for (int a = 0; a < actions; ++a) mdp.Successor(s, a, &serial[static_cast<size_t>(a)]);
#pragma omp parallel for schedule(dynamic, 1)
      for (int a = 0; a < actions; ++a) mdp.Successor(s, a, &parallel[static_cast<size_t>(a)]);
      for (int a = 0; a < actions; ++a) {
        if (internal::Signature(mdp, serial[static_cast<size_t>(a)]) !=
            internal::Signature(mdp, parallel[static_cast<size_t>(a)])) {
          report(episode,
                 "Successor(start, " + std::to_string(a) + ") differs when computed concurrently");
        }
      }
    }
    Rng noise(seed, 0x4E4F49);
    for (int t = 0; t < max_steps; ++t) {
      const std::string where = episode + " step " + std::to_string(t);
      const Terminal terminal = mdp.Classify(s);
      if (terminal != mdp.Classify(s)) report(where, "Classify is not deterministic");
      if (terminal != Terminal::kNone) break;
      mdp.Features(s, x.data());
      for (int f = 0; f < features; ++f) {
        if (!std::isfinite(x[static_cast<size_t>(f)])) {
          report(where, "feature " + std::to_string(f) + " is not finite");
        }
      }
      const int k = NetIndexOf(mdp, s);
      if (k < 0 || k >= nets) report(where, "NetIndex " + std::to_string(k) + " out of range");
      if constexpr (BatchSuccessorMdp<M>) {
        // The batched model successors are the one-by-one ones, for every action (and for a
        // sub-range, as lookahead's threads ask for them).
        std::vector<State> all(static_cast<size_t>(actions));
        mdp.Successors(s, 0, actions, all.data());
        const int first = actions / 3;
        std::vector<State> part(static_cast<size_t>(actions - first));
        mdp.Successors(s, first, actions - first, part.data());
        for (int a = 0; a < actions; ++a) {
          State one;
          mdp.Successor(s, a, &one);
          const std::vector<uint64_t> sig = internal::Signature(mdp, one);
          if (sig != internal::Signature(mdp, all[static_cast<size_t>(a)]) ||
              (a >= first &&
               sig != internal::Signature(mdp, part[static_cast<size_t>(a - first)]))) {
            report(where, "Successors(s) differs from Successor(s, " + std::to_string(a) + ")");
          }
        }
      }
      for (int j = 0; j < settings.successor_actions; ++j) {
        const int a = chooser.UniformInt(actions);
        State m1, m2;
        mdp.Successor(s, a, &m1);
        mdp.Successor(s, a, &m2);
        if (internal::Signature(mdp, m1) != internal::Signature(mdp, m2)) {
          report(where, "Successor(s, " + std::to_string(a) + ") is not deterministic");
        }
        Rng r1(DeriveSeed(seed, static_cast<uint64_t>(t), static_cast<uint64_t>(j)));
        Rng r2 = r1;
        mdp.Step(s, a, &r1, &m1);
        mdp.Step(s, a, &r2, &m2);
        if (internal::Signature(mdp, m1) != internal::Signature(mdp, m2) ||
            r1.state() != r2.state()) {
          report(where,
                 "Step(s, " + std::to_string(a) + ", rng) is not a function of the rng state");
        }
      }
      State next;
      mdp.Step(s, chooser.UniformInt(actions), &noise, &next);
      s = next;
    }
  }
  return problems;
}

}  // namespace stormer::rl
