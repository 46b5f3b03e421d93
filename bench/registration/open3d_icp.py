#!/usr/bin/python3
"""Open3D 0.16 point-to-point and point-to-plane ICP on the inputs bench_registration exported.

Same downsampled clouds, same initial guesses, same (fixed) maximum correspondence distance as
the README's Open3D baseline: registration_icp with max 100 iterations and relative fitness/RMSE
1e-7; target normals by hybrid search (radius 1 m, at most 20 neighbours: the neighbourhood our
NormalConfig uses). Times are process CPU time and wall time of the registration_icp call
(median of --repeat runs), normals separately. Set OMP_NUM_THREADS=1 for one core. With --save
the transforms are written to EXPORT_DIR/open3d_results.json, for evaluate_registration.py.

usage: OMP_NUM_THREADS=1 /usr/bin/python3 open3d_icp.py EXPORT_DIR [--repeat N] [--save]
"""
import json
import math
import os
import sys
import time

import numpy as np
import open3d as o3d

reg = o3d.pipelines.registration


def load(path):
    cloud = o3d.geometry.PointCloud()
    cloud.points = o3d.utility.Vector3dVector(np.loadtxt(path, ndmin=2))
    return cloud


def pose_error(reference, estimate):
    delta = np.linalg.inv(reference) @ estimate
    angle = math.degrees(math.acos(max(-1.0, min(1.0, (np.trace(delta[:3, :3]) - 1.0) / 2.0))))
    return angle, 100.0 * np.linalg.norm(delta[:3, 3])


def timed(repeat, f):
    cpu, wall, out = [], [], None
    for _ in range(repeat):
        c0, w0 = time.process_time(), time.perf_counter()
        out = f()
        wall.append(1e3 * (time.perf_counter() - w0))
        cpu.append(1e3 * (time.process_time() - c0))
    return sorted(cpu)[len(cpu) // 2], sorted(wall)[len(wall) // 2], out


def normals(cloud, repeat):
    # Orientation does not matter to point-to-plane ICP; Open3D's estimate_normals alone.
    return timed(repeat, lambda: cloud.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=1.0, max_nn=20)))


def icp(source, target, case, estimation, repeat):
    criteria = reg.ICPConvergenceCriteria(relative_fitness=1e-7, relative_rmse=1e-7, max_iteration=100)
    guess = np.asarray(case["guess"], dtype=float)
    return timed(repeat, lambda: reg.registration_icp(source, target, case["max_distance_m"], guess,
                                                      estimation, criteria))


def run_pairs(directory, cases, repeat, results):
    print("\n| pair | Open3D (%s threads) | CPU ms | wall ms | iter | error vs reference |" %
          os.environ.get("OMP_NUM_THREADS", "all"))
    print("|---|---|---|---|---|---|")
    for case in cases:
        source, target = load(os.path.join(directory, case["source"])), load(os.path.join(directory, case["target"]))
        cpu, wall, _ = normals(target, repeat)
        print("| %s | normals (hybrid r=1 m, 20 nn) | %.1f | %.1f | | %d source / %d target points |" %
              (case["name"], cpu, wall, len(source.points), len(target.points)))
        reference = np.asarray(case["reference"], dtype=float)
        for label, estimation in (("point-to-point", reg.TransformationEstimationPointToPoint()),
                                  ("point-to-plane", reg.TransformationEstimationPointToPlane())):
            cpu, wall, result = icp(source, target, case, estimation, repeat)
            angle, cm = pose_error(reference, result.transformation)
            results.setdefault(case["name"], {})[label] = result.transformation.tolist()
            # Open3D 0.16 does not report iterations; fitness = inlier fraction.
            print("| %s | %s, fixed d = %.2f m | %.1f | %.1f | - | %.3f deg / %.2f cm (fitness %.3f) |" %
                  (case["name"], label, case["max_distance_m"], cpu, wall, angle, cm, result.fitness))


def run_scan_to_map(directory, steps, repeat):
    print("\n| scan-to-map step | Open3D point-to-plane (%s threads): normals + ICP CPU ms | ICP only CPU ms | "
          "wall ms (normals + ICP) | final error |" % os.environ.get("OMP_NUM_THREADS", "all"))
    print("|---|---|---|---|---|")
    totals = []
    for step in steps:
        source, target = load(os.path.join(directory, step["source"])), load(os.path.join(directory, step["target"]))
        n_cpu, n_wall, _ = normals(target, repeat)
        cpu, wall, result = icp(source, target, step, reg.TransformationEstimationPointToPlane(), repeat)
        angle, cm = pose_error(np.asarray(step["reference"], dtype=float), result.transformation)
        totals.append(n_cpu + cpu)
        print("| step %2d | %.1f | %.1f | %.1f | %.2f mm %.4f deg |" % (step["step"], n_cpu + cpu, cpu, n_wall + wall,
                                                                        10.0 * cm, angle))
    if totals:
        print("\nOpen3D scan-to-map steps: median %.1f ms CPU (normals of the map + ICP; it has no incremental map)" %
              sorted(totals)[len(totals) // 2])


def main():
    directory = sys.argv[1]
    repeat = int(sys.argv[sys.argv.index("--repeat") + 1]) if "--repeat" in sys.argv else 5
    with open(os.path.join(directory, "manifest.json")) as f:
        manifest = json.load(f)
    results = {}
    run_pairs(directory, manifest.get("pairs", []), repeat, results)
    if "--save" in sys.argv:
        with open(os.path.join(directory, "open3d_results.json"), "w") as f:
            json.dump(results, f, indent=1)
    run_scan_to_map(directory, manifest.get("scan_to_map", []), repeat)


if __name__ == "__main__":
    main()
