"""The SymPy model of the paper, one module per section, built from the text's definitions."""
