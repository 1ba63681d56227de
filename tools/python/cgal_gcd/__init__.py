"""Generalized cylinder decomposition (Zhou et al., SIGGRAPH Asia 2015) for Python.

The CGAL package's pipeline on numpy arrays::

    import cgal_gcd
    vertices, faces = cgal_gcd.read_mesh("chair.off")
    result = cgal_gcd.decompose(vertices, faces)
    result.labels            # the part of every face, an (m,) int64 array
    result.parts[0].axis     # the first part's axis, a (k, 3) array
    skeleton = cgal_gcd.extract_curve_skeleton(result)

Every run releases the GIL: other Python threads go on meanwhile. Ctrl-C stops a run
within a fraction of a second and raises KeyboardInterrupt. Parameters are in units of
the shape normalized to a bounding-box diagonal of 1; results are in the input's
coordinates. ``python3 -m cgal_gcd.batch`` runs a folder of meshes on a Dask cluster.
"""

import os

from ._core import Cancelled, Decomposition, Part
from . import _core

__all__ = [
    "Cancelled",
    "Decomposition",
    "Part",
    "approximate_shape",
    "decompose",
    "extract_curve_skeleton",
    "measure_approximation_errors",
    "read_mesh",
    "segmentation_metrics",
]


def _positive(name, value):
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        raise ValueError(f"{name} must be a positive int, not {value!r}")
    return value


def read_mesh(path, return_repairs=False):
    """Reads a polygon mesh or soup (``.off``, ``.obj``, ``.ply``, ``.stl`` or GOCAD's ``.ts``:
    the formats CGAL reads without a library of its own) and repairs it into the triangle
    mesh that :func:`decompose` takes, with CGAL's repairs (duplicate points merged,
    degenerate and duplicate polygons removed, a consistent orientation, polygons
    triangulated, borders stitched).

    Returns ``(vertices, faces)``: an (n, 3) float64 and an (m, 3) int64 array; with
    ``return_repairs=True``, ``(vertices, faces, repairs)``, ``repairs`` a list of what each
    repair changed. Raises FileNotFoundError for a missing file and ValueError for a file
    that is not a mesh of these formats.
    """
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise FileNotFoundError(2, "No such file", path)
    vertices, faces, repairs = _core._read_mesh(path)
    return (vertices, faces, repairs) if return_repairs else (vertices, faces)


def decompose(vertices, faces, samples=500, seed=1, tau=0.15, C=0.1, alpha=1.0, epsilon=0.005,
              overlapping=False, threads=None, progress=None, boundary_refinement=True,
              joint_pricing=True, joint_measurement=True, joint_parts=True, step_splitting=True,
              waist_splitting=True, inner_and_outer_walls=True):
    """Decomposes a triangle mesh into generalized cylinders, as
    ``CGAL::generalized_cylinder_decomposition()`` does.

    vertices: an (n, 3) array of real numbers; faces: an (m, 3) array of integers, each row
    three vertex indices, the faces making a consistently oriented manifold surface (open
    borders and several components are fine; :func:`read_mesh` repairs files that are not).
    Arrays that are C-contiguous float64 and int64 are read in place; others are converted
    once. The mesh is always copied into CGAL's Surface_mesh.

    samples: |Omega|, the surface samples; seed: their seed; tau: the cylindricity
    threshold of the local cylinders; C, alpha, epsilon: the cylindricity measure's axis
    cost, profile weight and tolerance; overlapping: the overlapping cover (paper section
    5.1) instead of the exact cover; threads: None for every core, else how many;
    progress: None, or a callable taking the fraction done (0 to 1, never decreasing, about
    every 0.1 s) that may return False to stop the run, which then raises
    :class:`Cancelled`; boundary_refinement: the graph cut that moves the part boundaries
    (beyond the paper); joint_pricing: whether a part pays for the joints it takes;
    joint_measurement: whether a part that chains cylinders through a joint is measured on
    sections cut across the joint too; joint_parts: whether a joint may be a part of its own
    (a region no cylinder describes, as a sphere; the paper's section 7); step_splitting:
    whether a part is cut where its profile steps (beyond the paper); waist_splitting: whether
    a part is cut at its waists, where it narrows and widens again (beyond the paper);
    inner_and_outer_walls: whether each local cylinder follows the wall its sample lies on,
    so that a hollow part's outer and inner walls are each described, and the part holds
    both (its ``inner_walls``; the paper's Figure 15).

    Returns a :class:`Decomposition`: ``labels``, the (m,) int64 part of every face, which
    the bindings hand over without a copy; ``parts``, a list of :class:`Part` (faces, axis,
    axis_control_points, control_sections, control_profiles, cylindricity, Es, Ev, ...);
    ``statistics``, a dict of the run's counts and seconds. The same input and seed give
    the same labels with any number of threads.

    Raises ValueError for input the package refuses, with its message.
    """
    if isinstance(samples, bool) or not isinstance(samples, int) or samples < 0:
        raise ValueError(f"samples must be a non-negative int, not {samples!r}")
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2**32:
        raise ValueError(f"seed must be an int in [0, 2**32), not {seed!r}")
    return _core._decompose(vertices, faces, samples, seed, float(tau), float(C), float(alpha),
                            float(epsilon), bool(overlapping), bool(boundary_refinement),
                            bool(joint_pricing), bool(joint_measurement), bool(joint_parts),
                            bool(step_splitting), bool(waist_splitting), bool(inner_and_outer_walls),
                            threads, progress)


def extract_curve_skeleton(decomposition):
    """The curve skeleton of a decomposition (paper section 6): each part's axis, moved to
    the middle of its cross-sections, joined where parts meet, and smoothed.

    Returns a dict: ``points`` (s, 3), ``edges`` (e, 2) indices into points, ``branches``
    (a list of index arrays, each a path between ends and junctions), ``mesh_vertices``
    (for each skeleton vertex, the mesh vertices nearest to it in its part).
    """
    if not isinstance(decomposition, Decomposition):
        raise TypeError("extract_curve_skeleton takes what cgal_gcd.decompose() returns")
    return _core._extract_curve_skeleton(decomposition)


def approximate_shape(decomposition, number_of_profiles=None, number_of_control_points=None):
    """The skeleton+profile approximation of a decomposition (paper section 6): each
    described part swept along its axis through its profiles, under a budget of profile
    curves #P and control points #C (by default 10 profiles per part with an axis and 10
    control points per profile).

    Returns a dict: ``vertices`` and ``faces`` of the approximation (a closed surface per
    part), and the counts ``cylinders`` (#G), ``profiles`` (#P), ``control_points`` (#C),
    ``requested_profiles``, ``requested_control_points`` and ``parts_left_out``.
    """
    if not isinstance(decomposition, Decomposition):
        raise TypeError("approximate_shape takes what cgal_gcd.decompose() returns")
    if number_of_profiles is not None:
        _positive("number_of_profiles", number_of_profiles)
    if number_of_control_points is not None:
        _positive("number_of_control_points", number_of_control_points)
    return _core._approximate_shape(decomposition, number_of_profiles, number_of_control_points)


def measure_approximation_errors(vertices, faces, approximation_vertices, approximation_faces,
                                 samples=100000, seed=1):
    """The errors of an approximation as the paper's Table 2 gives them, in percent of the
    original's bounding-box diagonal: ``hausdorff`` (H, symmetric), ``M12`` (the mean
    distance from the original to the approximation) and ``M21`` (back), the means over
    ``samples`` points of each surface."""
    _positive("samples", samples)
    return _core._measure_approximation_errors(vertices, faces, approximation_vertices,
                                               approximation_faces, samples, seed)


def segmentation_metrics(vertices, faces, labels, humans):
    """The Princeton Segmentation Benchmark's metrics of ``labels`` (one per face) against
    the reference segmentations ``humans`` (a list of label arrays), each the mean over the
    references, as the project's psb_benchmark computes them: ``rand_index_error``
    (1 - Rand index), ``hamming``, ``missing_rate`` (Rm), ``false_alarm_rate`` (Rf), ``gce``,
    ``lce``, ``cut_discrepancy`` (NaN when no pair has a cut) and ``references``."""
    import numpy

    return _core._segmentation_metrics(vertices, faces, numpy.asarray(labels),
                                       [numpy.asarray(h) for h in humans])
