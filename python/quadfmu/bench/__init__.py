"""Benchmarks: follow-bench over scene families, the timing comparisons with fmpy's floor and
rotorpy, and the agreement of the five ways to run the loop."""
