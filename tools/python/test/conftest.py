"""Shared fixtures: the bundled meshes (GCD_DATA_DIR) and the gcd tool (GCD_TOOL), which
ctest passes (tools/python/CMakeLists.txt)."""

import os
import pathlib

import numpy
import pytest

import cgal_gcd


@pytest.fixture(scope="session")
def data_dir():
    return pathlib.Path(os.environ.get("GCD_DATA_DIR", pathlib.Path(__file__).parents[3] / "data"))


@pytest.fixture(scope="session")
def t_junction(data_dir):
    """(vertices, faces) of the bundled T junction: a bar and a stem, 8,178 faces."""
    return cgal_gcd.read_mesh(data_dir / "t_junction.off")


@pytest.fixture(scope="session")
def t_junction_decomposition(t_junction):
    return cgal_gcd.decompose(*t_junction)


@pytest.fixture(scope="session")
def ground_truth(data_dir):
    return numpy.loadtxt(data_dir / "t_junction_ground_truth.seg", dtype=numpy.int64)


@pytest.fixture(scope="session")
def gcd_tool():
    tool = os.environ.get("GCD_TOOL")
    if not tool:
        pytest.skip("GCD_TOOL is not set: the gcd tool was not built")
    return tool
