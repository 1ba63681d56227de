#!/usr/bin/python3
"""Summarizes a run of scripts/applications_suite.sh: OUT/skeleton.csv and
OUT/approximation.csv into OUT/README.md (Markdown tables, medians and means)."""

import csv
import statistics
import sys
from pathlib import Path

# The paper's Table 2 and Figure 24, for the model nearest to each kind of ours:
# (paper model, approximation I (#G, #P, #C, H, M12, M21), approximation II (same)).
PAPER = {
    "1.off": ("human", "Dancer", (10, 54, 540, 0.939, 0.096, 0.096), (10, 27, 108, 1.615, 0.294, 0.274)),
    "381.off": ("four-legged animal", "Wolf", (10, 55, 550, 1.469, 0.148, 0.15), (10, 27, 110, 2.799, 0.383, 0.365)),
    "101.off": ("chair", "Chair", (12, 35, 350, 1.358, 0.156, 0.157), (12, 17, 70, 2.102, 0.382, 0.369)),
    "141.off": ("table", "Table (Fig. 24)", (None, 40, 400, 0.884, 0.073, 0.109), None),
    "221.off": ("fish", "Fish", (3, 12, 120, 2.555, 0.288, 0.332), (3, 6, 24, 9.057, 0.739, 0.624)),
    "361.off": ("vase", "Vase", (9, 120, 1200, 2.871, 0.288, 0.279), (9, 40, 240, 1.487, 0.222, 0.217)),
    "241.off": ("bird", "Flamingo", (4, 40, 400, 2.454, 0.112, 0.126), (4, 20, 80, 2.455, 0.299, 0.354)),
}


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def number(value):
    try:
        return float(value)
    except (TypeError, ValueError):
        return None


def skeleton_section(rows):
    done = [r for r in rows if r.get("faces") != "failed" and number(r.get("skeleton_vertices")) is not None]
    failed = [r["model"] for r in rows if r not in done]
    ours_connected = sum(1 for r in done if r["skeleton_components"] == r["mesh_components"])
    mcf_ok = [r for r in done if r["mcf_status"] == "ok" and number(r["mcf_vertices"])]
    mcf_connected = sum(1 for r in mcf_ok if r["mcf_components"] == r["mesh_components"])

    def med(key, subset):
        values = [number(r[key]) for r in subset if number(r[key]) is not None]
        return statistics.median(values) if values else float("nan")

    def mean(key, subset):
        values = [number(r[key]) for r in subset if number(r[key]) is not None]
        return statistics.mean(values) if values else float("nan")

    whole = [number(r["decomposition_seconds"]) + number(r["skeleton_seconds"]) for r in done]
    lines = [
        "## Curve skeleton, all models",
        "",
        f"{len(rows)} models: {len(done)} skeletons extracted, {len(failed)} failed"
        + (f" ({', '.join(failed)})" if failed else "") + ".",
        "",
        "| | ours (from the decomposition) | CGAL's mean curvature flow |",
        "| --- | --- | --- |",
        f"| models with a skeleton | {len(done)} | {len(mcf_ok)} (others threw or gave none) |",
        f"| one connected skeleton per mesh component | {ours_connected} of {len(done)} | {mcf_connected} of {len(mcf_ok)} |",
        f"| median seconds | {med('skeleton_seconds', done):.3f} extraction; {statistics.median(whole):.3f} with the decomposition | {med('mcf_seconds', mcf_ok):.3f} |",
        f"| mean seconds | {mean('skeleton_seconds', done):.3f} extraction; {statistics.mean(whole):.3f} with the decomposition | {mean('mcf_seconds', mcf_ok):.3f} |",
        f"| median branches | {med('skeleton_branches', done):.0f} | {med('mcf_branches', mcf_ok):.0f} |",
        f"| mean centredness (1 = in the middle) | {mean('skeleton_centredness', done):.3f} | {mean('mcf_centredness', mcf_ok):.3f} |",
        "",
        "Centredness: for each skeleton vertex, its distance to the surface over the mean distance",
        "to the mesh vertices it stands for, averaged over the mesh vertices. Each model runs in a",
        "fresh process, ours and the peer one after the other in it, so under the same load.",
        "",
    ]
    return lines


def approximation_section(rows):
    lines = [
        "## Our Table 2: skeleton+profile approximation beside variational shape approximation and MCF axes",
        "",
        "Errors in percent of the bounding-box diagonal. Approximation I: #P as the paper's nearest",
        "model, #C = 10 #P; II: half the profiles, a fifth of the control points. VSA: CGAL's",
        "`Variational_shape_approximation` with at most 2 #C / 3 anchors (an anchor is three",
        "scalars, a control point two), the most proxies that stay within that. MCF axes: the",
        "paper's Figure 24 peer, the same approximation with the same budget along the branches",
        "of CGAL's mean curvature flow skeleton, each branch a part of the skeleton-driven",
        "segmentation (a face goes to the branch its vertices contracted to); its #G, #P and #C",
        "are as built (at least one profile per part, so #P may pass the budget). CGAL's flow",
        "does not give the same skeleton from run to run of the same binary (model 141: 527 and",
        "547 skeleton vertices in two runs): its result follows the allocations made before it",
        "(`benchmark/README.md`), so the MCF-axes figures move between runs of this suite; ours",
        "and VSA's do not.",
        "",
        "| model | kind | | #G | #P | #C | H | M12 | M21 | VSA anchors | VSA H | VSA M12 | VSA M21 "
        "| MCF axes #G/#P/#C | MCF axes H | MCF axes M12 | MCF axes M21 | paper (#G/#P/#C: H, M12, M21) |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for r in rows:
        kind, paper_model, first, second = PAPER.get(r["model"], ("", "", None, None))
        paper = first if r["approximation"] == "I" else second
        paper_text = (
            f"{paper_model} {paper[0] or '-'}/{paper[1]}/{paper[2]}: {paper[3]}, {paper[4]}, {paper[5]}" if paper else ""
        )
        lines.append(
            f"| {r['model']} | {kind} | {r['approximation']} | {r['cylinders']} | {r['profiles']} | {r['control_points']} "
            f"| {r['H']} | {r['M12']} | {r['M21']} | {r['vsa_anchors']} | {r['vsa_H']} | {r['vsa_M12']} | {r['vsa_M21']} "
            f"| {r.get('mcf_axes_cylinders', '')}/{r.get('mcf_axes_profiles', '')}/{r.get('mcf_axes_control_points', '')} "
            f"| {r.get('mcf_axes_H', '')} | {r.get('mcf_axes_M12', '')} | {r.get('mcf_axes_M21', '')} "
            f"| {paper_text} |"
        )
    lines.append("")
    return lines


def main(out):
    out = Path(out)
    lines = ["# The paper's applications on the Princeton Segmentation Benchmark", "",
             "Made by `scripts/applications_suite.sh`; do not edit.", ""]
    if (out / "skeleton.csv").exists():
        lines += skeleton_section(read(out / "skeleton.csv"))
    if (out / "approximation.csv").exists():
        lines += approximation_section(read(out / "approximation.csv"))
    (out / "README.md").write_text("\n".join(lines))
    print(f"wrote {out / 'README.md'}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "benchmark/results/applications")
