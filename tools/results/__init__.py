"""tools/make_results.py by role: data (reading doc/data), exponents (local slopes,
window fits, van Wyk's fit), rows (verdicts), deviations (the deviation sections),
figures, markdown (doc/results.md) and readme (doc/data/README.md)."""
