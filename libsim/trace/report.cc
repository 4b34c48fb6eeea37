// Text and JSON forms of the conformance reports; see report.h.
#include "libsim/trace/report.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace stormer::sim::trace {
namespace {

using nlohmann::json;

std::string Printf(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string Printf(const char* format, ...) {
  char buf[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof(buf), format, args);
  va_end(args);
  return buf;
}

// A max-error table cell: "-" when nothing was compared.
std::string Cell(const QuantityStats& s) {
  if (s.values == 0) return Printf("%9s", "-");
  return Printf("%9.2e", s.max_abs_error);
}

std::string Units(double u) {
  if (std::isinf(u)) return "inf";
  return Printf("%.3g", u);
}

std::string Describe(const ValueReport& v) {
  std::string s =
      Printf("t=%d %s expected %s got %s", v.t, v.what.c_str(), v.expected.c_str(), v.got.c_str());
  if (v.tolerance > 0.0) {
    s += Printf(" (error %.3g = %s u, tolerance %.3g)", v.abs_error, Units(v.units).c_str(),
                v.tolerance);
  }
  return s;
}

std::string TableHeader() {
  std::string h = Printf("%-18s %4s %4s %7s", "category", "eps", "fail", "records");
  for (int q = 0; q < kNumQuantities; ++q) {
    h += Printf(" %9s", std::string(QuantityName(static_cast<Quantity>(q))).c_str());
  }
  h += Printf(" %8s %8s\n", "worst_u", "discrete");
  return h;
}

std::string TableRow(const std::string& name, int eps, int failed, int records,
                     const std::array<QuantityStats, kNumQuantities>& stats, double worst_units,
                     int discrete) {
  std::string row = Printf("%-18s %4d %4d %7d", name.c_str(), eps, failed, records);
  for (int q = 0; q < kNumQuantities; ++q) {
    row += ' ';
    row += Cell(stats[q]);
  }
  row += Printf(" %8s %8d\n", Units(worst_units).c_str(), discrete);
  return row;
}

json StatsJson(const std::array<QuantityStats, kNumQuantities>& stats, bool units) {
  json j = json::object();
  for (int q = 0; q < kNumQuantities; ++q) {
    const std::string name(QuantityName(static_cast<Quantity>(q)));
    if (stats[q].values == 0) {
      j[name] = nullptr;
    } else {
      j[name] = units ? stats[q].max_units : stats[q].max_abs_error;
    }
  }
  return j;
}

json ValueJson(const std::optional<ValueReport>& v) {
  if (!v) return nullptr;
  return json{{"t", v->t},
              {"what", v->what},
              {"expected", v->expected},
              {"got", v->got},
              {"abs_error", v->abs_error},
              {"units", v->units},
              {"tolerance", v->tolerance}};
}

json SettingsJson(const CheckSettings& s) {
  return json{{"tolerance_units", s.tolerance_units},
              {"abs_floor", s.abs_floor},
              {"check_state_bits", s.check_state_bits},
              {"noise", false},
              {"referee", "per episode: off iff coach && !coach_w_referee"},
              {"start", "exact initial state, free-running"}};
}

}  // namespace

std::string SummaryLine(const ConformanceReport& report) {
  return Printf("trace-check: %d episodes, %d failed, max position error %.3g m", report.episodes,
                report.failed, report.max_position_error);
}

std::string SummaryLine(const NoisyReport& report) {
  return Printf("trace-check: %d scenarios, %d failed, %d of %d numbers with |z| >= %g",
                static_cast<int>(report.scenarios.size()), report.failed_scenarios,
                report.failed_numbers, report.numbers, report.settings.z_max);
}

std::string FormatReport(const ConformanceReport& report, bool verbose) {
  const CheckSettings& s = report.settings;
  std::string out;
  out += "trace-check: " + (report.file.empty() ? std::string("(traces)") : report.file) + "\n";
  out += Printf(
      "settings: free-running replay from the exact start state, noise off, referee per "
      "episode (off iff coach && !coach_w_referee); tolerance %g print unit(s) of the "
      "printed value (6 significant digits, floor %g); state bits %s\n",
      s.tolerance_units, s.abs_floor, s.check_state_bits ? "checked" : "not checked");
  if (report.skipped_noisy > 0) {
    out += Printf("skipped %d noisy episode(s) (use --noisy)\n", report.skipped_noisy);
  }
  out +=
      "max abs error per category (m, m/cycle, deg, stamina units; worst_u = largest error "
      "in print units; discrete = pmode/time/score/state mismatches)\n";
  out += TableHeader();
  std::array<QuantityStats, kNumQuantities> all{};
  int records = 0;
  int discrete = 0;
  double worst = 0.0;
  for (const CategoryResult& c : report.categories) {
    out += TableRow(c.category, c.episodes, c.failed, c.records, c.stats, c.worst_units,
                    c.discrete_failed);
    for (int q = 0; q < kNumQuantities; ++q) {
      all[q].max_abs_error = std::max(all[q].max_abs_error, c.stats[q].max_abs_error);
      all[q].max_units = std::max(all[q].max_units, c.stats[q].max_units);
      all[q].values += c.stats[q].values;
    }
    records += c.records;
    discrete += c.discrete_failed;
    worst = std::max(worst, c.worst_units);
  }
  out += TableRow("all", report.episodes, report.failed, records, all, worst, discrete);
  for (const EpisodeResult& r : report.results) {
    if (r.passed && !verbose) continue;
    std::string line =
        Printf("%-4s %-16s %-18s line %d, %d records, referee %s", r.passed ? "ok" : "FAIL",
               r.name.c_str(), r.category.c_str(), r.line, r.records, r.referee ? "on" : "off");
    if (r.worst) line += ", worst " + Units(r.worst_units) + " u at " + Describe(*r.worst);
    out += line + "\n";
    if (r.first_failure) {
      out += Printf("     first failure: %s; %d value(s) failed\n",
                    Describe(*r.first_failure).c_str(), r.failed_values);
    }
    if (r.initial_overlap) {
      out +=
          "     note: objects overlap in the recorded start state; the server's trainer set-up "
          "runs the collision resolver at once (PHYSICS.md §16), so record 1 may differ\n";
    }
  }
  out += SummaryLine(report) + "\n";
  return out;
}

std::string FormatReport(const NoisyReport& report, bool verbose) {
  const NoisySettings& s = report.settings;
  std::string out;
  out += "trace-check --noisy: " + (report.file.empty() ? std::string("(traces)") : report.file) +
         "\n";
  out += Printf(
      "settings: seed %llu, as many simulated repeats as recorded, noise on (each episode's "
      "server noise parameters), referee per episode; end positions of the objects that move "
      "in the noise-free replay; two-sample z (mean: SE^2 = s1^2/n1 + s2^2/n2; std: SE^2 = "
      "s1^2/(2(n1-1)) + s2^2/(2(n2-1))), pass iff |z| < %g\n",
      static_cast<unsigned long long>(s.seed), s.z_max);
  if (report.skipped_noise_free > 0) {
    out += Printf("skipped %d noise-free episode(s)\n", report.skipped_noise_free);
  }
  out += Printf("%-14s %4s %5s %5s %-8s %-4s %11s %11s %11s %7s %s\n", "scenario", "t", "n_srv",
                "n_sim", "quantity", "stat", "server", "sim", "noise-free", "z", "");
  for (const NoisyScenarioResult& sc : report.scenarios) {
    if (sc.numbers.empty()) {
      out += Printf("%-14s %4d %5d %5d (no object moves in the noise-free replay)\n",
                    sc.name.c_str(), sc.final_t, sc.repeats, sc.repeats);
    }
    for (size_t i = 0; i < sc.numbers.size(); ++i) {
      const NoisyNumber& n = sc.numbers[i];
      // numbers are x mean, x std, y mean, y std per object; noise_free is x, y per object.
      const size_t coord = i / 2;
      std::string nf = n.statistic == "mean" && coord < sc.noise_free.size()
                           ? Printf("%11.6g", sc.noise_free[coord])
                           : Printf("%11s", "");
      out += Printf("%-14s %4d %5d %5d %-8s %-4s %11.6g %11.6g %s %7.3f %s\n", sc.name.c_str(),
                    sc.final_t, n.n_server, n.n_sim, n.quantity.c_str(), n.statistic.c_str(),
                    n.server, n.sim, nf.c_str(), n.z, n.passed ? "ok" : "FAIL");
    }
    if (verbose) {
      out += Printf("  %s: %d repeats, compared objects:", sc.name.c_str(), sc.repeats);
      for (const std::string& m : sc.moving) out += " " + m;
      out += sc.passed ? " -> ok\n" : " -> FAIL\n";
    }
  }
  out += SummaryLine(report) + "\n";
  return out;
}

json ToJson(const ConformanceReport& report) {
  json j;
  j["file"] = report.file;
  j["settings"] = SettingsJson(report.settings);
  j["episodes"] = report.episodes;
  j["failed"] = report.failed;
  j["skipped_noisy"] = report.skipped_noisy;
  j["max_position_error"] = report.max_position_error;
  j["passed"] = report.passed();
  j["categories"] = json::array();
  for (const CategoryResult& c : report.categories) {
    j["categories"].push_back(json{{"category", c.category},
                                   {"episodes", c.episodes},
                                   {"failed", c.failed},
                                   {"records", c.records},
                                   {"discrete_failed", c.discrete_failed},
                                   {"worst_units", c.worst_units},
                                   {"max_abs_error", StatsJson(c.stats, false)},
                                   {"max_units", StatsJson(c.stats, true)}});
  }
  j["results"] = json::array();
  for (const EpisodeResult& r : report.results) {
    j["results"].push_back(json{{"name", r.name},
                                {"category", r.category},
                                {"line", r.line},
                                {"records", r.records},
                                {"referee", r.referee},
                                {"passed", r.passed},
                                {"failed_values", r.failed_values},
                                {"discrete_failed", r.discrete_failed},
                                {"worst_units", r.worst_units},
                                {"worst", ValueJson(r.worst)},
                                {"first_failure", ValueJson(r.first_failure)},
                                {"initial_overlap", r.initial_overlap},
                                {"max_abs_error", StatsJson(r.stats, false)}});
  }
  j["summary"] = SummaryLine(report);
  return j;
}

json ToJson(const NoisyReport& report) {
  json j;
  j["file"] = report.file;
  j["settings"] = json{{"seed", report.settings.seed},
                       {"z_max", report.settings.z_max},
                       {"move_threshold", report.settings.move_threshold},
                       {"noise", true}};
  j["skipped_noise_free"] = report.skipped_noise_free;
  j["numbers"] = report.numbers;
  j["failed_numbers"] = report.failed_numbers;
  j["failed_scenarios"] = report.failed_scenarios;
  j["passed"] = report.passed();
  j["scenarios"] = json::array();
  for (const NoisyScenarioResult& sc : report.scenarios) {
    json numbers = json::array();
    for (const NoisyNumber& n : sc.numbers) {
      numbers.push_back(json{{"quantity", n.quantity},
                             {"statistic", n.statistic},
                             {"n_server", n.n_server},
                             {"n_sim", n.n_sim},
                             {"server", n.server},
                             {"sim", n.sim},
                             {"se", n.se},
                             {"z", n.z},
                             {"passed", n.passed}});
    }
    j["scenarios"].push_back(json{{"name", sc.name},
                                  {"category", sc.category},
                                  {"repeats", sc.repeats},
                                  {"final_t", sc.final_t},
                                  {"moving", sc.moving},
                                  {"noise_free", sc.noise_free},
                                  {"passed", sc.passed},
                                  {"numbers", numbers}});
  }
  j["summary"] = SummaryLine(report);
  return j;
}

}  // namespace stormer::sim::trace
