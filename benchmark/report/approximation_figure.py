#!/usr/bin/env python3
"""The manual's picture of skeleton+profile approximations: each PSB model, then its
approximations, each part (a connected component of the approximation) in its colour, in
the view make_report.py draws the segmentations in.

  approximation_figure.py OUT.png PSB_ROOT "MODEL;APPROXIMATION.off[=TITLE];..." ...

Each argument after PSB_ROOT is a row: a model's id, then the approximations to draw
beside it, separated by semicolons (`scripts/applications_suite.sh` does not keep them;
make them with the approximate_shape example)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from make_report import draw_segmentation, read_off, view_frame  # noqa: E402


def components(faces, vertex_count):
    """The connected component of each face, by shared vertices."""
    parent = list(range(vertex_count))

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for face in faces:
        for v in face[1:]:
            ra, rb = find(face[0]), find(v)
            if ra != rb:
                parent[ra] = rb
    return np.array([find(face[0]) for face in faces])


def main():
    out, root, rows = sys.argv[1], sys.argv[2], sys.argv[3:]
    rows = [row.split(";") for row in rows]
    columns = max(len(row) for row in rows)
    fig, axes = plt.subplots(len(rows), columns, figsize=(3.4 * columns, 3.8 * len(rows)), squeeze=False)
    for r, row in enumerate(rows):
        model, approximations = row[0], row[1:]
        points, faces = read_off(os.path.join(root, "off", f"{model}.off"))
        faces = np.array(faces)
        centred, frame = view_frame(points)
        centre = points.mean(axis=0)
        draw_segmentation(axes[r][0], centred @ frame.T, faces, np.zeros(len(faces), int), f"{model}.off")
        for c, item in enumerate(approximations):
            path, _, title = item.partition("=")
            title = title or os.path.basename(path)
            approximation_points, approximation_faces = read_off(path)
            approximation_faces = np.array(approximation_faces)
            draw_segmentation(axes[r][c + 1], (approximation_points - centre) @ frame.T, approximation_faces,
                              components(approximation_faces, len(approximation_points)), title)
            axes[r][c + 1].set_xlim(axes[r][0].get_xlim())
            axes[r][c + 1].set_ylim(axes[r][0].get_ylim())
        for c in range(len(approximations) + 1, columns):
            axes[r][c].axis("off")
    fig.tight_layout()
    fig.savefig(out, dpi=60)


if __name__ == "__main__":
    main()
