# mvdc.Controller against closed forms: the impedance law and the mass-spring-damper response of a
# virtual object under a constant force (exact integrator: equal to the closed form at the samples).
import math

import numpy as np
import pytest

import mvdc

IMPEDANCE_GRAPH = """
axes: [x, z]
control_period: 0.001
nodes:
  target:
    type: target
    position: [0.5, -0.5]
  impedance:
    type: impedance
    reference: target
    stiffness: [1000, 4000]
    damping: [30, 50]
"""

M, K, X0 = 2.0, 800.0, 0.25  # kg, N/m, m: wn = 20 rad/s


def scalar_graph(zeta):
    return f"""
axes: [x]
control_period: 0.001
nodes:
  target:
    type: target
    position: [{X0}]
  vd:
    type: virtual_dynamics
    reference: target
    mass: {M}
    stiffness: {K}
    damping_ratio: {zeta}
    integrator: exact
    virtual_forces:
      - type: delayed_external_force
  impedance:
    type: impedance
    reference: vd
    stiffness: 1000
"""


def msd_closed_form(m, d, k, f, t):
    """e(t) of m e'' + d e' + k e = f from rest at e = 0 (under-, critically or over-damped)."""
    wn, zeta, ess = math.sqrt(k / m), d / (2 * math.sqrt(k * m)), f / k
    if abs(zeta - 1) < 1e-9:
        return ess - ess * math.exp(-wn * t) * (1 + wn * t)
    if zeta < 1:
        wd, s = wn * math.sqrt(1 - zeta * zeta), zeta * wn
        return ess - ess * math.exp(-s * t) * (math.cos(wd * t) + s / wd * math.sin(wd * t))
    root = math.sqrt(zeta * zeta - 1)
    r1, r2 = -wn * (zeta - root), -wn * (zeta + root)
    a = -ess * r2 / (r2 - r1)
    b = -ess - a
    return ess + a * math.exp(r1 * t) + b * math.exp(r2 * t)


@pytest.fixture
def graph_file(tmp_path):
    def write(text, name="graph.yaml"):
        path = tmp_path / name
        path.write_text(text)
        return mvdc.load_graph(path)
    return write


def test_impedance_torque_is_jacobian_transpose_of_the_spring_damper_force(graph_file):
    graph = graph_file(IMPEDANCE_GRAPH)
    ctl = mvdc.Controller(graph, joints=3)
    rng = np.random.default_rng(7)
    q, dq = rng.normal(size=3), rng.normal(size=3)
    J = rng.normal(size=(2, 3))
    target = np.array([0.5, -0.5])
    ctl.reset(q, dq, target, np.zeros(2), J)
    for _ in range(5):
        x = target + rng.normal(scale=0.01, size=2)
        dx = rng.normal(scale=0.1, size=2)
        tau = ctl.step(q, dq, x, dx, J, np.zeros(2))
        force = -np.array([1000, 4000]) * (x - target) - np.array([30, 50]) * dx
        np.testing.assert_allclose(ctl.task_force, force, rtol=1e-14, atol=1e-12)
        np.testing.assert_allclose(tau, J.T @ force, rtol=1e-13, atol=1e-12)
        np.testing.assert_array_equal(tau, ctl.torque)
        assert ctl.faults == 0 and ctl.limits == 0
    assert ctl.steps == 5


@pytest.mark.parametrize("zeta", [0.2, 1.0, 3.0])
def test_virtual_object_follows_the_closed_form_step_response(graph_file, zeta):
    graph = graph_file(scalar_graph(zeta))
    ctl = mvdc.Controller(graph, 1)
    q = dq = dx = np.zeros(1)
    x, J, force = np.array([X0]), np.ones((1, 1)), np.array([10.0])
    ctl.reset(q, dq, x, dx, J)
    d = 2 * zeta * math.sqrt(K * M)
    worst = 0.0
    for k in range(1, 1001):
        ctl.step(q, dq, x, dx, J, force)
        e = ctl.motion("vd")["x"][0] - X0
        worst = max(worst, abs(e - msd_closed_form(M, d, K, 10.0, k * 0.001)))
    assert worst / (10.0 / K) < 1e-11  # relative to the steady state F/K
    assert ctl.motion(1)["x"][0] == ctl.motion("vd")["x"][0]


def test_missed_cycle_advances_twice(graph_file):
    graph = graph_file(scalar_graph(1.0))
    a, b = mvdc.Controller(graph, 1), mvdc.Controller(graph, 1)
    args = (np.zeros(1), np.zeros(1), np.array([X0]), np.zeros(1), np.ones((1, 1)))
    a.reset(*args)
    b.reset(*args)
    a.step(*args, np.array([5.0]), dt=0.002)
    b.step(*args, np.array([5.0]))
    b.step(*args, np.array([5.0]))
    assert a.motion("vd")["x"][0] == b.motion("vd")["x"][0]
    assert a.steps == b.steps == 2


def test_faults_are_reported_not_raised(graph_file):
    graph = graph_file(scalar_graph(1.0))
    ctl = mvdc.Controller(graph, 1)
    args = (np.zeros(1), np.zeros(1), np.array([X0]), np.zeros(1), np.ones((1, 1)))
    ctl.reset(*args)
    tau = ctl.step(*args, np.array([math.nan]))
    assert ctl.faults == mvdc.FAULTS["bad_force_signal"]
    assert np.isfinite(tau).all()
    ctl.step(*args, np.array([1.0]), dt=0.0015)
    assert ctl.faults == mvdc.FAULTS["bad_period"]


def test_wrong_shapes_raise_value_error_and_change_nothing(graph_file):
    graph = graph_file(scalar_graph(1.0))
    ctl = mvdc.Controller(graph, 1)
    args = (np.zeros(1), np.zeros(1), np.array([X0]), np.zeros(1), np.ones((1, 1)))
    ctl.reset(*args)
    with pytest.raises(ValueError) as info:
        ctl.step(np.zeros(2), *args[1:], np.array([1.0]))
    assert str(info.value) == "Controller.step: q has shape (2,), expected (1,) (one per joint, rad)"
    with pytest.raises(ValueError) as info:
        ctl.step(*args[:4], np.ones((2, 1)), np.array([1.0]))
    assert str(info.value) == "Controller.step: J has shape (2, 1), expected (1, 1) (task axes x joints)"
    with pytest.raises(ValueError) as info:
        ctl.reset(*args[:2], np.zeros(20), *args[3:])
    assert str(info.value) == "Controller.reset: x has shape (20,), expected (1,) (one per task axis, m)"
    with pytest.raises(ValueError) as info:
        ctl.step(*args, np.array([1.0]), proximity=np.zeros(9))
    assert str(info.value) == "Controller.step: proximity has shape (9,), expected (n,) with n <= 8"
    assert ctl.steps == 0
    with pytest.raises(ValueError) as info:
        mvdc.Controller(graph, 13)
    assert str(info.value) == "joint count 13 is outside 1..12"
    with pytest.raises(KeyError):
        ctl.motion("nope")


def test_lists_are_accepted_like_arrays(graph_file):
    graph = graph_file(IMPEDANCE_GRAPH)
    ctl = mvdc.Controller(graph, 2)
    ctl.reset([0, 0], [0, 0], [0.5, -0.5], [0, 0], [[1, 0], [0, 1]])
    tau = ctl.step([0, 0], [0, 0], [0.51, -0.5], [0, 0], [[1, 0], [0, 1]], [0, 0])
    np.testing.assert_allclose(tau, [-10.0, 0.0], atol=1e-12)


def test_set_input_moves_the_target_at_once_and_ramped(graph_file):
    ctl = mvdc.Controller(graph_file(IMPEDANCE_GRAPH), joints=2)
    x, J = np.array([0.5, -0.5]), np.eye(2)
    ctl.reset(np.zeros(2), np.zeros(2), x, np.zeros(2), J)
    assert ctl.set_input("target.position", [0.6, -0.4])
    ctl.step(np.zeros(2), np.zeros(2), x, np.zeros(2), J, np.zeros(2))
    np.testing.assert_array_equal(ctl.motion("target")["x"], [0.6, -0.4])
    np.testing.assert_allclose(ctl.task_force, [100.0, 400.0], rtol=1e-12)  # K (x_ref - x)
    assert ctl.set_input("target.position", [0.5, -0.5], ramp_time=0.004)  # 4 periods
    for k in range(1, 5):
        ctl.step(np.zeros(2), np.zeros(2), x, np.zeros(2), J, np.zeros(2))
        np.testing.assert_allclose(ctl.motion("target")["x"], [0.6 - 0.025 * k, -0.4 - 0.025 * k], atol=1e-15)
    assert not ctl.set_input("target.position", [0.5])  # wrong size: refused, nothing changes
    assert not ctl.set_input("target.position", [0.5, np.nan])
    assert not ctl.set_input("target.position", [0.5, -0.5], ramp_time=-1)
    with pytest.raises(ValueError, match=r"the graph has no input 'target.positon' \(did you mean 'target.position'\?\)"):
        ctl.set_input("target.positon", [0.5, -0.5])


def test_set_input_refuses_a_gain_out_of_its_bound(graph_file):
    # a negative stiffness: False (it used to return True and be dropped by the node), nothing
    # changes, and the next step reports the limit bit kLimitInputRejected (64)
    ctl = mvdc.Controller(graph_file(IMPEDANCE_GRAPH), joints=2)
    x, J = np.array([0.45, -0.45]), np.eye(2)
    ctl.reset(np.zeros(2), np.zeros(2), x, np.zeros(2), J)
    assert not ctl.set_input("impedance.stiffness", [-500, 4000])
    ctl.step(np.zeros(2), np.zeros(2), x, np.zeros(2), J, np.zeros(2))
    assert ctl.limits == 64 == mvdc.LIMITS["input_rejected"]
    np.testing.assert_allclose(ctl.task_force, [1000 * 0.05, 4000 * -0.05], rtol=1e-12)  # K unchanged
    ctl.step(np.zeros(2), np.zeros(2), x, np.zeros(2), J, np.zeros(2))
    assert ctl.limits == 0
    assert ctl.set_input("impedance.stiffness", [500, 4000])


SENSOR_GRAPH = """
axes: [x, y, z]
control_period: 0.001
sensor:
  tare: {samples: 5}
nodes:
  target:
    type: target
    position: [0.4, 0.1, 0.3]
  admittance:
    type: virtual_dynamics
    reference: target
    mass: 1
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: delayed_external_force
  impedance:
    type: impedance
    reference: admittance
    stiffness: 5000
    damping_ratio: 1
"""


def test_a_wrist_sensor_graph_tares_and_reports_its_force_and_bias(graph_file):
    """sensor: with a 5-sample tare and nothing else: the bias becomes the mean reading (b), then
    force() is the reading minus b; tare() starts over (force 0 meanwhile)."""
    ctl = mvdc.Controller(graph_file(SENSOR_GRAPH), joints=3)
    q, x, J = np.zeros(3), np.array([0.4, 0.1, 0.25]), np.eye(3)
    tool = {"orientation": [1.0, 0.0, 0.0, 0.0], "angular_velocity": np.zeros(3), "J_angular": np.zeros((3, 3))}
    b = np.array([2.0, -1.0, 3.0, 0.1, -0.2, 0.05])
    ctl.reset(q, q, x, np.zeros(3), J, **tool)
    assert ctl.taring
    for _ in range(5):
        ctl.step(q, q, x, np.zeros(3), J, wrench=b, **tool)
        assert ctl.faults == 0
        np.testing.assert_allclose(ctl.force, np.zeros(3), atol=1e-14)
    assert not ctl.taring
    np.testing.assert_allclose(ctl.bias, b, atol=1e-15)
    ctl.step(q, q, x, np.zeros(3), J, wrench=b + [0.0, 0.0, 10.0, 0.0, 0.0, 0.0], **tool)
    np.testing.assert_allclose(ctl.force, [0.0, 0.0, 10.0], atol=1e-14)
    ctl.tare()
    assert ctl.taring
    ctl.step(q, q, x, np.zeros(3), J, wrench=b, **tool)
    np.testing.assert_array_equal(ctl.force, np.zeros(3))
    with pytest.raises(ValueError, match="orientation, angular_velocity and J_angular come together"):
        ctl.step(q, q, x, np.zeros(3), J, wrench=b, orientation=[1.0, 0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"Controller.step: needs force \(or wrench, for a graph with sensor:\)"):
        ctl.step(q, q, x, np.zeros(3), J)


JOINT_COMMAND_GRAPH = """
axes: [x, z]
control_period: 0.001
nodes:
  target:
    type: target
    position: [0.51, -0.5]
  command:
    type: joint_position_command
    reference: target
    gain: 200
    dls_damping: 0.01
    max_joint_speed: 1
"""


def test_a_joint_position_graph_commands_positions_and_reports_its_limit_bits(graph_file):
    """J = I, the target 1 cm ahead in x: v = k (x_ref - x) = 2 m/s, dq = v / (1 + lambda^2) scaled
    down to 1 rad/s (joint_speed), q_cmd = q + dq dt; the torque stays 0."""
    ctl = mvdc.Controller(graph_file(JOINT_COMMAND_GRAPH), joints=2)
    x, J = np.array([0.5, -0.5]), np.eye(2)
    ctl.reset(np.zeros(2), np.zeros(2), x, np.zeros(2), J)
    ctl.step(np.zeros(2), np.zeros(2), x, np.zeros(2), J, np.zeros(2))
    np.testing.assert_allclose(ctl.joint_velocity, [1.0, 0.0], atol=1e-15)
    np.testing.assert_allclose(ctl.joint_position, [0.001, 0.0], atol=1e-18)
    np.testing.assert_array_equal(ctl.torque, np.zeros(2))
    assert ctl.limits == mvdc.LIMITS["joint_speed"]
    assert mvdc.LIMITS["joint_position"] == 16 and mvdc.LIMITS["joint_speed"] == 32
    torque_graph = mvdc.Controller(graph_file(IMPEDANCE_GRAPH, "impedance.yaml"), joints=2)
    assert torque_graph.joint_position is None and torque_graph.joint_velocity is None


def _stub_names(cls_name):
    import ast
    import pathlib
    tree = ast.parse((pathlib.Path(mvdc.__file__).parent / "_core.pyi").read_text())
    if cls_name is None:
        return {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))} | {
            n.target.id for n in tree.body if isinstance(n, ast.AnnAssign)}
    cls = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == cls_name)
    return {n.name for n in cls.body if isinstance(n, ast.FunctionDef)}


@pytest.mark.parametrize("cls_name", [None, "Graph", "Plugin", "Controller"])
def test_the_type_stubs_name_everything_the_module_has(cls_name):
    obj = mvdc._core if cls_name is None else getattr(mvdc._core, cls_name)
    public = {n for n in dir(obj) if not n.startswith("__")}
    assert public - _stub_names(cls_name) == set()


def test_phases_are_visible_from_python(graph_file):
    graph = graph_file(scalar_graph(1.0) + """
phases:
  - name: wait
    until: force.x > 2
    for: 0.003
  - name: push
    set: {target.position: 0.3}
    until: moved > 0.01
  - name: done
""")
    ctl = mvdc.Controller(graph, 1)
    args = (np.zeros(1), np.zeros(1), np.array([X0]), np.zeros(1), np.ones((1, 1)))
    ctl.reset(*args)
    assert (ctl.phase, ctl.phase_index, ctl.phase_transitions) == ("wait", 0, 0)
    for _ in range(2):
        ctl.step(*args, np.array([3.0]))
    assert ctl.phase == "wait"  # 2 of the 3 periods the debounce needs
    ctl.step(*args, np.array([3.0]))
    assert (ctl.phase, ctl.phase_transitions) == ("push", 1)
    assert ctl.motion("target")["x"][0] == X0  # the entry value acts from the next period
    ctl.step(*args, np.array([0.0]))
    assert ctl.motion("target")["x"][0] == 0.3
    ctl.step(np.zeros(1), np.zeros(1), np.array([X0 + 0.011]), np.zeros(1), np.ones((1, 1)), np.array([0.0]))
    assert (ctl.phase, ctl.phase_index, ctl.phase_transitions) == ("done", 2, 2)
    no_phases = mvdc.Controller(graph_file(scalar_graph(1.0)), 1)
    assert (no_phases.phase, no_phases.phase_index) == (None, -1)
    assert mvdc.FAULTS["phase_timeout"] == 256


def test_the_contact_force_cap_and_the_wrong_sign_are_fault_bits(graph_file):
    assert mvdc.FAULTS["wrong_force_sign"] == 1 << 10
    assert mvdc.FAULTS["contact_force_cap"] == 1 << 11
    graph = graph_file(scalar_graph(1.0) + "safety: {max_contact_force: {norm: 5, reaction: hold}}\n")
    ctl = mvdc.Controller(graph, 1)
    q, J = np.zeros(1), np.ones((1, 1))
    ctl.reset(q, np.zeros(1), np.array([X0]), np.zeros(1), J)
    # 1 N more a step: 5 N is not above the cap, 6 N is, and the cap stays until reset
    for f in range(1, 6):
        ctl.step(q, np.zeros(1), np.array([X0]), np.zeros(1), J, np.array([float(f)]))
        assert ctl.faults == 0
    ctl.step(q, np.zeros(1), np.array([X0]), np.zeros(1), J, np.array([6.0]))
    assert ctl.faults == mvdc.FAULTS["contact_force_cap"]
    ctl.step(q, np.zeros(1), np.array([X0]), np.zeros(1), J, np.array([0.0]))
    assert ctl.faults == mvdc.FAULTS["contact_force_cap"]
    ctl.reset(q, np.zeros(1), np.array([X0]), np.zeros(1), J)
    ctl.step(q, np.zeros(1), np.array([X0]), np.zeros(1), J, np.array([0.0]))
    assert ctl.faults == 0


def test_a_singular_pose_faults_with_zero_torque_until_reset(graph_file):
    # one axis, one joint: w = |J|; safety.min_manipulability 0.1 trips when the Jacobian falls to 0.05
    graph = graph_file(scalar_graph(1.0) + "safety: {min_manipulability: 0.1}\n")
    ctl = mvdc.Controller(graph, 1)
    x = np.array([X0 + 0.01])  # 1 cm from the target: a torque of 1000 N/m * 0.01 m * J
    ctl.reset(np.zeros(1), np.zeros(1), x, np.zeros(1), np.ones((1, 1)))
    assert ctl.manipulability == 1.0
    tau = ctl.step(np.zeros(1), np.zeros(1), x, np.zeros(1), np.ones((1, 1)), np.zeros(1))
    assert ctl.faults == 0 and tau[0] != 0.0
    tau = ctl.step(np.zeros(1), np.zeros(1), x, np.zeros(1), np.full((1, 1), -0.05), np.zeros(1))
    assert ctl.manipulability == pytest.approx(0.05, rel=1e-12)
    assert (ctl.faults, tau[0]) == (mvdc.FAULTS["singular_pose"], 0.0)
    tau = ctl.step(np.zeros(1), np.zeros(1), x, np.zeros(1), np.ones((1, 1)), np.zeros(1))  # latched
    assert (ctl.faults, tau[0]) == (4096, 0.0)
    ctl.reset(np.zeros(1), np.zeros(1), x, np.zeros(1), np.ones((1, 1)))
    assert ctl.step(np.zeros(1), np.zeros(1), x, np.zeros(1), np.ones((1, 1)), np.zeros(1))[0] != 0.0
    assert ctl.faults == 0


TURNING_GRAPH = """
axes: [x, y, z]
control_period: 0.001
nodes:
  path:
    type: trajectory
    interpolation: linear
    waypoints:
      - {position: [0.5, 0.0, 0.3], time: 1.0, orientation: {rotation_axis: [0, 0, 1], rotation_angle: 90}}
  impedance:
    type: impedance
    reference: path
    stiffness: 1000
    orientation_stiffness: 20
"""


def test_motion_reads_a_turning_trajectorys_orientation(graph_file):
    # a linear 90 deg turn about z in 1 s: after 500 periods 45 deg, at pi/2 rad/s; the hold pulls
    # the tool (held at the identity, J_w = [0 I]) back with -K_o 2 vec(q q_ref^-1)
    ctl = mvdc.Controller(graph_file(TURNING_GRAPH), joints=6)
    J = np.hstack([np.eye(3), np.zeros((3, 3))])
    J_angular = np.hstack([np.zeros((3, 3)), np.eye(3)])
    x = np.array([0.5, 0.0, 0.3])
    tool = {"orientation": [1.0, 0.0, 0.0, 0.0], "angular_velocity": np.zeros(3), "J_angular": J_angular}
    ctl.reset(np.zeros(6), np.zeros(6), x, np.zeros(3), J, **tool)
    for _ in range(500):
        tau = ctl.step(np.zeros(6), np.zeros(6), x, np.zeros(3), J, np.zeros(3), **tool)
    m = ctl.motion("path")
    half = math.radians(22.5)
    np.testing.assert_allclose(m["orientation"], [math.cos(half), 0.0, 0.0, math.sin(half)], atol=1e-12)
    np.testing.assert_allclose(m["angular_velocity"], [0.0, 0.0, math.pi / 2], atol=1e-12)
    np.testing.assert_array_equal(m["angular_acceleration"], np.zeros(3))
    # the error q q_ref^-1 is -22.5 deg about z (half angle): moment 20 * 2 sin(22.5 deg); damping 0
    np.testing.assert_allclose(tau[3:], [0.0, 0.0, 40.0 * math.sin(half)], atol=1e-9)
    assert "orientation" not in mvdc.Controller(graph_file(IMPEDANCE_GRAPH), joints=2).motion("target")
