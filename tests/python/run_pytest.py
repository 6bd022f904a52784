"""Runs pytest on the given test files for ctest: exit 77 (ctest's skip) with the reason where numpy
or pytest is missing, or where every test skipped itself (e.g. no `blender`)."""
import sys

try:
    import numpy  # noqa: F401
    import pytest
except ImportError as e:
    print("skipped: the Python module's tests need %s (scripts/bootstrap installs python3-numpy and "
          "python3-pytest)" % e.name)
    sys.exit(77)


class Outcomes:
    def __init__(self):
        self.ran = 0
        self.skipped = 0

    def pytest_runtest_logreport(self, report):
        if report.when == "call":
            self.ran += 1
        if report.skipped:
            self.skipped += 1


# Guarded: the Dask tests' worker processes are spawned, and a spawned process imports this file.
if __name__ == "__main__":
    outcomes = Outcomes()
    code = pytest.main(["-q", "-rs", "-p", "no:cacheprovider", *sys.argv[1:]], plugins=[outcomes])
    if code == 0 and outcomes.ran == 0 and outcomes.skipped > 0:
        sys.exit(77)
    sys.exit(int(code))
