"""The benchmarks: `python -m benchmarks` runs them all (one JSON line at the end); each bench_*.py also runs alone.

Never timed tests: the figures are medians, quoted in the README with the machine they came from.
"""
