// Tests of the result rows (libreport/result_row.h): exact JSON in insertion order, absent values
// as null or left out, the table's columns in their order with their widths, notes, and rows
// without a column.
#include "libreport/result_row.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace stormer::report {
namespace {

Row Example(const std::string& task, double rate, std::optional<double> p) {
  Row r;
  r.Text("task", task, {"task", 6, -1, true, 0})
      .Int("n", 1000, {"n", 5, -1, false, 2})
      .Real("rate", rate, "%.3f", {"rate", 6, -1, false, 1})
      .Interval("ci95", 0.1234567, 0.2345678, "%.2f", {"CI", 12, 14})
      .OptionalReal("p", p, "%.2g", {"p", 8, -1, false, 3})
      .Json("extra", {1, 2})
      .Shown("shown", {"only", 5});
  return r;
}

TEST(ResultRowTest, JsonIsExactInInsertionOrderAndTableOnlyFieldsStayOut) {
  const nlohmann::ordered_json j = RowJson(Example("kick", 1.0 / 3.0, std::nullopt));
  EXPECT_EQ(j.dump(),
            "{\"task\":\"kick\",\"n\":1000,\"rate\":0.3333333333333333,\"ci95\":[0.1234567,"
            "0.2345678],\"p\":null,\"extra\":[1,2]}");
  Row omitted;
  omitted.OptionalReal("p", std::nullopt, "%g", {}, /*omit_if_absent=*/true).Int("k", 3);
  EXPECT_EQ(RowJson(omitted).dump(), "{\"k\":3}");
  nlohmann::ordered_json array = nlohmann::ordered_json::array();
  AppendJson({omitted, omitted}, &array);
  EXPECT_EQ(array.size(), 2u);
  EXPECT_EQ(Example("a", 0.5, 0.01).Get("rate"), 0.5);
  EXPECT_TRUE(Example("a", 0.5, 0.01).Get("missing").is_null());
}

TEST(ResultRowTest, TheTablePadsEachColumnInItsOrderAndRoundsOnlyThere) {
  const std::string t = Table({Example("kick", 1.0 / 3.0, std::nullopt),
                               Example("dribble-long", 0.5, 0.0123).Note("  (a note)")});
  // Columns by order: task (0), rate (1), n (2), p (3), then CI and only (order 0, inserted
  // after task: stable within equal orders).
  EXPECT_EQ(t,
            "task               CI  only   rate     n        p\n"
            "kick   [0.12, 0.23] shown  0.333  1000        -\n"
            "dribble-long [0.12, 0.23] shown  0.500  1000    0.012  (a note)\n");
  EXPECT_EQ(Table({}), "");
}

}  // namespace
}  // namespace stormer::report
