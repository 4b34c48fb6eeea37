// Player commands (PHYSICS.md §3 Phase A, §5-§7, §10): one body command per player per cycle
// (kick, dash, turn, catch, tackle, move or none) plus an optional turn_neck.
//
// Arguments are in the server's units: powers in [-100, 100] (clamped by Step), directions and
// moments in degrees relative to the body, move targets in metres in the global frame.
// ParseCommand reads the server's text syntax ("(kick 100 0)", "(dash 100 90)",
// "(dash (l 100 0) (r 50 0))", "(turn 30)(turn_neck 10)").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace stormer::sim {

/// The body command kinds.
enum class CommandType : uint8_t { kNone, kKick, kDash, kTurn, kCatch, kTackle, kMove };

/// One leg of a dash.
struct DashLeg {
  bool active = false;
  double power = 0.0;  // dash power
  double dir = 0.0;    // deg relative to body
};

/// A player's commands for one cycle.
struct Command {
  CommandType type = CommandType::kNone;
  double power = 0.0;  // kick power (kick)
  double dir = 0.0;    // deg: kick direction, turn moment, catch/tackle direction
  double x = 0.0;      // move target, m (move)
  double y = 0.0;
  bool foul = false;    // tackle: intentional foul
  DashLeg left, right;  // dash legs (a plain dash sets both the same)
  bool turn_neck = false;
  double neck_moment = 0.0;  // deg

  static Command None() { return {}; }
  static Command Kick(double power, double dir_deg);
  static Command Dash(double power, double dir_deg = 0.0);
  static Command DashLegs(DashLeg left, DashLeg right);
  static Command Turn(double moment_deg);
  static Command Catch(double dir_deg);
  static Command Tackle(double dir_deg, bool foul = false);
  static Command Move(double x, double y);
  /// Adds a turn_neck to this command.
  Command& WithTurnNeck(double moment_deg);
};

/// Parses the server's text syntax; nullopt with *error set for anything else.
std::optional<Command> ParseCommand(std::string_view text, std::string* error);

/// The server text of a command (round-trips through ParseCommand). Two commands have no text
/// form: None() formats as "" and a dash with no active leg as "(dash)"; neither parses.
std::string FormatCommand(const Command& command);

}  // namespace stormer::sim
