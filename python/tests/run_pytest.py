"""Runs pytest on one test file for ctest: exit 77 (ctest's skip) when this
Python lacks pytest or numpy, else pytest's own exit status."""
import sys


def main() -> int:
    try:
        import numpy  # noqa: F401
        import pytest
    except ImportError as e:  # pragma: no cover
        print(f"skipped: {e} (install python3-pytest and python3-numpy: bash tools/build.sh deps)")
        return 77
    # Debian 12's distributed (2022.12) calls a tornado API tornado deprecates: not ours.
    return pytest.main(["-q", "-p", "no:cacheprovider", "-W", "ignore:make_current is deprecated:DeprecationWarning",
                        *sys.argv[1:]])


if __name__ == "__main__":  # a LocalCluster's workers are processes that import this file again
    sys.exit(main())
