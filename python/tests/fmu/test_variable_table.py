"""Every variable of the three packaged FMUs against FMI 2.0 section 2.2.7: the allowed combinations
of causality and variability, the `initial` each allows (and its default), and whether a start
value is required, allowed or forbidden. fmpy's `validate` does not check all of this."""

import xml.etree.ElementTree as ET
import zipfile

import pytest

FMUS = ["OdinAuv", "RegionTrackingController", "OdinGuidance"]

# (variability, causality) -> (allowed values of `initial`, its default). None: no `initial`
# attribute is allowed. Combinations not listed are forbidden. FMI 2.0.x, section 2.2.7,
# the table of causality x variability and the table of `initial` that follows it.
EXACT = ({"exact"}, "exact")
CALC_APPROX = ({"calculated", "approx"}, "calculated")
ANY = ({"exact", "approx", "calculated"}, "calculated")
NO_INITIAL = (None, None)
ALLOWED = {
    ("constant", "output"): EXACT,
    ("constant", "local"): EXACT,
    ("fixed", "parameter"): EXACT,
    ("tunable", "parameter"): EXACT,
    ("fixed", "calculatedParameter"): CALC_APPROX,
    ("tunable", "calculatedParameter"): CALC_APPROX,
    ("fixed", "local"): CALC_APPROX,
    ("tunable", "local"): CALC_APPROX,
    ("discrete", "input"): NO_INITIAL,
    ("continuous", "input"): NO_INITIAL,
    ("discrete", "output"): ANY,
    ("continuous", "output"): ANY,
    ("discrete", "local"): ANY,
    ("continuous", "local"): ANY,
    ("continuous", "independent"): NO_INITIAL,
}
TYPES = ("Real", "Integer", "Boolean", "String", "Enumeration")


def variables(dist, model):
    with zipfile.ZipFile(dist / f"{model}.fmu") as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    return root.find("ModelVariables").findall("ScalarVariable")


def violations(sv):
    """What is wrong with one ScalarVariable element, as a list of sentences."""
    name = sv.get("name")
    causality = sv.get("causality", "local")
    variability = sv.get("variability", "continuous")
    typed = [c for c in sv if c.tag in TYPES]
    if len(typed) != 1:
        return [f"{name}: {len(typed)} type elements"]
    has_start = "start" in typed[0].attrib
    rule = ALLOWED.get((variability, causality))
    if rule is None:
        return [f"{name}: causality {causality} with variability {variability} is not allowed"]
    allowed, default = rule
    initial = sv.get("initial")
    found = []
    if allowed is None:
        if initial is not None:
            found.append(f"{name}: {causality} allows no initial attribute, has initial={initial!r}")
        start_required = causality == "input"
        if start_required and not has_start:
            found.append(f"{name}: an input needs a start value")
        if causality == "independent" and has_start:
            found.append(f"{name}: an independent variable has no start value")
        return found
    effective = initial if initial is not None else default
    if effective not in allowed:
        found.append(f"{name}: initial={effective!r} is not allowed for {variability} {causality}")
    if effective in ("exact", "approx") and not has_start:
        found.append(f"{name}: initial={effective!r} requires a start value")
    if effective == "calculated" and has_start:
        found.append(f"{name}: initial='calculated' forbids a start value")
    return found


@pytest.mark.parametrize("model", FMUS)
def test_every_variable_is_a_legal_fmi2_combination(dist, model):
    svs = variables(dist, model)
    assert svs, "no variables"
    problems = [p for sv in svs for p in violations(sv)]
    assert problems == []


# The guidance FMU has no inputs: its outputs are functions of time alone.
# The plant's state derivatives der(eta[i]), der(nu[i]) are continuous locals (Model Exchange).
CAUSALITIES = {
    "OdinAuv": {"parameter", "input", "output", "local"},
    "RegionTrackingController": {"parameter", "input", "output"},
    "OdinGuidance": {"parameter", "output"},
}


@pytest.mark.parametrize("model", FMUS)
def test_each_causality_the_fmus_use_is_walked(dist, model):
    """The table above is exercised: plant and controller have parameters, inputs and
    outputs; the guidance parameters and outputs."""
    kinds = {(sv.get("variability"), sv.get("causality")) for sv in variables(dist, model)}
    assert {c for _, c in kinds} == CAUSALITIES[model]


def test_the_walk_catches_what_the_standard_forbids():
    """The checker itself: an input with initial="exact" (the defect fixed in the generator),
    an output with a start value, a parameter without one, and a continuous parameter."""

    def sv(attributes, real):
        return ET.fromstring(f'<ScalarVariable name="v" {attributes}><Real {real}/></ScalarVariable>')

    bad = [
        sv('causality="input" variability="continuous" initial="exact"', 'start="0"'),
        sv('causality="input" variability="continuous"', ""),
        sv('causality="output" variability="continuous"', 'start="1"'),
        sv('causality="parameter" variability="fixed" initial="exact"', ""),
        sv('causality="parameter" variability="continuous"', 'start="1"'),
    ]
    for element in bad:
        assert violations(element), ET.tostring(element)
    assert violations(sv('causality="input" variability="continuous"', 'start="0"')) == []
