#!/usr/bin/env python3
"""Why a trained run fails its evaluation scenes: per scene, the highest stage,
the skill sequence with each skill's status, and the first Grasp's offset from
the block against the block's yaw (which the observation does not carry).

Needs the run's checkpoint (re-create a committed run bit for bit with
`skillseq train --config RUN/config.yaml ...`, see docs/results/README.md).
Usage: failure_breakdown.py SKILLSEQ RUN_DIR [SCENES] [SEED_BASE]
"""
import json
import os
import subprocess
import sys
import tempfile


def main():
    exe, run = sys.argv[1], sys.argv[2]
    scenes = int(sys.argv[3]) if len(sys.argv) > 3 else 50
    base = int(sys.argv[4]) if len(sys.argv) > 4 else 1000000000
    tmp = tempfile.mkdtemp()
    ok, fail = [], []
    for i in range(scenes):
        seed = base + i
        ep = os.path.join(tmp, f"e{i}.json")
        subprocess.run([exe, "record", "--policy", run, "--seed", str(seed), "--out", ep], check=True,
                       capture_output=True)
        scene = json.loads(subprocess.run([exe, "scene", "--seed", str(seed), "--json"], check=True,
                                          capture_output=True, text=True).stdout)
        skills = json.load(open(ep))["skills"]
        stage = max([s["stage"] for s in skills] or [0])
        bx, by, _ = scene["block"]["position"]
        grasps = [s for s in skills if s["name"] == "grasp"]
        row = {"seed": seed, "stage": stage, "yaw": scene["block_yaw"],
               "dx": grasps[0]["x"] - bx if grasps else float("nan"),
               "dy": grasps[0]["y"] - by if grasps else float("nan"),
               "first_grasp_stage": grasps[0]["stage"] if grasps else 0,
               "skills": " ".join(s["name"] + ("" if s["status"] == "completed" and not s["reason"] else
                                               f"[{s['status']}: {s['reason']}]") for s in skills)}
        (ok if stage >= 3 else fail).append(row)
    print(f"{run}: {len(ok)} of {scenes} scenes reach stage 3, {len(fail)} do not")

    def mean(rows, k):
        return sum(r[k] for r in rows) / len(rows) if rows else float("nan")

    for name, rows in (("reach stage 3", ok), ("fail", fail)):
        print(f"  {name:13s}: n {len(rows):2d}, block yaw mean {mean(rows, 'yaw'):+.3f} rad, first grasp offset "
              f"dx {mean(rows, 'dx') * 100:+.2f} cm, dy {mean(rows, 'dy') * 100:+.2f} cm, first grasp grasped "
              f"{sum(r['first_grasp_stage'] >= 2 for r in rows)}/{len(rows)}")
    for r in fail:
        print(f"  scene {r['seed']}: stage {r['stage']}, yaw {r['yaw']:+.2f}, offset ({r['dx'] * 100:+.1f}, "
              f"{r['dy'] * 100:+.1f}) cm: {r['skills'][:240]}")


if __name__ == "__main__":
    main()
