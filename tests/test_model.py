"""The model of a corner (frontwheel.model.Corner): built once, validated once, immutable, picklable, passed to the
closure and the loads, which build nothing of it again; a state records the Corner it was solved for."""
import copy
import dataclasses
import json
import pickle
from pathlib import Path

import numpy as np
import pytest

from frontwheel import closure, geometry, loads, model, paper
from frontwheel.io import chrono
from frontwheel.model import Corner, Spring

SEDAN = geometry.example("sedan")
DATA = Path(geometry.__file__).parent / "data" / "chrono"


@pytest.fixture
def describes(monkeypatch):
    """The calls of the paper's description (frontwheel.paper.describe), wherever the runtime makes them."""
    calls = []
    real = paper.describe

    def counted(g):
        calls.append(g)
        return real(g)

    monkeypatch.setattr(model, "describe", counted)
    return calls


def test_the_derived_geometry_is_built_once_per_corner_not_per_call(describes):
    """loads.corner on one unchanged corner rebuilt its description about three times per Newton iteration (15
    times for one tyre load on the Sedan: closure.solve, spindle_loads and loads.solve each).  A Corner is built
    once; a call given a Corner describes it never, one given a DoubleWishbone once."""
    c = Corner(SEDAN)
    assert len(describes) == 1
    st = closure.solve(c, np.linspace(-0.05, 0.05, 5), 0.0, 1.0)
    ld = loads.solve(c, st, loads.spindle_loads(c, st, 3000.0, 1000.0))
    st1, ld1 = loads.corner(c, np.array([2000.0, 3300.0, 5000.0]), 500.0)
    assert len(describes) == 1 and ld.ok.all() and ld1.ok.all()
    other = closure.solve(geometry.example("sedan"), 0.01)  # (its corner's hardpoints are not SEDAN)
    for call in (lambda: closure.solve(SEDAN, 0.01, 0.0, 1.0), lambda: loads.spindle_loads(SEDAN, other, 3000.0),
                 lambda: loads.solve(SEDAN, other, loads.spindle_loads(c, st, 1.0)), lambda: loads.corner(SEDAN, 3300.0)):
        before = len(describes)
        call()
        assert len(describes) == before + 1
    # a state solved for these very hardpoints carries their Corner, which the loads read (the README's use)
    st = closure.solve(SEDAN, np.linspace(-0.05, 0.05, 5), 0.0, 1.0)
    before = len(describes)
    ld = loads.solve(SEDAN, st, loads.spindle_loads(SEDAN, st, 3000.0, 1000.0))
    assert len(describes) == before and ld.corner is st.corner
    # and the results are the same, bit for bit, whichever was given
    np.testing.assert_array_equal(loads.corner(SEDAN, 3300.0)[1].F_S, loads.corner(c, 3300.0)[1].F_S)
    np.testing.assert_array_equal(closure.solve(SEDAN, 0.03, 0.01, -1.0).camber, closure.solve(c, 0.03, 0.01, -1.0).camber)


def test_a_state_records_the_corner_it_was_solved_for():
    c = Corner(SEDAN)
    st = closure.solve(c, np.array([0.0, 0.02]), 0.0, 1.0)
    ld = loads.solve(c, st, loads.spindle_loads(c, st, 3000.0))
    assert st.corner is c and ld.corner is c and st.geometry is SEDAN
    assert closure.solve(SEDAN, 0.0).corner.hardpoints is SEDAN
    # a Corner of another linkage is refused, one built again of the same file taken
    with pytest.raises(ValueError, match=r"state: solved for another geometry \('HMMWV"):
        loads.solve(Corner(geometry.example("sedan")), closure.solve(Corner(geometry.example("hmmwv")), 0.0), {})
    again = Corner(geometry.example("sedan"))
    assert again is not c and again.fingerprint == c.fingerprint
    np.testing.assert_array_equal(loads.solve(again, st, loads.spindle_loads(again, st, 3000.0)).F_S, ld.F_S)


def test_a_corner_is_immutable():
    c = Corner(SEDAN)
    with pytest.raises(dataclasses.FrozenInstanceError):
        c.spring = Spring(1e5, 0.4)
    with pytest.raises(dataclasses.FrozenInstanceError):
        c.paper.l_L = 1.0
    for array in (c.paper.origin, c.paper.c, c.paper.p_L, c.paper.points["k"], c.hardpoints.lower_ball,
                  c.design["wheel"][0][1.0][0], c.design["ball"][1][-1.0][1]):
        with pytest.raises(ValueError, match="read-only"):
            array[0] = 1.0
    with pytest.raises(TypeError, match="read-only"):
        c.paper.points["k"] = np.zeros(3)
    with pytest.raises(TypeError, match="read-only"):
        c.paper.points.update(k=np.zeros(3))


def test_a_corner_pickles_and_is_not_built_again(describes):
    """dask ships a Corner to its workers: unpickled (and copied), it is the same corner, its description and design
    poses carried, not computed again, and its states are accepted by the loads."""
    c = Corner(SEDAN)
    before = len(describes)
    for other in (pickle.loads(pickle.dumps(c)), copy.copy(c), copy.deepcopy(c)):
        assert other.fingerprint == c.fingerprint and other.paper.l_L == c.paper.l_L
        st = closure.solve(other, np.array([0.0, 0.03]), 0.01, 1.0)
        np.testing.assert_array_equal(st.camber, closure.solve(c, np.array([0.0, 0.03]), 0.01, 1.0).camber)
        loads.solve(c, st, loads.spindle_loads(c, st, 3000.0))
    assert len(describes) == before
    assert len(pickle.dumps(c)) < 8000  # cheap to send: the hardpoints, the description, the design poses


def test_a_corner_tokenizes_by_what_its_results_depend_on():
    """The dask graph's keys: the same for a corner built twice of one file, another for another linkage or spring."""
    tokenize = pytest.importorskip("dask.base").tokenize
    a, b = Corner(geometry.example("sedan")), Corner(geometry.example("sedan"))
    assert tokenize(a) == tokenize(b)
    assert tokenize(a) != tokenize(Corner(SEDAN.with_radius(0.33)))
    assert tokenize(a) != tokenize(Corner(SEDAN, spring=Spring(1e5, 0.45)))


def test_the_spring_is_the_hardpoints_unless_given():
    c = Corner(SEDAN)
    assert c.spring == Spring(SEDAN.spring_rate, SEDAN.spring_free_length) == Spring(5e5, 0.51)
    soft = Corner(SEDAN, spring=Spring(rate=2.5e5, free_length=0.55))
    st, st_soft = closure.solve(c, 0.0), closure.solve(soft, 0.0)
    assert st.spring_deflection == pytest.approx(0.51 - st.spring_length, abs=1e-15)
    assert st_soft.spring_deflection == pytest.approx(0.55 - st.spring_length, abs=1e-15)
    # loads.corner settles on the Corner's spring
    travel = loads.corner(c, 3300.0)[0].wheel_travel
    assert loads.corner(soft, 3300.0)[0].wheel_travel != travel
    assert loads.corner(soft, 3300.0)[0].wheel_travel == loads.corner(c, 3300.0, spring_rate=2.5e5,
                                                                       free_length=0.55)[0].wheel_travel
    none = Corner(dataclasses.replace(SEDAN, spring_rate=None, spring_free_length=None))
    assert none.spring == Spring() and "spring_deflection" not in closure.solve(none, 0.0).keys()
    with pytest.raises(geometry.GeometryError, match="spring_rate: must be positive"):
        Spring(rate=-1.0)
    with pytest.raises(geometry.GeometryError, match="spring_free_length: 5 m is outside"):
        Spring(free_length=5.0)
    with pytest.raises(TypeError, match="spring= a frontwheel.model.Spring"):
        Corner(SEDAN, spring=(1e5, 0.4))


def test_a_corner_is_validated_when_built_and_only_then(tmp_path):
    """The design pose must assemble: checked when the Corner is built (the hardpoints alone, as the file gives
    them, are checked field by field); frontwheel.geometry's readers build one to refuse the file."""
    d = json.loads((DATA / "Sedan_DoubleWishbone.json").read_text())
    d["Upper Control Arm"], d["Lower Control Arm"] = d["Lower Control Arm"], d["Upper Control Arm"]
    p = tmp_path / "swapped.json"
    p.write_text(json.dumps(d))
    g = chrono.from_chrono(p, 0.3)  # the hardpoints: each field fine
    with pytest.raises(geometry.GeometryError, match="the design pose does not assemble: .*are the arms swapped"):
        Corner(g)
    with pytest.raises(geometry.GeometryError, match="the design pose does not assemble"):
        closure.solve(g, 0.0)
    with pytest.raises(geometry.GeometryError, match=f"{p}: the design pose does not assemble"):
        geometry.from_chrono(p, 0.3)
    for wrong in ("sedan", None, Corner):
        with pytest.raises(TypeError, match="expected a frontwheel.model.Corner or a DoubleWishbone"):
            closure.solve(wrong, 0.0)
    with pytest.raises(TypeError, match="Corner: expected the hardpoints as a DoubleWishbone"):
        Corner("sedan")
    assert Corner.of(Corner(SEDAN)).name == "Sedan DoubleWishbone"
