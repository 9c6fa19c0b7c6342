"""Cross-check of every scalar equation: even or odd under the mirror, as the symbol table says."""
from __future__ import annotations

from derive.checks import cross_check, free, mirror
from derive.compare import compare
from derive.symbols import BY_NAME


@cross_check(when=lambda d: d.quantity)
def scalar_has_the_parity_of_the_symbol_table(d, derived, printed):
    name, f = d.quantity, d.forms["value"]
    parity = BY_NAME[name].parity
    return compare(f"({d.number}) mirror rule: {name} is {parity}", mirror(f), (-1 if parity == "odd" else 1) * f,
                   free(f), d.domains, seed=d.number)
