"""The settings the paper (doi 10.3390/jmse11112119) leaves open, as search factors with bounds.

Each `Factor` names one unstated quantity, its range or its readings, the reason for the
range, and how a value becomes FMU parameters (`to_params`). The S1 value (this repository's
default reading) is always inside the range. Vehicle factors set the plant and the controller's
nominal model alike (a matched model, as S1 is); the observer gain is the controller's alone.
The controller's gains are never factors: they are the paper's.

    from odin_fmu.identify import space
    f = space.FACTORS["noise_sample_time"]
    f.to_unit(0.01)                        # position in [0, 1] (log scale for "log" factors)
    space.to_params({"damping_quadratic": 1.2, "observer_L": 3.0})
    # -> {"plant": {"X_uu": -182.4, ...}, "ctrl": {"X_uu": -182.4, ..., "observer_L": 3.0}}
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from . import settings

# S1, the defaults of both FMUs (docs/model.md)
S1_LINEAR = {"X_u": -20.0, "Y_v": -20.0, "Z_w": -20.0, "K_p": -5.0, "M_q": -5.0, "N_r": -5.0}
S1_QUADRATIC = {"X_uu": -152.0, "Y_vv": -152.0, "Z_ww": -152.0, "K_pp": -20.0, "M_qq": -20.0, "N_rr": -20.0}
S1_MASS, S1_G = 125.0, 9.81
RAD2_TO_DEG2 = (180.0 / math.pi) ** 2

CHANNELS = settings.NOISE_READINGS
"""The readings of 'position' and 'velocity' (Section 4.1 (4)), each with noise on both signals:
name -> `noise_channels` mask (odin_fmu.identify.settings). Never a free mask."""


@dataclass(frozen=True)
class Factor:
    """One unstated quantity. kind: "float" (uniform on [low, high]), "log" (uniform in
    log on [low, high]) or "choice" (one of `choices`)."""

    name: str
    group: str
    kind: str
    default: object
    reason: str
    low: float = 0.0
    high: float = 1.0
    choices: tuple = field(default=())

    def from_unit(self, x: float):
        """The value at position `x` in [0, 1] (a choice: the bin that holds x)."""
        x = min(max(float(x), 0.0), 1.0)
        if self.kind == "choice":
            return self.choices[min(int(x * len(self.choices)), len(self.choices) - 1)]
        if self.kind == "log":
            v = math.exp(math.log(self.low) + x * (math.log(self.high) - math.log(self.low)))
            return min(max(v, self.low), self.high)  # exp(log(high)) may round above high
        return self.low + x * (self.high - self.low)

    def to_unit(self, v) -> float:
        """The position of value `v` in [0, 1] (a choice: its bin's centre)."""
        if self.kind == "choice":
            return (self.choices.index(v) + 0.5) / len(self.choices)
        if self.kind == "log":
            return (math.log(v) - math.log(self.low)) / (math.log(self.high) - math.log(self.low))
        return (v - self.low) / (self.high - self.low)

    def contains(self, v) -> bool:
        if self.kind == "choice":
            return v in self.choices
        return self.low <= v <= self.high

    def describe(self) -> str:
        """The range as text: `[low, high]`, `[low, high] (log)` or `{a, b, c}`."""
        if self.kind == "choice":
            return "{" + ", ".join(str(c) for c in self.choices) + "}"
        return f"[{self.low:g}, {self.high:g}]" + (" (log)" if self.kind == "log" else "")


_F = Factor
FACTOR_LIST = (
    # -- measurement noise (paper Section 4.1 (4)); the stated variances 0.05 / 0.01 and
    #    cut-offs 2 / 1 rad/s are kept, only their unstated readings vary
    _F(
        "noise_reading",
        "noise",
        "choice",
        1,
        "what 'variance 0.05' means in discrete time: 1 each white sample's variance, 2 a spectral "
        "density held over a sample (3, the filtered noise's variance, contradicts the text)",
        choices=(1, 2),
    ),
    _F(
        "noise_sample_time",
        "noise",
        "log",
        0.01,
        "unstated; from the plant's 1 ms solver step to ten communication steps",
        0.001,
        0.1,
    ),
    _F(
        "noise_channels",
        "noise",
        "choice",
        "pose+velocity",
        "noise on the position and on the velocity signal is stated; which components each "
        "names is not: the whole pose or x, y, z; all six velocities or u, v, w",
        choices=tuple(CHANNELS),
    ),
    _F(
        "noise_filter",
        "noise",
        "choice",
        1,
        "the low-pass filter's discretisation: 1 exact for a held input, 2 explicit Euler",
        choices=(1, 2),
    ),
    # -- ocean current (paper Section 4.1 (3))
    _F(
        "current_psi0",
        "current",
        "float",
        0.0,
        "the current's initial direction is not stated: any heading, rad",
        -math.pi,
        math.pi,
    ),
    _F(
        "current_mu",
        "current",
        "log",
        2.0,
        "the Gauss-Markov rate is not stated; 0.5 to 5 1/s keeps the unclamped mean speed "
        "1/mu between 0.2 and 2 m/s",
        0.5,
        5.0,
    ),
    _F(
        "current_sample_time",
        "current",
        "log",
        0.01,
        "unstated; from the solver step to ten communication steps",
        0.001,
        0.1,
    ),
    _F(
        "current_phase_unit",
        "current",
        "choice",
        "deg",
        "the direction noise's 'variance 50' read in deg^2/s^2 or rad^2/s^2",
        choices=("deg", "rad"),
    ),
    _F(
        "current_v_max",
        "current",
        "float",
        1.0,
        "the speed clamp is ours; 0.5 to 2 m/s spans the currents ODIN's tank and harbour tests would meet",
        0.5,
        2.0,
    ),
    # -- vehicle (S1 quantities a sphere does not pin down; docs/model.md)
    _F(
        "damping_linear",
        "vehicle",
        "log",
        1.0,
        "scale of all six linear damping terms; S1's are estimates, a factor 2 either way",
        0.5,
        2.0,
    ),
    _F(
        "damping_quadratic",
        "vehicle",
        "log",
        1.0,
        "scale of all six quadratic terms; C_D of a sphere with ducts and rings lies in 0.5..2",
        0.5,
        2.0,
    ),
    _F(
        "inertia",
        "vehicle",
        "float",
        5.0,
        "I_x = I_y = I_z, kg m^2: from below a solid sphere (4.7) to a thin shell (7.9) of "
        "125 kg and 0.3076 m",
        3.5,
        8.0,
    ),
    _F(
        "added_inertia",
        "vehicle",
        "float",
        0.0,
        "-K_pdot = -M_qdot = -N_rdot, kg m^2: an ideal sphere has none, appendages up to 40 % of I",
        0.0,
        2.0,
    ),
    _F(
        "z_g", "vehicle", "float", 0.05, "metacentric height, m: ODIN is bottom-heavy; 1 to 10 cm", 0.01, 0.10
    ),
    _F(
        "w_minus_b",
        "vehicle",
        "float",
        0.0,
        "W - B, N: neutral in S1; within 2 % of the weight (1226 N) either way",
        -25.0,
        25.0,
    ),
    # -- the disturbance observer (ours: the paper's ref. 48 was not found)
    _F(
        "observer_l",
        "observer",
        "log",
        2.0,
        "gain L of the substitute observer; 0.5 to 8 1/s around S1's 2",
        0.5,
        8.0,
    ),
    _F(
        "observer_form",
        "observer",
        "choice",
        0,
        "the substitute observer's form: 0 Levant's differentiator, 1 the first-order residual "
        "filter, 2 the fixed-time differentiator, 3 the sliding-mode observer (docs/controller.md)",
        choices=(0, 1, 2, 3),
    ),
    # -- the reconstructed R28's unstated constants (ours; docs/controller.md)
    _F(
        "adapt_omega",
        "comparison",
        "log",
        1.5,
        "R28's adaptation loop frequency, 1/s (gain omega^2); around k2/2 = 1.5, a factor 3 down and 6 up",
        0.5,
        9.0,
    ),
    _F(
        "adapt_sigma",
        "comparison",
        "log",
        0.01,
        "R28's sigma-modification, s; 0.001 to 1 around 0.01",
        0.001,
        1.0,
    ),
)
FACTORS = {f.name: f for f in FACTOR_LIST}


def s1() -> dict:
    """Every factor at its S1 value."""
    return {f.name: f.default for f in FACTOR_LIST}


def check(point: dict) -> None:
    """Raise ValueError for an unknown factor or a value outside its stated range."""
    for k, v in point.items():
        f = FACTORS.get(k)
        if f is None:
            raise ValueError(f"unknown factor {k!r}; factors: {', '.join(FACTORS)}")
        if not f.contains(v):
            raise ValueError(f"factor {k} = {v!r} lies outside its range {f.describe()}")


def _named(parameter: str):
    """A factor that is one FMU parameter, by the name `parameter`."""
    return lambda v: {parameter: v}


_PARAMETERS = {
    "noise_reading": _named("noise_reading"),
    "noise_sample_time": _named("noise_sample_time"),
    "noise_channels": lambda v: {"noise_channels": CHANNELS[v]},
    "noise_filter": _named("noise_filter"),
    "current_psi0": _named("current_psi0"),
    "current_mu": _named("current_mu"),
    "current_sample_time": _named("current_sample_time"),
    "current_phase_unit": lambda v: {"current_phase_variance": 50.0 if v == "deg" else 50.0 * RAD2_TO_DEG2},
    "current_v_max": _named("current_v_max"),
    "damping_linear": lambda v: {n: c * v for n, c in S1_LINEAR.items()},
    "damping_quadratic": lambda v: {n: c * v for n, c in S1_QUADRATIC.items()},
    "inertia": lambda v: {"I_x": v, "I_y": v, "I_z": v},
    "added_inertia": lambda v: {"K_pdot": -v, "M_qdot": -v, "N_rdot": -v},
    "z_g": _named("z_g"),
    "w_minus_b": lambda v: {"B": S1_MASS * S1_G - v},
    "observer_l": _named("observer_L"),
    "observer_form": _named("observer_form"),
    "adapt_omega": _named("adapt_omega"),
    "adapt_sigma": _named("adapt_sigma"),
}
"""Factor -> the FMU parameters of its value."""

_FMUS = {
    "noise": ("plant",),
    "current": ("plant",),
    "vehicle": ("plant", "ctrl"),
    "observer": ("ctrl",),
    "comparison": ("ctrl",),
}
"""A factor's group -> the FMUs its parameters are set on (both carry the vehicle's model)."""


def to_params(point: dict) -> dict:
    """FMU parameter overrides `{"plant": {...}, "ctrl": {...}}` for the factors in `point`
    (the others stay at the FMUs' defaults, i.e. S1)."""
    check(point)
    out: dict = {"plant": {}, "ctrl": {}}
    for k, v in point.items():
        for fmu in _FMUS[FACTORS[k].group]:
            out[fmu].update(_PARAMETERS[k](v))
    plant = out["plant"]
    bad = settings.preset_violations(plant, out["ctrl"])
    if bad:
        raise ValueError("; ".join(bad))
    if "current_mu" in plant:  # V_c(0) = 1/mu, the unclamped mean (docs/model.md), in the clamp
        plant["current_v0"] = min(1.0 / plant["current_mu"], plant.get("current_v_max", 1.0))
    elif "current_v_max" in plant:
        plant["current_v0"] = min(0.5, plant["current_v_max"])
    return out


def markdown_table(factors=FACTOR_LIST) -> str:
    """The factors as a Markdown table: name, group, S1 value, range, reason."""
    lines = ["| factor | group | S1 | range | why this range |", "|---|---|---|---|---|"]
    for f in factors:
        lines.append(f"| `{f.name}` | {f.group} | {f.default} | {f.describe()} | {f.reason} |")
    return "\n".join(lines) + "\n"
