"""Analyses: scenario (validated) -> sections of the results dictionary.

One module per analysis; each calls the physics core in reportgen.models and
returns plain data (SI). reportgen.compute assembles them.
"""
