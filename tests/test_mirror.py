"""The mirror rule on every kernel's output: the mirror-image state (the other side, u -> -u, every odd
input negated) gives each output with the parity the symbol table states for it (even: the same value,
odd: negated).  The compiled kernels are evaluated; nothing symbolic is assumed."""
from __future__ import annotations

import numpy as np
import pytest

import frontwheel
from derive.kernels import INTERNAL, SPECS
from derive.symbols import BY_NAME, POINTS

PARITY = {"even": 1.0, "odd": -1.0}


def output_parities(spec):
    """One sign per output value (row-major), or None where the table does not give the output one
    parity per value (a frame matrix: test_frames checks its entries; the closure's internals)."""
    if spec.parities:  # the equations of motion's: from their coordinates' (derive.kernels._motion_specs)
        return np.array([PARITY[p] for p in spec.parities])
    names = spec.returns
    if len(names) == 1 and names[0] in POINTS:
        return np.ones(3)  # own-frame coordinates of a point are even
    if len(names) != spec.n_out or any(n not in BY_NAME or BY_NAME[n].parity not in PARITY for n in names):
        return None
    return np.array([PARITY[BY_NAME[n].parity] for n in names])


def input_parities(spec):
    return {c: (0.0 if c == "u" else 1.0 if c not in BY_NAME else PARITY.get(BY_NAME[c].parity))
            for c in spec.components}


TESTED = [s for s in SPECS if output_parities(s) is not None]


def test_every_kernel_of_the_mechanics_states_its_outputs_parities():
    """From (23) on, every kernel's outputs have a parity each in the symbol table (none unknown)."""
    missing = [s.name for s in SPECS if min(s.equations) >= 23 and s not in TESTED and s.name not in INTERNAL]
    assert not missing, f"kernels whose outputs have no stated parity: {missing}"
    unknown = [(s.name, c) for s in TESTED for c, p in input_parities(s).items() if p is None]
    assert not unknown, f"inputs of unknown parity: {unknown}"


@pytest.mark.parametrize("spec", TESTED, ids=lambda s: s.name)
def test_mirror_image_state_gives_each_output_its_parity(spec):
    rng = np.random.default_rng(23)
    n = 2000
    par = input_parities(spec)
    if any(p is None for p in par.values()):
        pytest.fail(f"{spec.name}: an input of unknown parity")
    values = {c: rng.choice([-1.0, 1.0], n) if c == "u" else rng.uniform(*spec.domain(c), n) for c in spec.components}
    mirrored = {c: -v if c == "u" else par[c] * v for c, v in values.items()}
    f = getattr(frontwheel, spec.name)
    out = f(*spec.pack([values[c] for c in spec.components])).reshape(n, -1)
    back = f(*spec.pack([mirrored[c] for c in spec.components])).reshape(n, -1)
    sign = output_parities(spec)
    scale = np.maximum(np.abs(out).max(axis=0), 1e-300)
    np.testing.assert_allclose(back * sign / scale, out / scale, rtol=0, atol=1e-13,
                               err_msg=f"{spec.name}: outputs {spec.returns} break the mirror rule")


def test_the_mirror_test_fails_on_a_wrong_parity(monkeypatch):
    """Declare the ground steer angle (8) even: the rule must then fail."""
    spec = next(s for s in SPECS if s.name == "ground_steer_angle")
    from dataclasses import replace

    monkeypatch.setitem(BY_NAME, "alpha_R", replace(BY_NAME["alpha_R"], parity="even"))
    with pytest.raises(AssertionError):
        test_mirror_image_state_gives_each_output_its_parity(spec)
