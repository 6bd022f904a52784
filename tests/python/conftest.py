# Shared fixtures of the Python module's tests: the CLI, small procedural meshes.
import os
import subprocess

import numpy as np
import pytest

CLI = os.environ.get("SYMREMESH_CLI", "")


def uv_sphere(rings=16, segments=24, radii=(1.0, 0.7, 0.5), bump=0.3):
    """A closed ellipsoid with a bump on +y, mirror-symmetric in x = 0 (and only there and z = 0)."""
    v = [(0.0, 0.0, radii[2]), (0.0, 0.0, -radii[2])]
    for i in range(1, rings):
        theta = np.pi * i / rings
        for j in range(segments):
            phi = 2 * np.pi * j / segments
            x, y, z = np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)
            r = 1.0 + bump * max(0.0, y) ** 3
            v.append((radii[0] * x * r, radii[1] * y * r, radii[2] * z * r))
    f = []
    ring = lambda i, j: 2 + (i - 1) * segments + j % segments
    for j in range(segments):
        f.append((0, ring(1, j), ring(1, j + 1)))
        f.append((1, ring(rings - 1, j + 1), ring(rings - 1, j)))
    for i in range(1, rings - 1):
        for j in range(segments):
            a, b, c, d = ring(i, j), ring(i, j + 1), ring(i + 1, j), ring(i + 1, j + 1)
            f.append((a, c, b))
            f.append((b, c, d))
    return np.array(v, dtype=np.float64), np.array(f, dtype=np.int64)


@pytest.fixture(scope="session")
def sphere():
    return uv_sphere()


@pytest.fixture(scope="session")
def cli():
    if not CLI or not os.path.exists(CLI):
        pytest.skip("SYMREMESH_CLI is not set to the built symremesh executable")
    return CLI


@pytest.fixture(scope="session")
def mask(tmp_path_factory, cli):
    """`symremesh generate mask --faces 4000 --no-gash`: a scan-like, mirror-symmetric mask."""
    path = tmp_path_factory.mktemp("mask") / "mask.ply"
    subprocess.run([cli, "generate", "mask", "--faces", "4000", "--no-gash", "-o", str(path)], check=True)
    return path
