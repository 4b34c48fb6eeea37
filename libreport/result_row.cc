// Result rows, their JSON and their table (result_row.h).
#include "libreport/result_row.h"

#include <algorithm>
#include <cstdio>

namespace stormer::report {

std::string Format(const char* format, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

Row& Row::Add(const std::string& key, std::optional<nlohmann::ordered_json> json, Column column,
              std::string text) {
  fields_.push_back({key, std::move(json), std::move(column), std::move(text)});
  return *this;
}

Row& Row::Text(const std::string& key, const std::string& value, Column column) {
  column.left = true;
  return Add(key, nlohmann::ordered_json(value), std::move(column), value);
}

Row& Row::Int(const std::string& key, int64_t value, Column column) {
  return Add(key, nlohmann::ordered_json(value), std::move(column), std::to_string(value));
}

Row& Row::Real(const std::string& key, double value, const char* format, Column column) {
  return Add(key, nlohmann::ordered_json(value), std::move(column), Format(format, value));
}

Row& Row::OptionalReal(const std::string& key, std::optional<double> value, const char* format,
                       Column column, bool omit_if_absent) {
  std::optional<nlohmann::ordered_json> json;
  if (value) {
    json = nlohmann::ordered_json(*value);
  } else if (!omit_if_absent) {
    json = nlohmann::ordered_json(nullptr);
  }
  return Add(key, std::move(json), std::move(column), value ? Format(format, *value) : "-");
}

Row& Row::Interval(const std::string& key, double lo, double hi, const char* format,
                   Column column) {
  return Add(key, nlohmann::ordered_json::array({lo, hi}), std::move(column),
             "[" + Format(format, lo) + ", " + Format(format, hi) + "]");
}

Row& Row::Bool(const std::string& key, bool value, Column column) {
  return Add(key, nlohmann::ordered_json(value), std::move(column), value ? "yes" : "no");
}

Row& Row::Shown(const std::string& text, Column column) {
  return Add("", std::nullopt, std::move(column), text);
}

Row& Row::Json(const std::string& key, nlohmann::ordered_json value) {
  return Add(key, std::move(value), Column{}, "");
}

Row& Row::Note(const std::string& text) {
  note_ += text;
  return *this;
}

nlohmann::ordered_json Row::Get(const std::string& key) const {
  for (const Field& f : fields_) {
    if (f.key == key && f.json) return *f.json;
  }
  return nullptr;
}

nlohmann::ordered_json RowJson(const Row& row) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const Field& f : row.fields()) {
    if (!f.key.empty() && f.json) j[f.key] = *f.json;
  }
  return j;
}

void AppendJson(const std::vector<Row>& rows, nlohmann::ordered_json* array) {
  for (const Row& r : rows) array->push_back(RowJson(r));
}

namespace {

std::string Pad(const std::string& text, int width, bool left) {
  const int n = static_cast<int>(text.size());
  if (n >= width) return text;
  const std::string fill(static_cast<size_t>(width - n), ' ');
  return left ? text + fill : fill + text;
}

// The table fields of a row in column order.
std::vector<const Field*> Columns(const Row& row) {
  std::vector<const Field*> c;
  for (const Field& f : row.fields()) {
    if (!f.column.header.empty()) c.push_back(&f);
  }
  std::stable_sort(c.begin(), c.end(), [](const Field* a, const Field* b) {
    return a->column.order < b->column.order;
  });
  return c;
}

}  // namespace

std::string Table(const std::vector<Row>& rows) {
  if (rows.empty()) return "";
  std::string out;
  const std::vector<const Field*> head = Columns(rows.front());
  for (size_t i = 0; i < head.size(); ++i) {
    const Column& c = head[i]->column;
    out += (i ? " " : "") + Pad(c.header, c.header_width >= 0 ? c.header_width : c.width, c.left);
  }
  out += "\n";
  for (const Row& r : rows) {
    const std::vector<const Field*> cols = Columns(r);
    for (size_t i = 0; i < cols.size(); ++i) {
      out += (i ? " " : "") + Pad(cols[i]->text, cols[i]->column.width, cols[i]->column.left);
    }
    out += r.note() + "\n";
  }
  return out;
}

}  // namespace stormer::report
