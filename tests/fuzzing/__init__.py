"""The fuzzer: generated Logo programs and widget messages (`generators`, `widget_cases`),
the oracle that judges one input (`oracle`), and the runner that runs batches in forked
worker processes, catches crashes and hangs, and minimizes what it finds (`runner`).

Used by tests/test_fuzz.py (a seeded sample) and bench/fuzz.py (the long run).
"""
