"""tools/make_results.py by role: data (reading doc/data), rows (verdicts),
figures, markdown (doc/results.md) and readme (doc/data/README.md)."""
