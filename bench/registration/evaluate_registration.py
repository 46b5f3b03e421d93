#!/usr/bin/python3
"""One evaluator for every registration result of the real pairs: ours, Open3D's and the
published references, each scored by the same code.

Reads EXPORT_DIR/manifest.json (bench_registration --export: the pairs, their full-resolution
clouds, initial guesses, every reference the data's README lists, and our results) and
EXPORT_DIR/open3d_results.json (open3d_icp.py --save). For every transform T_target_source:

1. its error against each reference: rotation angle of inv(T_ref) T and the norm of its
   translation (deg / cm), both rotations first projected onto SO(3) (rigid());
2. a reference-free measure: the full-resolution source (not downsampled) moved by T against the
   full-resolution target, and the full-resolution target moved by T^-1 against the source, the
   two directions pooled. Each moved point is paired with its nearest point of the other cloud;
   the overlap is the pairs closer than tau (stated per pair: the pair's voxel size, the
   resolution it is registered at) whose fixed point has a planar neighbourhood (its 20 nearest
   points in its own cloud: lambda_min / sum <= 0.05 and lambda_mid / lambda_max >= 0.05, fixed
   before any result was looked at); for them the point-to-plane distance |n . (T p - q)| is
   taken. Reported: the share of all points in the overlap, the median and the 90 % trimmed mean
   (mean of the smallest 90 %) of the distances, and the truncated mean over all points
   (min(distance, tau), tau for a point without a pair), in mm. Lower is better (the share:
   higher); the references are scored too, which shows how finely the measure separates
   transforms.

Nearest neighbours come from Open3D's core.nns (a k-d tree, exact); the normals and distances
are numpy, here. Nothing in it depends on which method produced a transform.

usage: /usr/bin/python3 evaluate_registration.py EXPORT_DIR
"""
import json
import math
import os
import sys

import numpy as np
import open3d as o3d

NEIGHBOURS = 20
MAX_SURFACE_VARIATION = 0.05
MIN_PLANARITY = 0.05  # lambda_mid / lambda_max: below it the neighbourhood is a line
TRIM = 0.9


def load(path):
    return np.loadtxt(path, ndmin=2)


def nearest(target_tensor_index, points, k):
    indices, distances2 = target_tensor_index.knn_search(o3d.core.Tensor(points), k)
    return indices.numpy().astype(np.int64), distances2.numpy()


def target_normals(target, index):
    """Unit normals of the full-resolution target (zero where the neighbourhood is not planar)."""
    neighbours, _ = nearest(index, target, NEIGHBOURS)
    local = target[neighbours] - target[neighbours].mean(axis=1, keepdims=True)
    covariance = np.einsum("nki,nkj->nij", local, local) / NEIGHBOURS
    eigenvalues, eigenvectors = np.linalg.eigh(covariance)  # ascending
    total = eigenvalues.sum(axis=1)
    planar = (eigenvalues[:, 0] <= MAX_SURFACE_VARIATION * total) & \
             (eigenvalues[:, 1] >= MIN_PLANARITY * eigenvalues[:, 2]) & (total > 0)
    normals = eigenvectors[:, :, 0]
    normals[~planar] = 0.0
    return normals, planar


def rigid(T):
    """T with its rotation projected onto SO(3): the published references are printed to six
    digits, about 1e-6 from orthonormal, which shifts an acos-of-trace angle by up to 0.006 deg."""
    u, _, vt = np.linalg.svd(T[:3, :3])
    out = np.array(T, dtype=float)
    out[:3, :3] = u @ np.diag([1.0, 1.0, np.linalg.det(u @ vt)]) @ vt
    return out


def pose_error(reference, estimate):
    """Rotation angle (deg, from the axis-angle's sine and cosine) and translation (cm) of
    rigid(reference)^-1 rigid(estimate)."""
    delta = np.linalg.inv(rigid(reference)) @ rigid(estimate)
    R = delta[:3, :3]
    sine = 0.5 * np.linalg.norm([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    cosine = 0.5 * (np.trace(R) - 1.0)
    return math.degrees(math.atan2(sine, cosine)), 100.0 * np.linalg.norm(delta[:3, 3])


class Cloud:
    """A full-resolution cloud with its k-d tree and its normals."""

    def __init__(self, points):
        self.points = points
        self.index = o3d.core.nns.NearestNeighborSearch(o3d.core.Tensor(points))
        self.index.knn_index()
        self.normals, self.planar = target_normals(points, self.index)


def residuals(T, moving, fixed, tau):
    """Point-to-plane distances (m) of the `moving` points moved by T against `fixed`, for the
    pairs closer than tau whose fixed point is planar; and how many points were moved."""
    moved = moving.points @ T[:3, :3].T + T[:3, 3]
    idx, d2 = nearest(fixed.index, moved, 1)
    idx, d2 = idx[:, 0], d2[:, 0]
    within = (d2 <= tau * tau) & fixed.planar[idx]
    q = idx[within]
    return np.abs(np.einsum("ni,ni->n", moved[within] - fixed.points[q], fixed.normals[q]))


def overlap_measure(T, source, target, tau):
    """Both directions pooled: the source moved by T against the target and the target moved by
    T^-1 against the source (so neither cloud's sampling decides alone which pairs count).
    Returns the overlap share, the median and the trimmed mean (mm) of the distances, and the
    truncated mean (mm): every point counts, min(distance, tau), tau when it has no pair."""
    r = np.concatenate([residuals(T, source, target, tau),
                        residuals(np.linalg.inv(T), target, source, tau)])
    n = len(source.points) + len(target.points)
    r.sort()
    kept = r[: max(1, int(TRIM * r.size))]
    truncated = (r.sum() + tau * (n - r.size)) / n
    return r.size / n, 1e3 * np.median(r), 1e3 * kept.mean(), 1e3 * truncated


def transforms_of(case, open3d_results):
    rows = [("initial guess", np.asarray(case["guess"], dtype=float))]
    for label, T in case.get("ours", {}).items():
        rows.append(("ours, " + label, np.asarray(T, dtype=float)))
    for label, T in open3d_results.get(case["name"], {}).items():
        rows.append(("Open3D, %s, fixed d" % label, np.asarray(T, dtype=float)))
    for ref in case["references"]:
        rows.append(("reference: " + ref["name"], np.asarray(ref["T"], dtype=float)))
    return rows


def evaluate_pair(directory, case, open3d_results):
    source = Cloud(load(os.path.join(directory, case["source_full"])))
    target = Cloud(load(os.path.join(directory, case["target_full"])))
    tau = case["voxel_m"]
    refs = case["references"]
    print("\n### %s: %d source / %d target points (full resolution; %d / %d planar), "
          "tau = %.2f m\n" % (case["name"], len(source.points), len(target.points),
                               source.planar.sum(), target.planar.sum(), tau))
    print("| transform | " + " | ".join("vs " + r["name"] for r in refs) +
          " | overlap share | median mm | trimmed mean mm | truncated mean mm |")
    print("|---|" + "---|" * len(refs) + "---|---|---|---|")
    for label, T in transforms_of(case, open3d_results):
        errors = ["%.3f° / %.2f cm" % pose_error(np.asarray(r["T"], dtype=float), T) for r in refs]
        share, median, trimmed, truncated = overlap_measure(T, source, target, tau)
        print("| %s | %s | %.4f | %.2f | %.2f | %.2f |" % (label, " | ".join(errors), share,
                                                           median, trimmed, truncated))


def main():
    directory = sys.argv[1]
    with open(os.path.join(directory, "manifest.json")) as f:
        manifest = json.load(f)
    results_path = os.path.join(directory, "open3d_results.json")
    open3d_results = {}
    if os.path.exists(results_path):
        with open(results_path) as f:
            open3d_results = json.load(f)
    for case in manifest.get("pairs", []):
        evaluate_pair(directory, case, open3d_results)


if __name__ == "__main__":
    main()
