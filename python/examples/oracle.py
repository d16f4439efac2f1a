"""The scripted expert on the drawer task (as `skillseq oracle`), with the
timing split of each skill.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/oracle.py --episodes 3 [--record ep.json]
"""

import argparse

import skillseq


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--episodes", type=int, default=3)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--planner", default=None, help=f"one of {', '.join(skillseq.planners())}")
    p.add_argument("--record", default=None, help="episode file of the first episode (for `skillseq viewer`)")
    args = p.parse_args()
    env = skillseq.TaskEnv(overrides={"planner.planner": args.planner} if args.planner else None)
    reached = [0] * 4
    for e in range(args.episodes):
        env.reset(seed=args.seed + e)
        if args.record and e == 0:
            env.record(args.record)
        total, done = 0.0, False
        while not done:
            obs, reward, terminated, truncated, info = env.step(env.expert_action())
            total += reward
            done = terminated or truncated
            t = env.last_timing
            print(f"  {info['skill']:5s} reward {reward:+5.0f} stage {info['stage']}  "
                  f"{t['skill_ms']:6.1f} ms = IK {t['ik_ms']:.1f} + planning {t['plan_ms']:.1f} "
                  f"+ physics {t['physics_ms']:.1f}")
        for s in range(env.stage):
            reached[s] += 1
        print(f"scene {env.scene_seed}: return {total:g}, stage {env.stage} ({info['end_reason']})")
    print("stage success", " ".join(f"{r / args.episodes:.2f}" for r in reached))


if __name__ == "__main__":
    main()
