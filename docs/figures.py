"""`make figures`: the counterparts of Irie & Ueda's Figs. 6-10, 12, 13 and 18 on the Chrono Sedan, and the
loads in its members against the lateral force (``frontwheel.loads``, (49)-(66)).

Every curve comes from ``frontwheel.closure.solve`` (the generated closure kernels) and the paper's
kernels (8), (9); nothing is computed here but the axes.  The paper's Figs. 6-8 and 12 vary the lower
ball joint's vertical displacement Δz_a (the paper's stroke parameter), so these do too
(``travel_of="ball"``); the Sedan steers with a rack, so the steering input is the rack travel where
the paper has the Pitman arm angle α_P.  Conventions: the paper's, left wheel (u = +1): steer α left
positive, camber σ top outward positive, caster γ top rearward, kingpin inclination λ top inward.
"""
from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import frontwheel as fw  # noqa: E402
from frontwheel import closure, geometry, loads  # noqa: E402

OUT = Path(__file__).resolve().parent
GEOMETRY = "sedan"
DZ = np.array([-0.06, -0.03, 0.0, 0.03, 0.06])  # Δz_a, m (+ = up)
RACK = np.linspace(-0.045, 0.045, 91)  # m
DEG = 180 / np.pi
META = {"Software": None}  # no version string in the PNG: the files are byte-identical between runs


def _style():
    plt.rcParams.update({"figure.figsize": (6.4, 4.6), "figure.dpi": 100, "font.size": 9, "axes.grid": True,
                         "grid.alpha": 0.3, "savefig.bbox": "tight", "path.simplify": False})


def _note(ax, text):
    ax.text(0.01, -0.16, text, transform=ax.transAxes, fontsize=7, va="top", color="0.3", wrap=True)


def _save(fig, out_dir, name):
    path = Path(out_dir) / name
    fig.savefig(path, metadata=META)
    plt.close(fig)
    return path


def draw(out_dir: Path = OUT) -> list[Path]:
    _style()
    g = geometry.example(GEOMETRY)
    where = (f"Chrono Sedan double wishbone (left wheel, rack steering), Δz_a = lower ball joint's "
             f"vertical displacement from the design pose; frontwheel.closure.solve")
    c = closure.solve(g, DZ[:, None], RACK[None, :], 1.0, travel_of="ball")
    if not c.ok.all():
        raise RuntimeError(f"some states of the figures did not assemble: {set(c.reason[~c.ok])}")
    paths = []

    fig, ax = plt.subplots()
    for k, dz in enumerate(DZ):
        ax.plot(RACK * 1e3, c.alpha[k] * DEG, label=f"Δz_a = {dz * 1e3:+.0f} mm")
    ax.set(xlabel="rack travel [mm] (+ = to the vehicle's left)", ylabel="steer angle α [deg] (+ = left)",
           title="Fig. 6 counterpart: steer angle against steering input")
    ax.legend()
    _note(ax, where)
    paths.append(_save(fig, out_dir, "fig06_steer_angle.png"))

    fig, ax = plt.subplots()
    for k, dz in enumerate(DZ):
        ax.plot(c.alpha[k] * DEG, c.camber[k] * DEG, label=f"Δz_a = {dz * 1e3:+.0f} mm")
    ax.set(xlabel="steer angle α [deg] (+ = left; left wheel: + is the inner wheel of a left turn)",
           ylabel="camber σ [deg] (+ = top outward)", title="Fig. 7 counterpart: camber through the stroke")
    ax.legend()
    _note(ax, where)
    paths.append(_save(fig, out_dir, "fig07_camber.png"))

    fig, ax = plt.subplots()
    base = list(DZ).index(0.0)
    for k, dz in enumerate(DZ):
        if k != base:
            ax.plot(c.alpha[base] * DEG, (c.alpha[k] - c.alpha[base]) * DEG, label=f"Δz_a = {dz * 1e3:+.0f} mm")
    ax.set(xlabel="steer angle α at Δz_a = 0 [deg]", ylabel="steer increment Δα [deg] (same rack travel)",
           title="Fig. 8 counterpart: increment of steering angle through the stroke")
    ax.legend()
    _note(ax, where)
    paths.append(_save(fig, out_dir, "fig08_steer_increment.png"))

    # (8) and (9) on the design stroke, at roll and pitch
    a0, s0 = c.alpha[base], c.camber[base]
    fig, ax = plt.subplots()
    for psi, phi in ((0.0, 0.0), (3.0, 0.0), (-3.0, 0.0), (0.0, 2.0)):
        aR = fw.ground_steer_angle(a0, s0, np.radians(psi), np.radians(phi), 1.0)
        ax.plot(a0 * DEG, (aR - a0) * DEG, label=f"ψ = {psi:+.0f}°, φ = {phi:+.0f}°")
    ax.set(xlabel="steer angle α [deg]", ylabel="ground steer angle α_R − α [deg]  (8)",
           title="Fig. 9 counterpart: ground steer angle against steer at roll and pitch")
    ax.legend()
    _note(ax, where + "; ψ roll (+ rolls the body to the right), φ pitch (+ nose down)")
    paths.append(_save(fig, out_dir, "fig09_ground_steer.png"))

    fig, ax = plt.subplots()
    psi = np.radians(np.linspace(-6, 6, 61))
    for rack in (-0.03, 0.0, 0.03):
        cs = closure.solve(g, 0.0, rack, 1.0, travel_of="ball")
        sR = fw.ground_camber(cs.alpha, cs.camber, psi, 0.0, 1.0)
        ax.plot(psi * DEG, sR * DEG, label=f"α = {cs.alpha * DEG:+.1f}° (rack {rack * 1e3:+.0f} mm)")
    ax.set(xlabel="roll angle ψ [deg]", ylabel="ground camber σ_R [deg]  (9)",
           title="Fig. 10 counterpart: ground camber against roll")
    ax.legend()
    _note(ax, where + "; pitch φ = 0")
    paths.append(_save(fig, out_dir, "fig10_ground_camber.png"))

    dz = np.linspace(-0.07, 0.07, 57)
    cz = closure.solve(g, dz, 0.0, 1.0, travel_of="ball")
    fig, ax = plt.subplots()
    ax.plot(dz * 1e3, cz.caster * DEG, label="caster γ (+ = top rearward)")
    ax.plot(dz * 1e3, cz.kpi * DEG, label="kingpin inclination λ (+ = top inward)")
    ax.set(xlabel="Δz_a [mm] (+ = up)", ylabel="[deg]", title="Fig. 12 counterpart: caster and kingpin inclination")
    ax.legend()
    _note(ax, where + "; straight ahead (rack 0)")
    paths.append(_save(fig, out_dir, "fig12_caster_kpi.png"))

    fig, ax = plt.subplots()
    for k, d in enumerate(DZ):
        ax.plot(c.alpha[k] * DEG, (c.alpha_K[k] - c.alpha[k]) * DEG, label=f"Δz_a = {d * 1e3:+.0f} mm")
    ax.set(xlabel="steer angle α [deg]", ylabel="kingpin rotation angle α_K − α [deg]  (10), (11)",
           title="Fig. 13 counterpart: rotation about the kingpin against steer")
    ax.legend()
    _note(ax, where + "; α_K as (10) defines it (the spindle's turn about the kingpin)")
    paths.append(_save(fig, out_dir, "fig13_kingpin_rotation.png"))
    paths.append(_fig18_steer_gyro(g, out_dir))
    paths.append(_member_loads(g, out_dir))
    return paths


# The Sedan's wheel (Project Chrono, data/vehicle/sedan): rim Sedan_Wheel.json "Inertia" [0.100, 0.100, 0.100]
# and tyre Sedan_TMeasyTire.json "Inertia [kg.m2]" [0.156, 0.679, 0.156] (y: the spin axis), unloaded radius
# 0.3266 m.  The spindle body's own inertia (Sedan_DoubleWishbone.json, 0.0005 kg m^2) is left out.
SEDAN_J_W, SEDAN_J_W_P, SEDAN_RADIUS = 0.100 + 0.679, 0.100 + 0.156, 0.3266


def _fig18_steer_gyro(g, out_dir):
    """Fig. 18 counterpart: the steering gyroscopic moment M_α (42) against the steering rate."""
    eps = geometry.describe(g).eps
    rate = np.linspace(-3.0, 3.0, 121)  # α̇_K, rad/s
    fig, ax = plt.subplots()
    for v in (10.0, 20.0, 30.0, 40.0):
        omega = v / SEDAN_RADIUS
        ax.plot(rate, fw.steer_gyro_moment(SEDAN_J_W, SEDAN_J_W_P, omega, rate, eps, 1.0),
                label=f"V = {v:.0f} m/s (ω = {omega:.0f} rad/s)")
    ax.set(xlabel="steering rate α̇_K [rad/s] (+ = to the left)", ylabel="M_α [N m] (+ = forward, along η)  (42)",
           title="Fig. 18 counterpart: gyroscopic moment from steering")
    ax.legend()
    _note(ax, f"Chrono Sedan, left wheel: ε = {eps * DEG:.1f}° (design pose, frontwheel.geometry.describe); "
              f"J_W = {SEDAN_J_W:.3f} kg m², J'_W = {SEDAN_J_W_P:.3f} kg m² (Sedan_Wheel.json + Sedan_TMeasyTire.json "
              f"inertias), ω = V / r, r = {SEDAN_RADIUS} m; frontwheel.steer_gyro_moment")
    return _save(fig, out_dir, "fig18_steer_gyro.png")


# The Sedan's corner load at rest: a quarter of the chassis's 1250 kg (Sedan_Chassis.json), and its wheel and tyre
# (Sedan_Wheel.json 13.2 kg, Sedan_TMeasyTire.json 11.5 kg) at the wheel centre.
SEDAN_FZ, SEDAN_WHEEL_WEIGHT = 1250.0 * loads.G / 4 + 24.7 * loads.G, 24.7 * loads.G


def _member_loads(g, out_dir):
    """The force in every member against the lateral force, the corner settled where its spring carries it."""
    fy = np.linspace(-4000.0, 4000.0, 81)  # N, + = to the vehicle's left
    st, ld = loads.corner(g, SEDAN_FZ, fy, 0.0, 1.0, wheel_weight=SEDAN_WHEEL_WEIGHT)
    if not np.all(ld.ok):
        raise RuntimeError(f"some states of the loads figure did not settle: {set(ld.reason[~ld.ok])}")
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(6.4, 6.6), sharex=True, height_ratios=(3, 1))
    # (the upper arm carries no spring: its pivot's force is its ball joint's, one curve)
    for key, label in (("lower_ball_joint", "lower ball joint A, |force|"), ("lower_pivot", "lower arm's pivot, |force|"),
                       ("upper_ball_joint", "upper ball joint B = upper arm's pivot, |force|")):
        ax.plot(fy / 1e3, np.linalg.norm(ld[key], axis=-1) / 1e3, label=label)
    ax.plot(fy / 1e3, ld.F_S / 1e3, "k", label="spring F_S (66), + = compression")
    ax.plot(fy / 1e3, ld.F_I / 1e3, "k--", label="tie rod F_I, + = tension")
    ax.set(ylabel="force [kN]", title="Member loads of the Sedan's left front corner against the lateral force")
    ax.legend(fontsize=7, ncol=2)
    bx.plot(fy / 1e3, st.wheel_travel * 1e3, "C5")
    bx.set(xlabel="lateral force at the contact centre [kN] (+ = to the vehicle's left: outward on this wheel)",
           ylabel="wheel travel [mm]\n(+ = bump)")
    bx.text(0.0, -0.62, f"Chrono Sedan, left wheel, straight ahead; tyre load {SEDAN_FZ:.0f} N (a quarter of the 1250 kg chassis "
              f"and the 24.7 kg wheel, weight {SEDAN_WHEEL_WEIGHT:.0f} N at its centre); the corner settled where the "
              f"spring (k_S = {g.spring_rate / 1e3:.0f} kN/m, free length {g.spring_free_length * 1e3:.0f} mm, from the "
              f"file) carries it; frontwheel.loads.corner", transform=bx.transAxes, fontsize=7, va="top", color="0.3",
            wrap=True)
    return _save(fig, out_dir, "fig_member_loads.png")


if __name__ == "__main__":
    for p in draw(Path(sys.argv[1]) if len(sys.argv) > 1 else OUT):
        print(f"wrote {p}")
