"""The paper's diagrams: `make` draws them from the installed kernels; docs/ holds what it draws."""
import os
import sys
from pathlib import Path

import pytest

DOCS = Path(__file__).resolve().parents[1] / "docs"
FIGURES = ["fig06_steer_angle.png", "fig07_camber.png", "fig08_steer_increment.png", "fig09_ground_steer.png",
           "fig10_ground_camber.png", "fig12_caster_kpi.png", "fig13_kingpin_rotation.png",
           "fig18_steer_gyro.png", "fig_member_loads.png"]


@pytest.fixture(scope="module")
def drawn(tmp_path_factory):
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        if os.environ.get("CI") == "true":
            pytest.fail("matplotlib (the figures extra, installed by `make test`) is missing")
        pytest.skip("matplotlib (the figures extra) draws the figures: pip install 'frontwheel[figures]'")
    sys.path.insert(0, str(DOCS))
    import figures

    out = tmp_path_factory.mktemp("figures")
    return {p.name: p for p in figures.draw(out)}


def test_every_figure_is_drawn(drawn):
    assert sorted(drawn) == sorted(FIGURES)
    for p in drawn.values():
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_checked_in_figures_are_what_make_draws(drawn):
    for name in FIGURES:
        assert (DOCS / name).read_bytes() == drawn[name].read_bytes(), f"docs/{name} is stale: run `make`"


def test_readme_links_every_figure():
    text = (DOCS.parent / "README.md").read_text(encoding="utf-8")
    for name in FIGURES:
        assert f"docs/{name}" in text, name
