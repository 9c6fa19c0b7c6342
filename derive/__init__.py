"""Build-time derivation of Irie & Ueda (1967): model, printed records, audit, emission.

Nothing here is imported at run time; ``python -m derive`` writes ``generated/``.
"""
