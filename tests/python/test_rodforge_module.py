# tests/python/test_rodforge_module.py — the Python module rodforge (python/rodforge_module.cpp), run by Debian's
# /usr/bin/python3 -m pytest with PYTHONPATH at build/python: trajectories stepped from Python against the CLI's
# tables, inputs against the physics they stand for, callbacks as controllers, and bad input.
import csv
import math
import os
import re
import subprocess
import tempfile
import traceback

import numpy as np
import pytest

import rodforge

SOURCE = os.environ.get("RODFORGE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
EXE = os.environ.get("RODFORGE_EXE", os.path.join(SOURCE, "build", "cli", "rodforge"))
PENDULUM_INERTIA = 0.02 + 2.0 * 0.5 * 0.5  # kg m^2 about the pin


def pendulum(folder, joint_extra="", loads=""):
    path = os.path.join(folder, "pendulum.yaml")
    with open(path, "w") as f:
        f.write("rigid_bodies:\n"
                "  - {name: bob, mass: 2.0, inertia: [0.01, 0.02, 0.02], position: [0.5, 0, 0]}\n"
                "joints:\n"
                "  - {name: pin, type: revolute, a: ground, b: bob, position: [0, 0, 0]" + joint_extra + "}\n" +
                ("loads:\n" + loads if loads else "") +
                "analysis: {type: dynamic, duration: 1.0, step: 0.01, output_interval: 0.1}\n")
    return path


def point_rows(csv_path, point):
    with open(csv_path) as f:
        return [(float(r["time"]), float(r["x"]), float(r["y"]), float(r["z"]))
                for r in csv.DictReader(f) if r["point"] == point]


def test_stepped_from_python_as_the_cli_runs(tmp_path):
    model = os.path.join(SOURCE, "samples", "dynamics", "flexible_pendulum_joint.yaml")
    out = tmp_path / "out"
    subprocess.run([EXE, "run", model, "--set", "joints.shoulder.stiffness=2", "-o", str(out), "--outputs", "csv"],
                   check=True, capture_output=True)
    rows = point_rows(out / "tables" / "points.csv", "rod.end")
    assert len(rows) == 101

    sim = rodforge.Simulation(model, set={"joints.shoulder.stiffness": 2.0})
    seen = []

    def record(s):
        seen.append((s.t, s.points["rod.end"].position))

    record(sim)
    sim.run_until(2.0, record)
    frames = [(t, p) for t, p in seen if any(abs(t - r[0]) < 1e-9 for r in rows)]
    assert len(frames) == len(rows)
    for (t, p), r in zip(frames, rows):
        assert abs(t - r[0]) < 1e-9
        np.testing.assert_allclose(p, r[1:], rtol=0, atol=1e-12)


def test_joint_torque_on_a_pendulum(tmp_path):
    model = pendulum(str(tmp_path))
    rest = rodforge.Simulation(model)
    assert rest.input_names == ["joint.pin.force"]
    rest.run_until(0.3)
    assert rest.joints["pin"].q == 0.0
    # Set before the first step: q = tau t^2 / (2 I) exactly (a constant acceleration).
    sim = rodforge.Simulation(model)
    tau = 0.26
    sim.set_input("joint.pin.force", tau)
    sim.run_until(0.5)
    alpha = tau / PENDULUM_INERTIA
    j = sim.joints["pin"]
    assert j.q == pytest.approx(0.5 * alpha * 0.25, abs=1e-12)
    assert j.q_dot == pytest.approx(alpha * 0.5, abs=1e-12)
    assert j.drive_force == pytest.approx(tau, abs=1e-15)
    p = sim.bodies["bob"].position
    np.testing.assert_allclose(p[:2], [0.5 * math.cos(j.q), 0.5 * math.sin(j.q)], atol=1e-12)


def test_a_python_controller_holds_the_pendulum_against_gravity(tmp_path):
    # PD on the angle through the joint torque: at steady state the torque balances m g L cos(q).
    sim = rodforge.Simulation(pendulum(str(tmp_path), loads="  - {type: gravity, value: [0, -9.81, 0]}\n"),
                              set={"analysis.duration": 3.0})
    target, kp, kd, ki = 0.3, 60.0, 8.0, 200.0  # closed loop stable: kd kp > I ki
    integral, last = [0.0], [0.0]

    def controller(s):
        j = s.joints["pin"]
        integral[0] += (target - j.q) * (s.t - last[0])
        last[0] = s.t
        s.set_input("joint.pin.force", kp * (target - j.q) - kd * j.q_dot + ki * integral[0])

    sim.run_until(3.0, controller)
    j = sim.joints["pin"]
    assert j.q == pytest.approx(target, abs=2e-3)
    assert j.drive_force == pytest.approx(2.0 * 9.81 * 0.5 * math.cos(j.q), rel=1e-2)


def test_a_callback_exception_propagates_with_its_traceback(tmp_path):
    sim = rodforge.Simulation(pendulum(str(tmp_path)))

    def faulty(s):
        if s.t > 0.055:
            raise ValueError("controller fault at %.2f" % s.t)

    with pytest.raises(ValueError, match="controller fault") as info:
        sim.run_until(1.0, faulty)
    assert any(frame.name == "faulty" for frame in info.traceback)
    assert sim.t == pytest.approx(0.06)  # the step before the callback raised is kept
    with pytest.raises(ValueError, match="controller fault"):
        sim.run(str(tmp_path / "out"), faulty)
    assert (tmp_path / "out" / "summary.json").exists()


def test_run_writes_the_cli_outputs(tmp_path):
    model = pendulum(str(tmp_path))
    sim = rodforge.Simulation(model)
    sim.set_input("joint.pin.force", 0.26)
    sim.run(str(tmp_path / "out"))
    with open(tmp_path / "out" / "tables" / "joints.csv") as f:
        last = list(csv.DictReader(f))[-1]
    q_dot = next(float(v) for k, v in last.items() if k.startswith("q_dot"))
    assert q_dot == pytest.approx(0.26 / PENDULUM_INERTIA * 1.0, abs=1e-12)
    assert sim.t == 0.0


def test_bad_inputs_and_files(tmp_path):
    sim = rodforge.Simulation(pendulum(str(tmp_path)))
    with pytest.raises(rodforge.Error, match=r"did you mean 'joint.pin.force'"):
        sim.set_input("joint.pn.force", 1.0)
    with pytest.raises(rodforge.Error, match="has no motion drive"):
        sim.set_input("joint.pin.target", 1.0)
    with pytest.raises(KeyError, match="did you mean 'bob'"):
        sim.bodies["bobb"]
    assert "pin" in sim.joints and list(sim.joints) == ["pin"]
    bad = tmp_path / "bad.yaml"
    bad.write_text(open(pendulum(str(tmp_path))).read() + "colour: red\n")
    with pytest.raises(rodforge.Error, match=str(bad) + r":6:1: error:"):
        rodforge.Simulation(str(bad))
    assert issubclass(rodforge.Error, RuntimeError)


def test_target_on_a_driven_joint_and_the_state_views(tmp_path):
    # A smooth trajectory commanded a step ahead: the rigid drive holds q on it at every step.
    sim = rodforge.Simulation(pendulum(str(tmp_path), joint_extra=", motion: {type: constant, value: 0}"))
    assert sim.input_names == ["joint.pin.target"]
    amp, w, h = 0.1, 2.0 * math.pi, 0.01
    q_d = lambda t: amp * (1.0 - math.cos(w * t))
    errors = []

    def command(s):
        errors.append(abs(s.joints["pin"].q - q_d(s.t)))
        s.set_input("joint.pin.target", q_d(s.t + h))

    sim.set_input("joint.pin.target", q_d(h))
    assert sim.run_until(1.0, command) == 100
    assert max(errors) < 1e-12
    assert len(sim.nodes) == 1
    node = sim.nodes[0]
    np.testing.assert_allclose(node.position, sim.bodies["bob"].position, atol=1e-15)  # the bob's node at its CG
    assert node.rotation.shape == (3, 3) and node.twist.shape == (6,)
    np.testing.assert_allclose(node.rotation @ node.rotation.T, np.eye(3), atol=1e-12)


def test_nan_is_an_error_and_clear_input_gives_the_profile_back(tmp_path):
    sim = rodforge.Simulation(pendulum(str(tmp_path)))
    sim.set_input("joint.pin.force", 0.26)
    sim.run_until(0.25)
    with pytest.raises(rodforge.Error) as info:
        sim.set_input("joint.pin.force", float("nan"))
    assert str(info.value) == ("input 'joint.pin.force': the value is NaN at t = 0.25 s; "
                               "clear_input('joint.pin.force') gives the model's profile back")
    assert sim.input("joint.pin.force") == 0.26
    sim.clear_input("joint.pin.force")
    assert math.isnan(sim.input("joint.pin.force"))


def test_nan_from_a_callback_in_run_stops_it_with_the_frames_so_far(tmp_path):
    import json
    sim = rodforge.Simulation(pendulum(str(tmp_path)))

    def divides_by_zero(s):  # a gain scheduled on a quantity that vanishes at 0.26 s: 0 / 0 from there
        scale = np.float64(0.0 if s.t > 0.255 else 1.0)
        with np.errstate(invalid="ignore"):
            s.set_input("joint.pin.force", float(0.26 * scale / scale))

    with pytest.raises(rodforge.Error, match=r"input 'joint.pin.force': the value is NaN at t = 0.26 s") as info:
        sim.run(str(tmp_path / "out"), divides_by_zero)
    assert any(frame.name == "divides_by_zero" for frame in info.traceback)
    summary = json.load(open(tmp_path / "out" / "summary.json"))
    assert summary["status"] == "failed"
    # The exception's first line, as Python names it: "Error: input ...".
    assert re.match(r"stopped at t = 0\.26 s by an exception from the control: (\w+: )?input 'joint\.pin\.force': "
                    r"the value is NaN at t = 0\.26 s", summary["message"]), summary["message"]
    assert summary["load_factor"] == pytest.approx(0.26, abs=1e-12)
    with open(tmp_path / "out" / "tables" / "joints.csv") as f:
        times = [float(r["time"]) for r in csv.DictReader(f)]
    np.testing.assert_allclose(times, [0.0, 0.1, 0.2], atol=1e-12)  # output_interval 0.1


def test_model_file_controllers_as_the_cli_tables(tmp_path):
    model = os.path.join(SOURCE, "samples", "controllers", "pendulum_pid.yaml")
    out = tmp_path / "out"
    subprocess.run([EXE, "run", model, "--set", "analysis.duration=0.4", "-o", str(out), "--outputs", "csv"],
                   check=True, capture_output=True)
    with open(out / "tables" / "controllers.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) > 100
    sim = rodforge.Simulation(model, set={"analysis.duration": 0.4})
    assert list(sim.controllers) == ["hold_angle"]
    matched = [0]

    def compare(s):
        i = matched[0]
        if i >= len(rows) or abs(float(rows[i]["time"]) - s.t) > 1e-9:
            return
        r, c = rows[i], s.controllers["hold_angle"]
        assert (c.name, c.input) == (r["controller"], r["input"]) == ("hold_angle", "joint.hinge.force")
        for key in ("sampled_at", "target", "measurement", "error", "command"):
            assert getattr(c, key) == pytest.approx(float(r[key]), abs=1e-12), (key, s.t)
        assert c.saturated == (r["saturated"] == "1")
        matched[0] += 1

    compare(sim)
    sim.run_until(0.4, compare)
    assert matched[0] == len(rows)
    with pytest.raises(KeyError, match="did you mean 'hold_angle'"):
        sim.controllers["hold_angel"]


def read_matrix_market(path):
    """A Matrix Market 'coordinate real general' file (1-based) as a dense array."""
    with open(path) as f:
        lines = [line for line in f if not line.startswith("%")]
    rows, cols, entries = (int(v) for v in lines[0].split())
    a = np.zeros((rows, cols))
    for line in lines[1:1 + entries]:
        i, j, v = line.split()
        a[int(i) - 1, int(j) - 1] = float(v)
    return a


def test_linearize_returns_the_cli_linear_model(tmp_path):
    import json
    model = os.path.join(SOURCE, "samples", "benchmarks", "pendulum_linearize.yaml")
    out = tmp_path / "out"
    subprocess.run([EXE, "run", model, "-o", str(out), "--outputs", "csv"], check=True, capture_output=True)
    lm = rodforge.linearize(model)
    assert lm.about == "static" and lm.first_order
    for name in ("A", "B", "C", "D", "M", "Dmp", "K", "Bu", "Cz", "Cv"):
        np.testing.assert_allclose(getattr(lm, name), read_matrix_market(out / "linear" / (name + ".mtx")),
                                   rtol=0, atol=1e-12, err_msg=name)
    index = json.load(open(out / "linear" / "index.json"))
    assert lm.state_names == [s["name"] for s in index["states"]]
    assert lm.state_units == [s["unit"] for s in index["states"]]
    assert lm.input_names == [u["name"] for u in index["inputs"]]
    assert lm.input_units == [u["unit"] for u in index["inputs"]]
    assert lm.output_names == [y["name"] for y in index["outputs"]]
    assert lm.output_units == [y["unit"] for y in index["outputs"]]
    # The arrays are views of the result, kept alive by it: no copy, read-only.
    A = lm.A
    assert not A.flags.owndata and not A.flags.writeable and A.base is lm
    del lm
    np.testing.assert_allclose(A, read_matrix_market(out / "linear" / "A.mtx"), rtol=0, atol=1e-12)


def test_modes_return_the_cli_frequencies_and_shapes(tmp_path):
    model = os.path.join(SOURCE, "samples", "benchmarks", "cantilever_modes.yaml")
    out = tmp_path / "out"
    subprocess.run([EXE, "run", model, "-o", str(out), "--outputs", "csv"], check=True, capture_output=True)
    r = rodforge.modes(model)
    with open(out / "tables" / "modes.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(r) == len(rows) == 6
    np.testing.assert_allclose(r.frequencies, [float(m["frequency"]) for m in rows], rtol=1e-12, atol=0)
    assert r.kinds == [m["kind"] for m in rows]
    with open(out / "tables" / "mode_shapes.csv") as f:
        shapes = list(csv.DictReader(f))
    n = len(r.node_names)
    assert r.shapes.shape == (6, n, 6)
    expected = np.array([[float(s[k]) for k in ("ux", "uy", "uz", "rx", "ry", "rz")] for s in shapes])
    np.testing.assert_allclose(r.shapes.reshape(-1, 6), expected, rtol=0, atol=1e-12)
    assert [s["node"] for s in shapes[:n]] == r.node_names
    assert r.shapes.base is r and not r.frequencies.flags.owndata
    with pytest.raises(rodforge.Error, match=r"modes\(\) needs 'analysis: \{type: modal\}' \(this is a dynamic"):
        rodforge.modes(pendulum(str(tmp_path)))


def test_node_positions_are_a_view_that_each_step_updates(tmp_path):
    model = os.path.join(SOURCE, "samples", "dynamics", "flexible_pendulum_joint.yaml")
    sim = rodforge.Simulation(model)
    sim.set_input("joint.shoulder.force", 0.5)  # set before the first step: the initial state is made again
    p = sim.node_positions
    assert p.shape == (len(sim.nodes), 3)
    assert not p.flags.owndata and not p.flags.writeable and p.base is sim
    before = p.copy()
    sim.run_until(0.2)
    assert not np.array_equal(p, before)  # it moved, and the view shows it without being fetched again
    np.testing.assert_array_equal(p, [sim.nodes[i].position for i in range(len(sim.nodes))])
    del sim
    assert np.all(np.isfinite(p))  # the view keeps the Simulation alive


def flexible_pendulum_dict():
    """samples/dynamics/flexible_pendulum_joint.yaml, key for key, as a Python tree."""
    return {
        "title": "Soft rod on a flexible, damped revolute joint",
        "beams": [{"name": "rod", "start": [0, 0, 0], "end": np.array([1.0, 0.0, 0.0]), "elements": 10,
                   "section": {"EA": 1.0e5, "GA2": 1.0e5, "GA3": 1.0e5, "GJ": 5.0, "EI2": 5.0, "EI3": 5.0,
                               "mass_per_length": 0.1, "rotary_inertia": (1.0e-4, 1.0e-4, 1.0e-4)}}],
        "joints": [{"name": "shoulder", "type": "revolute", "a": "ground", "b": "rod.start", "axis": [0, 1, 0],
                    "stiffness": 0.5, "damping": 0.05}],
        "loads": [{"type": "gravity", "value": [0, 0, -9.81]}],
        "analysis": {"type": "dynamic", "duration": 2.0, "step": 0.005, "output_interval": 0.02, "rho_inf": 0.9},
        "outputs": {"points": ["rod.end"]},
    }


def test_a_model_built_as_a_dict_steps_as_its_file_bit_for_bit():
    model = os.path.join(SOURCE, "samples", "dynamics", "flexible_pendulum_joint.yaml")
    from_file = rodforge.Simulation(model, set={"joints.shoulder.stiffness": 2.0})
    from_dict = rodforge.Simulation(model=flexible_pendulum_dict(), set={"joints.shoulder.stiffness": 2.0})
    assert from_dict.file == ""
    for _ in range(150):
        assert from_file.step() and from_dict.step()
        assert from_dict.t == from_file.t
        assert np.array_equal(from_dict.node_positions, from_file.node_positions)
        assert from_dict.joints["shoulder"].q == from_file.joints["shoulder"].q


def test_a_dict_model_names_key_paths_in_its_errors():
    unknown = flexible_pendulum_dict()
    unknown["beams"][0]["section"]["EI22"] = 5.0
    with pytest.raises(rodforge.Error,
                       match=r"model \(built in code\): beams\[0\]\.section\.EI22: error: .*did you mean 'EI2'"):
        rodforge.Simulation(model=unknown)
    bad = flexible_pendulum_dict()
    bad["analysis"]["step"] = -0.005
    with pytest.raises(rodforge.Error, match=r"model \(built in code\): analysis\.step: error: "):
        rodforge.Simulation(model=bad)
    wrong_type = flexible_pendulum_dict()
    wrong_type["joints"][0]["axis"] = {0, 1}  # a set is no YAML value
    with pytest.raises(TypeError, match=r"model: joints\[0\]\.axis: expected a dict, list, .* got \{0, 1\} \(set\)"):
        rodforge.Simulation(model=wrong_type)
    wrong_key = flexible_pendulum_dict()
    wrong_key["loads"][0][3] = "x"
    with pytest.raises(TypeError, match=r"model: loads\[0\]: a key must be a str, got 3 \(int\)"):
        rodforge.Simulation(model=wrong_key)


def test_run_of_a_dict_model_writes_a_model_file_the_cli_solves_the_same(tmp_path):
    sim = rodforge.Simulation(model=flexible_pendulum_dict())
    sim.run(str(tmp_path / "out"))
    subprocess.run([EXE, "solve", str(tmp_path / "out" / "model" / "model.yaml"), "-o", str(tmp_path / "cli")],
                   check=True, capture_output=True)
    for table in ("points.csv", "joints.csv", "nodes.csv"):
        ran = (tmp_path / "out" / "tables" / table).read_text()
        assert len(ran) > 1000
        assert ran == (tmp_path / "cli" / "tables" / table).read_text(), table


def test_a_paced_run_calls_back_no_earlier_than_each_state_is_due(tmp_path):
    import json
    import time
    sim = rodforge.Simulation(pendulum(str(tmp_path)))
    seen = []
    sim.run(str(tmp_path / "paced"), lambda s: seen.append((s.t, time.monotonic())), realtime=10.0)
    assert len(seen) == 101 and seen[-1][0] == pytest.approx(1.0)
    t0, wall0 = seen[0]
    for t, wall in seen[1:]:  # 1 s of motion at ten times real time: state t is due 0.1 t after the first
        assert wall - wall0 >= (t - t0) / 10.0 - 1e-4
    with open(tmp_path / "paced" / "summary.json") as f:
        paced = json.load(f)["realtime"]
    assert paced["speed"] == 10.0 and paced["steps"] == 100 and paced["simulated_seconds"] == pytest.approx(1.0)
    sim.run(str(tmp_path / "free"))
    for table in ("nodes.csv", "joints.csv"):
        assert (tmp_path / "paced" / "tables" / table).read_text() == (tmp_path / "free" / "tables" / table).read_text()
    for bad in (-1.0, float("nan")):
        with pytest.raises(rodforge.Error, match="the speed is simulated seconds per wall second"):
            sim.run(str(tmp_path / "bad"), realtime=bad)


def test_modes_and_linear_model_of_a_dict_model_are_those_of_its_file():
    cantilever = {
        "materials": {"steel": {"E": 2.1e11, "nu": 0.3, "density": 7850}},
        "beams": [{"name": "bar", "start": [0, 0, 0], "end": [1, 0, 0], "elements": 40,
                   "section": {"material": "steel", "shape": {"type": "rectangle", "width": 0.01, "height": 0.01}}}],
        "supports": [{"point": "bar.start", "type": "clamp"}],
        "analysis": {"type": "modal", "modes": 6},
    }
    from_file = rodforge.modes(os.path.join(SOURCE, "samples", "benchmarks", "cantilever_modes.yaml"))
    from_dict = rodforge.modes(model=cantilever)
    assert np.array_equal(from_dict.frequencies, from_file.frequencies)
    assert np.array_equal(from_dict.shapes, from_file.shapes)
    pendulum_model = {
        "rigid_bodies": [{"name": "bob", "mass": 2.0, "inertia": [0.01, 0.02, 0.03], "position": [0, 0, -0.5]}],
        "joints": [{"name": "hinge", "type": "revolute", "a": "ground", "b": "bob", "position": [0, 0, 0],
                    "axis": [0, 1, 0], "stiffness": 3.0, "damping": 0.2}],
        "loads": [{"type": "gravity", "value": [0, 0, -9.81]}],
        "analysis": {"type": "linearize", "about": "static", "inputs": [{"joint": "hinge"}, {"load": 0}],
                     "outputs": [{"point": "bob", "quantity": "position"}, {"joint": "hinge", "quantity": "q"},
                                 {"joint": "hinge", "quantity": "q_dot"}]},
    }
    lf = rodforge.linearize(os.path.join(SOURCE, "samples", "benchmarks", "pendulum_linearize.yaml"))
    lb = rodforge.linearize(model=pendulum_model)
    assert np.array_equal(lb.A, lf.A) and np.array_equal(lb.B, lf.B) and np.array_equal(lb.C, lf.C)
    assert lb.output_names == lf.output_names
    pendulum_model["analysis"]["inputs"][0]["joint"] = "hinje"
    with pytest.raises(rodforge.Error, match=r"model \(built in code\): analysis\.inputs\[0\]\.joint: error: "):
        rodforge.linearize(model=pendulum_model)
