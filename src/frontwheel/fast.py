"""The opt-in fast build of the compiled kernels: same names and signatures as ``frontwheel``.

Where every angle of a block of samples is within ±0.78 rad (±44.7°, the
physical range; ±2.35 rad, after one step of reduction, for the kernels whose
angles are routinely larger, such as the kingpin's ε in (11) and the wheel's θ
in (40)), the fast build computes inline in single precision: a degree-2
sin/cos polynomial, the equation's algebra and its atan2, asin and acos in
float (within 2 float ulps, tested over the whole float range), FMA
contraction, and an AVX2/FMA clone where the CPU has one; inputs and outputs
stay float64.  A block with a larger angle takes the strict build's reduction
and sin and cos for that angle, and the same float algebra.  The Newton
solvers' step and check kernels compute their sin, cos and algebra in double
(their residuals must reach 1e-12 m); their results, as every fast kernel's,
are rounded to float on output.  So its
results carry single-precision error: ``ERROR_BUDGET`` is the largest
error of any output against the 30-digit reference, measured against
max(1, the output's size) (absolute for the frame matrices, bounded by 1;
relative for forces and moments; for the balances of (23) on, against the
sizes of the terms they sum), and is checked by the tests, on every angle
of a sample within the path's range and the other inputs (speeds, lengths,
forces) over the kernels' test ranges.  Near a standstill, where the
contact centre's velocity of (12) nearly cancels, the float algebra's error
in θ_W grows as the speed falls (1.1e-6 rad at 4 cm/s beside a yaw rate of
0.35 rad/s, built without FMA).  The path is
chosen per block of 256 samples, so a sample's result may differ (within the
budget) with the other samples it is computed with.  Use it for
sweeps, plots and Monte-Carlo where 1e-6 is ample; use ``frontwheel`` where
the last digits matter.

What that means for a member force read from ``member_loads`` (the loads of
(49)-(62)), measured against the strict build on real states: the shipped
Sedan, Generic (0.35 m tyre) and HMMWV, both sides, 20 000 states each over
±100 mm of travel, the steering to lock (40 mm of rack; the HMMWV's Pitman arm
to its 50° limit), tyre loads to 8 kN (HMMWV 20 kN), lateral forces to ±fz,
rolling resistance, camber thrust and the wheel's weight
(tests/test_fast_loads.py).  Each of a state's 15 member forces (N, the
moments N m) is within 3e-6 of the largest of them (measured 2.1e-6, the
HMMWV's tie rod near its Pitman arm's limit; 7.7e-7 on the Sedan and
Generic).  Relative to a force f itself that is 3e-6 times the state's
largest over |f|: 3e-6 for the largest, 3e-5 for a force a tenth of it, 3e-4
for one a hundredth of it (measured 1.1e-5 and 6.5e-5), and a force near zero
has only the absolute bound.  The system's two pivots are within 3e-6 of
themselves (measured 2.0e-6); ``loads_system``'s coefficients within 1e-6 of
the largest of their column, its right-hand side within 1e-6 of its largest
(measured 2.7e-7, 4.1e-7).  Off real corners the system can be close to
singular and amplify the error: on inputs drawn at random over the kernels'
test ranges, a member force differed by up to 1.6e-2 of its state's largest
(10^5 samples a side).
"""
from frontwheel import _ufuncs_fast
from frontwheel._generated.numpy_kernels import __all__

ERROR_BUDGET = 1e-6

for _name in __all__:
    globals()[_name] = getattr(_ufuncs_fast, _name)
del _name
