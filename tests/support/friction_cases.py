"""The cases of tests/reference/friction.json as model files, for the
Python tests that run them (the friction reference, the sweep's
lamsa.loading_limit column)."""
import json
import math
import os

SOLVER = "solver: {rtol: 1.0e-10, atol: 1.0e-14}\n"


def load(root):
    """The reference's cases (a list of dicts: name, model, lamsa, direct)."""
    with open(os.path.join(root, "tests", "reference", "friction.json")) as f:
        return json.load(f)


def yaml_value(v):
    return ".inf" if v == math.inf else repr(v)


def model_text(case, replace=None):
    """The case's components and solver rtol 1e-10 as model YAML; replace
    maps "role.param" to a YAML value written instead of the case's."""
    replace = replace or {}
    lines = [f"name: {case['name']}"]
    for role, component in case["model"].items():
        fields = [f"plugin: {component['plugin']}"] + [
            f"{k}: {replace.get(role + '.' + k, yaml_value(v))}"
            for k, v in component.items() if k != "plugin"]
        lines.append(f"{role}: {{{', '.join(fields)}}}")
    return "\n".join(lines) + "\n" + SOLVER
