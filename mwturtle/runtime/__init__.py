"""The runtime: procedures, variables, primitives, and running compiled code."""
