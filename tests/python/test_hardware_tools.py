# mvdc.identify_tool and mvdc.check_signs: the CLI's results as dicts (docs/hardware.md).
import numpy as np
import pytest

import mvdc

G = np.array([0.0, 0.0, -9.81])
COLUMNS = ["orientation.w", "orientation.x", "orientation.y", "orientation.z",
           "wrench.fx", "wrench.fy", "wrench.fz", "wrench.tx", "wrench.ty", "wrench.tz"]


def rotation(axis, degrees):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    half = np.radians(degrees) / 2
    return np.concatenate([[np.cos(half)], np.sin(half) * axis])  # w, x, y, z


def matrix(q):
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def write_static_log(path, quaternions, mass, com, bias, rows=100):
    lines = [",".join(COLUMNS)]
    for q in quaternions:
        weight = mass * matrix(q).T @ G
        wrench = np.concatenate([weight, np.cross(com, weight)]) + bias
        lines += [",".join(f"{v:.17g}" for v in np.concatenate([q, wrench]))] * rows
    path.write_text("\n".join(lines) + "\n")


def test_identify_tool_recovers_a_noise_free_tool_exactly(tmp_path):
    log = tmp_path / "poses.csv"
    com, bias = np.array([0.01, -0.02, 0.05]), np.array([2, -1, 3, 0.05, -0.03, 0.02])
    write_static_log(log, [rotation([1, 0, 0], 180), rotation([1, 0, 0], 120), rotation([0, 1, 0], 60),
                           rotation([0, 1, 0], -60)], 0.5, com, bias)
    r = mvdc.identify_tool(log)
    assert r["mass"] == pytest.approx(0.5, abs=1e-9)
    np.testing.assert_allclose(r["center_of_mass"], com, atol=1e-9)
    np.testing.assert_allclose(r["bias"], bias, atol=1e-9)
    assert r["force_residual"] < 1e-9 and r["moment_residual"] < 1e-9
    assert [(p["first_line"], p["last_line"], p["averaged"]) for p in r["poses"]] == [
        (2, 101, 50), (102, 201, 50), (202, 301, 50), (302, 401, 50)]
    assert "  tool: {mass: 0.5000, center_of_mass: [0.0100, -0.0200, 0.0500]}\n" in r["report"]


def test_identify_tool_refuses_a_single_pose(tmp_path):
    log = tmp_path / "poses.csv"
    write_static_log(log, [rotation([1, 0, 0], 180)], 0.5, np.zeros(3), np.zeros(6))
    with pytest.raises(ValueError, match=r"1 static pose found; identify-tool needs at least 3 orientations"):
        mvdc.identify_tool(log)


def test_identify_tool_names_a_missing_column(tmp_path):
    log = tmp_path / "poses.csv"
    log.write_text("t,wrench.fx\n0,1\n")
    with pytest.raises(ValueError, match=r"poses.csv:1: error: missing column 'wrench.fy'"):
        mvdc.identify_tool(log)


def write_push_log(path, hand=300.0):
    """A 3-joint arm whose joints are the tool's x, y, z; a push of 1 cm along x, y, z in turn."""
    head = ["t"] + [f"q.{j}" for j in (1, 2, 3)] + [f"dq.{j}" for j in (1, 2, 3)] + \
        [f"ee.{a}" for a in "xyz"] + [f"ee_velocity.{a}" for a in "xyz"] + \
        [f"J.{a}.{j}" for a in "xyz" for j in (1, 2, 3)] + ["f_sensed.x", "f_sensed.y", "f_sensed.z"]
    lines = [",".join(head)]
    start = np.array([0.4, 0.0, 0.3])
    for k in range(3000):
        d, v = np.zeros(3), np.zeros(3)
        axis, s = k // 1000, (k % 1000) * 0.001
        d[axis], v[axis] = 0.01 * np.sin(np.pi * s), 0.01 * np.pi * np.cos(np.pi * s)
        row = np.concatenate([[k * 0.001], start + d, v, start + d, v, np.eye(3).ravel(), hand * d])
        lines.append(",".join(f"{x:.17g}" for x in row))
    path.write_text("\n".join(lines) + "\n")


def test_check_signs_tells_the_right_sign_from_the_wrong_one(tmp_path):
    graph_file = tmp_path / "graph.yaml"
    graph_file.write_text("axes: [x, y, z]\ncontrol_period: 0.001\nnodes:\n"
                          "  target: {type: target, position: [0.4, 0.0, 0.3]}\n"
                          "  impedance: {type: impedance, reference: target, stiffness: 2000, damping_ratio: 1}\n")
    graph = mvdc.load_graph(graph_file)
    right, wrong = tmp_path / "right.csv", tmp_path / "wrong.csv"
    write_push_log(right)
    write_push_log(wrong, hand=-300.0)
    r = mvdc.check_signs(right, graph)
    assert r["right"] and r["rows"] == 3000
    assert [a["verdict"] for a in r["axes"]] == ["right"] * 3
    assert [a["push"] for a in r["axes"]] == pytest.approx([0.01] * 3, abs=1e-6)
    assert [a["largest_force"] for a in r["axes"]] == pytest.approx([3.0] * 3, abs=1e-3)
    w = mvdc.check_signs(wrong, graph)
    assert not w["right"]
    assert [a["verdict"] for a in w["axes"]] == ["wrong_sign"] * 3
    assert [a["correlation"] for a in w["axes"]] == pytest.approx([-1.0] * 3, abs=1e-9)
    assert "likely mistake: the sign, on every axis" in w["report"]
