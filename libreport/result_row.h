// The result rows of every benchmark (sim, soak, skill, train, decide, attack): one row type, one
// JSON writer and one table printer, so that every row is reported the same way.
//
// A row is an ordered list of fields. Each field has its JSON key and exact JSON value (numbers
// are never rounded in JSON) and, if it is a table column, its header, its printed text and the
// widths the column is padded to (the header's may differ: a wide header over narrower values).
// The table printer is the only place where numbers are rounded: each field's printed text is
// made when the field is added, with the format given there. Table columns appear in the order
// of `column` (then insertion), JSON keys in insertion order.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace stormer::report {

/// How a column is laid out.
struct Column {
  std::string header;     // "" = not a table column (JSON only)
  int width = 0;          // the values' width (padded)
  int header_width = -1;  // the header's width (-1: width)
  bool left = false;      // left-aligned (text), else right-aligned (numbers)
  int order = 0;          // table position (stable: equal orders keep insertion order)
};

/// One field.
struct Field {
  std::string key;                             // JSON key ("" = table only)
  std::optional<nlohmann::ordered_json> json;  // nullopt: not in JSON
  Column column;
  std::string text;  // printed text
};

/// A result row.
class Row {
 public:
  /// Text, left-aligned.
  Row& Text(const std::string& key, const std::string& value, Column column = {});
  /// An integer.
  Row& Int(const std::string& key, int64_t value, Column column = {});
  /// A number printed with printf `format` (e.g. "%.3f", "%.4g"); JSON exact.
  Row& Real(const std::string& key, double value, const char* format, Column column = {});
  /// A number that may be absent: JSON null (or left out with `omit_if_absent`), printed "-".
  Row& OptionalReal(const std::string& key, std::optional<double> value, const char* format,
                    Column column = {}, bool omit_if_absent = false);
  /// A closed interval [lo, hi]: JSON [lo, hi], printed "[lo, hi]" with `format` for each.
  Row& Interval(const std::string& key, double lo, double hi, const char* format,
                Column column = {});
  /// A yes/no value: JSON true / false, printed "yes" / "no".
  Row& Bool(const std::string& key, bool value, Column column = {});
  /// A table column whose text is given as is (no JSON), e.g. a rate shown as a percentage.
  Row& Shown(const std::string& text, Column column);
  /// A JSON-only value.
  Row& Json(const std::string& key, nlohmann::ordered_json value);
  /// Text printed after the row's columns in the table (no JSON), e.g. a remark.
  Row& Note(const std::string& text);

  const std::vector<Field>& fields() const { return fields_; }
  const std::string& note() const { return note_; }
  /// The JSON value of `key` (null if absent).
  nlohmann::ordered_json Get(const std::string& key) const;

 private:
  Row& Add(const std::string& key, std::optional<nlohmann::ordered_json> json, Column column,
           std::string text);
  std::vector<Field> fields_;
  std::string note_;
};

/// printf of one number.
std::string Format(const char* format, double value);

/// The rows' JSON objects.
nlohmann::ordered_json RowJson(const Row& row);
/// Appends every row's JSON object to `array`.
void AppendJson(const std::vector<Row>& rows, nlohmann::ordered_json* array);

/// The rows as an aligned table with a header line (the columns of the first row; every row of
/// one table has the same columns), one line per row; "" for no rows.
std::string Table(const std::vector<Row>& rows);

}  // namespace stormer::report
