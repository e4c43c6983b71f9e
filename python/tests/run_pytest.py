"""Runs pytest on one test file for ctest: exit 77 (ctest's skip) when this
Python lacks pytest or numpy, else pytest's own exit status."""
import sys

try:
    import numpy  # noqa: F401
    import pytest
except ImportError as e:  # pragma: no cover
    print(f"skipped: {e} (install python3-pytest and python3-numpy: bash tools/build.sh deps)")
    sys.exit(77)

sys.exit(pytest.main(["-q", "-p", "no:cacheprovider", *sys.argv[1:]]))
