#!/usr/bin/env bash
# Print the path of a python3 that can `import numpy, matplotlib`.
# Usage: py=$(tools/find-python.sh) && "$py" tools/analysis.py ...
# Order: $FIBERFRIC_PYTHON, each python3 on PATH, /usr/bin/python3 (Debian).
set -eu
. "$(dirname "$0")/common.sh"
fiberfric_find_python
