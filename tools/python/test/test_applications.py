"""The applications from Python: the curve skeleton, the approximation and its errors, the
same as the gcd tool's; and the benchmark's metrics against an independent computation."""

import json
import subprocess

import numpy
import pytest

import cgal_gcd
from test_decompose import rand_index_error


def test_the_skeleton_of_a_t_junction_has_one_junction(t_junction, t_junction_decomposition):
    skeleton = cgal_gcd.extract_curve_skeleton(t_junction_decomposition)
    points, edges = skeleton["points"], skeleton["edges"]
    assert points.shape[1] == 3 and edges.shape[1] == 2 and edges.max() < len(points)
    degree = numpy.bincount(edges.ravel(), minlength=len(points))
    assert (degree >= 3).sum() == 1 and (degree == 1).sum() == 3
    assert len(skeleton["branches"]) == 3
    # every mesh vertex stands for one skeleton vertex
    mapped = numpy.concatenate(skeleton["mesh_vertices"])
    assert len(mapped) == len(numpy.unique(mapped)) == len(t_junction[0])


def test_the_skeleton_is_the_tools(tmp_path, data_dir, gcd_tool, t_junction_decomposition):
    subprocess.run([gcd_tool, "--quiet", "skeleton", str(data_dir / "t_junction.off"), "-o", str(tmp_path / "s.txt")],
                   check=True)
    lines = (tmp_path / "s.txt").read_text().splitlines()
    skeleton = cgal_gcd.extract_curve_skeleton(t_junction_decomposition)
    assert len(lines) == len(skeleton["branches"])
    for line, branch in zip(lines, skeleton["branches"]):
        values = numpy.array(line.split(), dtype=float)
        assert int(values[0]) == len(branch)
        numpy.testing.assert_allclose(values[1:].reshape(-1, 3), skeleton["points"][branch], rtol=0, atol=1e-12)


def test_the_approximation_and_its_errors_are_the_tools(tmp_path, data_dir, gcd_tool, t_junction,
                                                        t_junction_decomposition):
    tool = subprocess.run([gcd_tool, "--json", "approximate", str(data_dir / "t_junction.off"), "-o",
                           str(tmp_path / "a.off"), "--profiles", "12", "--control-points", "96"],
                          check=True, capture_output=True, text=True)
    expected = json.loads(tool.stdout)
    approximation = cgal_gcd.approximate_shape(t_junction_decomposition, number_of_profiles=12,
                                               number_of_control_points=96)
    for count in ("cylinders", "profiles", "control_points", "parts_left_out"):
        assert approximation[count] == expected[count], count
    errors = cgal_gcd.measure_approximation_errors(*t_junction, approximation["vertices"], approximation["faces"])
    assert errors["hausdorff"] == pytest.approx(expected["hausdorff_percent"], rel=1e-9)
    assert errors["M12"] == pytest.approx(expected["M12_percent"], rel=1e-9)
    assert errors["M21"] == pytest.approx(expected["M21_percent"], rel=1e-9)
    assert 0 < errors["M12"] <= errors["hausdorff"] < 10


def test_the_default_budget_is_ten_profiles_per_part(t_junction_decomposition):
    approximation = cgal_gcd.approximate_shape(t_junction_decomposition)
    assert approximation["requested_profiles"] == 10 * approximation["cylinders"]


def test_the_applications_refuse_what_is_not_a_decomposition(t_junction_decomposition):
    with pytest.raises(TypeError):
        cgal_gcd.extract_curve_skeleton(None)
    with pytest.raises(ValueError, match="number_of_profiles"):
        cgal_gcd.approximate_shape(t_junction_decomposition, number_of_profiles=0)


def test_the_metrics_against_an_independent_rand_index(t_junction, t_junction_decomposition, ground_truth):
    labels = t_junction_decomposition.labels
    same = cgal_gcd.segmentation_metrics(*t_junction, labels, [labels])
    assert same["rand_index_error"] == 0 and same["hamming"] == 0 and same["references"] == 1
    one_part = numpy.zeros_like(labels)
    metrics = cgal_gcd.segmentation_metrics(*t_junction, one_part, [ground_truth, labels])
    expected = (rand_index_error(one_part, ground_truth) + rand_index_error(one_part, labels)) / 2
    assert metrics["rand_index_error"] == pytest.approx(expected, rel=1e-12)
    assert metrics["references"] == 2 and numpy.isnan(metrics["cut_discrepancy"])
    with pytest.raises(ValueError, match="labels for"):
        cgal_gcd.segmentation_metrics(*t_junction, labels[:-1], [labels])
