#!/usr/bin/python3
"""Do the normals our edge-on rule rejects come from single-scan-line neighbourhoods? (issue 5)

For the real scans whose scan lines are known: the Velodyne pair (HDL-32 rings from the
elevation, -30.67..+10.67 deg, 1.333 deg apart) and the three 3DTK scans (organised: 226 lines of
360 points in file order, range filter 48-3270 cm). Each cloud is voxel-downsampled like the
bench (centroids; a voxel keeps the lowest and highest line index of its points), normals are
fitted like NormalConfig (k nearest within r, PCA; linearity > 0.9 and surface variation > 0.3
rejected), and for every normal seen within 3 deg of edge-on (the rule's 87 deg) we count
whether its neighbourhood lies on one scan line (all its voxels on the same single line) or
spans several.

usage: /usr/bin/python3 edge_on_lines.py [REAL_SCANS_DIR]
"""
import os
import sys

import numpy as np
import open3d as o3d


def voxel(points, lines, size):
    keys = np.floor(points / size).astype(np.int64)
    _, inverse = np.unique(keys, axis=0, return_inverse=True)
    inverse = inverse.ravel()
    n = inverse.max() + 1
    count = np.bincount(inverse, minlength=n)
    centroids = np.stack([np.bincount(inverse, points[:, k], n) for k in range(3)], 1) / count[:, None]
    low, high = np.full(n, 1e9), np.full(n, -1e9)
    np.minimum.at(low, inverse, lines)
    np.maximum.at(high, inverse, lines)
    return centroids, low, high


def analyse(name, centroids, low, high, k, radius, max_incidence_deg=87.0):
    cloud = o3d.geometry.PointCloud()
    cloud.points = o3d.utility.Vector3dVector(centroids)
    tree = o3d.geometry.KDTreeFlann(cloud)
    normals = single = 0
    spans = []
    for p in centroids:
        _, index, _ = tree.search_hybrid_vector_3d(p, radius, k)
        index = np.asarray(index)
        if len(index) < 3:
            continue
        w, v = np.linalg.eigh(np.cov((centroids[index] - p).T, bias=True))
        if w[2] <= 0 or (w[2] - w[1]) / w[2] > 0.9 or w[0] / w.sum() > 0.3:
            continue
        normals += 1
        cos_incidence = abs(v[:, 0] @ -p) / np.linalg.norm(p)  # the scanner at the origin
        if cos_incidence >= np.cos(np.radians(max_incidence_deg)):
            continue
        span = high[index].max() - low[index].min()
        spans.append(span)
        single += span == 0
    spans = np.array(spans)
    print("| %s | %d | %d | %d | %d | %d | %.1f (%.0f-%.0f) |" % (
        name, len(centroids), normals, len(spans), single, len(spans) - single, np.median(spans),
        *np.percentile(spans, [25, 75])))


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "../../../shared/data/real-scans")
    print("| cloud | voxel, k, r | points | normals | edge-on | single line | several lines | lines spanned, median (quartiles) |")
    print("|---|---|---|---|---|---|---|---|")
    for name in ("251370668.pcd", "251371071.pcd"):
        p = np.asarray(o3d.io.read_point_cloud(os.path.join(root, "koide3-velodyne-pair", name)).points)
        p = p[np.linalg.norm(p, axis=1) > 0]
        ring = np.round((np.degrees(np.arctan2(p[:, 2], np.hypot(p[:, 0], p[:, 1]))) + 30.67) / 1.3333)
        analyse("velodyne %s | 0.25 m, 20, 1 m" % name, *voxel(p, ring, 0.25), 20, 1.0)
    for name in ("scan000.3d", "scan001.3d", "scan002.3d"):
        raw = np.loadtxt(os.path.join(root, "3dtk-dat", name))
        line = (np.arange(len(raw)) // 360).astype(float)
        keep = (np.linalg.norm(raw, axis=1) > 48) & (np.linalg.norm(raw, axis=1) < 3270)
        p, line = raw[keep] / 100.0, line[keep]
        analyse("3dtk %s | 0.05 m, 20, 1 m (pairs)" % name, *voxel(p, line, 0.05), 20, 1.0)
        analyse("3dtk %s | 0.1 m, 20, 0.5 m (ScanRegistrar)" % name, *voxel(p, line, 0.1), 20, 0.5)


if __name__ == "__main__":
    main()
