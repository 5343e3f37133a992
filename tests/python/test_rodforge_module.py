# tests/python/test_rodforge_module.py — the Python module rodforge (python/rodforge_module.cpp), run by Debian's
# /usr/bin/python3 -m pytest with PYTHONPATH at build/python: trajectories stepped from Python against the CLI's
# tables, inputs against the physics they stand for, callbacks as controllers, and bad input.
import csv
import math
import os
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
