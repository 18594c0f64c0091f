"""Shared fixtures: the hevsim command of the same build (HEVSIM_BIN, else
<repository>/build/hevsim) to compare the package with."""
import json
import os
import subprocess
import sys

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
try:
    import hevsim  # noqa: F401  (PYTHONPATH or an installed package)
except ImportError:  # the package beside the tests
    sys.path.insert(0, os.path.join(REPO, "python"))


def _bin():
    return os.environ.get("HEVSIM_BIN") or os.path.join(REPO, "build", "hevsim")


@pytest.fixture(scope="session")
def hevsim_bin():
    b = _bin()
    if not os.access(b, os.X_OK):
        pytest.skip("no hevsim binary (set HEVSIM_BIN): %s" % b)
    return b


@pytest.fixture(scope="session")
def cli_json(hevsim_bin):
    """cli_json("power-split", "--cycle", "udds", ...) -> the parsed
    output of `hevsim run ... --json`."""
    def call(*args):
        p = subprocess.run([hevsim_bin, "run", *args, "--json"], capture_output=True,
                           text=True, timeout=300)
        assert p.returncode == 0, p.stderr
        return json.loads(p.stdout)
    return call
