"""Cross-checks of §2, the frames (1)-(7)."""
from __future__ import annotations

import sympy

from derive.checks import cross_check, free, mirror
from derive.compare import Domain, compare
from derive.model import frames

MATRIX_EQUATIONS = (1, 2, 3, 4, 6, 7)


def frame_checks(number, m):
    """A frame matrix is a rotation (rows orthonormal, inverse = transpose, det +1) and obeys the
    mirror rule."""
    v = free(m)
    ev = []
    ev += compare(f"({number}) rows orthonormal: M M^T = I", m * m.T, sympy.eye(3), v, seed=number)
    ev += compare(f"({number}) inverse = transpose: M^T M = I", m.T * m, sympy.eye(3), v, seed=number)
    ev += compare(f"({number}) det M = +1", m.det(), 1, v, seed=number)
    ev += compare(f"({number}) mirror rule: M(mirrored state, -u) = M(state, u)", mirror(m), m, v, seed=number)
    return ev


@cross_check(*MATRIX_EQUATIONS)
def frame_is_a_rotation_obeying_the_mirror_rule(d, derived, printed):
    return frame_checks(d.number, d.forms["expanded"])


@cross_check(*MATRIX_EQUATIONS)
def printed_matrix_obeys_the_mirror_rule(d, derived, printed):
    m = printed[d.number]["expanded"]
    return compare(f"({d.number}) mirror rule holds for the printed matrix", mirror(m), m, free(m), seed=d.number)


@cross_check(5)
def theta_K_gives_back_caster_and_inclination(d, derived, printed):
    """(5) from the geometry of Fig. 4: the solved θ_K gives back γ and λ."""
    tk = frames.kingpin_theta_K()
    dom = {frames.gamma: Domain(-1.2, 1.2), frames.lam: Domain(-1.2, 1.2)}
    v = {frames.gamma, frames.lam}
    return (compare("(5) caster of the kingpin axis (Fig. 4, side view) = γ", frames.caster_of(tk, frames.lam),
                    frames.gamma, v, dom, seed=5)
            + compare("(5) front-view inclination of the kingpin axis = λ", frames.kpi_of(tk, frames.lam),
                      frames.lam, v, dom, seed=5))


@cross_check(7)
def printed_7_is_the_product_of_printed_4_and_1(d, derived, printed):
    prod = printed[4]["expanded"] * printed[1]["expanded"].T
    return compare("(7) printed = printed (4) times transpose of printed (1)", printed[7]["expanded"], prod,
                   free(prod), seed=7)
