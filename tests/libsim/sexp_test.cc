#include "libsim/sexp.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace stormer::sim {
namespace {

TEST(Sexp, ReadsListsAtomsAndStringsAsViewsOfTheText) {
  const std::string text =
      "(see_global 1 ((b) 0 -1.5 0 0) ((p \"TL one\" 1 goalie) 9.4 5))  (think)";
  std::vector<Sexp> out;
  std::string error;
  ASSERT_TRUE(ReadSexps(text, 8, &out, &error)) << error;
  ASSERT_EQ(out.size(), 2u);
  const Sexp& see = out[0];
  EXPECT_EQ(see.head(), "see_global");
  EXPECT_EQ(see.text, text.substr(0, text.find("  (think)")));
  ASSERT_EQ(see.items.size(), 4u);
  EXPECT_TRUE(see.items[1].is_atom());
  EXPECT_EQ(see.items[1].text, "1");
  const Sexp& ball = see.items[2];
  EXPECT_EQ(ball.head(), "");  // starts with a list
  EXPECT_EQ(ball.items[0].head(), "b");
  EXPECT_EQ(ball.items[2].text, "-1.5");
  const Sexp& player = see.items[3].items[0];
  EXPECT_EQ(player.items[1].kind, Sexp::Kind::kString);
  EXPECT_EQ(player.items[1].text, "TL one");  // blanks inside quotes, quotes dropped
  EXPECT_EQ(out[1].head(), "think");
  // Find: the first sub-list with that head
  const std::string fs = "(fullstate 3 (pmode play_on) (vmode high normal) (score 1 0))";
  out.clear();
  ASSERT_TRUE(ReadSexps(fs, 8, &out, &error));
  ASSERT_NE(out[0].Find("score"), nullptr);
  EXPECT_EQ(out[0].Find("score")->items[1].text, "1");
  EXPECT_EQ(out[0].Find("pmode")->items[1].text, "play_on");
  EXPECT_EQ(out[0].Find("count"), nullptr);
  // data points into the text
  EXPECT_GE(out[0].items[0].text.data(), fs.data());
  EXPECT_LT(out[0].items[0].text.data(), fs.data() + fs.size());
}

TEST(Sexp, RefusesWhatIsNoListWithAOneLineError) {
  struct Case {
    std::string text;
    std::string error;
  };
  const std::vector<Case> cases = {
      {"(a (b c)", "missing ')'"},
      {"(a \"b c)", "missing '\"'"},
      {"a (b)", "expected '(' at 'a (b)'"},
      {"(a) b\nc", "expected '(' at 'b\\x0ac'"},
      {"((((((((((x))))))))))", "too deeply nested"},
  };
  for (const Case& c : cases) {
    std::vector<Sexp> out;
    std::string error;
    EXPECT_FALSE(ReadSexps(c.text, 8, &out, &error)) << c.text;
    EXPECT_EQ(error, c.error) << c.text;
  }
  std::vector<Sexp> out;
  std::string error;
  EXPECT_TRUE(ReadSexps("((((x))))", 4, &out, &error)) << error;
  out.clear();
  EXPECT_FALSE(ReadSexps("(((((x)))))", 4, &out, &error));
  out.clear();
  EXPECT_TRUE(ReadSexps("  \n ", 4, &out, &error));
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace stormer::sim
