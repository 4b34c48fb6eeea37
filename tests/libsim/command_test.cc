// Tests for libsim/command.cc: the factories, ParseCommand on every accepted form and on
// malformed text, and FormatCommand round trips.
#include "libsim/command.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace stormer::sim {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

bool SameLeg(const DashLeg& a, const DashLeg& b) {
  return a.active == b.active && SameBits(a.power, b.power) && SameBits(a.dir, b.dir);
}

// Exact (bitwise) equality of every field.
::testing::AssertionResult SameCommand(const Command& a, const Command& b) {
  if (a.type == b.type && SameBits(a.power, b.power) && SameBits(a.dir, b.dir) &&
      SameBits(a.x, b.x) && SameBits(a.y, b.y) && a.foul == b.foul && SameLeg(a.left, b.left) &&
      SameLeg(a.right, b.right) && a.turn_neck == b.turn_neck &&
      SameBits(a.neck_moment, b.neck_moment)) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << FormatCommand(a) << " vs " << FormatCommand(b);
}

Command Parse(std::string_view text) {
  std::string error;
  const std::optional<Command> c = ParseCommand(text, &error);
  EXPECT_TRUE(c.has_value()) << "'" << text << "': " << error;
  return c.value_or(Command::None());
}

std::string ParseError(std::string_view text) {
  std::string error;
  const std::optional<Command> c = ParseCommand(text, &error);
  EXPECT_FALSE(c.has_value()) << "'" << text << "' parsed as " << FormatCommand(*c);
  return error;
}

TEST(CommandTest, Factories) {
  const Command none = Command::None();
  EXPECT_EQ(none.type, CommandType::kNone);
  EXPECT_FALSE(none.turn_neck);

  const Command kick = Command::Kick(80.0, -30.0);
  EXPECT_EQ(kick.type, CommandType::kKick);
  EXPECT_EQ(kick.power, 80.0);
  EXPECT_EQ(kick.dir, -30.0);

  const Command dash = Command::Dash(100.0, 90.0);
  EXPECT_EQ(dash.type, CommandType::kDash);
  EXPECT_TRUE(SameLeg(dash.left, DashLeg{true, 100.0, 90.0}));
  EXPECT_TRUE(SameLeg(dash.right, DashLeg{true, 100.0, 90.0}));
  EXPECT_TRUE(SameLeg(Command::Dash(50.0).left, DashLeg{true, 50.0, 0.0}));

  const Command legs = Command::DashLegs(DashLeg{true, 100.0, 0.0}, DashLeg{});
  EXPECT_EQ(legs.type, CommandType::kDash);
  EXPECT_TRUE(legs.left.active);
  EXPECT_FALSE(legs.right.active);

  const Command turn = Command::Turn(45.0);
  EXPECT_EQ(turn.type, CommandType::kTurn);
  EXPECT_EQ(turn.dir, 45.0);

  const Command catch_cmd = Command::Catch(-20.0);
  EXPECT_EQ(catch_cmd.type, CommandType::kCatch);
  EXPECT_EQ(catch_cmd.dir, -20.0);

  const Command tackle = Command::Tackle(10.0, true);
  EXPECT_EQ(tackle.type, CommandType::kTackle);
  EXPECT_EQ(tackle.dir, 10.0);
  EXPECT_TRUE(tackle.foul);
  EXPECT_FALSE(Command::Tackle(10.0).foul);

  const Command move = Command::Move(-10.0, 5.5);
  EXPECT_EQ(move.type, CommandType::kMove);
  EXPECT_EQ(move.x, -10.0);
  EXPECT_EQ(move.y, 5.5);

  Command with_neck = Command::Turn(30.0);
  Command& ref = with_neck.WithTurnNeck(-15.0);
  EXPECT_EQ(&ref, &with_neck);
  EXPECT_TRUE(with_neck.turn_neck);
  EXPECT_EQ(with_neck.neck_moment, -15.0);
  EXPECT_EQ(with_neck.type, CommandType::kTurn);
}

TEST(ParseCommandTest, EveryForm) {
  EXPECT_TRUE(SameCommand(Parse("(kick 100 -30)"), Command::Kick(100, -30)));
  EXPECT_TRUE(SameCommand(Parse("(dash 80)"), Command::Dash(80)));
  EXPECT_TRUE(SameCommand(Parse("(dash 100 90)"), Command::Dash(100, 90)));
  EXPECT_TRUE(SameCommand(Parse("(dash (l 100 0) (r 50 10))"),
                          Command::DashLegs({true, 100, 0}, {true, 50, 10})));
  EXPECT_TRUE(SameCommand(Parse("(dash (r 50 10) (l 100 0))"),
                          Command::DashLegs({true, 100, 0}, {true, 50, 10})));
  EXPECT_TRUE(SameCommand(Parse("(dash (l 100 0))"), Command::DashLegs({true, 100, 0}, {})));
  EXPECT_TRUE(SameCommand(Parse("(dash (r 60 -45))"), Command::DashLegs({}, {true, 60, -45})));
  EXPECT_TRUE(SameCommand(Parse("(turn 30)"), Command::Turn(30)));
  EXPECT_TRUE(SameCommand(Parse("(catch -45)"), Command::Catch(-45)));
  EXPECT_TRUE(SameCommand(Parse("(tackle 20)"), Command::Tackle(20)));
  EXPECT_TRUE(SameCommand(Parse("(tackle 20 on)"), Command::Tackle(20, true)));
  EXPECT_TRUE(SameCommand(Parse("(tackle 20 true)"), Command::Tackle(20, true)));
  EXPECT_TRUE(SameCommand(Parse("(tackle 20 off)"), Command::Tackle(20, false)));
  EXPECT_TRUE(SameCommand(Parse("(tackle 20 false)"), Command::Tackle(20, false)));
  EXPECT_TRUE(SameCommand(Parse("(move -10 5.5)"), Command::Move(-10, 5.5)));
  EXPECT_TRUE(SameCommand(Parse("(turn_neck 10)"), Command::None().WithTurnNeck(10)));
}

TEST(ParseCommandTest, BodyCommandWithTurnNeck) {
  const Command expected = Command::Turn(30).WithTurnNeck(10);
  EXPECT_TRUE(SameCommand(Parse("(turn 30)(turn_neck 10)"), expected));
  EXPECT_TRUE(SameCommand(Parse("(turn 30) (turn_neck 10)"), expected));
  EXPECT_TRUE(SameCommand(Parse("(turn_neck 10)(turn 30)"), expected));
  EXPECT_TRUE(SameCommand(Parse("(dash (l 100 0) (r 100 0))(turn_neck -90)"),
                          Command::Dash(100).WithTurnNeck(-90)));
  EXPECT_TRUE(SameCommand(Parse("(kick 50 0)(turn_neck 0)"), Command::Kick(50, 0).WithTurnNeck(0)));
}

TEST(ParseCommandTest, WhitespaceTolerantAndNumberForms) {
  EXPECT_TRUE(SameCommand(Parse("  ( kick\t100   -30 )\n"), Command::Kick(100, -30)));
  EXPECT_TRUE(
      SameCommand(Parse("(dash( l 1 2 )(r 3 4 ))"), Command::DashLegs({true, 1, 2}, {true, 3, 4})));
  EXPECT_TRUE(SameCommand(Parse("\r\n(turn 30)\r\n\t(turn_neck 10)  "),
                          Command::Turn(30).WithTurnNeck(10)));
  EXPECT_TRUE(SameCommand(Parse("(kick 1e2 -3.5E1)"), Command::Kick(100, -35)));
  EXPECT_TRUE(SameCommand(Parse("(kick +100 .5)"), Command::Kick(100, 0.5)));
  EXPECT_TRUE(SameCommand(Parse("(move 0x1p1 -0)"), Command::Move(2, -0.0)));
}

TEST(ParseCommandTest, Rejects) {
  for (const char* text : {
           "(kick 100)",                      // too few arguments
           "(kick a b)",                      // not numbers
           "(fly 1)",                         // unknown command
           "",                                // nothing
           "   \t\n",                         // nothing but whitespace
           "(dash (x 1 2))",                  // unknown leg
           "(kick 100 0 5)",                  // too many arguments
           "(kick 100 0",                     // unbalanced
           "(kick 100 0))",                   // unbalanced
           "kick 100 0",                      // no parentheses
           "(kick 100 0) junk",               // trailing atom
           "()",                              // no name
           "((kick 1 2))",                    // list as name
           "(kick 100x 0)",                   // trailing junk in a number
           "(kick 1,5 0)",                    // not a C number
           "(turn inf)",                      // not finite
           "(turn nan)",                      // not finite
           "(turn 1e999)",                    // overflows
           "(turn)",                          // missing moment
           "(turn 1 2)",                      // extra argument
           "(turn_neck)",                     // missing moment
           "(catch)",                         // missing direction
           "(move 1)",                        // missing y
           "(dash)",                          // no power
           "(dash 1 2 3)",                    // too many numbers
           "(dash 100 (l 1 2))",              // mixed forms
           "(dash (l 1 2) 100)",              // mixed forms
           "(dash (l 1))",                    // leg without direction
           "(dash (l 1 2 3))",                // leg with too much
           "(dash (l a 2))",                  // leg power not a number
           "(dash (l 1 2) (l 3 4))",          // a leg twice
           "(dash (l 1 2) (r 3 4) (l 5 6))",  // three legs
           "(dash ())",                       // empty leg
           "(tackle)",                        // missing direction
           "(tackle 10 maybe)",               // bad foul flag
           "(tackle 10 on 1)",                // too many
           "(tackle 10 (on))",                // flag as list
           "(turn 1)(dash 2)",                // two body commands
           "(turn_neck 1)(turn_neck 2)",      // two neck commands
           "(turn 30)(turn_neck 10)(kick 1 2)",
           "(KICK 1 2)",      // names are lower case
           "(kick 1 2)\x01",  // control character after the command
       }) {
    const std::string error = ParseError(text);
    EXPECT_FALSE(error.empty()) << text;
    EXPECT_EQ(error.find('\n'), std::string::npos) << text;
  }
}

TEST(ParseCommandTest, ErrorMessages) {
  EXPECT_EQ(ParseError(""), "empty command");
  EXPECT_EQ(ParseError("(fly 1)"), "unknown command 'fly'");
  EXPECT_EQ(ParseError("(kick 100)"), "kick: expected 2 numbers");
  EXPECT_EQ(ParseError("(kick a b)"), "kick: bad number 'a'");
  EXPECT_EQ(ParseError("(turn nan)"), "turn: bad number 'nan'");
  EXPECT_EQ(ParseError("(dash (x 1 2))"), "dash: expected numbers or legs (l P D) / (r P D)");
  EXPECT_EQ(ParseError("(dash (l 1))"), "dash l: expected 2 numbers");
  EXPECT_EQ(ParseError("(dash (l 1 2) (l 3 4))"), "dash: leg 'l' given twice");
  EXPECT_EQ(ParseError("(kick 1 2"), "missing ')'");
  EXPECT_EQ(ParseError("(kick 1 2))"), "expected '(' at ')'");
  EXPECT_EQ(ParseError("(turn 1)(dash 2)"), "more than one body command");
  EXPECT_EQ(ParseError("(turn_neck 1)(turn_neck 2)"), "more than one turn_neck");
  EXPECT_EQ(ParseError("(tackle 10 maybe)"), "tackle: foul flag must be on, off, true or false");
}

// A 10 MB command (a traces file's) gives a short error: the text it quotes is cut.
TEST(ParseCommandTest, HugeTextGivesAShortError) {
  const std::string big(10u << 20, 'x');
  EXPECT_EQ(ParseError("(" + big + " 1)"), "unknown command '" + std::string(37, 'x') + "...'");
  EXPECT_EQ(ParseError("(kick 1" + big + " 0)"),
            "kick: bad number '1" + std::string(36, 'x') + "...'");
  EXPECT_LT(ParseError("(turn 1)" + big).size(), 100u);
}

TEST(ParseCommandTest, NullErrorPointerIsAllowed) {
  EXPECT_FALSE(ParseCommand("(fly 1)", nullptr).has_value());
  EXPECT_TRUE(ParseCommand("(turn 1)", nullptr).has_value());
}

TEST(FormatCommandTest, Text) {
  EXPECT_EQ(FormatCommand(Command::Kick(100, -30)), "(kick 100 -30)");
  EXPECT_EQ(FormatCommand(Command::Dash(100)), "(dash 100 0)");
  EXPECT_EQ(FormatCommand(Command::Dash(100, 90)), "(dash 100 90)");
  EXPECT_EQ(FormatCommand(Command::DashLegs({true, 100, 0}, {true, 50, 10})),
            "(dash (l 100 0) (r 50 10))");
  EXPECT_EQ(FormatCommand(Command::DashLegs({}, {true, 50, 10})), "(dash (r 50 10))");
  EXPECT_EQ(FormatCommand(Command::DashLegs({true, 1, 2}, {true, 1, 2})), "(dash 1 2)");
  EXPECT_EQ(FormatCommand(Command::Turn(30).WithTurnNeck(10)), "(turn 30)(turn_neck 10)");
  EXPECT_EQ(FormatCommand(Command::Catch(-45)), "(catch -45)");
  EXPECT_EQ(FormatCommand(Command::Tackle(20)), "(tackle 20)");
  EXPECT_EQ(FormatCommand(Command::Tackle(20, true)), "(tackle 20 on)");
  EXPECT_EQ(FormatCommand(Command::Move(-10, 5.5)), "(move -10 5.5)");
  EXPECT_EQ(FormatCommand(Command::None().WithTurnNeck(10)), "(turn_neck 10)");
  EXPECT_EQ(FormatCommand(Command::Kick(0.1, 0)), "(kick 0.10000000000000001 0)");
  // A player that does nothing sends nothing (and "" is not a command, see command.h).
  EXPECT_EQ(FormatCommand(Command::None()), "");
}

TEST(FormatCommandTest, RoundTripsExactly) {
  const double awkward[] = {0.0,
                            -0.0,
                            0.1,
                            1.0 / 3.0,
                            -2.0 / 3.0,
                            100.0,
                            -180.0,
                            123456789.123456789,
                            1e-300,
                            5e-324,
                            std::numeric_limits<double>::max(),
                            -std::numeric_limits<double>::min()};
  std::vector<Command> commands;
  for (double a : awkward) {
    for (double b : {awkward[2], awkward[3], -7.25}) {
      commands.push_back(Command::Kick(a, b));
      commands.push_back(Command::Dash(a, b));
      commands.push_back(Command::Dash(a));
      commands.push_back(Command::DashLegs({true, a, b}, {true, b, a}));
      commands.push_back(Command::DashLegs({true, a, b}, {}));
      commands.push_back(Command::DashLegs({}, {true, a, b}));
      commands.push_back(Command::Turn(a));
      commands.push_back(Command::Catch(a));
      commands.push_back(Command::Tackle(a, false));
      commands.push_back(Command::Tackle(a, true));
      commands.push_back(Command::Move(a, b));
      commands.push_back(Command::Kick(a, b).WithTurnNeck(b));
      commands.push_back(Command::Dash(b, a).WithTurnNeck(a));
      commands.push_back(Command::DashLegs({true, 0.0, b}, {true, -0.0, b}));
      commands.push_back(Command::None().WithTurnNeck(a));
    }
  }
  for (const Command& c : commands) {
    const std::string text = FormatCommand(c);
    std::string error;
    const std::optional<Command> back = ParseCommand(text, &error);
    ASSERT_TRUE(back.has_value()) << text << ": " << error;
    EXPECT_TRUE(SameCommand(*back, c)) << text;
    EXPECT_EQ(FormatCommand(*back), text);
  }
}

TEST(FormatCommandTest, ParsedTextFormatsCanonically) {
  EXPECT_EQ(FormatCommand(Parse("( dash 80 )")), "(dash 80 0)");
  EXPECT_EQ(FormatCommand(Parse("(dash (r 50 10) (l 100 0))")), "(dash (l 100 0) (r 50 10))");
  EXPECT_EQ(FormatCommand(Parse("(dash (l 5 1) (r 5 1))")), "(dash 5 1)");
  EXPECT_EQ(FormatCommand(Parse("(turn_neck 10) (turn 30)")), "(turn 30)(turn_neck 10)");
  EXPECT_EQ(FormatCommand(Parse("(tackle 1e1 off)")), "(tackle 10)");
}

}  // namespace
}  // namespace stormer::sim
