"""The simulator from Python (python/bind_sim.cc): Params, World, step and Worlds against the
C++ step (the demo tool's log, StepBatch per world), determinism, errors, and no leak."""
import re
import subprocess

import numpy as np
import pytest

import stormer


# ---- Params ----------------------------------------------------------------------------------

def test_params_defaults_presets_and_replace(params):
    assert params.ball_decay == 0.94
    assert params["player_speed_max"] == 1.05
    assert isinstance(params.half_time, int)
    assert "v19" in stormer.Params.presets() and "paper" in stormer.Params.presets()
    assert stormer.Params("v19") == params
    assert stormer.Params("paper") != params
    q = params.replace(ball_decay=0.9, half_time=600)
    assert (q.ball_decay, q.half_time, params.ball_decay) == (0.9, 600, 0.94)
    assert q.hash() != params.hash()
    assert q.differences(params) == ["ball_decay 0.90000000000000002 / 0.93999999999999995",
                                     "half_time 600 / 300"]
    assert "ball_decay" in stormer.Params.names()


def test_params_errors_are_one_line(params, tmp_path):
    with pytest.raises(ValueError, match=r"outside its valid range") as e:
        params.replace(ball_decay=5.0)
    assert "\n" not in str(e.value)
    with pytest.raises(ValueError, match="no parameter 'no_such'"):
        params.replace(no_such=1)
    with pytest.raises(TypeError):
        params.replace(half_time=1.5)
    with pytest.raises(AttributeError):
        params.no_such_parameter
    with pytest.raises(KeyError):
        params["no_such_parameter"]
    with pytest.raises(ValueError, match="no_preset") as e:
        stormer.Params("no_preset")
    assert "\n" not in str(e.value)
    bad = tmp_path / "bad.conf"
    bad.write_text("server::ball_decay = 0.9\nserver::ball_decay = banana\n")
    with pytest.raises(ValueError, match=r"bad\.conf:2:"):
        stormer.Params(str(bad))


# ---- World and step --------------------------------------------------------------------------

def test_world_views_follow_the_state_and_are_read_only(params):
    w = stormer.World(params, seed=3)
    assert w.num_players == 0 and w.mode == "play_on" and w.score == (0, 0)
    assert w.add_player(params, "l", 1, (0.0, 0.0)) == 0
    assert w.add_player(params, "r", 1, (5.0, 1.0), body=np.pi) == 1
    w.set_ball(pos=(1.0, 0.0))
    pos = w.player_pos
    assert pos.shape == (2, 2) and pos[1].tolist() == [5.0, 1.0]
    assert w.player_side == ["l", "r"] and w.player_unum == [1, 1]
    with pytest.raises(ValueError):
        pos[0, 0] = 1.0
    stormer.step(params, w, ["(dash 100)", None], noise=False)
    assert pos[0, 0] == pytest.approx(0.6)  # the view shows the stepped state
    assert w.player_vel[0, 0] == pytest.approx(0.24)
    assert w.cycle == 1 and w.time == 1
    w.set_player(1, body=0.5)
    assert w.player_body[1] == 0.5
    stormer.step(params, w, [None, None], noise=False)
    assert w.player_body[1] == 0.5  # a set body stays (the pending turn follows it)
    assert w.kickable(params, 0)


def test_a_resting_ball_is_dropped_after_drop_ball_time(params):
    w = stormer.World(params, seed=3)
    w.add_player(params, "l", 1, (20.0, 0.0))
    w.set_ball(pos=(1.0, 0.0))
    drops = [stormer.step(params, w, [None])["drop_ball"] for _ in range(params.drop_ball_time)]
    assert drops == [False] * (params.drop_ball_time - 1) + [True]
    assert w.mode == "play_on"


def test_copies_are_clones_and_the_same_seed_gives_the_same_run(params):
    a = stormer.scenario.two_v_two(params, 11)
    b = a.copy()
    rng = np.random.default_rng(5)
    for _ in range(200):
        kinds = rng.integers(0, 4, size=4).astype(np.int32)
        args = rng.uniform(-100, 100, size=(4, 2))
        stormer.step(params, a, kinds, args)
        stormer.step(params, b, kinds, args)
    assert a == b and a.hash() == b.hash()
    c = stormer.scenario.two_v_two(params, 11)
    assert c != a and c.cycle == 0


def _demo_shows(path):
    """(time, ball [x, y, vx, vy], players [[x, y, vx, vy, body_deg] for l1, l2, r1, r2])."""
    shows = []
    for line in open(path):
        if not line.startswith("(show "):
            continue
        t = int(line.split()[1])
        ball = [float(v) for v in re.search(r"\(\(b\) ([^)]*)\)", line).group(1).split()]
        players = []
        for side, unum in (("l", 1), ("l", 2), ("r", 1), ("r", 2)):
            m = re.search(r"\(\(%s %d\) \S+ \S+ ([^(]*)\(" % (side, unum), line)
            players.append([float(v) for v in m.group(1).split()[:5]])
        shows.append((t, ball, players))
    return shows


def test_python_steps_the_demo_tool_run(params, build_dir, tmp_path):
    """The C++ demo tool's noisy 2v2 chase (300 cycles, referee on: two goals and their
    kick-offs) replayed through the module: every logged position, velocity and body within the
    log's printing precision (4 decimals, the body 3)."""
    log = tmp_path / "demo.rcg"
    subprocess.run([f"{build_dir}/bin/demo", "--seed", "7", "--cycles", "300", "--out", str(log)],
                   check=True, capture_output=True)
    shows = _demo_shows(log)
    assert len(shows) == 301  # the start and one per cycle
    w = stormer.scenario.two_v_two(params, 7)
    goals = 0
    for k, (time, ball, players) in enumerate(shows):
        if k > 0:
            commands = [stormer.scenario.chase_ball_command(params, w, i) for i in range(4)]
            ev = stormer.step(params, w, commands)
            goals += ev["goal_l"] + ev["goal_r"]
        assert w.time == time
        assert [*w.ball_pos, *w.ball_vel] == pytest.approx(ball, abs=5.1e-5), k
        for i in range(4):
            got = [*w.player_pos[i], *w.player_vel[i]]
            assert got == pytest.approx(players[i][:4], abs=5.1e-5), (k, i)
            assert np.degrees(w.player_body[i]) == pytest.approx(players[i][4], abs=5.1e-4)
    assert goals == 2 and w.score == (1, 1)


# ---- Worlds ----------------------------------------------------------------------------------

def _random_commands(rng, n, p):
    kinds = rng.choice([stormer.NONE, stormer.DASH, stormer.TURN, stormer.KICK], size=(n, p))
    args = np.stack([rng.uniform(-100, 100, (n, p)), rng.uniform(-180, 180, (n, p))], axis=-1)
    return kinds.astype(np.int32), args


def test_worlds_step_is_step_per_world(params):
    n = 37
    worlds = [stormer.scenario.two_v_two(params, s) for s in range(n)]
    ws = stormer.Worlds(params, n, 4)
    for i, w in enumerate(worlds):
        ws.load(i, w)
    rng = np.random.default_rng(1)
    fast = 0
    for _ in range(60):
        kinds, args = _random_commands(rng, n, 4)
        fast += ws.step(kinds, args)["fast"]
        for i, w in enumerate(worlds):
            stormer.step(params, w, kinds[i], args[i])
    assert fast > 0
    for i, w in enumerate(worlds):
        got = ws.get(i)
        assert got == w and got.hash() == w.hash(), i
        assert ws.ball[i].tolist() == [*w.ball_pos, *w.ball_vel]
        assert ws.players[i, :, 0:2].tolist() == w.player_pos.tolist()
        assert ws.players[i, :, 4].tolist() == w.player_body.tolist()
        assert ws.clock[i, 0] == w.time


def test_worlds_arrays_update_in_place_and_report_goals(params):
    w = stormer.scenario.one_v_zero(params, 1)
    w.set_ball(pos=(51.5, 0.0), vel=(2.0, 0.0))
    ws = stormer.Worlds(params, 3, 1, noise=False)
    ws.load(None, w)
    ball = ws.ball
    with pytest.raises(ValueError):
        ball[0, 0] = 0.0
    kinds = np.zeros((3, 1), np.int32)
    args = np.zeros((3, 1, 2))
    ws.step(kinds, args)
    assert ball[0, 0] > 51.5  # the same array, updated
    assert ws.goal.tolist() == [1, 1, 1]
    assert stormer.play_mode_name(int(ws.clock[0, 1])) == "goal_l"
    assert ws.clock[:, 2].tolist() == [1, 1, 1]


def test_load_from_resets_the_masked_worlds(params):
    n = 70  # three chunks of the batch
    starts = stormer.Worlds(params, n, 4)
    for i in range(n):
        starts.load(i, stormer.scenario.two_v_two(params, 500 + i))
    ws = stormer.Worlds(params, n, 4)
    ws.load_from(starts)
    rng = np.random.default_rng(4)
    for _ in range(10):
        ws.step(*_random_commands(rng, n, 4))
    mask = np.zeros(n, bool)
    mask[[0, 33, 69]] = True
    ws.load_from(starts, mask)
    for i in range(n):
        same = ws.get(i) == starts.get(i)
        assert same == mask[i], i
        if mask[i]:
            assert ws.ball[i].tolist() == starts.ball[i].tolist()
    with pytest.raises(ValueError, match="mask must have shape"):
        ws.load_from(starts, np.ones(3, bool))
    with pytest.raises(ValueError, match="a source of 2 worlds"):
        ws.load_from(stormer.Worlds(params, 2, 4))


def test_worlds_same_seed_same_arrays(params):
    def run():
        ws = stormer.Worlds(params, 64, 4)
        for i in range(64):
            ws.load(i, stormer.scenario.two_v_two(params, 100 + i))
        rng = np.random.default_rng(9)
        for _ in range(100):
            ws.step(*_random_commands(rng, 64, 4))
        return ws.ball.copy(), ws.players.copy()
    (b1, p1), (b2, p2) = run(), run()
    assert np.array_equal(b1, b2) and np.array_equal(p1, p2)


def test_bad_arguments_raise_one_line_errors(params):
    ws = stormer.Worlds(params, 2, 4)
    with pytest.raises(ValueError, match=r"kinds must have shape \(2, 4\)"):
        ws.step(np.zeros((2, 3), np.int32), np.zeros((2, 4, 2)))
    with pytest.raises(ValueError, match=r"args must have shape"):
        ws.step(np.zeros((2, 4), np.int32), np.zeros((2, 4)))
    with pytest.raises(ValueError, match="command kind 9"):
        ws.step(np.full((2, 4), 9, np.int32), np.zeros((2, 4, 2)))
    with pytest.raises(IndexError):
        ws.get(2)
    with pytest.raises(IndexError):
        ws.load(-1, stormer.scenario.two_v_two(params, 1))
    with pytest.raises(ValueError, match="players into a batch"):
        ws.load(0, stormer.scenario.one_v_zero(params, 1))
    with pytest.raises(ValueError):
        stormer.Worlds(params, 0, 4)
    with pytest.raises(ValueError):
        stormer.Worlds(params, 1, 23)
    w = stormer.scenario.two_v_two(params, 1)
    with pytest.raises(ValueError, match="command '\\(dash banana\\)'"):
        stormer.step(params, w, ["(dash banana)"])
    with pytest.raises(ValueError, match="5 commands for 4 players"):
        stormer.step(params, w, [None] * 5)
    with pytest.raises(TypeError):
        stormer.step(params, w, 42)
    with pytest.raises(IndexError):
        w.set_player(4, pos=(0, 0))
    with pytest.raises(IndexError):
        w.kickable(params, -1)
    with pytest.raises(ValueError, match="side must be"):
        w.add_player(params, "x", 1, (0, 0))
    with pytest.raises(ValueError, match="2 values"):
        w.set_ball(pos=(1, 2, 3))
    full = stormer.World(params)
    for i in range(22):
        full.add_player(params, "l" if i < 11 else "r", i % 11 + 1, (i, 0))
    with pytest.raises(ValueError, match="at most 22"):
        full.add_player(params, "l", 1, (0, 0))
    assert w.cycle == 0  # nothing was stepped by the failed calls


def _rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096


def test_no_leak_over_a_million_steps(params):
    ws = stormer.Worlds(params, 1000, 4)
    ws.load(None, stormer.scenario.two_v_two(params, 3))
    kinds = np.full((1000, 4), stormer.DASH, np.int32)
    args = np.zeros((1000, 4, 2))
    args[..., 0] = 30.0
    w = stormer.scenario.two_v_two(params, 3)
    commands = ["(dash 30)"] * 4
    for _ in range(50):  # warm up (allocator pools, the first arrays)
        ws.step(kinds, args)
        stormer.step(params, w, commands)
        ws.ball, ws.players, w.player_pos
    before = _rss_bytes()
    for _ in range(1000):  # 10^6 world-cycles, each call reading the arrays
        ws.step(kinds, args)
        ws.ball.sum(), ws.players[:, :, 0].max()
    for _ in range(100000):
        stormer.step(params, w, commands)
        w.player_pos
    grown = _rss_bytes() - before
    assert grown < 8 << 20, grown
