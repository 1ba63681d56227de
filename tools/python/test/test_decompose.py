"""cgal_gcd.decompose() and read_mesh(): the same labels as the C++ tool, the parts' fields,
the conversions of the input arrays, and the errors."""

import subprocess

import numpy
import pytest

import cgal_gcd


def rand_index_error(a, b):
    """1 - Rand index, from its definition over face pairs (independent of the package's)."""
    pairs = lambda n: n * (n - 1) / 2
    _, joint = numpy.unique(numpy.stack([a, b]), axis=1, return_counts=True)
    _, sizes_a = numpy.unique(a, return_counts=True)
    _, sizes_b = numpy.unique(b, return_counts=True)
    return (pairs(sizes_a).sum() + pairs(sizes_b).sum() - 2 * pairs(joint).sum()) / pairs(len(a))


@pytest.mark.parametrize("mesh, options", [("t_junction.off", []), ("elbow.off", []),
                                           ("t_junction.off", ["--samples", "300", "--seed", "7"]),
                                           ("t_junction.off", ["--overlapping"])])
def test_the_labels_are_those_of_the_cpp_tool(tmp_path, data_dir, gcd_tool, mesh, options):
    subprocess.run([gcd_tool, "--quiet", "decompose", str(data_dir / mesh), "-o", str(tmp_path / "cpp"), *options],
                   check=True)
    cpp = numpy.loadtxt(tmp_path / "cpp.seg", dtype=numpy.int64)
    keywords = {"samples": 300, "seed": 7} if "--samples" in options else {}
    python = cgal_gcd.decompose(*cgal_gcd.read_mesh(data_dir / mesh), overlapping="--overlapping" in options,
                                **keywords)
    numpy.testing.assert_array_equal(python.labels, cpp)


def test_the_t_junction_comes_out_as_its_bar_and_stem(t_junction_decomposition, ground_truth):
    assert len(t_junction_decomposition) == 2
    assert rand_index_error(t_junction_decomposition.labels, ground_truth) < 0.03


def test_the_parts_describe_the_labels(t_junction, t_junction_decomposition):
    vertices, faces = t_junction
    result = t_junction_decomposition
    assert result.labels.shape == (len(faces),) and result.labels.dtype == numpy.int64
    assert result.statistics["parts"] == len(result.parts) == len(set(result.labels.tolist()))
    covered = numpy.zeros(len(faces), dtype=bool)
    for part in result.parts:
        assert (result.labels[part.faces] == part.part).all()
        covered[part.faces] = True
        if part.is_measured:
            assert part.axis.ndim == 2 and part.axis.shape[1] == 3 and len(part.axis) >= 2
            assert numpy.isfinite(part.cylindricity) and part.Es == part.straightness
            assert part.axis_control_points.max() < len(part.axis)
            assert len(part.control_profiles) == len(part.control_sections) > 0
            assert all(p.ndim == 2 and p.shape[1] == 2 for p in part.control_profiles)
            # the axis lies inside the mesh's bounding box
            assert (part.axis >= vertices.min(axis=0) - 1e-9).all() and (part.axis <= vertices.max(axis=0) + 1e-9).all()
    assert covered.all()
    assert result.statistics["total_seconds"] > 0


def test_the_labels_are_handed_over_without_a_copy(t_junction_decomposition):
    labels = t_junction_decomposition.labels
    assert not labels.flags.owndata and labels.base is not None


def test_any_thread_count_gives_the_same_labels(t_junction, t_junction_decomposition):
    for threads in (1, 2):
        numpy.testing.assert_array_equal(cgal_gcd.decompose(*t_junction, threads=threads).labels,
                                         t_junction_decomposition.labels)


def test_other_dtypes_and_layouts_give_the_same_labels(t_junction, t_junction_decomposition):
    vertices, faces = t_junction
    converted = cgal_gcd.decompose(numpy.asfortranarray(vertices), faces.astype(numpy.int32)[:, :])
    numpy.testing.assert_array_equal(converted.labels, t_junction_decomposition.labels)
    sliced = cgal_gcd.decompose(numpy.hstack([vertices, vertices])[:, :3], faces.astype(numpy.uint64))
    numpy.testing.assert_array_equal(sliced.labels, t_junction_decomposition.labels)


def test_the_seed_changes_the_samples_not_the_parts(t_junction):
    result = cgal_gcd.decompose(*t_junction, seed=5)
    assert len(result) == 2 and result.statistics["samples"] == 500


TETRAHEDRON = (numpy.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]),
               numpy.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]))


@pytest.mark.parametrize("vertices, faces, message", [
    (numpy.zeros((4, 2)), TETRAHEDRON[1], "vertices must be an \\(n, 3\\) array"),
    (TETRAHEDRON[0], TETRAHEDRON[1].astype(float), "faces must hold integers"),
    (TETRAHEDRON[0], TETRAHEDRON[1] + 1, "names vertex 4, not one of the 4 vertices"),
    (TETRAHEDRON[0], -TETRAHEDRON[1], "names vertex -2"),
    (TETRAHEDRON[0], numpy.array([[0, 1, 1]]), "names a vertex twice"),
    (TETRAHEDRON[0], numpy.zeros((0, 3), dtype=int), "faces is empty"),
    (numpy.where(TETRAHEDRON[0] == 1, numpy.nan, TETRAHEDRON[0]), TETRAHEDRON[1], "not finite"),
    (TETRAHEDRON[0], numpy.array([[0, 1, 2], [0, 1, 3], [0, 1, 2]]), "consistently oriented manifold"),
    (numpy.array(["a", "b", "c"] * 4).reshape(4, 3), TETRAHEDRON[1], "real numbers"),
])
def test_bad_arrays_raise_value_error(vertices, faces, message):
    with pytest.raises(ValueError, match=message):
        cgal_gcd.decompose(vertices, faces)


def test_the_package_refusals_raise_value_error_with_its_message(t_junction):
    with pytest.raises(ValueError, match="Cylindricity_measure: a parameter is out of its range"):
        cgal_gcd.decompose(*t_junction, C=-1.)
    with pytest.raises(ValueError, match="number_of_samples must be at least 1"):
        cgal_gcd.decompose(*t_junction, samples=0)
    point = numpy.array([[1., 2, 3]] * 3)
    with pytest.raises(ValueError, match="no extent"):
        cgal_gcd.decompose(point, numpy.array([[0, 1, 2]]))
    with pytest.raises(ValueError, match="samples"):
        cgal_gcd.decompose(*t_junction, samples=-3)
    with pytest.raises(ValueError, match="threads"):
        cgal_gcd.decompose(*t_junction, threads=0)
    with pytest.raises(TypeError, match="threads"):
        cgal_gcd.decompose(*t_junction, threads=True)
    with pytest.raises(TypeError, match="progress"):
        cgal_gcd.decompose(*t_junction, progress=3)


def write_obj(path, vertices, faces):
    with open(path, "w") as out:
        out.writelines(f"v {x!r} {y!r} {z!r}\n" for x, y, z in vertices)
        out.writelines(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in faces)


def write_ply(path, vertices, faces):
    with open(path, "w") as out:
        out.write(f"ply\nformat ascii 1.0\nelement vertex {len(vertices)}\nproperty double x\nproperty double y\n"
                  f"property double z\nelement face {len(faces)}\nproperty list uchar int vertex_indices\nend_header\n")
        out.writelines(f"{x!r} {y!r} {z!r}\n" for x, y, z in vertices)
        out.writelines(f"3 {a} {b} {c}\n" for a, b, c in faces)


def write_binary_stl(path, vertices, faces):
    triangles = vertices[faces].astype(numpy.float32)
    record = numpy.zeros(len(faces), dtype=[("normal", "<f4", 3), ("points", "<f4", (3, 3)), ("attribute", "<u2")])
    record["points"] = triangles
    with open(path, "wb") as out:
        out.write(b"\0" * 80 + numpy.uint32(len(faces)).tobytes() + record.tobytes())


def write_gocad(path, vertices, faces):
    with open(path, "w") as out:
        out.write("GOCAD TSurf 1\nHEADER {\nname:mesh\n}\nTFACE\n")
        out.writelines(f"VRTX {i} {x!r} {y!r} {z!r}\n" for i, (x, y, z) in enumerate(vertices))
        out.writelines(f"TRGL {a} {b} {c}\n" for a, b, c in faces)
        out.write("END\n")


@pytest.mark.parametrize("writer, suffix", [(write_obj, ".obj"), (write_ply, ".ply"), (write_gocad, ".ts")])
def test_read_mesh_reads_indexed_formats_as_written(tmp_path, t_junction, writer, suffix):
    vertices, faces = t_junction
    writer(tmp_path / ("mesh" + suffix), vertices, faces)
    read_vertices, read_faces = cgal_gcd.read_mesh(tmp_path / ("mesh" + suffix))
    numpy.testing.assert_array_equal(read_vertices, vertices)
    numpy.testing.assert_array_equal(read_faces, faces)


def test_read_mesh_merges_the_points_of_an_stl_soup(tmp_path, t_junction):
    vertices, faces = t_junction
    write_binary_stl(tmp_path / "mesh.stl", vertices, faces)
    read_vertices, read_faces, repairs = cgal_gcd.read_mesh(tmp_path / "mesh.stl", return_repairs=True)
    assert len(read_faces) == len(faces) and len(read_vertices) == len(vertices)
    assert numpy.allclose(numpy.sort(read_vertices, axis=0), numpy.sort(vertices, axis=0), atol=1e-6)
    assert isinstance(repairs, list)  # CGAL's STL reader merges the points of the soup itself
    assert len(cgal_gcd.decompose(read_vertices, read_faces)) == 2


def test_read_mesh_errors(tmp_path):
    with pytest.raises(FileNotFoundError):
        cgal_gcd.read_mesh(tmp_path / "missing.off")
    (tmp_path / "bad.off").write_text("OFF\n3 1 0\n0 0 0\n")
    with pytest.raises(ValueError, match="bad.off"):
        cgal_gcd.read_mesh(tmp_path / "bad.off")
    (tmp_path / "mesh.xyz").write_text("0 0 0\n")
    with pytest.raises(ValueError, match="does not end with"):
        cgal_gcd.read_mesh(tmp_path / "mesh.xyz")
