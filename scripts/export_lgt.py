#!/usr/bin/env python3
"""The LGT network of an lgt checkpoint as a TorchScript module for `lgt run -p torchscript:`.

    /usr/bin/python3 scripts/export_lgt.py [CHECKPOINT] OUT.pt
    lgt run -p torchscript:OUT.pt            # the same forecasts as -p lgt

CHECKPOINT defaults to the shipped weights, predictor/models/lgt_default.pt. Needs PyTorch
1.13 (Debian's python3-torch, the version of the LibTorch lgt is built with).

LibTorch cannot script C++ modules, so this file re-implements the network of
predictor/torch/lgt_model.cpp op for op (the same tensor operations in the same order, so
LibTorch's kernels give the same float32 results), reads the checkpoint container
(predictor/README.md, "Checkpoints"), loads every parameter by name and saves the
scripted module. Its forward() follows the TorchScript plugin contract (docs/plugins.md):
the network, the lane decoder and select_modes (by the checkpoint's mode_select: the
greedy medoids, their swaps and each mode moved to the weighted mean of what it owns, or
paths first and the greedy merge of candidates ending near a more probable one),
returning the six selected trajectories and as scores the logarithms (float64) of the
probabilities -p lgt reports for them, which lgt computes as the float32 softmax of
select_modes' log-probabilities. lgt's softmax of these scores gives those probabilities to float64 rounding, renormalised (float32's sum
is not exactly 1), and the same order. A selection left unfilled (fewer than six valid
candidates, which lgt's collate() never builds: every scene has a path of six) repeats
the first one with score -1e9, probability 0.

Only the "lane" decoder is implemented (the shipped one); a checkpoint with another
decoder, an unknown model option or a horizon other than 60 steps is refused with one
error line and exit code 2, as is a file that is not an lgt checkpoint or whose weights do
not fit its options (a parameter missing, left over or of another shape).
"""
import io
import json
import math
import os
import struct
import sys
from typing import Dict, List, Optional, Tuple

try:
    import torch
    from torch import Tensor, nn
except ImportError:
    sys.exit(f"{os.path.basename(sys.argv[0])}: error: needs PyTorch 1.13 (Debian: "
             "python3-torch, for /usr/bin/python3)")

# ---- the checkpoint container ----------------------------------------------------------

MAGIC = b"LGTCKPT\0"
VERSION = 1

# LgtModelOptions (predictor/include/lgt/predictor/lgt_options.h): every field and its
# type, and the defaults model_options_from_json gives the two that older checkpoints lack.
_INT_OPTIONS = [
    "d_model", "heads", "ffn_mult", "history_steps", "hte_patch_steps", "hte_layers",
    "ain_layers", "lane_points", "ne_patch_steps", "ne_layers", "lgt_layers", "a2l_layers",
    "l2l_layers", "l2a_layers", "a2a_layers", "a2a_neighbors", "a2l_neighbors",
    "l2a_neighbors", "ct_hidden", "modes", "horizon_steps", "decoder_knots", "max_paths",
    "path_points", "path_profiles", "rule_profiles", "mode_swaps",
]
_FLOAT_OPTIONS = [
    "max_accel_mps2", "max_decel_mps2", "max_lat_accel_mps2", "max_curvature_per_m",
    "path_spacing_m", "max_lateral_offset_m", "mode_nms_m", "mode_path_min_p", "pos_scale_m",
    "vel_scale_mps", "mode_miss_cost_m", "mode_min_gap_m", "mode_temperature",
    "mode_refine_m",
]
MODEL_OPTIONS = {**{k: int for k in _INT_OPTIONS}, **{k: float for k in _FLOAT_OPTIONS},
                 "decoder": str, "path_sampling": str, "mode_select": str,
                 "use_rpe_bias": bool, "use_spd": bool, "use_local_attention": bool,
                 "turn_signals": bool, "traffic_ahead": bool, "junction_priority": bool,
                 "rule_leader_trend": bool}
# Options added after the first lane-decoder checkpoints: what those checkpoints did.
# The mode selection is an inference choice: a checkpoint without it gets lgt's default.
MODEL_OPTION_DEFAULTS = {"mode_path_min_p": 0.02, "path_sampling": "uniform",
                         "turn_signals": False, "traffic_ahead": False,
                         "junction_priority": False, "rule_profiles": 0,
                         "rule_leader_trend": True,
                         "mode_select": "medoids", "mode_miss_cost_m": 8.0,
                         "mode_min_gap_m": 1.0, "mode_swaps": 6, "mode_temperature": 1.0,
                         "mode_refine_m": 2.0}

# What lgt's TorchScript path builds the scenes with (FeatureOptions' defaults, features.h;
# TorchScriptModuleForecaster in predictor/torch/lgt_runtime.cpp). -p lgt builds them with
# the checkpoint's; where the two differ the module sees other inputs than -p lgt.
PLUGIN_FEATURES = {
    "history_steps": 50, "step_s": 0.1, "max_agents": 16, "agent_radius_m": 50.0,
    "max_lanes": 32, "lane_radius_m": 50.0, "lane_lookahead_s": 2.0,
    "lane_lookahead_max_m": 40.0, "lane_points": 10, "max_paths": 10, "path_points": 150,
    "path_spacing_m": 2.0,
}
PLUGIN_HORIZON_STEPS = 60  # sim::kHorizonSteps: the plugin contract's 60 points


class CheckpointError(Exception):
    """A file that is not a usable lgt checkpoint (the message names what is wrong)."""


class OutputError(Exception):
    """The module could not be written (the message says why)."""


def fnv1a(data: bytes) -> int:
    h = 1469598103934665603
    for byte in data:
        h = ((h ^ byte) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def read_checkpoint(path: str) -> Tuple[dict, bytes]:
    """(header JSON, model weights archive) of an lgt checkpoint, checked as lgt does."""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise CheckpointError(f"cannot open ({e.strerror})") from None
    if not data.startswith(MAGIC):
        raise CheckpointError("not an lgt checkpoint (bad magic)")
    pos = len(MAGIC)

    def take(n: int, what: str) -> bytes:
        nonlocal pos
        if len(data) - pos < n:
            raise CheckpointError(f"truncated ({what} at byte {pos}, file has {len(data)} bytes)")
        pos += n
        return data[pos - n:pos]

    (version,) = struct.unpack("<I", take(4, "version"))
    if version != VERSION:
        raise CheckpointError(f"format version {version}, this script reads version {VERSION}")
    blocks = []
    for what in ("header", "model weights", "optimizer state"):
        (n,) = struct.unpack("<Q", take(8, what))
        blocks.append(take(n, what))
    body = pos
    (checksum,) = struct.unpack("<Q", take(8, "checksum"))
    if pos != len(data):
        raise CheckpointError("trailing bytes after the checksum")
    if checksum != fnv1a(data[:body]):
        raise CheckpointError("checksum mismatch (file corrupted)")
    try:
        header = json.loads(blocks[0])
    except ValueError as e:
        raise CheckpointError(f"bad header: {e}") from None
    if not isinstance(header, dict) or not isinstance(header.get("model_options"), dict):
        raise CheckpointError("bad header: no model_options")
    return header, blocks[1]


def model_options(header: dict) -> dict:
    """The checkpoint's model options, refused where this exporter does not implement them."""
    o = dict(MODEL_OPTION_DEFAULTS)
    o.update(header["model_options"])
    unknown = sorted(set(o) - set(MODEL_OPTIONS))
    if unknown:
        raise CheckpointError("model option(s) this exporter does not implement: "
                              + ", ".join(unknown))
    missing = sorted(set(MODEL_OPTIONS) - set(o))
    if missing:
        raise CheckpointError("model options lack " + ", ".join(missing)
                              + " (a checkpoint older than the lane decoder?)")
    for key, kind in MODEL_OPTIONS.items():
        value = o[key]
        ok = (isinstance(value, (int, float)) and not isinstance(value, bool)
              if kind is float else type(value) is kind)
        if not ok:
            want = {int: "an integer", float: "a number", str: "a string", bool: "a boolean"}
            raise CheckpointError(f"model option {key} = {json.dumps(value)}: expected "
                                  f"{want[kind]}")
    if o["decoder"] != "lane":
        raise CheckpointError(f"decoder '{o['decoder']}': only the lane decoder is exported")
    if o["path_sampling"] not in ("uniform", "near"):
        raise CheckpointError(f"path_sampling '{o['path_sampling']}' is not implemented")
    if o["horizon_steps"] != PLUGIN_HORIZON_STEPS:
        raise CheckpointError(f"horizon_steps {o['horizon_steps']}: the plugin contract "
                              f"wants {PLUGIN_HORIZON_STEPS} points")
    return o


def feature_mismatches(header: dict, o: dict) -> List[str]:
    """Where the scenes -p lgt builds for this checkpoint differ from the plugin's."""
    lgt = dict(header.get("feature_options", {}))
    for key in ("history_steps", "lane_points", "max_paths", "path_points", "path_spacing_m"):
        lgt[key] = o[key]  # LgtModelOptions::feature_options
    return [f"{k} {lgt.get(k)} (the plugin's {v})" for k, v in PLUGIN_FEATURES.items()
            if lgt.get(k) != v]


def load_weights(model: nn.Module, archive: bytes) -> None:
    """Copies every tensor of the LibTorch archive into `model`, matched by name and shape."""
    try:
        saved = torch.jit.load(io.BytesIO(archive), map_location="cpu")
    except Exception as e:  # noqa: BLE001 (torch raises several kinds)
        raise CheckpointError("cannot read the weights: "
                              + (str(e).splitlines() or ["?"])[0]) from None
    tensors = dict(saved.named_parameters())
    tensors.update(saved.named_buffers())
    own = dict(model.named_parameters())
    own.update(model.named_buffers())
    missing = sorted(set(own) - set(tensors))
    if missing:
        raise CheckpointError(f"parameter '{missing[0]}' missing ({len(missing)} in all)")
    unused = sorted(set(tensors) - set(own))
    if unused:
        raise CheckpointError(f"tensor '{unused[0]}' is not a parameter of the model its "
                              f"options describe ({len(unused)} in all)")
    with torch.no_grad():
        for name, dst in own.items():
            src = tensors[name]
            if src.shape != dst.shape:
                raise CheckpointError(f"parameter '{name}' has shape {list(src.shape)}, the "
                                      f"model options give {list(dst.shape)}")
            dst.copy_(src)


# ---- building blocks (lgt_model.cpp, "building blocks") ---------------------------------

NUM_LANE_MARKS = 6  # maps::kNumLaneMarks
PATH_SAMPLES = 15  # kPathSamples
PATH_KINDS = 4  # kPathKinds
PATH_FEATURES = 4  # kPathFeatures
PATH_ENCODER_INPUTS = PATH_SAMPLES * PATH_FEATURES + PATH_KINDS + 6 + 2
STEP_S = 0.1  # kStepS
LATERAL_UNIT_M = 8.0  # kLateralUnitM
LATERAL_UNIT_S = 1.5  # kLateralUnitS
FADE_UNITS = 2.0  # kFadeUnits
LATERAL_CONTROLS = 5  # kLateralControls


class Mlp(nn.Module):
    """Linear -> LayerNorm -> ReLU -> Linear."""

    def __init__(self, d_in: int, hidden: int, d_out: int):
        super().__init__()
        self.fc1 = nn.Linear(d_in, hidden)
        self.norm = nn.LayerNorm(hidden)
        self.fc2 = nn.Linear(hidden, d_out)

    def forward(self, x: Tensor) -> Tensor:
        return self.fc2(torch.relu(self.norm(self.fc1(x))))


class Attention(nn.Module):
    """out = [D_outer (.) softmax(QK^T / sqrt(d) (.) B + D_inter)] V, masked keys weight 0."""

    def __init__(self, d_model: int, heads: int):
        super().__init__()
        self.heads = heads
        self.d_head = d_model // heads
        self.q = nn.Linear(d_model, d_model)
        self.k = nn.Linear(d_model, d_model)
        self.v = nn.Linear(d_model, d_model)
        self.o = nn.Linear(d_model, d_model)

    def forward(self, q_in: Tensor, kv_in: Tensor, key_mask: Tensor, b: Optional[Tensor],
                d_inter: Optional[Tensor], d_outer: Optional[Tensor]) -> Tensor:
        n, nq, d = q_in.shape[0], q_in.shape[1], q_in.shape[2]
        nk = kv_in.shape[1]
        qh = self.q(q_in).view(n, nq, self.heads, self.d_head).transpose(1, 2)
        kh = self.k(kv_in).view(n, nk, self.heads, self.d_head).transpose(1, 2)
        vh = self.v(kv_in).view(n, nk, self.heads, self.d_head).transpose(1, 2)
        scores = torch.matmul(qh, kh.transpose(-2, -1)) / math.sqrt(float(self.d_head))
        if b is not None:
            scores = scores * b
        if d_inter is not None:
            scores = scores + d_inter
        if key_mask.dim() == 2:
            m = key_mask.view(n, 1, 1, nk)
        else:
            m = key_mask.view(n, 1, nq, nk)
        scores = scores.masked_fill(m.logical_not(), -1e9)
        w = torch.softmax(scores, -1) * m.to(scores.dtype)
        if d_outer is not None:
            w = w * d_outer
        return self.o(torch.matmul(w, vh).transpose(1, 2).reshape(n, nq, d))


class TransformerLayer(nn.Module):
    """Pre-LayerNorm layer: x += Attn(LN(x), LN(ctx)); x += FFN(LN(x))."""

    def __init__(self, d_model: int, heads: int, ffn_hidden: int):
        super().__init__()
        self.norm_q = nn.LayerNorm(d_model)
        self.norm_kv = nn.LayerNorm(d_model)
        self.attn = Attention(d_model, heads)
        self.norm_ff = nn.LayerNorm(d_model)
        self.ff1 = nn.Linear(d_model, ffn_hidden)
        self.ff2 = nn.Linear(ffn_hidden, d_model)

    def forward(self, x: Tensor, ctx: Optional[Tensor], key_mask: Tensor,
                b: Optional[Tensor] = None, d_inter: Optional[Tensor] = None,
                d_outer: Optional[Tensor] = None) -> Tensor:
        hq = self.norm_q(x)
        kv = self.norm_kv(ctx if ctx is not None else x)
        y = x + self.attn(hq, kv, key_mask, b, d_inter, d_outer)
        return y + self.ff2(torch.relu(self.ff1(self.norm_ff(y))))

    def fuse(self, q: Tensor, kv: Tensor, q_pos: Tensor, k_pos: Tensor, k_mask: Tensor,
             e: int, local: bool) -> Tensor:
        """Cross attention of q over its e nearest keys (all of them: global attention)."""
        bsz, nq, nk, d = q.shape[0], q.shape[1], kv.shape[1], q.shape[2]
        if not local or e >= nk:
            return self.forward(q, kv, k_mask)
        dist = torch.cdist(q_pos, k_pos)
        dist = dist.masked_fill(k_mask.unsqueeze(1).logical_not(), 1e9)
        idx = torch.topk(dist, e, -1, largest=False, sorted=False)[1]
        gidx = (idx + torch.arange(bsz).view(bsz, 1, 1) * nk).reshape(-1)
        sel = kv.reshape(bsz * nk, d).index_select(0, gidx).view(bsz * nq, e, d)
        msel = k_mask.reshape(-1).index_select(0, gidx).view(bsz * nq, e)
        return self.forward(q.reshape(bsz * nq, 1, d), sel, msel).view(bsz, nq, d)


class SequenceEncoder(nn.Module):
    """HTE / Nodes Encoder: patches -> MLP + position -> transformer -> MLP aggregator."""

    def __init__(self, steps: int, features: int, patch: int, d_model: int, heads: int,
                 ffn_hidden: int, layers: int):
        super().__init__()
        self.features = features
        self.patch = patch
        self.tokens = steps // patch
        self.d_model = d_model
        self.input = Mlp(patch * features, d_model, d_model)
        self.position = nn.Parameter(torch.zeros(self.tokens, d_model))
        self.layers = nn.ModuleList(
            [TransformerLayer(d_model, heads, ffn_hidden) for _ in range(layers)])
        self.aggregator = Mlp(self.tokens * d_model, d_model, d_model)

    def forward(self, x: Tensor, valid: Tensor) -> Tensor:
        n = x.shape[0]
        tok_valid = valid.view(n, self.tokens, self.patch).any(-1)
        h = self.input(x.reshape(n, self.tokens, self.patch * self.features)) + self.position
        for layer in self.layers:
            h = layer(h, None, tok_valid)
        h = h * tok_valid.unsqueeze(-1).to(h.dtype)
        return self.aggregator(h.reshape(n, self.tokens * self.d_model))

    def encode_valid(self, x: Tensor, step_valid: Tensor, mask: Tensor) -> Tensor:
        """x [B, N, steps, features] -> [B, N, D]: the encoder on real rows only, 0 elsewhere."""
        bsz, n = x.shape[0], x.shape[1]
        flat_x = x.reshape(bsz * n, x.shape[2], x.shape[3])
        flat_v = step_valid.reshape(bsz * n, step_valid.shape[2])
        idx = mask.reshape(-1).nonzero().squeeze(1)
        out = torch.zeros(bsz * n, self.d_model, dtype=x.dtype)
        if idx.numel() > 0:
            out = out.index_copy(
                0, idx, self.forward(flat_x.index_select(0, idx), flat_v.index_select(0, idx)))
        return out.view(bsz, n, self.d_model)


class RelationBias(nn.Module):
    """B, D_inter, D_outer of the LGT layers from the relation matrices (None = off)."""

    def __init__(self, heads: int, ct_hidden: int, use_rpe_bias: bool, use_spd: bool):
        super().__init__()
        self.use_rpe_bias = use_rpe_bias
        self.use_spd = use_spd
        self.heads = heads
        for on, names in ((use_rpe_bias, ("w_p", "w_s", "w_l", "w_r")),
                          (use_spd, ("w_pre1", "w_suc1", "w_pre2", "w_suc2"))):
            for name in names:
                if on:
                    self.register_parameter(name, nn.Parameter(torch.zeros(heads)))
                else:  # no parameter, but an attribute for TorchScript to compile against
                    setattr(self, name, torch.zeros(0))
        self.ct_mlp = Mlp(NUM_LANE_MARKS, ct_hidden, heads) if use_rpe_bias else nn.Identity()
        codes = torch.zeros(NUM_LANE_MARKS + 1, NUM_LANE_MARKS)
        codes[1:] = torch.eye(NUM_LANE_MARKS)
        self.codes = codes  # the one-hot M_c of "no neighbour" and of each lane mark

    def forward(self, rel: Tensor, lateral: Tensor
                ) -> Tuple[Optional[Tensor], Optional[Tensor], Optional[Tensor]]:
        b: Optional[Tensor] = None
        d_inter: Optional[Tensor] = None
        d_outer: Optional[Tensor] = None
        if self.use_rpe_bias:
            table = self.ct_mlp(self.codes)  # [kNumLaneMarks + 1, H]
            sz = lateral.shape
            wc = table.index_select(0, lateral.reshape(-1)) \
                .view(sz[0], sz[1], sz[2], self.heads).permute(0, 3, 1, 2)
            b = 1.0 + per_head(self.w_p, rel[:, 0]) + per_head(self.w_s, rel[:, 1]) + \
                wc * (per_head(self.w_l, rel[:, 2]) + per_head(self.w_r, rel[:, 3]))
        if self.use_spd:
            d_inter = per_head(self.w_pre1, rel[:, 4]) + per_head(self.w_suc1, rel[:, 5])
            d_outer = 1.0 + per_head(self.w_pre2, rel[:, 4]) + per_head(self.w_suc2, rel[:, 5])
        return b, d_inter, d_outer


def per_head(w: Tensor, m: Tensor) -> Tensor:
    return w.view(1, -1, 1, 1) * m.unsqueeze(1)  # [B, H, L, L]


# ---- the lane decoder (lgt_model.cpp, "decoders") ---------------------------------------

def knot_interpolation(knots: int, horizon: int) -> Tensor:
    """[knots, H]: linear interpolation of knot values placed every H / knots steps."""
    w = torch.zeros(knots, horizon)
    spacing = horizon / knots
    for t in range(horizon):
        u = min(t / spacing, float(knots - 1))
        j = math.floor(u)
        f = u - j
        w[j, t] = 1.0 - f
        if f > 0:
            w[j + 1, t] = f
    return w


def cubic_bspline(x: Tensor) -> Tensor:
    a = x.abs()
    inner = 2.0 / 3.0 - a * a + 0.5 * a * a * a
    outer = (2.0 - a).clamp_min(0.0).pow(3) / 6.0
    return torch.where(a < 1.0, inner, outer)


def lookup(table: Tensor, idx: Tensor, extend: bool = False) -> Tensor:
    """table [B, M, N, 2] at fractional indices idx [B, M, J, H] (linear, clamped to the
    table, or with `extend` its first and last piece extended) -> [B, M, J, H, 2]."""
    n = table.shape[2]
    i0 = idx.floor().clamp(0, n - 2)
    f = idx - i0
    if not extend:
        f = f.clamp(0.0, 1.0)
    f = f.unsqueeze(-1)
    src = table.unsqueeze(2).expand(table.shape[0], table.shape[1], idx.shape[2], n, 2)
    return gather_rows(src, i0) * (1.0 - f) + gather_rows(src, i0 + 1) * f


def path_limit_at(limit: Tensor, arc: Tensor, spacing: float) -> Tensor:
    """The speed limit of the path point under arc [B, M, R] (limit [B, M, N])."""
    k = (arc / spacing).floor().clamp(0, limit.shape[2] - 1).to(torch.long)
    return limit.gather(2, k.view(arc.shape[0], arc.shape[1], -1)).view(arc.shape)


def gather_rows(src: Tensor, i: Tensor) -> Tensor:
    """src [B, M, J, N, 2] at the (whole-numbered) indices i [B, M, J, H] of dimension 3."""
    index = i.to(torch.long).unsqueeze(-1)
    return src.gather(3, index.expand(i.shape[0], i.shape[1], i.shape[2], i.shape[3], 2))


# ---- the model ---------------------------------------------------------------------------

class LgtModule(nn.Module):
    """LgtModelImpl (lane decoder) + select_modes behind the TorchScript plugin contract."""

    def __init__(self, o: dict):
        super().__init__()
        d, heads, ffn = o["d_model"], o["heads"], o["ffn_mult"] * o["d_model"]

        def layers(n: int) -> nn.ModuleList:
            return nn.ModuleList([TransformerLayer(d, heads, ffn) for _ in range(n)])

        self.d_model = d
        self.history_steps = o["history_steps"]
        self.lane_points = o["lane_points"]
        self.path_points = o["path_points"]
        self.path_profiles = o["path_profiles"]
        self.rule_profiles = o["rule_profiles"]
        self.rule_leader_trend = bool(o["rule_leader_trend"])
        self.decoder_knots = o["decoder_knots"]
        self.horizon_steps = o["horizon_steps"]
        self.modes = o["modes"]
        self.pos_scale_m = float(o["pos_scale_m"])
        self.vel_scale_mps = float(o["vel_scale_mps"])
        self.max_accel_mps2 = float(o["max_accel_mps2"])
        self.max_decel_mps2 = float(o["max_decel_mps2"])
        self.max_lateral_offset_m = float(o["max_lateral_offset_m"])
        self.path_spacing_m = float(o["path_spacing_m"])
        self.mode_nms_m = float(o["mode_nms_m"])
        self.mode_path_min_p = float(o["mode_path_min_p"])
        self.medoids = o["mode_select"] == "medoids"
        self.mode_miss_cost_m = float(o["mode_miss_cost_m"])
        self.mode_min_gap_m = float(o["mode_min_gap_m"])
        self.mode_swaps = int(o["mode_swaps"])
        self.mode_temperature = float(o["mode_temperature"])
        self.mode_refine_m = float(o["mode_refine_m"])
        self.near_sampling = o["path_sampling"] == "near"
        self.turn_signals = o["turn_signals"]
        self.traffic_ahead = o["traffic_ahead"]
        self.junction_priority = o["junction_priority"]
        self.use_local_attention = bool(o["use_local_attention"])
        self.a2l_neighbors = o["a2l_neighbors"]
        self.l2a_neighbors = o["l2a_neighbors"]
        self.a2a_neighbors = o["a2a_neighbors"]
        self.knot_weights = knot_interpolation(o["decoder_knots"], o["horizon_steps"])
        # The constants above, as attributes for TorchScript (it reads no global numbers).
        self.step_s = STEP_S
        self.rule_dawdle_gain = 0.75  # kRuleDawdleGain
        # trail_points, kTrailJumpM, kTrailSmoothing, kTrailMinLengthM (lgt_model_impl.h)
        self.trail_points = int(math.ceil(30.0 / self.path_spacing_m)) + 1
        self.trail_jump_m = 1.0
        self.trail_smoothing = 4
        self.trail_min_length_m = 8.0
        self.lateral_unit_m = LATERAL_UNIT_M
        self.lateral_unit_s = LATERAL_UNIT_S
        self.fade_units = FADE_UNITS
        self.lateral_controls = LATERAL_CONTROLS
        self.path_samples = PATH_SAMPLES
        self.path_kinds = PATH_KINDS

        self.hte = SequenceEncoder(o["history_steps"], 8, o["hte_patch_steps"], d, heads, ffn,
                                   o["hte_layers"])
        self.ain = layers(o["ain_layers"])
        self.ne = SequenceEncoder(o["lane_points"], 11, o["ne_patch_steps"], d, heads, ffn,
                                  o["ne_layers"])
        self.relation_bias = RelationBias(heads, o["ct_hidden"], bool(o["use_rpe_bias"]),
                                          bool(o["use_spd"]))
        self.lgt = layers(o["lgt_layers"])
        self.a2l = layers(o["a2l_layers"])
        self.l2l = layers(o["l2l_layers"])
        self.l2a = layers(o["l2a_layers"])
        self.a2a = layers(o["a2a_layers"])
        # The target's two turn signals follow the path's inputs when the model reads them.
        self.path_encoder = Mlp(PATH_ENCODER_INPUTS + (2 if self.turn_signals else 0) +
                                (8 if self.traffic_ahead else 0) +
                                (2 if self.junction_priority else 0), d, d)
        self.path_context = TransformerLayer(d, heads, ffn)
        n_out = o["decoder_knots"] + LATERAL_CONTROLS
        self.path_header = Mlp(2 * d, 2 * d, o["path_profiles"] * (n_out + 1))
        # rule_header: per path, the rule profiles' confidences relative to the path's own
        self.has_rules = self.rule_profiles > 0
        self.rule_header = nn.Linear(2 * d, max(1, self.rule_profiles)) if self.has_rules \
            else nn.Identity()

    def forward(self, batch: Dict[str, Tensor]) -> Tuple[Tensor, Tensor]:
        traj, conf, valid = self.network(batch)
        return self.select_modes(traj, conf, valid)

    def network(self, batch: Dict[str, Tensor]) -> Tuple[Tensor, Tensor, Tensor]:
        """LgtModelImpl::forward: candidates [B, M * J, H, 2], confidences, validity."""
        agents, agent_mask = batch["agents"], batch["agent_mask"]
        lanes, lane_mask = batch["lanes"], batch["lane_mask"]
        paths, path_info, path_mask = batch["paths"], batch["path_info"], batch["path_mask"]
        t_steps, d = self.history_steps, self.d_model
        if agents.dim() != 4 or agents.shape[2] != t_steps or agents.shape[3] != 8:
            raise RuntimeError("LGT: agents must be [B, A, " + str(t_steps) + ", 8]")
        if lanes.dim() != 4 or lanes.shape[2] != self.lane_points or lanes.shape[3] != 11:
            raise RuntimeError("LGT: lanes must be [B, L, " + str(self.lane_points) + ", 11]")
        if paths.dim() != 4 or paths.shape[2] != self.path_points or paths.shape[3] != 4:
            raise RuntimeError("LGT: paths must be [B, M, " + str(self.path_points) + ", 4]")
        bsz = agents.shape[0]
        ps, vs = 1.0 / self.pos_scale_m, 1.0 / self.vel_scale_mps
        a_scale = torch.tensor([ps, ps, 1.0, 1.0 / 3.0, 1.0 / 5.0, 1.0 / math.pi, vs, vs],
                               dtype=torch.float32)
        l_scale = torch.tensor([ps, ps, 1.0, 1.0, 0.5, 1.0, 1.0 / 30.0, 1.0, 1.0, 1.0, 1.0],
                               dtype=torch.float32)

        # AgentNet: HTE per agent, AIN across the agents of a scene.
        a_steps = agents[:, :, :, 2] > 0.5
        a = self.hte.encode_valid(agents * a_scale, a_steps, agent_mask)
        for layer in self.ain:
            a = layer(a, None, agent_mask)

        # MapNet: Nodes Encoder per lane segment, LGT layers with the shared B / D terms.
        l_steps = lanes[:, :, :, 7] > 0.5
        lane = self.ne.encode_valid(lanes * l_scale, l_steps, lane_mask)
        b, d_inter, d_outer = self.relation_bias(batch["relations"], batch["lateral"])
        for layer in self.lgt:
            lane = layer(lane, None, lane_mask, b, d_inter, d_outer)

        # FusionNet: A2L, L2L (LGT), L2A, A2A.
        a_pos = agents[:, :, t_steps - 1, 0:2]
        lv = l_steps.to(torch.float32).unsqueeze(-1)
        l_pos = (lanes[:, :, :, 0:2] * lv).sum(2) / lv.sum(2).clamp_min(1.0)
        local = self.use_local_attention
        for layer in self.a2l:
            lane = layer.fuse(lane, a, l_pos, a_pos, agent_mask, self.a2l_neighbors, local)
        for layer in self.l2l:
            lane = layer(lane, None, lane_mask, b, d_inter, d_outer)
        for layer in self.l2a:
            a = layer.fuse(a, lane, a_pos, l_pos, lane_mask, self.l2a_neighbors, local)
        for layer in self.a2a:
            a = layer.fuse(a, a, a_pos, a_pos, agent_mask, self.a2a_neighbors, local)

        # Lane decoder: each path, encoded, attending to the fused agents and lanes, with
        # the target's feature -> per profile the knots and a confidence.
        target = a[:, 0]
        m, j = paths.shape[1], self.path_profiles
        n = self.decoder_knots + self.lateral_controls
        p = self.path_encoder(self.path_encoder_input(paths, path_info))
        ctx = torch.cat([a, lane], 1)
        ctx_mask = torch.cat([agent_mask, lane_mask], 1)
        p = self.path_context(p, ctx, ctx_mask)
        y = self.path_header(torch.cat([p, target.unsqueeze(1).expand(bsz, m, d)], -1)) \
            .view(bsz, m, j, n + 1)
        speed = agents[:, 0, t_steps - 1, 6:8].norm(2, -1)
        # path_info 20 = PathInfo::kLengthM, the same on every path of a target
        trail = self.front_trail(agents, path_info[:, 0, 20])
        traj = self.decode_lane(y[:, :, :, 0:n], paths, path_info, speed, trail, None)
        conf = y[:, :, :, n]
        if self.has_rules:
            # the rule's candidates follow each path's own (lgt_model.cpp, forward)
            r, h = self.rule_profiles, self.horizon_steps
            rule = self.decode_lane(torch.zeros(bsz, m, r, n, dtype=y.dtype), paths, path_info,
                                    speed, trail, self.rule_speeds(agents, paths, path_info,
                                                                   path_mask))
            traj = torch.cat([traj.view(bsz, m, j, h, 2), rule.view(bsz, m, r, h, 2)], 2) \
                .view(bsz, m * (j + r), h, 2)
            own = torch.logsumexp(conf, -1, True)
            rule_conf = own + self.rule_header(
                torch.cat([p, target.unsqueeze(1).expand(bsz, m, d)], -1))
            conf = torch.cat([conf, rule_conf], -1)
        per_path = conf.shape[-1]
        valid = path_mask.unsqueeze(2).expand(bsz, m, per_path).reshape(bsz, m * per_path)
        conf = conf.reshape(bsz, m * per_path).masked_fill(valid.logical_not(), -1e9)
        return traj, conf, valid

    def sampled_path_points(self, paths: Tensor) -> Tensor:
        """The points of each path the path encoder sees, [B, M, 15, 4] (path_sampling)."""
        n, s = paths.shape[2], self.path_samples
        pick: List[int] = []
        for i in range(s):
            u = float(i) / float(s - 1)
            if self.near_sampling:
                pick.append(int(math.floor(float(n - 1) * u * u + 0.5)))  # llround, x >= 0
            else:
                pick.append(i * (n - 1) // (s - 1))
        sel = paths.index_select(2, torch.tensor(pick, dtype=torch.long))
        if not self.near_sampling:
            return sel
        limit: List[Tensor] = []
        stop: List[Tensor] = []
        for i in range(s):
            lo = 0 if i == 0 else (pick[i - 1] + pick[i]) // 2 + 1
            hi = n - 1 if i == s - 1 else max(lo, (pick[i] + pick[i + 1]) // 2)
            window = paths[:, :, min(lo, pick[i]):hi + 1]
            limit.append(window[:, :, :, 2].amin(-1))
            stop.append(window[:, :, :, 3].amax(-1))
        return torch.stack([sel[:, :, :, 0], sel[:, :, :, 1], torch.stack(limit, -1),
                            torch.stack(stop, -1)], -1)

    def path_encoder_input(self, paths: Tensor, path_info: Tensor) -> Tensor:
        sel = self.sampled_path_points(paths)
        scale = torch.tensor([1.0 / self.pos_scale_m, 1.0 / self.pos_scale_m, 1.0 / 30.0, 1.0],
                             dtype=torch.float32)
        pts = (sel * scale).flatten(2)
        kind = torch.nn.functional.one_hot(
            path_info[:, :, 0].round().clamp(0, self.path_kinds - 1).to(torch.long),
            self.path_kinds).to(torch.float32)
        rest = path_info[:, :, 1:7] * torch.tensor(
            [1.0 / 3.5, 1.0, 1.0 / 50.0, 1.0, 1.0 / 50.0, 1.0 / 15.0], dtype=torch.float32)
        near = torch.exp(-torch.stack([path_info[:, :, 3], path_info[:, :, 5]], -1)
                         .clamp_min(0) / 15.0)
        parts = [pts, kind, rest, near]
        if self.turn_signals:
            parts.append(path_info[:, :, 7:9])
        if self.traffic_ahead:
            # path_info 11-18: per stretch ahead the vehicles / 4 and the slowest speed / 15
            scale = torch.tensor([0.25, 1.0 / 15.0], dtype=torch.float32).repeat(4)
            parts.append(path_info[:, :, 11:19] * scale)
        if self.junction_priority:
            # path_info 21 = PathInfo::kYieldM: where the path first gives way, / 50 m and as
            # exp(-d / 15 m)
            dist = path_info[:, :, 21].clamp_min(0.0)
            parts.append(torch.stack([dist / 50.0, torch.exp(-dist / 15.0)], -1))
        return torch.cat(parts, -1)

    def step_speeds(self, accel_raw: Tensor, v0: Tensor) -> Tensor:
        """Mean speed over each step from v0 under the bounded acceleration knots."""
        h = self.horizon_steps
        ta = torch.tanh(accel_raw)
        accel = torch.matmul(
            torch.where(ta < 0, ta * self.max_decel_mps2, ta * self.max_accel_mps2),
            self.knot_weights)
        v_end = (v0 + torch.cumsum(accel * self.step_s, -1)).clamp_min(0.0)
        v_start = torch.cat([v0.expand_as(v_end)[:, :, :, 0:1], v_end[:, :, :, 0:h - 1]], -1)
        return 0.5 * (v_start + v_end)

    def front_trail(self, agents: Tensor, length: Tensor) -> Tensor:
        """The way the target's front came, [B, 16, 2] (lgt_model.cpp, front_trail)."""
        bsz, t = agents.shape[0], agents.shape[2]
        q_n = self.trail_points
        own = agents[:, 0].flip([1])  # newest first
        h = own[:, :, 5]  # AgentFeature::kHeading
        unit = torch.stack([torch.cos(h), torch.sin(h)], -1)
        half = (0.5 * length.clamp(0.0, 30.0)).view(bsz, 1, 1)
        front = own[:, :, 0:2] + half * unit
        obs = own[:, :, 2] > 0.5  # AgentFeature::kObserved
        step = front[:, 0:t - 1] - front[:, 1:]
        u_new = unit[:, 0:t - 1]
        side = (step[:, :, 0] * u_new[:, :, 1] - step[:, :, 1] * u_new[:, :, 0]).abs()
        good = obs[:, 0:t - 1] & obs[:, 1:] & (side < self.trail_jump_m)
        kept = torch.cumprod(good.to(torch.float32), 1)
        last = kept.sum(1).to(torch.long)
        gi = last.view(bsz, 1, 1).expand(bsz, 1, 2)
        k = torch.arange(t + 1, dtype=torch.float32).view(1, t + 1, 1)
        beyond = (k - last.to(torch.float32).view(bsz, 1, 1)).clamp_min(0.0)
        front = torch.where(beyond > 0.0,
                            front.gather(1, gi) - 1000.0 * beyond * unit.gather(1, gi),
                            torch.cat([front, front[:, t - 1:]], 1))
        seg = (front[:, 1:] - front[:, 0:t]).norm(2, -1)
        sigma = torch.cat([torch.zeros(bsz, 1, dtype=torch.float32), torch.cumsum(seg, 1)], 1)
        q = (torch.arange(q_n, dtype=torch.float32) * self.path_spacing_m).view(1, q_n) \
            .expand(bsz, q_n).contiguous()
        hi = torch.searchsorted(sigma.contiguous(), q, out_int32=False, right=True).clamp(1, t)
        lo = hi - 1
        s_lo = sigma.gather(1, lo)
        s_hi = sigma.gather(1, hi)
        f = ((q - s_lo) / (s_hi - s_lo).clamp_min(1e-6)).clamp(0.0, 1.0).unsqueeze(-1)
        trail = front.gather(1, lo.unsqueeze(-1).expand(bsz, q_n, 2)) * (1.0 - f) \
            + front.gather(1, hi.unsqueeze(-1).expand(bsz, q_n, 2)) * f
        for _ in range(self.trail_smoothing):
            inner = 0.25 * trail[:, 0:q_n - 2] + 0.5 * trail[:, 1:q_n - 1] + 0.25 * trail[:, 2:]
            trail = torch.cat([trail[:, 0:1], inner, trail[:, q_n - 1:]], 1)
        # shorter vehicles keep the straight line back along the heading
        straight = torch.stack([half.view(bsz, 1) - q, torch.zeros_like(q)], -1)
        longer = (length >= self.trail_min_length_m).view(bsz, 1, 1)
        return torch.where(longer, trail, straight)

    def rule_speeds(self, agents: Tensor, paths: Tensor, path_info: Tensor,
                    path_mask: Tensor) -> Tensor:
        """SUMO's car-following rule along each path, [B, M, R, H] (lgt_model.cpp)."""
        bsz, m, n_pts = paths.shape[0], paths.shape[1], paths.shape[2]
        h, t_steps, r = self.horizon_steps, agents.shape[2], self.rule_profiles
        last = agents[:, 0, t_steps - 1]
        v0 = last[:, 6:8].norm(2, -1)
        cls = last[:, 4].round().clamp(0, 5).to(torch.long)
        # SUMO's default acceleration / deceleration / top speed by class
        f32 = torch.float32
        accel = torch.tensor([2.6, 1.2, 1.3, 6.0, 1.2, 2.6], dtype=f32).index_select(0, cls)
        decel = torch.tensor([4.5, 4.0, 4.0, 10.0, 3.0, 4.5], dtype=f32).index_select(0, cls)
        top = torch.tensor([1e3, 1e3, 1e3, 1e3, 5.56, 1e3], dtype=f32).index_select(0, cls)
        before = agents[:, 0, max(0, t_steps - 11)]
        steady = (before[:, 2] > 0.5) & ((before[:, 6:8].norm(2, -1) - v0).abs() < 0.3)
        # path_info 20 kLengthM, 3 kStopM, 4 kStop, 5 kLeaderM, 6 kLeaderSpeed
        half = 0.5 * path_info[:, :, 20].clamp(0.0, 30.0)
        limit = paths[:, :, :, 2]
        limit = torch.where(limit > 0.0, limit, torch.full_like(limit, 1e3))
        spacing = self.path_spacing_m

        half3 = half.unsqueeze(-1).expand(bsz, m, r)
        lim0 = path_limit_at(limit, half3, spacing)
        leader_m = path_info[:, :, 5].unsqueeze(-1).expand(bsz, m, r)
        leader_v = path_info[:, :, 6].unsqueeze(-1).expand(bsz, m, r)
        path_len = spacing * float(n_pts - 1)
        has_leader = (leader_m > 0.0) & (leader_m < path_len - 1.0)
        v0_3 = v0.view(bsz, 1, 1).expand(bsz, m, r)
        free_road = has_leader.logical_not() | (leader_m > 80.0) | (leader_v > v0_3 + 1.0)
        own_ok = steady.view(bsz, 1, 1).expand(bsz, m, r) & free_road & (lim0 < 999.0) \
            & (v0_3 > 0.6 * lim0)
        own = torch.where(own_ok, (v0_3 / lim0).clamp(0.7, 1.4), torch.ones_like(v0_3))
        variant = torch.arange(r, dtype=torch.float32).view(1, 1, r).expand(bsz, m, r)
        factor = torch.where(variant == 1.0, torch.ones_like(own), own)
        gain = torch.where(variant == 2.0, torch.zeros_like(own),
                           torch.full_like(own, self.rule_dawdle_gain))
        a3 = accel.view(bsz, 1, 1).expand(bsz, m, r)
        b3 = decel.view(bsz, 1, 1).expand(bsz, m, r)
        top3 = top.view(bsz, 1, 1).expand(bsz, m, r)
        light_m = path_info[:, :, 3].unsqueeze(-1).expand(bsz, m, r)
        light = path_info[:, :, 4].unsqueeze(-1).expand(bsz, m, r)
        red_light = (light > 0.99) | ((light > 0.4) & (v0_3 * v0_3 / (2.0 * b3) < light_m - half3))
        # variant 3 gives way: it stops before path_info 21 (yield_m) if it can
        yield_m = path_info[:, :, 21].unsqueeze(-1).expand(bsz, m, r)
        gives_way = (variant == 3.0) & (yield_m < path_len - 1.0) \
            & (v0_3 * v0_3 / (2.0 * b3) < yield_m - half3)
        red = red_light | gives_way
        # a leader between the target and a red light waits there too: the target stops
        # behind it, 5 + 2.5 m short of the light (lgt_model.cpp, kRuleQueueBackM)
        queued = (light > 0.99) & has_leader & (leader_m < light_m - (1.0 + 2.5))
        light_stop = torch.where(queued, light_m - (5.0 + 2.5), light_m)
        stop_m = torch.where(gives_way, torch.where(red_light, torch.minimum(light_stop, yield_m),
                                                     yield_m), light_stop)
        arc = (torch.arange(n_pts, dtype=torch.float32) * spacing).view(1, 1, 1, n_pts)
        lim4 = factor.unsqueeze(-1) * limit.unsqueeze(2)
        budget = lim4 * lim4 + 2.0 * b3.unsqueeze(-1) * arc
        budget = torch.cummin(budget.flip([-1]), -1)[0].flip([-1])
        budget = torch.cat([budget, torch.full_like(budget[:, :, :, 0:1], 1e12)], -1)
        # the leader's trend: the agent within 1.6 m of the leader's path point and its
        # speed change over the last second (10 steps), kept until it stops or reaches the
        # factor x the limit under it
        leader_a = torch.zeros(bsz, m, r, dtype=torch.float32)
        leader_top = torch.full((bsz, m, r), 1e3, dtype=torch.float32)
        if self.rule_leader_trend:
            k = (path_info[:, :, 5] / spacing).round().clamp(0, n_pts - 1).to(torch.long)
            at = paths[:, :, :, 0:2].gather(2, k.view(bsz, m, 1, 1).expand(bsz, m, 1, 2)) \
                .squeeze(2)
            now = agents[:, :, t_steps - 1]
            then = agents[:, :, max(0, t_steps - 11)]
            seen = (now[:, :, 2] > 0.5) & (then[:, :, 2] > 0.5) \
                & (torch.arange(now.shape[1]) > 0)
            d2 = (at.unsqueeze(2) - now[:, :, 0:2].unsqueeze(1)).pow(2).sum(-1)
            d2 = torch.where(seen.unsqueeze(1).expand_as(d2), d2, torch.full_like(d2, 1e9))
            nearest = d2.min(-1)
            change = (now[:, :, 6:8].norm(2, -1) - then[:, :, 6:8].norm(2, -1)) \
                / (self.step_s * 10.0)
            trend = change.gather(1, nearest[1]).view(bsz, m)
            trend = torch.where(nearest[0] < 1.6 * 1.6, trend, torch.zeros_like(trend))
            leader_a = trend.unsqueeze(-1).expand(bsz, m, r).contiguous()
            leader_top = torch.maximum(leader_v, factor * path_limit_at(limit, leader_m, spacing)) \
                .contiguous()
        tb = 1.0 * b3
        s = torch.zeros(bsz, m, r, dtype=torch.float32)
        v = v0_3.clone()
        l_pos = leader_m.clone()
        l_v = leader_v.clone()
        l_a = leader_a * self.step_s
        l_top = leader_top.clamp_min(0.0)
        out: List[Tensor] = []
        for t in range(h):
            front = s + half3
            nxt = torch.minimum(v + gain * a3 * self.step_s,
                                torch.maximum(v, factor * path_limit_at(limit, front, spacing)))
            nxt = torch.minimum(nxt, top3)
            ahead = ((front / spacing).floor() + 1.0).clamp(0, n_pts).to(torch.long)
            left = budget.gather(-1, ahead.unsqueeze(-1)).squeeze(-1) - 2.0 * b3 * front
            nxt = torch.minimum(nxt, left.clamp_min(0.0).sqrt())
            stop_v = torch.sqrt(2.0 * b3 * (stop_m - front - 1.0).clamp_min(0.0))
            nxt = torch.where(red, torch.minimum(nxt, stop_v), nxt)
            # Krauss (tau 1 s) behind the leader: 2.5 m minimum gap + its half (5 m long)
            if self.rule_leader_trend:
                gap = (l_pos - s - half3 - 5.0).clamp_min(0.0)
                v_l = l_v
            else:
                gap = (leader_m + leader_v * (float(t) * self.step_s) - s - half3 - 5.0) \
                    .clamp_min(0.0)
                v_l = leader_v
            safe = -tb + torch.sqrt(tb * tb + v_l * v_l + 2.0 * b3 * gap)
            nxt = torch.where(has_leader, torch.minimum(nxt, safe), nxt)
            nxt = torch.maximum(nxt, (v - 9.0 * self.step_s).clamp_min(0.0))
            out.append(nxt)
            s = s + nxt * self.step_s
            v = nxt
            if self.rule_leader_trend:
                l_pos = l_pos + l_v * self.step_s
                l_v = torch.minimum((l_v + l_a).clamp_min(0.0), l_top)
        speeds = torch.stack(out, -1)
        return torch.where(path_mask.view(bsz, m, 1, 1), speeds, torch.zeros_like(speeds))

    def decode_lane(self, raw: Tensor, paths: Tensor, path_info: Tensor,
                    speed: Tensor, trail: Tensor, free_speeds: Optional[Tensor]) -> Tensor:
        """raw [B, M, J, knots + 5] -> [B, M * J, H, 2] (lgt_model.cpp, decode_lane);
        free_speeds [B, M, J, H], when given, replaces the knots' speeds (the rule)."""
        bsz, m, j, n = raw.shape[0], raw.shape[1], raw.shape[2], self.decoder_knots
        h = self.horizon_steps
        if free_speeds is None:
            free_v = self.step_speeds(raw[:, :, :, 0:n], speed.view(bsz, 1, 1, 1))
        else:
            free_v = free_speeds
        # path_info 19 = PathInfo::kEndM: progress stops where the lanes end at the network's
        # edge, and the speed that drives the progress clock is the one that stops there
        end_m = path_info[:, :, 19].clamp_min(0.0).view(bsz, m, 1, 1)
        s = torch.minimum(torch.cumsum(free_v * self.step_s, -1), end_m)
        v = (s - torch.cat([torch.zeros_like(s[:, :, :, 0:1]), s[:, :, :, 0:h - 1]], -1)) / self.step_s
        pos = paths[:, :, :, 0:2]
        ahead = torch.cat([pos[:, :, 1:], pos[:, :, -1:] * 2 - pos[:, :, -2:-1]], 2)
        behind = torch.cat([pos[:, :, 0:1] * 2 - pos[:, :, 1:2], pos[:, :, 0:-1]], 2)
        tangent_raw = ahead - behind
        tangent = tangent_raw / tangent_raw.norm(2, -1, True).clamp_min(1e-6)
        idx = s / self.path_spacing_m
        # path_info 20 = PathInfo::kLengthM: the centre on the chord between the front and
        # the back (the path at s + L/2 and s - L/2, behind the path's first point along the
        # front's trail), heading along it
        half = (path_info[:, :, 20].clamp(0.0, 30.0) * (0.5 / self.path_spacing_m)).view(bsz, m, 1, 1)
        front = lookup(pos, idx + half, True)
        behind_idx = idx - half
        first = paths[:, :, 0, 0:2].reshape(bsz, m, 1, 1, 2)
        # behind the path's first point the back follows the shape of the front's trail
        table = trail.view(bsz, 1, self.trail_points, 2).expand(bsz, m, self.trail_points, 2)
        h2 = half.expand_as(idx)
        trail_half = lookup(table, half, True)  # one point per path
        back = torch.where(behind_idx.unsqueeze(-1) < 0.0,
                           first + lookup(table, 2.0 * h2 - idx, True) - trail_half,
                           lookup(pos, behind_idx))
        centre = 0.5 * (front + back)
        direction = torch.where(half.unsqueeze(-1) > 0.0, front - back, lookup(tangent, idx))
        direction = direction / direction.norm(2, -1, True).clamp_min(1e-6)
        normal = torch.stack([-direction[:, :, :, :, 1], direction[:, :, :, :, 0]], -1)
        du = torch.clamp_max(v / self.lateral_unit_m, 1.0 / self.lateral_unit_s) * self.step_s
        u = torch.cumsum(du, -1)
        fade = torch.where(u < self.fade_units,
                           0.5 * (1.0 + torch.cos(math.pi * u / self.fade_units)),
                           torch.zeros_like(u))
        centres = torch.arange(self.lateral_controls, dtype=raw.dtype) + 2.0
        basis = cubic_bspline(u.unsqueeze(-1) - centres)
        t_lat = torch.tanh(raw[:, :, :, n:n + self.lateral_controls])
        # path_info 9 / 10 = PathInfo::kRoomLeft / kRoomRight
        room_left = path_info[:, :, 9].clamp(0.0, self.max_lateral_offset_m).view(bsz, m, 1, 1)
        room_right = path_info[:, :, 10].clamp(0.0, self.max_lateral_offset_m).view(bsz, m, 1, 1)
        control = torch.where(t_lat > 0, t_lat * room_left, t_lat * room_right)
        learned = (basis * control.unsqueeze(3)).sum(-1)
        half0 = half.expand(bsz, m, 1, 1)  # the own offset: a fixed vector from the chord at s = 0
        zero0 = torch.zeros_like(half0)
        start = 0.5 * (lookup(pos, half0, True)
                       + (first + lookup(table, 2.0 * half0 - zero0, True) - lookup(table, half0, True)))
        return (centre + learned.unsqueeze(-1) * normal - fade.unsqueeze(-1) * start).reshape(
            bsz, m * j, h, 2)

    def choose_medoids(self, pb: Tensor, vb: List[bool], eb: Tensor, order: List[int],
                       k: int) -> Tuple[List[int], List[int]]:
        """choose_medoids (lgt_model.cpp) on float64 tensors: pb [C] probabilities, eb [C, 2]
        endings. The greedy step's sums are tensor sums here and sequential there, which
        can differ in the last bit; both round them to 1e-9 before comparing, so the
        distances, costs and ties are the same."""
        cand: List[int] = []
        for i in order:
            if vb[i]:
                cand.append(i)
        n = len(cand)
        owner = [-1] * pb.shape[0]
        if n == 0:
            return [], owner
        idx = torch.tensor(cand, dtype=torch.long)
        e = eb.index_select(0, idx)
        p = pb.index_select(0, idx).view(n, 1)
        dx = e[:, 0].view(n, 1) - e[:, 0].view(1, n)
        dy = e[:, 1].view(n, 1) - e[:, 1].view(1, n)
        dist = (dx * dx + dy * dy).sqrt()
        cost = torch.where(dist > self.mode_nms_m, dist + self.mode_miss_cost_m, dist)
        nearest = torch.full([n, 1], math.inf, dtype=torch.float64)
        taken = torch.zeros([n], dtype=torch.bool)
        near_picked = torch.zeros([n], dtype=torch.bool)  # within mode_min_gap_m of a mode
        picked: List[int] = []
        for _ in range(min(k, n)):
            sums = (p * torch.minimum(nearest, cost)).sum(0)
            sums = torch.round(sums * 1e9) * 1e-9  # as lgt rounds its sequential sums
            out_of_play = taken
            if bool((taken.logical_not() & near_picked.logical_not()).any()):
                out_of_play = taken | near_picked
            sums = torch.where(out_of_play, torch.full_like(sums, math.inf), sums)
            best = int(torch.argmin(sums).item())
            taken[best] = True
            near_picked = near_picked | (dist[:, best] < self.mode_min_gap_m)
            picked.append(best)
            nearest = torch.minimum(nearest, cost[:, best].view(n, 1))
        picked = self.swap_medoids(p, dist, cost, picked, n)
        # Each valid candidate to its nearest mode (ties: the one chosen first).
        own = torch.argmin(dist.index_select(1, torch.tensor(picked, dtype=torch.long)), 1)
        own_l: List[int] = own.tolist()
        for i in range(n):
            owner[cand[i]] = cand[picked[own_l[i]]]
        return [cand[m] for m in picked], owner

    def swap_medoids(self, p: Tensor, dist: Tensor, cost: Tensor, picked: List[int],
                     n: int) -> List[int]:
        """swap_medoids (lgt_model.cpp): at most mode_swaps single swaps of a mode for a
        candidate that is no mode, each the one that lowers the expected cost most, while
        one lowers it by more than 1e-6; a candidate comes in only at least mode_min_gap_m
        from every other mode. Ties: the earlier mode, then the more probable candidate
        (argmin's first index)."""
        k = len(picked)
        if self.mode_swaps <= 0 or n <= k:
            return picked
        for _ in range(self.mode_swaps):
            cp = cost.index_select(1, torch.tensor(picked, dtype=torch.long))  # [n, K]
            now = float((torch.round((p.view(n) * cp.min(1)[0]).sum() * 1e9) * 1e-9).item())
            bar = now - 1e-6
            out = -1
            into = -1
            free = torch.ones([n], dtype=torch.bool)
            for q in picked:
                free[q] = False
            for slot in range(k):
                others: List[int] = []
                for i in range(k):
                    if i != slot:
                        others.append(picked[i])
                rest = torch.full([n], math.inf, dtype=torch.float64)
                if len(others) > 0:
                    rest = cost.index_select(1, torch.tensor(others, dtype=torch.long)).min(1)[0]
                ok = free
                if len(others) > 0:
                    ok = ok & (dist.index_select(1, torch.tensor(others, dtype=torch.long))
                               >= self.mode_min_gap_m).all(1)
                sums = (p * torch.minimum(rest.view(n, 1), cost)).sum(0)
                sums = torch.round(sums * 1e9) * 1e-9
                sums = torch.where(ok, sums, torch.full_like(sums, math.inf))
                m = int(torch.argmin(sums).item())
                if float(sums[m].item()) < bar:
                    bar = float(sums[m].item())
                    out = slot
                    into = m
            if out < 0:
                break
            picked[out] = into
        return picked

    def choose_paths_first(self, pb: List[float], vb: List[bool], eb: List[List[float]],
                           order: List[int], k: int) -> Tuple[List[int], List[int]]:
        """choose_paths_first (lgt_model.cpp): each likely path's best candidate first, then
        greedily, a candidate ending within mode_nms_m of a chosen one merged into it."""
        c = len(pb)
        per_path = max(1, self.path_profiles + self.rule_profiles)
        r2 = self.mode_nms_m * self.mode_nms_m
        if self.mode_path_min_p <= 1.0:
            # Paths first: the most probable candidate of every path carrying at least
            # mode_path_min_p goes ahead of the others (both groups in order).
            path_mass = [0.0] * ((c + per_path - 1) // per_path)
            for i in range(c):
                if vb[i]:
                    path_mass[i // per_path] += pb[i]
            seen = [False] * len(path_mass)
            first: List[int] = []
            rest: List[int] = []
            for i in order:
                path = i // per_path
                if not seen[path] and vb[i] and path_mass[path] >= self.mode_path_min_p:
                    seen[path] = True
                    first.append(i)
                else:
                    rest.append(i)
            order = first + rest
        # Greedy: a candidate ending near a chosen one is merged into it (its owner).
        owner = [-1] * c
        chosen: List[int] = []
        for i in order:
            if not vb[i]:
                continue
            for q in chosen:
                dx, dy = eb[i][0] - eb[q][0], eb[i][1] - eb[q][1]
                if dx * dx + dy * dy < r2:
                    owner[i] = q
                    break
            if owner[i] < 0 and len(chosen) < k:
                owner[i] = i
                chosen.append(i)
        # Fewer distinct endings than K: the most probable merged ones fill the rest.
        for i in order:
            if len(chosen) >= k:
                break
            if vb[i] and owner[i] >= 0 and owner[i] != i:
                owner[i] = i
                chosen.append(i)
        return chosen, owner

    def refine_mode(self, traj: Tensor, pb: Tensor, vb: List[bool], eb: Tensor,
                    owner: List[int], q: int) -> Tensor:
        """refine_mode (lgt_model.cpp) on float64: the mean of the trajectories [C, H, 2] of
        the candidates mode q owns, weighted by probability x exp(-d^2 / 2 w^2), d the
        distance of their endings from the mode's, w = min(mode_refine_m, the medoid's
        distance from the start), after three mean-shift steps; the medoid's own trajectory
        if the width or the weights vanish."""
        c = pb.shape[0]
        width = min(self.mode_refine_m, float(eb[q].norm().item()))
        if not width > 1e-6:
            return traj[q]
        own = torch.tensor([vb[i] and owner[i] == q for i in range(c)], dtype=torch.bool)
        at = eb[q]
        weight = torch.zeros([c], dtype=torch.float64)
        total = 0.0
        for _ in range(3):
            d2 = ((eb - at.view(1, 2)) ** 2).sum(1)
            weight = torch.where(own, pb * torch.exp(-d2 * (0.5 / (width * width))),
                                 torch.zeros_like(pb))
            total = float(weight.sum().item())
            if not total > 0.0:
                return traj[q]
            at = (weight.view(c, 1) * eb).sum(0) / total
        mean = (weight.view(c, 1, 1) * traj.to(torch.float64)).sum(0) / total
        return mean.to(torch.float32)

    def select_modes(self, traj: Tensor, conf: Tensor, valid: Tensor) -> Tuple[Tensor, Tensor]:
        """select_modes (lgt_model.cpp), then the probabilities lgt reports for its output:
        the K = 6 trajectories [B, K, H, 2] and the logarithms of those probabilities."""
        bsz, c, h = traj.shape[0], traj.shape[1], traj.shape[2]
        k = min(self.modes, c)
        prob_t = torch.softmax(conf, -1)
        # std::stable_sort by descending probability = a stable ascending sort of -p.
        orders: List[List[int]] = torch.sort(-prob_t, dim=-1, stable=True)[1].tolist()
        probs: List[List[float]] = prob_t.to(torch.float64).tolist()
        valids: List[List[bool]] = valid.tolist()
        ends = traj[:, :, h - 1].to(torch.float64)
        probs64 = prob_t.to(torch.float64)
        picks: List[List[int]] = []
        refined: List[Tensor] = []
        log_probs: List[List[float]] = []
        for b in range(bsz):
            pb, vb = probs[b], valids[b]
            if self.medoids:
                chosen, owner = self.choose_medoids(probs64[b], vb, ends[b], orders[b], k)
            else:
                eb: List[List[float]] = ends[b].tolist()
                chosen, owner = self.choose_paths_first(pb, vb, eb, orders[b], k)
            mass = [0.0] * c
            total = 0.0
            for i in range(c):
                if owner[i] >= 0 and vb[i]:
                    mass[owner[i]] += pb[i]
                    total += pb[i]
            if self.mode_temperature != 1.0:  # tempered: (mass / total)^(1/T), renormalised
                inv_t = 1.0 / self.mode_temperature
                for q in chosen:
                    mass[q] = max(1e-12, mass[q] / max(1e-12, total)) ** inv_t
                total = 0.0
                for q in chosen:
                    total += mass[q]
            lp = [math.log(max(1e-12, mass[q] / max(1e-12, total))) for q in chosen]
            unfilled = k - len(chosen)
            if self.medoids and self.mode_refine_m > 0.0:
                rows: List[Tensor] = []
                for q in chosen:
                    rows.append(self.refine_mode(traj[b], probs64[b], vb, ends[b], owner, q))
                for _ in range(unfilled):  # as the gather below: the first medoid's own
                    rows.append(traj[b, chosen[0] if len(chosen) > 0 else 0])
                refined.append(torch.stack(rows, 0))
            picks.append(chosen + [chosen[0] if len(chosen) > 0 else 0] * unfilled)
            log_probs.append(lp + [-1e9] * unfilled)
        if len(refined) > 0:
            selected = torch.stack(refined, 0)
        else:
            pick = torch.tensor(picks, dtype=torch.long).view(bsz, k)
            selected = traj.gather(1, pick.view(bsz, k, 1, 1).expand(bsz, k, h, 2))
        # What lgt's LGT predictor reports: softmax of the float32 log-probabilities.
        confidences = torch.tensor(log_probs, dtype=torch.float64).view(bsz, k).to(torch.float32)
        p = torch.softmax(confidences, -1).to(torch.float64)
        scores = torch.where(p > 0, p.log(), torch.full_like(p, -1e9))
        return selected, scores


# ---- the command -------------------------------------------------------------------------

def export(checkpoint: str, out: str) -> List[str]:
    """Writes the scripted module of `checkpoint` to `out` (atomically); returns the
    warnings about scenes the plugin path builds otherwise than -p lgt."""
    header, weights = read_checkpoint(checkpoint)
    o = model_options(header)
    model = LgtModule(o)
    load_weights(model, weights)
    model.eval()
    scripted = torch.jit.script(model)
    tmp = out + ".tmp"
    try:
        scripted.save(tmp)
        os.replace(tmp, out)
    except (OSError, RuntimeError) as e:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise OutputError(str(e).splitlines()[0] if str(e) else type(e).__name__) from None
    return feature_mismatches(header, o)


def main(argv: List[str]) -> int:
    prog = os.path.basename(argv[0])
    args = argv[1:]
    if len(args) not in (1, 2) or args[0] in ("-h", "--help"):
        print(f"usage: {prog} [CHECKPOINT] OUT.pt (default CHECKPOINT: the shipped "
              "predictor/models/lgt_default.pt)", file=sys.stderr)
        return 0 if args and args[0] in ("-h", "--help") else 2
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    checkpoint = args[0] if len(args) == 2 else os.path.join(root, "predictor", "models",
                                                             "lgt_default.pt")
    out = args[-1]
    torch.set_num_threads(1)
    try:
        warnings = export(checkpoint, out)
    except CheckpointError as e:
        print(f"{prog}: error: checkpoint {checkpoint}: {e}", file=sys.stderr)
        return 2
    except OutputError as e:
        print(f"{prog}: error: {out}: cannot write ({e})", file=sys.stderr)
        return 2
    for w in warnings:
        print(f"{prog}: warning: lgt's TorchScript path builds scenes with {w}: its "
              "forecasts will differ from -p lgt", file=sys.stderr)
    print(f"{out}: LGT of {checkpoint} as a TorchScript module (lgt run -p torchscript:{out})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
