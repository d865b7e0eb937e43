"""Every setting of the reproduction as *stated*, *open* or *ours*, with the place in the paper
(doi 10.3390/jmse11112119) that decides it: the single source of what a study may vary.

- stated: the paper gives the value (or the fact). A study never varies it, and a shipped
  preset never changes it. `r5` is stated (1) and departs by a documented rule
  (docs/controller.md), never by a fit.
- open: the paper's text leaves it undecided; a study may vary it within the readings the
  text allows (`readings`, or the range of the search factor `factor`).
- ours: a substitute for something the paper does not give (the observer, the filters'
  unstated constants, the reconstructed comparison methods); open within a stated range.

    from odin_fmu.identify import settings
    settings.SETTINGS["noise_channels"].status       # "open"
    settings.refuse_stated(["k1"])                   # SystemExit naming Section 4.2 (1)
    settings.preset_violations(plant, ctrl)          # [] when every stated setting is kept
    print(settings.markdown())                       # the table of docs/identification.md
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

RAD2_TO_DEG2 = (180.0 / math.pi) ** 2

# noise_channels: bit i-1 for eta[i] (x, y, z, phi, theta, psi), bit i+5 for nu[i] (u, v, w,
# p, q, r) (docs/model.md, measurement noise)
_XYZ = 0b000000000111
_ANGLES = 0b000000111000
_UVW = 0b000111000000
_RATES = 0b111000000000
NOISE_READINGS = {
    "pose+velocity": _XYZ | _ANGLES | _UVW | _RATES,  # 4095
    "xyz+velocity": _XYZ | _UVW | _RATES,  # 4039
    "pose+uvw": _XYZ | _ANGLES | _UVW,  # 511
    "xyz+uvw": _XYZ | _UVW,  # 455
}
"""The four readings of Section 4.1 (4), which puts noise on "the position signal" and on "the
velocity signal": position = the whole pose (x, y, z and the three angles) or x, y, z only;
velocity = all six components or u, v, w only. Each reading carries noise on both signals."""


@dataclass(frozen=True)
class Setting:
    """One setting. `parameters`: the FMU parameters it concerns; `stated`: parameter -> the
    paper's value (checked in presets and FMU defaults); `readings`: parameter -> the values
    the text allows (an open setting with discrete readings); `factor`: the search factor of
    `odin_fmu.identify.space` that varies it."""

    name: str
    status: str
    where: str
    paper: str
    ours: str
    parameters: tuple = ()
    stated: dict = field(default_factory=dict)
    readings: dict = field(default_factory=dict)
    factor: str | None = None


S = Setting
SETTINGS_LIST = (
    # ---------------------------------------------------------------- stated
    S(
        "thrust allocation",
        "stated",
        "Section 4.1 (1)",
        "E (6 x 8), s = sin(pi/4), R = 0.381 m, R_z = 0.508 m",
        "the same (built in)",
    ),
    S(
        "dead zone and saturation",
        "stated",
        "Section 4.1 (2)",
        "dead zone 10 N / -15 N, saturation 150 N / -100 N",
        "the same",
        ("deadzone_pos", "deadzone_neg", "saturation_pos", "saturation_neg"),
        dict(deadzone_pos=10.0, deadzone_neg=15.0, saturation_pos=150.0, saturation_neg=100.0),
    ),
    S(
        "current on",
        "stated",
        "Section 4.1 (3)",
        "an ocean current acts",
        "on",
        ("current_enabled",),
        dict(current_enabled=True),
    ),
    S(
        "current speed noise",
        "stated",
        "Section 4.1 (3)",
        "first-order Gauss-Markov speed driven by white noise of mean 1, variance 2",
        "the same",
        ("current_w_mean", "current_w_variance"),
        dict(current_w_mean=1.0, current_w_variance=2.0),
    ),
    S(
        "current direction noise (number)",
        "stated",
        "Section 4.1 (3)",
        "direction = integral of white noise of mean 0, variance 50 (unit open, below)",
        "50 deg^2/s^2 or its rad^2/s^2 reading",
        ("current_phase_variance",),
        readings=dict(current_phase_variance=(50.0, 50.0 * RAD2_TO_DEG2)),
    ),
    S(
        "measurement noise on",
        "stated",
        "Section 4.1 (4)",
        "measurement noise acts",
        "on",
        ("noise_enabled",),
        dict(noise_enabled=True),
    ),
    S(
        "noise variances and filters",
        "stated",
        "Section 4.1 (4)",
        "position: variance 0.05, low-pass 2 rad/s; velocity: variance 0.01, low-pass 1 rad/s",
        "the same",
        ("noise_eta_variance", "noise_eta_cutoff", "noise_nu_variance", "noise_nu_cutoff"),
        dict(noise_eta_variance=0.05, noise_eta_cutoff=2.0, noise_nu_variance=0.01, noise_nu_cutoff=1.0),
    ),
    S(
        "noise on position and velocity",
        "stated",
        "Section 4.1 (4)",
        "both the position and the velocity signal carry noise (which components: open, below)",
        "one of the four readings",
        ("noise_channels",),
        readings=dict(noise_channels=tuple(NOISE_READINGS.values())),
    ),
    S(
        "thruster fault",
        "stated",
        "Section 4.1 (5)",
        "T2 loses k_f: ramp from 20 s to 0.29 with a 0.01 ripple at pi/5 rad/s, then 0.29",
        "the same (the ramp's end at 50 s read from the cases of k_f)",
        (
            "fault_enabled",
            "fault_thruster",
            "fault_t_start",
            "fault_k_final",
            "fault_ripple",
            "fault_ripple_omega",
        ),
        dict(
            fault_enabled=True,
            fault_thruster=2,
            fault_t_start=20.0,
            fault_k_final=0.29,
            fault_ripple=0.01,
            fault_ripple_omega=math.pi / 5,
        ),
    ),
    S(
        "reference trajectory",
        "stated",
        "Section 4.1 (6)",
        "eta_d = [3(1 - cos 0.15t), 3 sin 0.15t, -0.2t, 0, 0, 0]",
        "the same (the guidance FMU)",
    ),
    S(
        "initial state",
        "stated",
        "Section 4.1 (7)",
        "eta(0) = [1, 1, -1, pi/18, pi/18, pi/9], eta_dot(0) = [0.04, 0.04, 0.04, 0.02, 0.02, 0.02]",
        "the same (built in)",
    ),
    S(
        "performance function",
        "stated",
        "Section 4.2, Cases 1 and 2",
        "rho(T) 0.5 / 0.2, rho(0) = 1 + rho(T), T = 40, q1 = 1, q2 = 2",
        "the same",
        ("rho_final", "rho_init", "t_converge", "q1", "q2"),
        dict(rho_final=0.5, rho_init=1.5, t_converge=40.0, q1=1.0, q2=2.0),
    ),
    S(
        "allowed error, transformation",
        "stated",
        "Section 4.2 (1), (2)",
        "theta_t 0.2 / 0.1, epsilon 0.2 / 0.4",
        "the same",
        ("theta_t", "epsilon"),
        dict(theta_t=0.2, epsilon=0.2),
    ),
    S(
        "controller gains",
        "stated",
        "Section 4.2 (1), (2)",
        "k1 1.2 / 1.5, k2 3 / 5, k_v = k_tau = 1, P = 1/3, omega = 0.1",
        "the same",
        ("k1", "k2", "k_v", "k_tau", "P", "omega"),
        dict(k1=1.2, k2=3.0, k_v=1.0, k_tau=1.0, P=1.0 / 3.0, omega=0.1),
    ),
    S(
        "command filter gains",
        "stated",
        "Section 4.2 (1)",
        "r3 = 5, r4 = 10, r6 = 10",
        "the same",
        ("r3", "r4", "r6"),
        dict(r3=5.0, r4=10.0, r6=10.0),
    ),
    S(
        "second filter gain r5",
        "stated",
        "Section 4.2 (1)",
        "r5 = 1",
        "58.09: the documented departure (the smallest r5 that holds the funnel with "
        "margin, docs/controller.md), never fitted",
        ("r5",),
        dict(r5=58.09),
    ),
    # ---------------------------------------------------------------- open
    S(
        "noise components",
        "open",
        "Section 4.1 (4)",
        "'position' and 'velocity' name no components",
        "the four readings of `noise_channels` (4095, 4039, 511, 455) as one discrete factor",
        ("noise_channels",),
        readings=dict(noise_channels=tuple(NOISE_READINGS.values())),
        factor="noise_channels",
    ),
    S(
        "noise sample time",
        "open",
        "Section 4.1 (4)",
        "not stated",
        "searched in [1, 100] ms",
        ("noise_sample_time",),
        factor="noise_sample_time",
    ),
    S(
        "noise discretisation",
        "open",
        "Section 4.1 (4)",
        "white noise of the stated variance, in discrete time unstated",
        "each sample's variance (1) or a density held over a sample (2); 3 (the filtered noise's "
        "variance) contradicts the text, which gives the variance before the filter",
        ("noise_reading",),
        readings=dict(noise_reading=(1, 2)),
        factor="noise_reading",
    ),
    S(
        "noise filter discretisation",
        "open",
        "Section 4.1 (4)",
        "not stated",
        "exact for a held input (1) or explicit Euler (2)",
        ("noise_filter",),
        factor="noise_filter",
    ),
    S(
        "current sample time",
        "open",
        "Section 4.1 (3)",
        "not stated",
        "searched in [1, 100] ms",
        ("current_sample_time",),
        factor="current_sample_time",
    ),
    S(
        "current direction at t = 0",
        "open",
        "Section 4.1 (3)",
        "not stated",
        "any heading",
        ("current_psi0",),
        factor="current_psi0",
    ),
    S(
        "current rate mu",
        "open",
        "Section 4.1 (3)",
        "not stated",
        "searched in [0.5, 5] 1/s; V_c(0) = 1/mu",
        ("current_mu", "current_v0"),
        factor="current_mu",
    ),
    S(
        "unit of 'variance 50'",
        "open",
        "Section 4.1 (3)",
        "no unit",
        "deg^2/s^2 or rad^2/s^2",
        ("current_phase_variance",),
        factor="current_phase_unit",
    ),
    S(
        "ODIN's vehicle numbers",
        "open",
        "Section 4.1 (refs. 28, 31)",
        "ODIN is named, its numbers are not given",
        "S1 (docs/model.md); scales searched",
        ("X_u", "X_uu", "I_x", "K_pdot", "z_g"),
        factor="damping_quadratic",
    ),
    S(
        "W - B",
        "open",
        "Section 4.1 (refs. 28, 31)",
        "not stated",
        "0 in S1; searched in +-25 N",
        ("B",),
        factor="w_minus_b",
    ),
    # ---------------------------------------------------------------- ours
    S(
        "current speed clamp",
        "ours",
        "Section 4.1 (3)",
        "none given (a Gauss-Markov speed is unbounded)",
        "V_max searched in [0.5, 2] m/s",
        ("current_v_max",),
        factor="current_v_max",
    ),
    S(
        "disturbance observer",
        "ours",
        "Section 3 (ref. 48, not found)",
        "a finite-time observer",
        "super-twisting differentiator on the velocity dynamics, gain L searched in [0.5, 8]",
        ("observer_L",),
        factor="observer_l",
    ),
    S(
        "observer form",
        "ours",
        "Section 3 (ref. 48, not found)",
        "the observer's form is not given",
        "0 Levant's differentiator (S1); 1 first-order filter of the model residual (Chen et al. "
        "2000); 2 fixed-time differentiator (Cruz-Zavala et al. 2011); 3 sliding-mode observer with "
        "a filtered equivalent injection (Utkin et al. 1999); docs/controller.md",
        ("observer_form",),
        readings=dict(observer_form=(0, 1, 2, 3)),
        factor="observer_form",
    ),
    S(
        "filter constants",
        "ours",
        "Section 3.2",
        "delta, a1, b1, epsilon_r not given",
        "1, 1, 1, 0.01",
        ("delta", "a1", "b1", "epsilon_r"),
    ),
    S(
        "R28 and R31 constants",
        "ours",
        "Section 4.2 (refs. 28, 31, reconstructed)",
        "the comparison laws are cited, not given",
        "adapt_omega = k2/2, adapt_sigma = 0.01 (docs/controller.md); searched in [0.5, 9] and [0.001, 1]",
        ("adapt_omega", "adapt_sigma"),
        factor="adapt_omega",
    ),
    S(
        "numerics",
        "ours",
        "not stated",
        "no discretisation given",
        "RK4 1 ms plant, 1 ms controller inner step, 10 ms communication",
        ("solver_step", "inner_step"),
    ),
)
SETTINGS = {s.name: s for s in SETTINGS_LIST}

STATED_PARAMETERS: dict[str, tuple[object, str]] = {
    p: (v, s.where) for s in SETTINGS_LIST if s.status == "stated" for p, v in s.stated.items()
}
"""Parameter -> (the stated value, where), over every stated setting (Case 1's values)."""
READINGS: dict[str, tuple[tuple, str]] = {
    p: (vals, s.where) for s in SETTINGS_LIST for p, vals in s.readings.items()
}
"""Parameter -> (the values the text allows, where)."""


FACTOR_NAMES = {s.factor for s in SETTINGS_LIST if s.factor}


def stated_setting(name: str) -> Setting | None:
    """The stated setting that `name` (a parameter or a setting's name) belongs to, else None
    (None too for a search factor of an open setting, such as `noise_channels`, whose values
    the stated setting restricts to its readings)."""
    if name in FACTOR_NAMES:
        return None
    for s in SETTINGS_LIST:
        if s.status == "stated" and (name == s.name or name in s.parameters):
            return s
    return None


def refuse_stated(names) -> None:
    """SystemExit naming the first of `names` that is a stated setting, where the paper states
    it and what it states: a study varies only what is open or ours."""
    for n in names:
        s = stated_setting(n)
        if s is not None:
            raise SystemExit(
                f"identify: {n} is stated by the paper ({s.where}: {s.paper}); only "
                f"open settings and our substitutes may vary (odin_fmu.identify.settings)"
            )


def preset_violations(plant: dict, ctrl: dict) -> list[str]:
    """Every way a preset's values change a stated setting or leave the readings the text allows
    (empty: the preset keeps every stated setting)."""
    out = []
    for side, values in (("OdinAuv", plant), ("RegionTrackingController", ctrl)):
        for k, v in values.items():
            if k in READINGS:
                allowed, w = READINGS[k]
                if not any(math.isclose(float(v), float(a), rel_tol=1e-12) for a in allowed):
                    out.append(f"{side}.{k} = {v} is none of the readings {allowed} ({w})")
            elif k in STATED_PARAMETERS:
                stated, w = STATED_PARAMETERS[k]
                if not math.isclose(float(v), float(stated), rel_tol=1e-12):
                    out.append(f"{side}.{k} = {v} changes the stated {stated} ({w})")
    return out


def markdown() -> str:
    """The settings as a Markdown table (docs/identification.md carries it verbatim)."""
    L = ["| setting | status | decided by | the paper | ours | FMU parameters |", "|---|---|---|---|---|---|"]
    for s in SETTINGS_LIST:
        params = ", ".join(f"`{p}`" for p in s.parameters) or "(built in)"
        L.append(f"| {s.name} | {s.status} | {s.where} | {s.paper} | {s.ours} | {params} |")
    return "\n".join(L) + "\n"


BLOCKS = {"settings": markdown}
"""Generated blocks of docs/identification.md, between `<!-- NAME:begin -->` and
`<!-- NAME:end -->` lines."""


def render(text: str, blocks=None) -> str:
    """`text` with every generated block replaced by its current content."""
    import re

    for name, fn in (blocks or _blocks()).items():
        pat = re.compile(rf"(<!-- {name}:begin -->\n).*?(<!-- {name}:end -->)", re.S)
        if not pat.search(text):
            raise ValueError(f"no block {name!r} (<!-- {name}:begin --> ... <!-- {name}:end -->)")
        text = pat.sub(lambda m: m.group(1) + fn() + m.group(2), text)
    return text


def _blocks() -> dict:
    from . import space

    return {**BLOCKS, "factors": space.markdown_table}
