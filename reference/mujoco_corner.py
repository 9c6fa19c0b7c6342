"""One front corner in MuJoCo, built from its hardpoints alone: the independent engine the motion is checked against.

:func:`mjcf` writes the MJCF of a corner (a :class:`frontwheel.geometry.DoubleWishbone`, the LEFT corner's
hardpoints, metres, x forward, y left = outward, z up; MuJoCo's world frame is that suspension frame) and its
:class:`Parameters`; :func:`build` compiles it into a :class:`Corner` (the ``mujoco.MjModel`` and what the runs
need to read it).  Nothing here uses the project's derivation or its closure: the linkage is MuJoCo's own
joints and equality constraints, placed at the hardpoints.

The model (every body frame parallel to the world's, its origin at a hardpoint):

* the body: the world ("fixed body"), or with ``Parameters.sprung_mass`` a body on a vertical slide (a quarter
  car); the spring's body end Q and the inner tie-rod joint I are sites on it;
* the lower arm: a hinge about the axis through its two body pivots (origin at ``lower_back``, axis
  ``lower_front - lower_back``); the spring seat P is a site on it;
* the upright: a ball joint at the lower ball joint A, on the lower arm; closed to the upper arm (a hinge about
  its pivots' axis) at the upper ball joint B by an equality ``connect`` (3 rows);
* the tie rod: a spatial tendon I-H (H a site on the upright) whose length is held at its design value by an
  equality ``tendon`` (1 row: MuJoCo holds L - L(qpos0) at ``polycoef[0]``, here the design length less the
  length at qpos0, which differ when the steering is held off its design input).  That is the tie rod exactly:
  a link with a ball joint at each end holds one distance and adds no freedom of its own, where a tie-rod body
  (ball at I, ``connect`` at H) would add its spin about its own axis, a freedom with no stiffness and only the
  tiny inertia of a massless link;
* the wheel: a hinge on the upright about the spindle axis through the wheel centre K (the hardpoints' spindle
  direction), so that spin is a freedom; its mass and inertias (J_W about the spindle, J'_W about a diameter)
  are the wheel's;
* the spring and the damper: one spatial tendon P-Q with ``stiffness`` k_S, ``damping`` c_S and ``springlength``
  l_S(0): MuJoCo's tendon spring is F = -k_S (L - springlength) along the tendon (a single springlength value
  is the rest length; -1, its default, would mean the length at qpos0, the design pose), so the spring is
  Chrono's linear TSDA F = k_S (l_S(0) - l_S) + c_S (-dl_S/dt), compression positive;
* gravity along -z;
* the tyre's vertical spring: F_N = k_T max(0, z_road - z_E) upward at E, the wheel's lowest point (one tyre
  radius from K, in the wheel plane, straight down it), added to MuJoCo's passive force by ``mjcb_passive``
  as J_E^T (0, 0, F_N).  MuJoCo calls it at every evaluation of the dynamics (each RK4 stage, each finite
  difference of ``mjd_transitionFD``), so it is part of the model's vector field, not a force held over a step.
  The material point at E moves, to first order, as E itself does (the envelope theorem: E is a minimiser of
  the height over the rim), so this force is the gradient of V_T = k_T max(0, z_road - z_E)^2 / 2 and the
  spring is linear, of rate k_T, and conservative.  No side force, no rolling resistance.

MuJoCo needs mass on every body with a freedom; the paper's arms and upright are massless.  By default each gets
``Parameters.link_mass`` (10 g) and ``link_inertia`` (1e-6 kg m^2 about each axis), against the wheel's 25.8 kg
(the Sedan's :func:`hop_frequency` moves by 1.1e-4 relative when they are halved; the tests hold it to 5e-4), or with
``links`` the masses, centres of mass and principal moments Chrono gives (:func:`chrono_links`).

The closed loops are MuJoCo's soft equality constraints, made as hard as MuJoCo allows: impedance 0.9999 (its
maximum) and a time constant of twice the step (its smallest stable one), critically damped.  They carry their
reactions with a small violation of their own: 3e-8 m at the Sedan's static state (:func:`settle`), where the
wheel centre sits 2e-8 m from the exactly closed linkage.  The kinematics (:func:`assemble`) do not use that
softness: they solve MuJoCo's own constraint residuals (``efc_pos``) by Newton's method on its Jacobian
(``efc_J``) to 1e-13 m.

Integrator: RK4 at ``Parameters.timestep`` (1e-4 s by default: the Sedan's wheel-hop period is about 550 steps);
halving it moves the Sedan's step response by less than 1e-6 of its peak (the tests hold it to 0.1 %).

``python -m reference.mujoco_corner [sedan|generic|hmmwv]`` prints a corner's numbers and how long each run took.
"""
from __future__ import annotations

import contextlib
import json
import math
import re
import time
from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path

import mujoco
import numpy as np

from frontwheel.geometry import EXAMPLES, DoubleWishbone, PitmanSteering

__all__ = ["Link", "Parameters", "Corner", "SEDAN_QUARTER", "chrono_links", "example_parameters", "mjcf", "build",
           "assemble", "static", "settle", "hop_frequency", "free_response_frequency", "step_response", "energy",
           "quarter_car_estimate", "tyre", "modes", "linearise", "mechanism_direction", "wheel_pose", "tyre_force",
           "contact_point", "design_tyre_load", "with_params"]

IMPEDANCE = 0.9999  # MuJoCo's largest constraint impedance (mjMAXIMP): the hardest equality it has
NEWTON_TOL = 1e-13  # m: the kinematic closure's residual


@dataclass(frozen=True)
class Link:
    """A rigid body of the linkage: mass [kg], centre of mass [m, suspension frame] and principal moments of
    inertia about it [kg m^2, along the suspension's x, y, z] (Chrono's "Mass", "COM", "Moments of Inertia"; its
    products of inertia are zero in every shipped file)."""

    mass: float
    com: tuple
    inertia: tuple


@dataclass(frozen=True)
class Parameters:
    """What the motion adds to the hardpoints, each with its default's source.

    spring_rate: k_S [N/m]; None: the hardpoints' (Chrono's Spring "Spring Coefficient"; the Sedan's 500 000).
    free_length: l_S(0) [m]; None: the hardpoints' (Chrono's Spring "Free Length"; the Sedan's 0.51).
    damping: c_S [N s/m] on the spring's line P-Q; the Sedan's Shock (and Spring) "Damping Coefficient", 10 000.
    tyre_rate: k_T [N/m], the tyre's vertical rate: 200 000, a typical passenger tyre's (the paper's era and
        today's; Chrono's Sedan TMeasy tyre, data/vehicle/sedan/tire/Sedan_TMeasyTire.json, gives 411 121 for a
        modern low-profile tyre, not in the shared data).
    wheel_mass, wheel_spin_inertia (J_W), wheel_diameter_inertia (J'_W) [kg, kg m^2]: what Chrono's Sedan puts on
        its spindle body: the Spindle (Sedan_DoubleWishbone.json: 1.103 kg, 0.000496 about y, 0.000478 about x
        and z), the Wheel (data/vehicle/sedan/wheel/Sedan_Wheel.json: 13.2 kg, 0.1 each) and the tyre
        (Sedan_TMeasyTire.json "Mass [kg]" 11.5, "Inertia [kg.m2]" 0.156, 0.679, 0.156) (projectchrono/chrono):
        25.803 kg and J_W = 0.779496.  Their moments about a diameter add to 0.256478, which no rigid body with
        that J_W has (it needs 2 J'_W >= J_W; MuJoCo refuses it): J'_W is J_W / 2 plus each part's axial spread,
        m w^2 / 12 over its width (the Wheel's 0.205 m, the tyre's 0.245 m), 0.4935 (0.49349946).
    link_mass, link_inertia [kg, kg m^2]: the small mass and moments given to each of the upper arm, the lower arm
        and the upright, which the paper takes as massless (MuJoCo needs mass on a body with a freedom); the mass at
        the centroid of the body's hardpoints.
    links: (upper arm, lower arm, upright) as :class:`Link`, instead of the small masses: Chrono's
        (:func:`chrono_links`).  None: the small masses.
    sprung_mass: None, the body fixed in the world; or the mass [kg] of a body on a vertical slide (a quarter car;
        the Sedan's quarter, :data:`SEDAN_QUARTER`, 312.5 kg).
    tyre_load: the static tyre load [N] :func:`static` puts the fixed-body corner at; None: the weight of the
        Sedan's quarter, (SEDAN_QUARTER + the corner's own mass) g.  (A quarter car's is its weight.)
    steering: held steering input, as :func:`frontwheel.closure.solve` takes it: the rack's travel [m] (+ to the
        vehicle's left) or the Pitman arm's angle α_P [rad]; the inner tie-rod joint I is fixed where it puts it.
    gravity [m/s^2]: 9.81, MuJoCo's default.
    timestep [s]: 1e-4 with RK4 (see the module's docstring).
    """

    spring_rate: float | None = None
    free_length: float | None = None
    damping: float = 10_000.0
    tyre_rate: float = 200_000.0
    wheel_mass: float = 25.803
    wheel_spin_inertia: float = 0.779496
    wheel_diameter_inertia: float = 0.4934994583333333
    link_mass: float = 0.01
    link_inertia: float = 1e-6
    links: tuple | None = None
    sprung_mass: float | None = None
    tyre_load: float | None = None
    steering: float = 0.0
    gravity: float = 9.81
    timestep: float = 1e-4

    @classmethod
    def from_chrono(cls, path, links=False, balance=False, **overrides) -> "Parameters":
        """The spring, damper and (``links=True``) the linkage's masses of a Chrono DoubleWishbone suspension
        JSON: Spring "Spring Coefficient" (a "Curve Data" spring, as the HMMWV's: its slope at zero, the central
        difference of the curve's points either side of 0), Spring "Free Length", Shock (else Spring) "Damping
        Coefficient".  The wheel's mass and the tyre stay the defaults (the suspension file has neither).
        ``balance``: see :func:`chrono_links`."""
        d = _read_json(path)
        spring, shock = d.get("Spring", {}), d.get("Shock", {})
        values = {}
        if "Spring Coefficient" in spring:
            values["spring_rate"] = float(spring["Spring Coefficient"])
        elif "Curve Data" in spring:
            values["spring_rate"] = _slope_at_zero(spring["Curve Data"])
        if "Free Length" in spring:
            values["free_length"] = float(spring["Free Length"])
        for section in (shock, spring):
            if "Damping Coefficient" in section:
                values["damping"] = float(section["Damping Coefficient"])
                break
        if links:
            values["links"] = chrono_links(path, balance)
        values.update(overrides)
        return cls(**values)


SEDAN_QUARTER = 312.5  # kg: Chrono's Sedan chassis (Sedan_Chassis.json, 1250 kg, its centre of mass midway between
# the axles of Sedan_Vehicle.json, front at x = 1.388 m, wheelbase 2.776 m), a quarter on each wheel


def _slope_at_zero(curve) -> float:
    pts = sorted((float(x), float(f)) for x, f in curve)
    below = max(p for p in pts if p[0] < 0)
    above = min(p for p in pts if p[0] > 0)
    return (above[1] - below[1]) / (above[0] - below[0])


_JSON_TOKENS = re.compile(r'"(?:[^"\\]|\\.)*"|//[^\n]*|/\*.*?\*/|[^"/]+|.', re.S)


def _read_json(path) -> dict:
    """A Chrono JSON file, its // and /* */ comments (which Chrono's reader accepts) dropped."""
    text = Path(path).read_text(encoding="utf-8")
    return json.loads("".join(t for t in (m.group() for m in _JSON_TOKENS.finditer(text))
                              if not t.startswith(("//", "/*"))))


def _rigid(moments, what: str, balance: bool) -> tuple:
    """Principal moments a rigid body has (each at most the sum of the other two; MuJoCo refuses others).  With
    ``balance``, the two smaller of moments that break it are raised by half the shortfall each (the least added
    inertia that makes them a rigid body's); without, a ValueError naming the body."""
    m = [float(x) for x in moments]
    k = int(np.argmax(m))
    short = m[k] - (sum(m) - m[k])
    if short <= 0:
        return tuple(m)
    if not balance:
        raise ValueError(f"{what}: moments of inertia {tuple(m)} are no rigid body's (the largest exceeds the sum of "
                         f"the other two by {short:.6g} kg m^2); pass balance=True to raise the other two by half that "
                         f"each")
    return tuple(x if j == k else x + short / 2 for j, x in enumerate(m))


def chrono_links(path, balance=False) -> tuple:
    """(upper arm, lower arm, upright) as Chrono's suspension JSON gives them ("Mass", "COM", "Moments of Inertia",
    or "Inertia" in the older files), the moments taken along the suspension's axes.  (Chrono's DoubleWishbone
    without "Vehicle-Frame Inertia" takes an arm's moments in the arm's own frame, turned into the plane of its
    hardpoints; they are not turned here: the arms' rotary inertia is a small part of the wheel hop's mass.)  Some
    of Chrono's moments are no rigid body's (the HMMWV's and the van's lower arm, 0.4, 0.4, 0.8938): a ValueError,
    or with ``balance`` the smaller two raised until they are (:func:`_rigid`)."""
    d = _read_json(path)
    out = []
    for s in ("Upper Control Arm", "Lower Control Arm", "Upright"):
        b = d[s]
        moments = b.get("Moments of Inertia", b.get("Inertia"))  # the older files' key (the Generic's)
        if any(float(x) != 0.0 for x in b.get("Products of Inertia", (0, 0, 0))):
            raise ValueError(f"{path}: {s}: products of inertia are not supported")
        out.append(Link(float(b["Mass"]), tuple(map(float, b["COM"])), _rigid(moments, f"{path}: {s}", balance)))
    return tuple(out)


def example_parameters(name: str, links=False, balance=False, **overrides) -> Parameters:
    """:meth:`Parameters.from_chrono` of a shipped example's suspension file ('sedan', 'generic', 'hmmwv': the
    files :func:`frontwheel.geometry.example` reads)."""
    with resources.as_file(resources.files("frontwheel") / "data" / "chrono" / EXAMPLES[name][0]) as path:
        return Parameters.from_chrono(path, links, balance, **overrides)


def _inner_joint(g: DoubleWishbone, steering: float) -> np.ndarray:
    """The inner tie-rod joint I with the steering held at ``steering`` (rack travel [m] along +y, or the Pitman
    arm's angle [rad]: the steering link's translation, :meth:`PitmanSteering.link_translation`)."""
    if isinstance(g.steering, PitmanSteering):
        return g.tierod_inner + g.steering.link_translation(steering)
    return g.tierod_inner + np.array([0.0, steering, 0.0])


def _v(x) -> str:
    return " ".join(repr(float(c)) for c in np.ravel(x))


def _inertial(link: Link | None, points, origin, p: Parameters) -> str:
    if link is None:
        com = np.mean(points, axis=0)
        mass, moments = p.link_mass, (p.link_inertia,) * 3
    else:
        com, mass, moments = np.asarray(link.com), link.mass, link.inertia
    return f'<inertial pos="{_v(com - origin)}" mass="{mass!r}" diaginertia="{_v(moments)}"/>'


def mjcf(g: DoubleWishbone, p: Parameters = Parameters(), road: float = 0.0) -> str:
    """The MJCF text of the corner g with parameters p (see the module's docstring).  ``road``: the road's height
    [m] at the start (the runs move it: :attr:`Corner.road`)."""
    k_S = g.spring_rate if p.spring_rate is None else p.spring_rate
    l0 = g.spring_free_length if p.free_length is None else p.free_length
    if k_S is None or l0 is None:
        raise ValueError(f"{g.name}: give the spring's rate and free length (the hardpoints have none)")
    s = g.spindle_axis
    J = p.wheel_spin_inertia * np.outer(s, s) + p.wheel_diameter_inertia * (np.eye(3) - np.outer(s, s))
    full = (J[0, 0], J[1, 1], J[2, 2], J[0, 1], J[0, 2], J[1, 2])
    upper, lower, upright = p.links or (None, None, None)
    A, B, K, H, P = g.lower_ball, g.upper_ball, g.wheel_centre, g.tierod_outer, g.spring_arm
    I = _inner_joint(g, p.steering)
    l_I = float(np.linalg.norm(H - g.tierod_inner))  # the tie rod's length, the design pose's
    tc = 2.0 * p.timestep
    body_open = body_close = ""
    if p.sprung_mass is not None:
        body_open = (f'<body name="body"><joint name="body_z" type="slide" axis="0 0 1"/>'
                     f'<inertial pos="0 0 0" mass="{float(p.sprung_mass)!r}" diaginertia="1 1 1"/>')
        body_close = "</body>"
    return f"""<mujoco model="{g.name} corner">
  <compiler angle="radian" inertiafromgeom="false" autolimits="true"/>
  <option timestep="{p.timestep!r}" integrator="RK4" gravity="0 0 {-p.gravity!r}" solver="Newton"
          iterations="50" tolerance="1e-14">
    <flag contact="disable" energy="enable"/>
  </option>
  <default>
    <equality solref="{tc!r} 1" solimp="{IMPEDANCE} {IMPEDANCE} 0.001 0.5 2"/>
  </default>
  <worldbody>
    {body_open}
    <site name="Q" pos="{_v(g.spring_body)}"/>
    <site name="I" pos="{_v(I)}"/>
    <body name="lower_arm" pos="{_v(g.lower_back)}">
      <joint name="lower" type="hinge" axis="{_v(g.lower_front - g.lower_back)}"/>
      {_inertial(lower, [g.lower_front, g.lower_back, A], g.lower_back, p)}
      <site name="P" pos="{_v(P - g.lower_back)}"/>
      <body name="upright" pos="{_v(A - g.lower_back)}">
        <joint name="ball" type="ball"/>
        {_inertial(upright, [A, B, H, K], A, p)}
        <site name="H" pos="{_v(H - A)}"/>
        <body name="wheel" pos="{_v(K - A)}">
          <joint name="spin" type="hinge" axis="{_v(s)}"/>
          <inertial pos="0 0 0" mass="{p.wheel_mass!r}" fullinertia="{_v(full)}"/>
        </body>
      </body>
    </body>
    <body name="upper_arm" pos="{_v(g.upper_back)}">
      <joint name="upper" type="hinge" axis="{_v(g.upper_front - g.upper_back)}"/>
      {_inertial(upper, [g.upper_front, g.upper_back, B], g.upper_back, p)}
    </body>
    {body_close}
  </worldbody>
  <tendon>
    <spatial name="tierod"><site site="I"/><site site="H"/></spatial>
    <spatial name="spring" stiffness="{float(k_S)!r}" damping="{float(p.damping)!r}" springlength="{float(l0)!r}">
      <site site="P"/><site site="Q"/>
    </spatial>
  </tendon>
  <equality>
    <connect name="B" body1="upper_arm" body2="upright" anchor="{_v(B - g.upper_back)}"/>
    <tendon name="tierod" tendon1="tierod" polycoef="{l_I - float(np.linalg.norm(H - I))!r} 0 0 0 0"/>
  </equality>
</mujoco>
"""


@dataclass
class Corner:
    """A compiled corner: the MjModel, its hardpoints and parameters, and the ids the runs read.  ``road``: the
    road's height [m] (a number, or a function of time [s]), read by the tyre at every evaluation."""

    model: mujoco.MjModel
    geometry: DoubleWishbone
    params: Parameters
    road: object = 0.0
    ids: dict = field(default_factory=dict)

    def road_height(self, t: float) -> float:
        return float(self.road(t)) if callable(self.road) else float(self.road)

    @property
    def tyre_radius(self) -> float:
        return self.geometry.wheel_radius


def build(g: DoubleWishbone, p: Parameters = Parameters()) -> Corner:
    """The compiled corner (:func:`mjcf` given to ``mujoco.MjModel.from_xml_string``)."""
    m = mujoco.MjModel.from_xml_string(mjcf(g, p))
    name = lambda kind, n: mujoco.mj_name2id(m, kind, n)  # noqa: E731
    J, T, Bd = mujoco.mjtObj.mjOBJ_JOINT, mujoco.mjtObj.mjOBJ_TENDON, mujoco.mjtObj.mjOBJ_BODY
    ids = {n: m.jnt_dofadr[name(J, n)] for n in ("lower", "upper", "ball", "spin")}
    ids.update(wheel=name(Bd, "wheel"), upright=name(Bd, "upright"), spring=name(T, "spring"),
               tierod=name(T, "tierod"), spin_joint=name(J, "spin"))
    if p.sprung_mass is not None:
        ids["body_z"] = m.jnt_dofadr[name(J, "body_z")]
    return Corner(m, g, p, 0.0, ids)


# --- the tyre -----------------------------------------------------------------------------------------------------

def contact_point(c: Corner, d: mujoco.MjData) -> np.ndarray:
    """E, the wheel's lowest point: one tyre radius from K in the wheel plane, straight down it [m]."""
    s = d.xaxis[c.ids["spin_joint"]]
    down = np.array([0.0, 0.0, -1.0]) + s[2] * s
    return d.xpos[c.ids["wheel"]] + c.tyre_radius * down / np.linalg.norm(down)


def tyre_deflection(c: Corner, d: mujoco.MjData) -> float:
    """z_road - z_E [m]: the road's penetration of the wheel's lowest point (negative: off the road)."""
    return c.road_height(d.time) - contact_point(c, d)[2]


def tyre_force(c: Corner, d: mujoco.MjData) -> float:
    """F_N = k_T max(0, deflection) [N], upward."""
    return c.params.tyre_rate * max(0.0, tyre_deflection(c, d))


def _passive(c: Corner):
    jacp = np.zeros((3, c.model.nv))

    def add_tyre(m, d):
        if m is not c.model:
            return
        F = tyre_force(c, d)
        if F > 0.0:
            mujoco.mj_jac(m, d, jacp, None, contact_point(c, d), c.ids["wheel"])
            d.qfrc_passive[:] += F * jacp[2]

    return add_tyre


@contextlib.contextmanager
def tyre(c: Corner):
    """The tyre's force in MuJoCo's passive force (``mjcb_passive``, process-wide) while in the block."""
    before = mujoco.get_mjcb_passive()
    mujoco.set_mjcb_passive(_passive(c))
    try:
        yield
    finally:
        mujoco.set_mjcb_passive(before)


# --- kinematics ---------------------------------------------------------------------------------------------------

def _dependent(c: Corner) -> np.ndarray:
    """The dofs the closure solves for: the upper arm and the upright's ball joint."""
    return np.r_[c.ids["upper"], c.ids["ball"]:c.ids["ball"] + 3]


def assemble(c: Corner, d: mujoco.MjData, lower_angle: float | None = None) -> mujoco.MjData:
    """Close the linkage in place: the upper arm's angle and the upright's ball joint solved, by Newton's method on
    MuJoCo's own equality residuals (``efc_pos``) and Jacobian (``efc_J``), to NEWTON_TOL, with the lower arm at
    ``lower_angle`` [rad, from the design pose, about lower_front - lower_back] (None: as it is) and everything
    else held.  Forward kinematics follow (``mj_forward``)."""
    m = c.model
    if lower_angle is not None:
        d.qpos[m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "lower")]] = lower_angle
    cols = _dependent(c)
    for _ in range(50):
        mujoco.mj_forward(m, d)
        rows = np.flatnonzero(d.efc_type[:d.nefc] == mujoco.mjtConstraint.mjCNSTR_EQUALITY)
        r = d.efc_pos[rows].copy()
        if np.max(np.abs(r)) < NEWTON_TOL:
            return d
        dv = np.zeros(m.nv)
        dv[cols] = -np.linalg.solve(_efc_dense(c, d)[np.ix_(rows, cols)], r)
        mujoco.mj_integratePos(m, d.qpos, dv, 1.0)
    raise RuntimeError(f"{c.geometry.name}: the linkage does not close at lower arm angle {lower_angle!r}")


def mechanism_direction(c: Corner, d: mujoco.MjData) -> np.ndarray:
    """The generalised velocity (nv,) of a unit rate of the lower arm's angle with the linkage closed (the body,
    if it moves, and the spin held)."""
    m = c.model
    rows = np.flatnonzero(d.efc_type[:d.nefc] == mujoco.mjtConstraint.mjCNSTR_EQUALITY)
    Jfull = _efc_dense(c, d)[rows]
    cols = _dependent(c)
    v = np.zeros(m.nv)
    v[c.ids["lower"]] = 1.0
    v[cols] = -np.linalg.solve(Jfull[:, cols], Jfull[:, c.ids["lower"]])
    return v


def _efc_dense(c: Corner, d: mujoco.MjData) -> np.ndarray:
    m = c.model
    J = np.zeros((d.nefc, m.nv))
    if mujoco.mj_isSparse(m):
        mujoco.mju_sparse2dense(J, d.efc_J, d.efc_J_rownnz, d.efc_J_rowadr, d.efc_J_colind)
    else:
        J[:] = d.efc_J[:d.nefc * m.nv].reshape(d.nefc, m.nv)
    return J


def wheel_pose(c: Corner, d: mujoco.MjData) -> dict:
    """The wheel centre K [m], the spin axis, camber (top outward positive: -asin s_z) and toe-in
    (atan2(s_x, s_y), the left wheel's front turned inward positive: the spindle's inverse of
    :attr:`DoubleWishbone.spindle_axis`) [rad], and the spring's length [m]."""
    s = d.xaxis[c.ids["spin_joint"]].copy()
    return dict(K=d.xpos[c.ids["wheel"]].copy(), spindle=s, camber=-math.asin(s[2]), toe_in=math.atan2(s[0], s[1]),
                spring_length=float(d.ten_length[c.ids["spring"]]))


# --- statics -------------------------------------------------------------------------------------------------------

def corner_mass(c: Corner) -> float:
    """The corner's own moving mass [kg] (wheel and linkage, not the body)."""
    m = c.model
    total = float(np.sum(m.body_mass))
    return total - (float(c.params.sprung_mass) if c.params.sprung_mass is not None else 0.0)


def design_tyre_load(c: Corner) -> float:
    """The static tyre load [N] of :func:`static`: the parameters', else the Sedan quarter's weight with the corner's
    own; a quarter car's is its weight."""
    p = c.params
    if p.sprung_mass is not None:
        return (p.sprung_mass + corner_mass(c)) * p.gravity
    if p.tyre_load is not None:
        return float(p.tyre_load)
    return (SEDAN_QUARTER + corner_mass(c)) * p.gravity


def _static_residual(c: Corner, d: mujoco.MjData, load: float):
    """The mechanism's generalised force [N m] at the lower arm's angle in d with the tyre at ``load`` (the road
    placed there), and the road's height."""
    d.qvel[:] = 0.0
    mujoco.mj_forward(c.model, d)
    v = mechanism_direction(c, d)
    jacp = np.zeros((3, c.model.nv))
    E = contact_point(c, d)
    mujoco.mj_jac(c.model, d, jacp, None, E, c.ids["wheel"])
    Q = v @ (d.qfrc_passive - d.qfrc_bias) + load * (v @ jacp[2])
    return Q, E[2] + load / c.params.tyre_rate


def static(c: Corner, load: float | None = None) -> mujoco.MjData:
    """The static state at the tyre load ``load`` [N] (default :func:`design_tyre_load`): the lower arm's angle at
    which spring, gravity and the tyre balance (a secant solve of the virtual work along the closed mechanism, to
    1e-9 N m), the road placed under the wheel at that load (``c.road`` set; a quarter car's body moved to put it
    at z = 0).  Returns the MjData, at rest."""
    load = design_tyre_load(c) if load is None else float(load)
    d = mujoco.MjData(c.model)
    x0, x1 = 0.0, 0.01
    assemble(c, d, x0)
    f0, _ = _static_residual(c, d, load)
    for _ in range(60):
        assemble(c, d, x1)
        f1, road = _static_residual(c, d, load)
        if abs(f1) < 1e-9:
            break
        x0, x1, f0 = x1, x1 - f1 * (x1 - x0) / (f1 - f0), f1
    else:
        raise RuntimeError(f"{c.geometry.name}: no static state at tyre load {load} N")
    if c.params.sprung_mass is not None:
        d.qpos[c.model.jnt_qposadr[mujoco.mj_name2id(c.model, mujoco.mjtObj.mjOBJ_JOINT, "body_z")]] -= road
        mujoco.mj_forward(c.model, d)
        road = 0.0
    c.road = road
    return settle(c, d)


def settle(c: Corner, d: mujoco.MjData, eps=1e-7) -> mujoco.MjData:
    """The state d moved, at rest, to where MuJoCo's own accelerations vanish (Newton's method on qacc(qpos), its
    Jacobian by central differences, least squares for the neutral spin): MuJoCo's equality constraints are soft,
    and carry their reactions with a small violation of their own, which the exact closure of
    :func:`assemble` does not have (3e-8 m at the Sedan's static state).  The road is held."""
    m = c.model
    d.qvel[:] = 0.0
    q = d.qpos.copy()
    with tyre(c):
        for _ in range(6):
            d.qpos[:] = q
            mujoco.mj_forward(m, d)
            a = d.qacc.copy()
            if np.max(np.abs(a)) < 1e-9:
                break
            Jac = np.zeros((m.nv, m.nv))
            for j in range(m.nv):
                for sign in (1.0, -1.0):
                    dq = np.zeros(m.nv)
                    dq[j] = sign * eps
                    d.qpos[:] = q
                    mujoco.mj_integratePos(m, d.qpos, dq, 1.0)
                    mujoco.mj_forward(m, d)
                    Jac[:, j] += sign * d.qacc / (2 * eps)
            step = -np.linalg.lstsq(Jac, a, rcond=1e-10)[0]
            mujoco.mj_integratePos(m, q, step, 1.0)
        d.qpos[:] = q
        mujoco.mj_forward(m, d)
    return d


# --- motion ---------------------------------------------------------------------------------------------------------

def accelerations(c: Corner, d: mujoco.MjData) -> np.ndarray:
    """qacc [rad/s^2, m/s^2] of the state d, the tyre on."""
    with tyre(c):
        mujoco.mj_forward(c.model, d)
    return d.qacc.copy()


def linearise(c: Corner, d: mujoco.MjData, eps=1e-6, refine=10):
    """The continuous eigenvalues [1/s] of MuJoCo's one-step transition about the state d (``mjd_transitionFD``,
    centred, the tyre on): log(z) / h for each eigenvalue z of the discrete A.  ``mjd_transitionFD`` takes no RK4:
    the transition is MuJoCo's semi-implicit Euler at h = timestep / ``refine`` (1e-5 s by default), whose
    eigenvalues give an undamped mode's frequency to (h ω)^2 / 24 (5e-8 relative for the Sedan's hop) and a
    damped one's to O(h |λ|) (1e-3 relative)."""
    m = c.model
    n = 2 * m.nv + m.na
    A = np.zeros((n, n))
    integrator, h = m.opt.integrator, m.opt.timestep
    m.opt.integrator, m.opt.timestep = mujoco.mjtIntegrator.mjINT_EULER, h / refine
    try:
        with tyre(c):
            mujoco.mjd_transitionFD(m, d, eps, True, A, None, None, None)
    finally:
        m.opt.integrator, m.opt.timestep = integrator, h
    z = np.linalg.eigvals(A)
    return np.log(z.astype(complex)) / (h / refine)


def modes(c: Corner, d: mujoco.MjData):
    """The corner's vibration modes about the state d: (natural frequency |λ| / 2π [Hz], damping ratio) of each
    complex pair of :func:`linearise` slower than the constraints' own (|λ| below a tenth of 1/time constant), the
    fastest last.  A mode damped past critical (a real pair) is not among them."""
    lam = linearise(c, d)
    tc = 2.0 * c.model.opt.timestep  # the equality constraints' time constant (solref)
    keep = [x for x in lam if x.imag > 1e-3 and abs(x) < 0.1 / tc]
    return sorted((abs(x) / (2 * math.pi), -x.real / abs(x)) for x in keep)


def hop_frequency(c: Corner, d: mujoco.MjData | None = None) -> float:
    """The wheel-hop natural frequency [Hz] from MuJoCo's linearisation about a static state: the fastest mode of
    :func:`modes` of the corner with its damping off (c_S = 0: a natural frequency, defined however heavily the
    damper damps it), about d (a static state of c, default :func:`static`).  For the fixed body the only mode."""
    d = static(c) if d is None else d
    u = c if c.params.damping == 0.0 else with_params(c, damping=0.0)
    e = mujoco.MjData(u.model)
    e.qpos[:], e.time, u.road = d.qpos, d.time, c.road
    mujoco.mj_forward(u.model, e)
    return modes(u, e)[-1][0]


def _run(c: Corner, d: mujoco.MjData, duration: float, every: int, record):
    """Step d for ``duration`` [s], the tyre on, calling record(d) at the start and every ``every`` steps."""
    m = c.model
    n = int(round(duration / m.opt.timestep))
    out = [record(d)]
    with tyre(c):
        mujoco.mj_forward(m, d)
        for k in range(1, n + 1):
            mujoco.mj_step(m, d)
            if k % every == 0:
                out.append(record(d))
    return np.array(out)


def free_response_frequency(c: Corner, velocity=0.05, duration=0.5) -> float:
    """The hop frequency [Hz] from a free response: the static state (default tyre load), the lower arm given
    ``velocity`` [rad/s], the wheel centre's height sampled every step for ``duration`` [s]; the frequency is the
    number of its mean-crossings over the time between the first and the last (linearly interpolated).  With
    damping on this is the damped frequency: pass a corner built with ``damping=0`` for the natural one."""
    d = static(c)
    d.qvel[:] = velocity * mechanism_direction(c, d)
    z = _run(c, d, duration, 1, lambda d: d.xpos[c.ids["wheel"], 2])
    t = np.arange(z.size) * c.model.opt.timestep
    x = z - 0.5 * (z.max() + z.min())
    i = np.flatnonzero(np.signbit(x[:-1]) != np.signbit(x[1:]))
    tc = t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i])
    return 0.5 * (tc.size - 1) / (tc[-1] - tc[0])


def step_response(c: Corner, step=0.02, duration=1.0, dt_out=1e-3) -> dict:
    """The response to a road step of ``step`` [m] at t = 0 from the static state: the road at its static height
    plus ``step`` for t >= 0.  Named arrays on the grid t = 0, dt_out, ..., duration [s]: ``t``, ``wheel_centre_z``
    [m], ``travel`` [m, from the static state], ``spring_length`` [m], ``tyre_force`` [N]; ``seconds``, the wall
    time of the run; ``integrator`` and ``timestep``."""
    d = static(c)
    z0 = d.xpos[c.ids["wheel"], 2]
    c.road = c.road + step
    every = int(round(dt_out / c.model.opt.timestep))
    if abs(every * c.model.opt.timestep - dt_out) > 1e-9 * dt_out:
        raise ValueError(f"dt_out {dt_out} s is not a whole number of steps of {c.model.opt.timestep} s")
    t0 = time.perf_counter()
    rec = _run(c, d, duration, every, lambda d: (d.xpos[c.ids["wheel"], 2], d.ten_length[c.ids["spring"]],
                                                 tyre_force(c, d)))
    seconds = time.perf_counter() - t0
    c.road -= step
    return dict(t=np.arange(len(rec)) * dt_out, wheel_centre_z=rec[:, 0], travel=rec[:, 0] - z0,
                spring_length=rec[:, 1], tyre_force=rec[:, 2], seconds=seconds, integrator="RK4",
                timestep=c.model.opt.timestep)


def energy(c: Corner, d: mujoco.MjData) -> float:
    """Total mechanical energy [J]: MuJoCo's potential (gravity, the spring tendon) and kinetic, plus the tyre's
    k_T max(0, deflection)^2 / 2."""
    with tyre(c):
        mujoco.mj_forward(c.model, d)
    mujoco.mj_energyPos(c.model, d)
    mujoco.mj_energyVel(c.model, d)
    return float(d.energy[0] + d.energy[1] + 0.5 * c.params.tyre_rate * max(0.0, tyre_deflection(c, d)) ** 2)


def quarter_car_estimate(wheel_mass: float, tyre_rate: float, spring_rate: float, motion_ratio: float) -> float:
    """The textbook wheel-hop frequency [Hz] of the fixed-body corner: the wheel's mass on the tyre and the spring
    at the wheel, sqrt((k_T + k_S MR^2) / m_W) / 2π."""
    return math.sqrt((tyre_rate + spring_rate * motion_ratio ** 2) / wheel_mass) / (2 * math.pi)


def with_params(c: Corner, **changes) -> Corner:
    """The corner rebuilt with some parameters changed."""
    return build(c.geometry, replace(c.params, **changes))


def main(argv=None) -> None:
    """Print a shipped corner's static state, hop frequency (both ways), step response and the time of each run."""
    import sys

    from frontwheel.geometry import example

    args = sys.argv[1:] if argv is None else list(argv)
    name = args[0] if args else "sedan"
    g = example(name, 0.3 if name == "generic" else None)
    c = build(g, example_parameters(name))
    c0 = build(g, example_parameters(name, damping=0.0))  # for the free response's natural frequency

    def timed(f, *a):
        t0 = time.perf_counter()
        out = f(*a)
        return out, time.perf_counter() - t0

    d, t = timed(static, c)
    w = wheel_pose(c, d)
    print(f"{g.name}: tyre load {tyre_force(c, d):.3f} N (static, {t:.3f} s): wheel centre z {w['K'][2]:.6f} m "
          f"({1e3 * (w['K'][2] - g.wheel_centre[2]):+.3f} mm from design), spring length {w['spring_length']:.6f} m, "
          f"road z {c.road:.6f} m, camber {w['camber']:.6f} rad, toe-in {w['toe_in']:.6f} rad")
    ms, t = timed(modes, c, d)
    print(f"modes, damping on (linearisation, {t:.3f} s): " + ", ".join(f"{f:.4f} Hz zeta {z:.4f}" for f, z in ms))
    f_lin, t = timed(hop_frequency, c0)
    print(f"hop frequency, damping off: linearisation {f_lin:.6f} Hz ({t:.3f} s)", end="")
    f_free, t = timed(free_response_frequency, c0)
    print(f", free response {f_free:.6f} Hz ({t:.3f} s), relative difference {(f_free - f_lin) / f_lin:.2e}")
    r = step_response(c)
    k = int(np.argmax(np.abs(r["travel"])))
    print(f"20 mm road step over 1 s (RK4, {r['timestep']:g} s; {r['seconds']:.2f} s): peak travel "
          f"{1e3 * r['travel'][k]:.4f} mm at {r['t'][k]:.3f} s, tyre force {r['tyre_force'].min():.1f} to "
          f"{r['tyre_force'].max():.1f} N, spring length {r['spring_length'].min():.6f} to "
          f"{r['spring_length'].max():.6f} m, final travel {1e3 * r['travel'][-1]:.4f} mm")


if __name__ == "__main__":
    main()
