"""The Python package `lgt` (python/), run by CTest through Debian's python3-pytest with
PYTHONPATH at build/python and LGT_BINARY / LGT_SOURCE_DIR in the environment."""
import csv
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import lgt

SRC = pathlib.Path(os.environ.get("LGT_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
LGT = os.environ.get("LGT_BINARY", str(SRC / "build" / "cli" / "lgt"))
# The environment of the lgt processes started here: without the LD_PRELOAD the python_lgt
# test sets for the interpreter under scripts/sanitize.sh (lgt carries its own runtime).
LGT_ENV = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}
CFG = SRC / "scenarios" / "ci_small" / "ci_small.sumocfg"
NET = SRC / "scenarios" / "ci_small" / "ci_small.net.xml"


def cv_callable(batch):
    agents = batch["agents"]
    v = agents[:, 0, -1, 6:8].astype(np.float64)
    t = np.arange(1, 61) * 0.1
    return v[:, None, None, :] * t[None, None, :, None], np.zeros((agents.shape[0], 1))


def test_lane_graph_arrays_match_the_av2_map_of_lgt_map(tmp_path):
    g = lgt.lane_graph(NET)
    n = len(g["lane_ids"])
    assert n > 0 and g["centerlines"].shape == (n, 10, 2)
    assert g["speed_limits"].shape == (n,) and g["is_intersection"].dtype == bool
    for i, succ in enumerate(g["successors"]):
        for j in succ:
            assert i in g["predecessors"][j]
    out = tmp_path / "lanes.json"
    subprocess.run([LGT, "map", str(NET), "-o", str(out)], check=True, capture_output=True,
                   env=LGT_ENV)
    assert lgt.av2_map(NET) == json.loads(out.read_text())
    assert len(json.loads(out.read_text())["lane_segments"]) == n


def test_score_of_one_forecast():
    truth = np.stack([np.arange(1, 61) * 1.0, np.zeros(60)], axis=1)
    modes = np.stack([truth, truth + [0.0, 3.0]])
    s = lgt.score(modes, np.array([0.25, 0.75]), truth)
    assert s["min_fde6"] == 0.0 and s["best_mode"] == 0 and not s["miss6"]
    assert s["min_fde1"] == pytest.approx(3.0) and s["miss1"]
    assert s["b_min_fde6"] == pytest.approx((1 - 0.25) ** 2)
    with pytest.raises(lgt.InputError, match=r"modes must be \[K, 60, 2\]"):
        lgt.score(np.zeros((2, 59, 2)), np.array([0.5, 0.5]), truth)
    with pytest.raises(lgt.InputError, match="not finite"):
        lgt.score(np.full((1, 60, 2), np.inf), np.array([1.0]), truth)


def read_rows(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def test_score_all_gives_the_numbers_of_lgt_score(tmp_path):
    run = tmp_path / "run"
    subprocess.run([LGT, "run", str(CFG), "-p", "lane", "--end", "60", "-q", "--save-forecasts",
                    "-o", str(run)], check=True, capture_output=True, env=LGT_ENV)
    scored = tmp_path / "scored"
    subprocess.run([LGT, "score", str(run / "forecasts.csv"), str(run / "truth.csv"), "-q", "-o",
                    str(scored)], check=True, capture_output=True, env=LGT_ENV)
    expected = json.loads((scored / "metrics.json").read_text())["overall"]
    _, frows = read_rows(run / "forecasts.csv")
    _, trows = read_rows(run / "truth.csv")
    modes = {}
    for r in frows:
        key = (r[0], r[1])
        modes.setdefault(key, []).append((float(r[2]), np.array(r[3:], float).reshape(60, 2)))
    forecasts = []
    for r in trows:
        key = (r[0], r[1])
        if key not in modes:
            continue
        pts = np.array([x for x in r[4:] if x != ""], float).reshape(-1, 2)
        if len(pts) != 60:
            continue
        m = modes[key]
        forecasts.append((np.stack([x for _, x in m]), np.array([p for p, _ in m]), pts))
    got = lgt.score_all(forecasts)
    assert got["count"] == expected["count"] > 100
    for k, v in expected.items():
        assert got[k] == pytest.approx(v, rel=1e-12, abs=1e-12), k


def test_a_callable_predictor_reproduces_the_cv_baseline():
    mine = lgt.run(CFG, cv_callable, end_s=60)
    builtin = lgt.run(CFG, "cv", end_s=60)
    a, b = mine["overall"], builtin["overall"]
    assert a["count"] == b["count"] > 100
    assert a["mr6"] == b["mr6"] and a["mr1"] == b["mr1"]
    for k in ("min_ade6", "min_fde6", "b_min_fde6", "min_ade1", "min_fde1"):
        assert a[k] == pytest.approx(b[k], abs=1e-6), k  # float32 features: 1e-7 m
    assert mine["unscorable"] == builtin["unscorable"]


def test_the_shipped_lgt_by_name_gives_the_cli_numbers(tmp_path):
    # The weights are found from the module's place in the build tree, as lgt finds them
    # from its executable's (no LGT_RESOURCE_DIR in CTest's environment).
    env = {k: v for k, v in LGT_ENV.items() if k != "LGT_RESOURCE_DIR"}
    subprocess.run([LGT, "run", str(CFG), "-p", "lgt", "-j", "1", "--end", "30", "-q",
                    "-o", str(tmp_path / "cli")], check=True, env=env)
    cli = json.loads((tmp_path / "cli" / "metrics.json").read_text())["overall"]
    mine = lgt.run(CFG, "lgt", end_s=30)["overall"]
    assert mine["count"] == cli["count"] > 10
    for k in ("min_fde6", "b_min_fde6", "mr6", "min_fde1"):
        assert mine[k] == pytest.approx(cli[k], abs=1e-9), k


def test_the_callable_sees_the_documented_batch():
    seen = {}

    def probe(batch):
        seen.update({k: (v.shape, v.dtype) for k, v in batch.items()})
        return cv_callable(batch)

    lgt.run(CFG, probe, end_s=10)
    b = seen["agents"][0][0]
    assert seen["agents"] == ((b, seen["agents"][0][1], 50, 8), np.float32)
    assert seen["lanes"][0][2:] == (10, 11) and seen["agent_mask"][1] == bool
    assert seen["paths"][0][2:] == (150, 4) and seen["path_info"][0][2] == 22
    assert seen["origin"] == ((b, 2), np.float64) and seen["heading"][0] == (b,)
    assert seen["lateral"][1] == np.int64 and seen["relations"][0][1] == 6


def test_bad_predictors_and_scenarios_are_input_errors(tmp_path):
    with pytest.raises(lgt.InputError, match=r"trajectories must be \[B, K, 60, 2\]"):
        lgt.run(CFG, lambda b: (np.zeros((1, 60, 2)), np.zeros((1, 1))), end_s=10)
    with pytest.raises(lgt.InputError, match="tuple"):
        lgt.run(CFG, lambda b: None, end_s=10)
    with pytest.raises(lgt.InputError, match="predictor"):
        lgt.run(CFG, "kalman", end_s=10)
    with pytest.raises(lgt.InputError):
        lgt.run(tmp_path / "missing.sumocfg", "cv", end_s=10)
    with pytest.raises(lgt.InputError):
        lgt.lane_graph(tmp_path / "missing.net.xml")
