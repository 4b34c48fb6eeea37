// The simulator in Python: Params, World (numpy views of the state), Command, step, and Worlds,
// N worlds stepped together by libsim's StepBatch with commands given as arrays. A thin layer:
// every value is libsim's, computed by libsim.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "libsim/batch_step.h"
#include "libsim/command.h"
#include "libsim/params.h"
#include "libsim/play_mode.h"
#include "libsim/scenario.h"
#include "libsim/step.h"
#include "libsim/world_state.h"
#include "python/bind.h"

namespace py = pybind11;

namespace stormer::python {
namespace {

using sim::Command;
using sim::CommandType;
using sim::Params;
using sim::Player;
using sim::WorldState;

// ---- Params ---------------------------------------------------------------------------------

py::object ParamValue(const Params& params, const std::string& name) {
  const sim::ParamInfo* info = sim::FindParam(name);
  if (info == nullptr) throw py::attribute_error("Params has no parameter '" + name + "'");
  const std::string text = sim::GetParam(params, name);
  switch (info->kind) {
    case sim::ParamKind::kReal:
      return py::float_(std::stod(text));
    case sim::ParamKind::kInt:
      return py::int_(std::stoll(text));
    case sim::ParamKind::kBool:
      return py::bool_(text == "true");
    case sim::ParamKind::kString:
      break;
  }
  // Strings print quoted.
  return py::str(text.size() >= 2 ? text.substr(1, text.size() - 2) : text);
}

// The conf-file text of a Python value for parameter `name`.
std::string ParamText(const std::string& name, const py::handle& value) {
  const sim::ParamInfo* info = sim::FindParam(name);
  if (info == nullptr) throw py::value_error("Params has no parameter '" + name + "'");
  if (info->kind == sim::ParamKind::kBool) {
    if (!py::isinstance<py::bool_>(value)) {
      throw py::type_error(name + " is a bool, not " + std::string(py::str(value.get_type())));
    }
    return value.cast<bool>() ? "true" : "false";
  }
  if (info->kind == sim::ParamKind::kString) {
    if (!py::isinstance<py::str>(value)) throw py::type_error(name + " is a str");
    return "\"" + value.cast<std::string>() + "\"";
  }
  if (py::isinstance<py::bool_>(value) ||
      !(py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value))) {
    throw py::type_error(name + " is a number, not " + std::string(py::str(value.get_type())));
  }
  if (info->kind == sim::ParamKind::kInt) {
    if (!py::isinstance<py::int_>(value)) throw py::type_error(name + " is an int");
    return std::to_string(value.cast<long long>());
  }
  return py::repr(value).cast<std::string>();  // a float's repr reads back exactly
}

Params Replace(const Params& params, const py::kwargs& values) {
  Params out = params;
  for (const auto& [key, value] : values) {
    const std::string name = key.cast<std::string>();
    std::string error;
    if (!sim::SetParam(&out, name, ParamText(name, value), &error)) throw py::value_error(error);
  }
  try {
    sim::ValidateParams(out);
  } catch (const sim::ParamsError& e) {
    throw py::value_error(e.what());
  }
  return out;
}

// ---- World ----------------------------------------------------------------------------------

// A read-only numpy view of `count` values of type T, `stride` bytes apart, starting at `first`,
// kept alive by `owner` (the Python object holding the memory).
template <typename T>
py::array View(const T* first, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides,
               const py::object& owner) {
  py::array a(py::dtype::of<T>(), std::move(shape), std::move(strides), first, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// The view of one field of every live player: shape (num_players,) for a double, (num_players,
// 2) for a Vec2.
template <typename M>
py::array PlayerField(const py::object& self, M Player::*member) {
  const WorldState& w = self.cast<const WorldState&>();
  const auto* first = reinterpret_cast<const double*>(&(w.players[0].*member));
  const auto stride = static_cast<py::ssize_t>(sizeof(Player));
  if constexpr (std::is_same_v<M, sim::Vec2>) {
    return View(first, {w.num_players, 2}, {stride, static_cast<py::ssize_t>(sizeof(double))},
                self);
  } else {
    static_assert(std::is_same_v<M, double>);
    return View(first, {w.num_players}, {stride}, self);
  }
}

sim::Vec2 ToVec2(const py::handle& v, const char* what) {
  const auto xs = v.cast<std::vector<double>>();
  if (xs.size() != 2) throw py::value_error(std::string(what) + " must have 2 values (x, y)");
  return {xs[0], xs[1]};
}

void CheckPlayer(const WorldState& w, int i) {
  if (i < 0 || i >= w.num_players) {
    throw py::index_error("player " + std::to_string(i) + " of a world with " +
                          std::to_string(w.num_players) + " players");
  }
}

sim::Side SideOf(const std::string& side) {
  if (side == "l" || side == "left") return sim::Side::kLeft;
  if (side == "r" || side == "right") return sim::Side::kRight;
  throw py::value_error("side must be 'l' or 'r', not '" + side + "'");
}

// ---- Commands from arrays -------------------------------------------------------------------

// The command of kind `kind` (sim::CommandType's value) with the numbers a, b in the order of
// the server's text: kick power dir, dash power dir, turn moment, catch dir, tackle dir, move x y.
Command CommandOf(int kind, double a, double b) {
  switch (static_cast<CommandType>(kind)) {
    case CommandType::kNone:
      return Command::None();
    case CommandType::kKick:
      return Command::Kick(a, b);
    case CommandType::kDash:
      return Command::Dash(a, b);
    case CommandType::kTurn:
      return Command::Turn(a);
    case CommandType::kCatch:
      return Command::Catch(a);
    case CommandType::kTackle:
      return Command::Tackle(a);
    case CommandType::kMove:
      return Command::Move(a, b);
  }
  throw py::value_error("command kind " + std::to_string(kind) +
                        " is none of NONE, KICK, DASH, TURN, CATCH, TACKLE, MOVE (0-6)");
}

using KindArray = py::array_t<int32_t, py::array::c_style | py::array::forcecast>;
using ArgArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Checks that kinds has shape (worlds, players) and args (worlds, players, 2); a single world may
// drop the leading axis.
void CheckCommandArrays(const KindArray& kinds, const ArgArray& args, int worlds, int players) {
  const bool one = worlds == 1;
  const bool kinds_ok =
      (kinds.ndim() == 2 && kinds.shape(0) == worlds && kinds.shape(1) == players) ||
      (one && kinds.ndim() == 1 && kinds.shape(0) == players);
  if (!kinds_ok) {
    throw py::value_error("kinds must have shape (" + std::to_string(worlds) + ", " +
                          std::to_string(players) + ")");
  }
  const bool args_ok = (args.ndim() == 3 && args.shape(0) == worlds && args.shape(1) == players &&
                        args.shape(2) == 2) ||
                       (one && args.ndim() == 2 && args.shape(0) == players && args.shape(1) == 2);
  if (!args_ok) {
    throw py::value_error("args must have shape (" + std::to_string(worlds) + ", " +
                          std::to_string(players) + ", 2)");
  }
  const int32_t* k = kinds.data();
  for (py::ssize_t i = 0; i < kinds.size(); ++i) {
    if (k[i] < 0 || k[i] > static_cast<int>(CommandType::kMove)) CommandOf(k[i], 0.0, 0.0);
  }
}

// out[i] = the command of kinds[i], args[2 i], args[2 i + 1] for i < count.
void ConvertCommands(const int32_t* kinds, const double* args, size_t count, Command* out) {
  for (size_t i = 0; i < count; ++i) out[i] = CommandOf(kinds[i], args[2 * i], args[2 * i + 1]);
}

// A list of commands: Command objects or server text ("(dash 100)").
std::vector<Command> CommandList(const py::sequence& seq) {
  std::vector<Command> out;
  out.reserve(seq.size());
  for (const py::handle& item : seq) {
    if (py::isinstance<py::str>(item)) {
      std::string error;
      const std::string text = item.cast<std::string>();
      const auto c = sim::ParseCommand(text, &error);
      if (!c) throw py::value_error("command '" + text + "': " + error);
      out.push_back(*c);
    } else if (item.is_none()) {
      out.push_back(Command::None());
    } else {
      out.push_back(item.cast<Command>());
    }
  }
  return out;
}

py::dict EventsDict(const sim::StepEvents& e) {
  py::dict d;
  d["ball_vel_after_accel"] = py::make_tuple(e.ball_vel_after_accel.x, e.ball_vel_after_accel.y);
  d["ball_accelerated"] = e.ball_accelerated;
  d["kicks"] = e.kicks;
  d["ball_collided"] = e.ball_collided;
  d["post_collision"] = e.post_collision;
  d["goal_l"] = e.goal_l;
  d["goal_r"] = e.goal_r;
  d["ball_out"] = e.ball_out;
  d["mode_changed"] = e.mode_changed;
  d["drop_ball"] = e.drop_ball;
  d["random_separations"] = e.random_separations;
  return d;
}

// ---- Worlds ---------------------------------------------------------------------------------

// N worlds in chunks of sim::WorldBatch (at most kChunk worlds each, so that a chunk's arrays
// and commands stay in cache while it steps, as the benchmark's sim-2v2-batch row does; per
// world the result is StepBatch's, which is Step's), with the arrays an observer reads kept up
// to date after every call (numpy arrays owned here, updated in place: nothing is allocated per
// step).
class Worlds {
 public:
  static constexpr int kChunk = 32;

  Worlds(const Params& params, int num_worlds, int num_players, bool noise, bool referee)
      : params_(params),
        n_(num_worlds),
        np_(num_players),
        options_{.noise = noise, .referee = referee},
        ball_({num_worlds, sim::WorldBatch::kBallValues}),
        players_({num_worlds, num_players, sim::WorldBatch::kPlayerValues}),
        clock_({num_worlds, sim::WorldBatch::kClockValues}),
        goal_(num_worlds),
        kicks_(num_worlds),
        events_(num_worlds),
        commands_(static_cast<size_t>(kChunk) * num_players),
        ball_out_(ball_.mutable_data()),
        players_out_(players_.mutable_data()),
        clock_out_(clock_.mutable_data()),
        goal_out_(goal_.mutable_data()),
        kicks_out_(kicks_.mutable_data()) {
    for (int first = 0; first < n_; first += kChunk) {
      chunks_.emplace_back(std::min(kChunk, n_ - first), np_);
    }
    std::memset(goal_out_, 0, goal_.nbytes());
    std::memset(kicks_out_, 0, kicks_.nbytes());
    for (int c = 0; c < static_cast<int>(chunks_.size()); ++c) Export(c);
  }

  int size() const { return n_; }
  int num_players() const { return np_; }

  void Load(int i, const WorldState& w) {
    if (i < 0 || i >= n_)
      throw py::index_error("world " + std::to_string(i) + " of " + std::to_string(n_));
    chunks_[i / kChunk].Load(i % kChunk, w);
    Export(i / kChunk);
  }
  void LoadAll(const WorldState& w) {
    for (int c = 0; c < static_cast<int>(chunks_.size()); ++c) {
      for (int j = 0; j < chunks_[c].size(); ++j) chunks_[c].Load(j, w);
      Export(c);
    }
  }
  // World i := source's world i wherever mask[i] (every i without a mask).
  void LoadFrom(const Worlds& source, const py::object& mask) {
    if (source.n_ != n_ || source.np_ != np_) {
      throw py::value_error("load_from: a source of " + std::to_string(source.n_) + " worlds of " +
                            std::to_string(source.np_) + " players for " + std::to_string(n_) +
                            " of " + std::to_string(np_));
    }
    std::vector<uint8_t> take(n_, 1);
    if (!mask.is_none()) {
      const auto m = mask.cast<py::array_t<bool, py::array::c_style | py::array::forcecast>>();
      if (m.ndim() != 1 || m.shape(0) != n_) {
        throw py::value_error("mask must have shape (" + std::to_string(n_) + ",)");
      }
      for (int i = 0; i < n_; ++i) take[i] = m.data()[i] ? 1 : 0;
    }
    py::gil_scoped_release release;
    WorldState w;
    for (int c = 0; c < static_cast<int>(chunks_.size()); ++c) {
      bool any = false;
      for (int j = 0; j < chunks_[c].size(); ++j) {
        if (!take[c * kChunk + j]) continue;
        source.chunks_[c].Store(j, &w);
        chunks_[c].Load(j, w);
        any = true;
      }
      if (any) Export(c);
    }
  }
  WorldState Get(int i) const {
    if (i < 0 || i >= n_)
      throw py::index_error("world " + std::to_string(i) + " of " + std::to_string(n_));
    return chunks_[i / kChunk].Get(i % kChunk);
  }

  py::dict Step(const KindArray& kinds, const ArgArray& args) {
    CheckCommandArrays(kinds, args, n_, np_);
    sim::BatchStepStats stats;
    {
      py::gil_scoped_release release;
      const int32_t* k = kinds.data();
      const double* a = args.data();
      for (int c = 0; c < static_cast<int>(chunks_.size()); ++c) {
        const int first = c * kChunk;
        const size_t count = static_cast<size_t>(chunks_[c].size()) * np_;
        ConvertCommands(k + static_cast<size_t>(first) * np_,
                        a + static_cast<size_t>(first) * np_ * 2, count, commands_.data());
        const sim::BatchStepStats s =
            sim::StepBatch(params_, &chunks_[c], std::span<const Command>(commands_.data(), count),
                           options_, events_.data() + first);
        stats.fast += s.fast;
        stats.scalar += s.scalar;
        for (int w = first; w < first + chunks_[c].size(); ++w) {
          goal_out_[w] = events_[w].goal_l ? 1 : (events_[w].goal_r ? -1 : 0);
          kicks_out_[w] = events_[w].kicks;
        }
        Export(c);
      }
    }
    py::dict d;
    d["fast"] = stats.fast;
    d["scalar"] = stats.scalar;
    return d;
  }

  const py::array_t<double>& ball() const { return ball_; }
  const py::array_t<double>& players() const { return players_; }
  const py::array_t<int32_t>& clock() const { return clock_; }
  const py::array_t<int8_t>& goal() const { return goal_; }
  const py::array_t<int32_t>& kicks() const { return kicks_; }

 private:
  // Chunk c's worlds into the arrays.
  void Export(int c) {
    const size_t first = static_cast<size_t>(c) * kChunk;
    const size_t n = static_cast<size_t>(chunks_[c].size());
    chunks_[c].ExportState(
        {ball_out_ + first * sim::WorldBatch::kBallValues, n * sim::WorldBatch::kBallValues},
        {players_out_ + first * np_ * sim::WorldBatch::kPlayerValues,
         n * np_ * sim::WorldBatch::kPlayerValues},
        {clock_out_ + first * sim::WorldBatch::kClockValues, n * sim::WorldBatch::kClockValues});
  }

  Params params_;
  int n_, np_;
  sim::StepOptions options_;
  std::vector<sim::WorldBatch> chunks_;
  py::array_t<double> ball_, players_;
  py::array_t<int32_t> clock_;
  py::array_t<int8_t> goal_;
  py::array_t<int32_t> kicks_;
  std::vector<sim::StepEvents> events_;
  std::vector<Command> commands_;  // one chunk's
  // The arrays' memory, written with the GIL released.
  double* ball_out_;
  double* players_out_;
  int32_t* clock_out_;
  int8_t* goal_out_;
  int32_t* kicks_out_;
};

// A read-only view of one of Worlds' arrays, kept alive by the Worlds object.
template <typename T>
py::array ArrayView(const py::object& self, const py::array_t<T>& a) {
  std::vector<py::ssize_t> shape(a.shape(), a.shape() + a.ndim());
  std::vector<py::ssize_t> strides(a.strides(), a.strides() + a.ndim());
  return View(a.data(), shape, strides, self);
}

}  // namespace

void BindSim(py::module_& m) {
  py::class_<Params>(m, "Params",
                     "rcssserver v19's server and player parameters (immutable). Params() is "
                     "the v19 defaults; Params('paper') a shipped preset; Params('file.conf') "
                     "an rcssserver-style conf file. Read a parameter as an attribute "
                     "(p.ball_decay) or p['ball_decay'].")
      .def(py::init([](const std::string& preset) {
             try {
               return sim::LoadPreset(preset);
             } catch (const sim::ParamsError& e) {
               throw py::value_error(e.what());
             }
           }),
           py::arg("preset") = "v19")
      .def_static("presets", &sim::PresetNames, "the names of the shipped presets")
      .def_static(
          "names",
          [] {
            std::vector<std::string> names;
            for (const sim::ParamInfo& info : sim::ParamTable()) names.emplace_back(info.name);
            return names;
          },
          "every parameter's name, in table order")
      .def("__getattr__", &ParamValue)
      .def("__getitem__",
           [](const Params& p, const std::string& name) {
             if (sim::FindParam(name) == nullptr) throw py::key_error(name);
             return ParamValue(p, name);
           })
      .def("replace", &Replace,
           "a copy with the given parameters changed (checked against their valid ranges)")
      .def("hash", &sim::ParamsHash, "the 64-bit hash net files record")
      .def("to_conf", &sim::ParamsToConf, "every parameter as conf-file text")
      .def("differences", &sim::ParamDifferences,
           "the parameters that differ from another Params, as 'name a / b'")
      .def("__eq__", [](const Params& a, const Params& b) { return a == b; })
      .def("__repr__", [](const Params& p) {
        return "<stormer.Params hash=" + std::to_string(sim::ParamsHash(p)) + ">";
      });

  py::class_<Command>(m, "Command",
                      "one player's commands for a cycle, in the server's units (powers "
                      "-100..100, angles in degrees relative to the body, move targets in m)")
      .def(py::init([](const std::string& text) {
             std::string error;
             const auto c = sim::ParseCommand(text, &error);
             if (!c) throw py::value_error("command '" + text + "': " + error);
             return *c;
           }),
           py::arg("text"), "parses the server's text: Command('(kick 100 0)')")
      .def_static("none", &Command::None)
      .def_static("kick", &Command::Kick, py::arg("power"), py::arg("dir"))
      .def_static("dash", &Command::Dash, py::arg("power"), py::arg("dir") = 0.0)
      .def_static("turn", &Command::Turn, py::arg("moment"))
      .def_static("catch_", &Command::Catch, py::arg("dir"))
      .def_static("tackle", &Command::Tackle, py::arg("dir"), py::arg("foul") = false)
      .def_static("move", &Command::Move, py::arg("x"), py::arg("y"))
      .def("with_turn_neck", [](Command c, double m) { return c.WithTurnNeck(m); })
      .def_property_readonly("kind", [](const Command& c) { return static_cast<int>(c.type); })
      .def("__repr__", [](const Command& c) { return "Command('" + sim::FormatCommand(c) + "')"; });
  m.attr("NONE") = static_cast<int>(CommandType::kNone);
  m.attr("KICK") = static_cast<int>(CommandType::kKick);
  m.attr("DASH") = static_cast<int>(CommandType::kDash);
  m.attr("TURN") = static_cast<int>(CommandType::kTurn);
  m.attr("CATCH") = static_cast<int>(CommandType::kCatch);
  m.attr("TACKLE") = static_cast<int>(CommandType::kTackle);
  m.attr("MOVE") = static_cast<int>(CommandType::kMove);

  py::class_<WorldState>(
      m, "World",
      "the complete world state (ball, players, clock, play mode, score, referee memory and "
      "noise generator); copying it is the clone. Angles in radians, positions in m, velocities "
      "in m/cycle. The array properties are read-only views of the state (no copy); change the "
      "state with set_ball / set_player.")
      .def(py::init([](const Params& p, uint64_t seed) { return sim::MakeWorld(p, seed); }),
           py::arg("params"), py::arg("seed") = 0,
           "a world in play_on without players, the ball at rest at the centre")
      .def(
          "add_player",
          [](WorldState& w, const Params& p, const std::string& side, int unum,
             const py::object& pos, double body) {
            if (unum < 1 || unum > 11) throw py::value_error("unum must be 1..11");
            try {
              return w.AddPlayer(p, SideOf(side), unum, ToVec2(pos, "pos"), body);
            } catch (const std::length_error&) {
              throw py::value_error("a world holds at most 22 players");
            }
          },
          py::arg("params"), py::arg("side"), py::arg("unum"), py::arg("pos"),
          py::arg("body") = 0.0, "appends a player of type 0; returns its index")
      .def(
          "set_ball",
          [](WorldState& w, const py::object& pos, const py::object& vel) {
            if (!pos.is_none()) w.ball.pos = ToVec2(pos, "pos");
            if (!vel.is_none()) w.ball.vel = ToVec2(vel, "vel");
          },
          py::arg("pos") = py::none(), py::arg("vel") = py::none())
      .def(
          "set_player",
          [](WorldState& w, int i, const py::object& pos, const py::object& vel,
             const py::object& body, const py::object& neck, const py::object& stamina) {
            CheckPlayer(w, i);
            Player& pl = w.players[i];
            if (!pos.is_none()) pl.pos = ToVec2(pos, "pos");
            if (!vel.is_none()) pl.vel = ToVec2(vel, "vel");
            if (!body.is_none()) pl.body = pl.body_pending = body.cast<double>();
            if (!neck.is_none()) pl.neck = pl.neck_pending = neck.cast<double>();
            if (!stamina.is_none()) pl.stamina = stamina.cast<double>();
          },
          py::arg("i"), py::arg("pos") = py::none(), py::arg("vel") = py::none(),
          py::arg("body") = py::none(), py::arg("neck") = py::none(),
          py::arg("stamina") = py::none())
      .def_readonly("num_players", &WorldState::num_players)
      .def_readonly("time", &WorldState::time)
      .def_readonly("cycle", &WorldState::cycle)
      .def_property_readonly(
          "mode", [](const WorldState& w) { return std::string(sim::PlayModeName(w.mode)); })
      .def_property_readonly(
          "score", [](const WorldState& w) { return py::make_tuple(w.score_l, w.score_r); })
      .def_property_readonly("ball_pos",
                             [](const py::object& self) {
                               const WorldState& w = self.cast<const WorldState&>();
                               return View(&w.ball.pos.x, {2}, {sizeof(double)}, self);
                             })
      .def_property_readonly("ball_vel",
                             [](const py::object& self) {
                               const WorldState& w = self.cast<const WorldState&>();
                               return View(&w.ball.vel.x, {2}, {sizeof(double)}, self);
                             })
      .def_property_readonly("player_pos",
                             [](const py::object& self) { return PlayerField(self, &Player::pos); })
      .def_property_readonly("player_vel",
                             [](const py::object& self) { return PlayerField(self, &Player::vel); })
      .def_property_readonly(
          "player_body", [](const py::object& self) { return PlayerField(self, &Player::body); })
      .def_property_readonly(
          "player_neck", [](const py::object& self) { return PlayerField(self, &Player::neck); })
      .def_property_readonly(
          "player_stamina",
          [](const py::object& self) { return PlayerField(self, &Player::stamina); })
      .def_property_readonly("player_side",
                             [](const WorldState& w) {
                               std::vector<std::string> s;
                               for (int i = 0; i < w.num_players; ++i) {
                                 s.push_back(w.players[i].side == sim::Side::kLeft ? "l" : "r");
                               }
                               return s;
                             })
      .def_property_readonly("player_unum",
                             [](const WorldState& w) {
                               std::vector<int> u;
                               for (int i = 0; i < w.num_players; ++i)
                                 u.push_back(w.players[i].unum);
                               return u;
                             })
      .def("kickable",
           [](const WorldState& w, const Params& p, int i) {
             CheckPlayer(w, i);
             return sim::Kickable(p, w, i);
           })
      .def("hash", &sim::StateHash, "a stable 64-bit hash of the whole state")
      .def("copy", [](const WorldState& w) { return WorldState(w); })
      .def("__copy__", [](const WorldState& w) { return WorldState(w); })
      .def("__deepcopy__", [](const WorldState& w, const py::object&) { return WorldState(w); })
      .def("__eq__", [](const WorldState& a, const WorldState& b) { return a == b; })
      .def("__repr__", [](const WorldState& w) {
        return "<stormer.World cycle=" + std::to_string(w.cycle) +
               " mode=" + std::string(sim::PlayModeName(w.mode)) +
               " players=" + std::to_string(w.num_players) + ">";
      });

  m.def(
      "step",
      [](const Params& p, WorldState& w, const py::object& commands, const py::object& args,
         bool noise, bool referee) {
        std::vector<Command> c;
        if (!args.is_none()) {
          const auto kinds = commands.cast<KindArray>();
          const auto numbers = args.cast<ArgArray>();
          CheckCommandArrays(kinds, numbers, 1, w.num_players);
          c.resize(w.num_players);
          ConvertCommands(kinds.data(), numbers.data(), c.size(), c.data());
        } else {
          c = CommandList(commands.cast<py::sequence>());
          if (static_cast<int>(c.size()) > w.num_players) {
            throw py::value_error(std::to_string(c.size()) + " commands for " +
                                  std::to_string(w.num_players) + " players");
          }
        }
        return EventsDict(sim::Step(p, &w, c, {.noise = noise, .referee = referee}));
      },
      py::arg("params"), py::arg("world"), py::arg("commands"), py::arg("args") = py::none(),
      py::arg("noise") = true, py::arg("referee") = true,
      "advances the world by one cycle: commands is a list (Command, server text or None) per "
      "player, or an int array of kinds with args, a float array of shape (players, 2); "
      "returns the step's events");

  py::module_ scenario = m.def_submodule("scenario", "libsim's seeded scene builders");
  scenario.def("one_v_zero", &sim::Make1v0World, py::arg("params"), py::arg("seed"));
  scenario.def("two_v_two", &sim::Make2v2World, py::arg("params"), py::arg("seed"));
  scenario.def("eleven_v_eleven", &sim::Make11v11World, py::arg("params"), py::arg("seed"));
  scenario.def("chase_ball_command", &sim::ChaseBallCommand, py::arg("params"), py::arg("world"),
               py::arg("player"));

  py::class_<Worlds>(
      m, "Worlds",
      "N independent worlds of one player count, stepped together (libsim's StepBatch: per world "
      "bit-identical to step). ball (N, 4: x, y, vx, vy), players (N, P, 7: x, y, vx, vy, body, "
      "neck, stamina), clock (N, 4: time, mode id, score_l, score_r), goal (N: 1 left scored, -1 "
      "right, 0) and kicks (N) are read-only arrays updated in place by every call.")
      .def(py::init([](const Params& p, int num_worlds, int num_players, bool noise, bool referee) {
             if (num_worlds < 1) throw py::value_error("num_worlds must be at least 1");
             if (num_players < 0 || num_players > WorldState::kMaxPlayers) {
               throw py::value_error("num_players must be 0..22");
             }
             return new Worlds(p, num_worlds, num_players, noise, referee);
           }),
           py::arg("params"), py::arg("num_worlds"), py::arg("num_players"),
           py::arg("noise") = true, py::arg("referee") = true)
      .def_property_readonly("num_worlds", &Worlds::size)
      .def_property_readonly("num_players", &Worlds::num_players)
      .def("__len__", &Worlds::size)
      .def(
          "load",
          [](Worlds& ws, const py::object& index, const WorldState& w) {
            try {
              if (index.is_none()) {
                ws.LoadAll(w);
              } else {
                ws.Load(index.cast<int>(), w);
              }
            } catch (const std::invalid_argument& e) {
              throw py::value_error(e.what());
            }
          },
          py::arg("index"), py::arg("world"),
          "sets world `index` (None: every world) to a copy of `world`")
      .def("get", &Worlds::Get, py::arg("index"), "a copy of world `index` as a World")
      .def("load_from", &Worlds::LoadFrom, py::arg("source"), py::arg("mask") = py::none(),
           "world i := source's world i wherever mask[i] (a bool array of N; None: every "
           "world), e.g. to reset finished worlds to their starts without a call per world")
      .def("step", &Worlds::Step, py::arg("kinds"), py::arg("args"),
           "advances every world by one cycle; kinds (N, P) ints (NONE, KICK, ...), args (N, P, "
           "2) the command's numbers in the server's order (kick power dir, dash power dir, turn "
           "moment, catch dir, tackle dir, move x y); returns how many worlds took the fast path")
      .def_property_readonly(
          "ball",
          [](const py::object& self) { return ArrayView(self, self.cast<const Worlds&>().ball()); })
      .def_property_readonly("players",
                             [](const py::object& self) {
                               return ArrayView(self, self.cast<const Worlds&>().players());
                             })
      .def_property_readonly("clock",
                             [](const py::object& self) {
                               return ArrayView(self, self.cast<const Worlds&>().clock());
                             })
      .def_property_readonly(
          "goal",
          [](const py::object& self) { return ArrayView(self, self.cast<const Worlds&>().goal()); })
      .def_property_readonly("kicks", [](const py::object& self) {
        return ArrayView(self, self.cast<const Worlds&>().kicks());
      });

  m.def("batch_lanes", &sim::BatchLanes, "StepBatch's vector width, in worlds");
  m.def(
      "play_mode_name",
      [](int id) {
        if (id < 0 || id > 51) throw py::value_error("play mode id " + std::to_string(id));
        return std::string(sim::PlayModeName(static_cast<sim::PlayMode>(id)));
      },
      py::arg("id"));
}

}  // namespace stormer::python
