// Learning-curve CSV and SVG; see learning_curve.h.
#include "librl/learning_curve.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string_view>
#include <system_error>
#include <type_traits>

#include "librl/binary_io.h"
#include "librl/text.h"

namespace stormer::rl {
namespace {

constexpr char kCsvHeader[] =
    "cycle,updates,seconds,cycle_seconds,n,successes,success_rate,ci_low,ci_high,mean_steps,"
    "train_success";
constexpr int kCsvFields = 11;

std::string Header(const std::vector<std::string>& extra_names) {
  std::string h = kCsvHeader;
  for (const std::string& name : extra_names) h += "," + name;
  return h;
}

std::string Fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::vector<std::string_view> SplitCommas(std::string_view line) {
  std::vector<std::string_view> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

template <typename T>
T ParseNumber(std::string_view text, const std::string& label, int line, const char* column) {
  T value{};
  const std::from_chars_result r = std::from_chars(text.data(), text.data() + text.size(), value);
  bool finite = true;
  if constexpr (std::is_floating_point_v<T>) finite = std::isfinite(value);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || text.empty() || !finite) {
    throw FileError(
        label, "line " + std::to_string(line) + ": bad " + column + " '" + io::Clip(text) + "'");
  }
  return value;
}

std::string XmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `ticks` intervals up to max.
double NiceStep(double max, int ticks) {
  const double raw = max / ticks;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 5.0 ? 5.0 : 10.0) * mag;
}

// Tick label of an update count: 150000 -> "150k", 2500000 -> "2.5M".
std::string UpdatesLabel(double v) {
  char buf[32];
  if (v >= 1e6) {
    std::snprintf(buf, sizeof buf, "%gM", v / 1e6);
  } else if (v >= 1e3) {
    std::snprintf(buf, sizeof buf, "%gk", v / 1e3);
  } else {
    std::snprintf(buf, sizeof buf, "%g", v);
  }
  return buf;
}

}  // namespace

std::string CurveCsv(const std::vector<CurvePoint>& curve,
                     const std::vector<std::string>& extra_names, bool exact) {
  std::string out = Header(extra_names) + "\n";
  const auto rate = [&](double v) { return exact ? ExactText(v) : Fixed(v, 4); };
  const auto secs = [&](double v) { return exact ? ExactText(v) : Fixed(v, 2); };
  const auto mean = [&](double v) { return exact ? ExactText(v) : Fixed(v, 3); };
  for (const CurvePoint& p : curve) {
    out += std::to_string(p.cycle) + "," + std::to_string(p.updates) + "," + secs(p.seconds) + "," +
           secs(p.cycle_seconds) + "," + std::to_string(p.progress.n) + "," +
           std::to_string(p.progress.successes) + "," + rate(p.progress.rate) + "," +
           rate(p.progress.ci95.lo) + "," + rate(p.progress.ci95.hi) + "," +
           mean(p.progress.mean_steps) + "," + rate(p.train_success);
    for (size_t i = 0; i < extra_names.size(); ++i) {
      out += "," + mean(i < p.extra.size() ? p.extra[i] : 0.0);
    }
    out += "\n";
  }
  return out;
}

std::vector<CurvePoint> ParseCurveCsv(const std::string& text,
                                      const std::vector<std::string>& extra_names,
                                      const std::string& label) {
  std::vector<CurvePoint> curve;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  const std::string header = Header(extra_names);
  const int fields = kCsvFields + static_cast<int>(extra_names.size());
  while (std::getline(in, line)) {
    ++number;
    if (number == 1) {
      if (line != header) {
        throw FileError(label, "line 1: not a learning-curve header '" + header + "': '" +
                                   line.substr(0, 200) + "'");
      }
      continue;
    }
    if (line.empty()) continue;
    const std::vector<std::string_view> f = SplitCommas(line);
    if (static_cast<int>(f.size()) != fields) {
      throw FileError(label, "line " + std::to_string(number) + ": " + std::to_string(f.size()) +
                                 " fields, expected " + std::to_string(fields));
    }
    CurvePoint p;
    p.cycle = ParseNumber<int>(f[0], label, number, "cycle");
    p.updates = ParseNumber<int64_t>(f[1], label, number, "updates");
    p.seconds = ParseNumber<double>(f[2], label, number, "seconds");
    p.cycle_seconds = ParseNumber<double>(f[3], label, number, "cycle_seconds");
    p.progress.n = ParseNumber<int64_t>(f[4], label, number, "n");
    p.progress.successes = ParseNumber<int64_t>(f[5], label, number, "successes");
    p.progress.rate = ParseNumber<double>(f[6], label, number, "success_rate");
    p.progress.ci95.lo = ParseNumber<double>(f[7], label, number, "ci_low");
    p.progress.ci95.hi = ParseNumber<double>(f[8], label, number, "ci_high");
    p.progress.mean_steps = ParseNumber<double>(f[9], label, number, "mean_steps");
    p.train_success = ParseNumber<double>(f[10], label, number, "train_success");
    for (size_t i = 0; i < extra_names.size(); ++i) {
      p.extra.push_back(
          ParseNumber<double>(f[kCsvFields + i], label, number, extra_names[i].c_str()));
    }
    if (p.progress.n < 0 || p.progress.successes < 0 || p.progress.successes > p.progress.n) {
      throw FileError(label, "line " + std::to_string(number) + ": successes outside 0..n");
    }
    curve.push_back(std::move(p));
  }
  if (number == 0) throw FileError(label, "empty learning curve (no header)");
  return curve;
}

bool SameCurveIgnoringTiming(const std::vector<CurvePoint>& a, const std::vector<CurvePoint>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    CurvePoint x = a[i];
    CurvePoint y = b[i];
    x.seconds = y.seconds = 0.0;
    x.cycle_seconds = y.cycle_seconds = 0.0;
    if (!(x == y)) return false;
  }
  return true;
}

std::string CurveSvg(const std::vector<CurvePoint>& curve, const CurvePlot& plot) {
  // Plot area inside the canvas.
  constexpr double kWidth = 720, kHeight = 440;
  constexpr double kLeft = 70, kRight = 690, kTop = 50, kBottom = 380;
  double max_updates = 0.0;
  for (const CurvePoint& p : curve) {
    max_updates = std::max(max_updates, static_cast<double>(p.updates));
  }
  if (max_updates <= 0.0) max_updates = 1000.0;
  const double step = NiceStep(max_updates, 6);
  const double x_max = std::ceil(max_updates / step) * step;
  const auto px = [&](double updates) { return kLeft + (kRight - kLeft) * updates / x_max; };
  const auto py = [&](double rate) { return kBottom - (kBottom - kTop) * rate; };
  const auto num = [](double v) { return Fixed(v, 1); };

  std::string svg;
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(kWidth) + "\" height=\"" +
         num(kHeight) + "\" viewBox=\"0 0 " + num(kWidth) + " " + num(kHeight) +
         "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"" + num(kWidth / 2) + "\" y=\"28\" text-anchor=\"middle\" font-size=\"15\">" +
         XmlEscape(plot.title) + "</text>\n";

  // Grid, ticks and tick labels.
  svg += "<g stroke=\"#dddddd\" stroke-width=\"1\">\n";
  for (int i = 0; i <= 10; ++i) {
    const double y = py(i / 10.0);
    svg += "<line x1=\"" + num(kLeft) + "\" y1=\"" + num(y) + "\" x2=\"" + num(kRight) +
           "\" y2=\"" + num(y) + "\"/>\n";
  }
  for (double u = step; u <= x_max + 0.5 * step; u += step) {
    svg += "<line x1=\"" + num(px(u)) + "\" y1=\"" + num(kTop) + "\" x2=\"" + num(px(u)) +
           "\" y2=\"" + num(kBottom) + "\"/>\n";
  }
  svg += "</g>\n<g stroke=\"black\" stroke-width=\"1\">\n";
  svg += "<line x1=\"" + num(kLeft) + "\" y1=\"" + num(kBottom) + "\" x2=\"" + num(kRight) +
         "\" y2=\"" + num(kBottom) + "\"/>\n";
  svg += "<line x1=\"" + num(kLeft) + "\" y1=\"" + num(kTop) + "\" x2=\"" + num(kLeft) +
         "\" y2=\"" + num(kBottom) + "\"/>\n";
  for (int i = 0; i <= 10; ++i) {
    svg += "<line x1=\"" + num(kLeft - 5) + "\" y1=\"" + num(py(i / 10.0)) + "\" x2=\"" +
           num(kLeft) + "\" y2=\"" + num(py(i / 10.0)) + "\"/>\n";
  }
  for (double u = 0.0; u <= x_max + 0.5 * step; u += step) {
    svg += "<line x1=\"" + num(px(u)) + "\" y1=\"" + num(kBottom) + "\" x2=\"" + num(px(u)) +
           "\" y2=\"" + num(kBottom + 5) + "\"/>\n";
  }
  svg += "</g>\n<g fill=\"black\">\n";
  for (int i = 0; i <= 10; ++i) {
    svg += "<text x=\"" + num(kLeft - 8) + "\" y=\"" + num(py(i / 10.0) + 4) +
           "\" text-anchor=\"end\">" + Fixed(i / 10.0, 1) + "</text>\n";
  }
  for (double u = 0.0; u <= x_max + 0.5 * step; u += step) {
    svg += "<text x=\"" + num(px(u)) + "\" y=\"" + num(kBottom + 19) +
           "\" text-anchor=\"middle\">" + UpdatesLabel(u) + "</text>\n";
  }
  svg += "<text x=\"" + num((kLeft + kRight) / 2) + "\" y=\"" + num(kHeight - 18) +
         "\" text-anchor=\"middle\">" + XmlEscape(plot.x_label) + "</text>\n";
  svg += "<text x=\"18\" y=\"" + num((kTop + kBottom) / 2) + "\" text-anchor=\"middle\" " +
         "transform=\"rotate(-90 18 " + num((kTop + kBottom) / 2) +
         ")\">success rate (held-out starts, Wilson 95% band)</text>\n";
  svg += "</g>\n";

  for (const ReferenceLine& ref : plot.references) {
    const double reference_rate = ref.rate;
    if (!(reference_rate > 0.0 && reference_rate <= 1.0)) continue;
    svg += "<line x1=\"" + num(kLeft) + "\" y1=\"" + num(py(reference_rate)) + "\" x2=\"" +
           num(kRight) + "\" y2=\"" + num(py(reference_rate)) +
           "\" stroke=\"#aa3333\" stroke-dasharray=\"6 4\"/>\n";
    svg += "<text x=\"" + num(kRight - 4) + "\" y=\"" + num(py(reference_rate) - 5) +
           "\" text-anchor=\"end\" fill=\"#aa3333\">" +
           (ref.label.empty() ? Fixed(100.0 * reference_rate, 0) + "%" : XmlEscape(ref.label)) +
           "</text>\n";
  }
  if (!curve.empty()) {
    // Confidence band: upper edge left to right, lower edge back.
    std::string band;
    for (const CurvePoint& p : curve) {
      band += num(px(static_cast<double>(p.updates))) + "," + num(py(p.progress.ci95.hi)) + " ";
    }
    for (auto it = curve.rbegin(); it != curve.rend(); ++it) {
      band += num(px(static_cast<double>(it->updates))) + "," + num(py(it->progress.ci95.lo)) + " ";
    }
    svg += "<polygon points=\"" + band + "\" fill=\"#3366cc\" fill-opacity=\"0.15\"/>\n";
    std::string line;
    for (const CurvePoint& p : curve) {
      line += num(px(static_cast<double>(p.updates))) + "," + num(py(p.progress.rate)) + " ";
    }
    svg += "<polyline points=\"" + line +
           "\" fill=\"none\" stroke=\"#3366cc\" stroke-width=\"2\"/>\n<g fill=\"#3366cc\">\n";
    for (const CurvePoint& p : curve) {
      svg += "<circle cx=\"" + num(px(static_cast<double>(p.updates))) + "\" cy=\"" +
             num(py(p.progress.rate)) + "\" r=\"2.5\"/>\n";
    }
    svg += "</g>\n";
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace stormer::rl
