"""lgt from Python: SUMO networks as lane graphs, the Argoverse 2 scorer, and the closed
loop with your own predictor.

    import lgt
    graph = lgt.lane_graph("scenarios/default/default.net.xml")   # NumPy arrays
    av2 = lgt.av2_map("scenarios/default/default.net.xml")        # the AV2 map dict
    s = lgt.score(modes, probabilities, truth)                   # one forecast
    metrics = lgt.run("scenarios/ci_small/ci_small.sumocfg", my_predictor, end_s=60)

A predictor is "cv", "lane" or a callable taking the batch dict of docs/plugins.md (NumPy
arrays instead of tensors: agents [B, A, 50, 8], lanes [B, L, 10, 11], masks, relations,
paths, origin, heading) and returning (trajectories [B, K, 60, 2] in each target's frame,
scores [B, K] as logits). Bad input raises lgt.InputError (a ValueError).
"""
import json

from ._lgt import Error, InputError  # noqa: F401
from . import _lgt

__all__ = ["lane_graph", "av2_map", "score", "score_all", "run", "Error", "InputError"]

_FIELDS = ("min_ade6", "min_fde6", "b_min_fde6", "miss6", "min_ade1", "min_fde1", "miss1",
           "best_mode")


def lane_graph(net):
    """The lane graph of a SUMO .net.xml: a dict of lane_ids, sumo_lanes, centerlines
    [n, P, 2] (metres, upstream to downstream), lane_types, is_intersection,
    speed_limits (m/s), successors / predecessors (lists of lane ids), left / right
    (a lane id or None)."""
    return _lgt.lane_graph(str(net))


def av2_map(net):
    """The lane graph as the Argoverse 2 map dict `lgt map` writes (docs/formats.md)."""
    return json.loads(_lgt.av2_map_json(str(net)))


def score(modes, probabilities, truth):
    """One forecast against its truth, AV2 definitions (miss = final error > 2 m):
    modes [K, 60, 2], probabilities [K], truth [60, 2] -> dict of min_ade6, min_fde6,
    b_min_fde6, miss6, min_ade1, min_fde1, miss1, best_mode."""
    s = _lgt.score_forecast(modes, probabilities, truth)
    return {f: getattr(s, f) for f in _FIELDS}


def score_all(forecasts):
    """Many forecasts, pooled as `lgt score` pools them: an iterable of (modes,
    probabilities, truth) -> dict of count, b_min_fde6, min_ade6, min_fde6, mr6, min_ade1,
    min_fde1, mr1 (metrics.json's "overall")."""
    acc = _lgt.MetricAccumulator()
    for modes, probabilities, truth in forecasts:
        acc.add(_lgt.score_forecast(modes, probabilities, truth))
    return json.loads(acc.summary_json())


def run(sumocfg, predictor="cv", seed=42, scale=1.0, end_s=None, predict_every_s=1.0,
        min_history_s=1.0):
    """The closed loop on a scenario, graded online: metrics.json's content (overall,
    by_class, by_maneuver, by_history, by_horizon, unscorable, plausibility, ...) as a dict.
    One simulation per process at a time (libsumo)."""
    return json.loads(_lgt.run(str(sumocfg), predictor, seed, scale,
                               -1.0 if end_s is None else float(end_s), predict_every_s,
                               min_history_s))
