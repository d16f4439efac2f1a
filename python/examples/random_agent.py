"""A random agent on the drawer task: uniform skills, uniform parameters in each
skill's bounds.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/random_agent.py --episodes 3
"""

import argparse

import numpy as np

import skillseq


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--episodes", type=int, default=3)
    p.add_argument("--seed", type=int, default=1, help="first scene seed; the agent's stream is seeded with it too")
    args = p.parse_args()
    env = skillseq.TaskEnv()
    rng = np.random.default_rng(args.seed)
    for e in range(args.episodes):
        obs, info = env.reset(seed=args.seed + e)
        total, done = 0.0, False
        while not done:
            action = env.sample_action(rng)
            obs, reward, terminated, truncated, info = env.step(action)
            total += reward
            done = terminated or truncated
            print(f"  {info['skill']:5s} ({action[1]:.3f}, {action[2]:.3f})  reward {reward:+5.0f}  "
                  f"stage {info['stage']}  {info['status']}")
        print(f"episode {e + 1} (scene {env.scene_seed}): return {total:g}, stage {env.stage}, "
              f"{info['end_reason']}")


if __name__ == "__main__":
    main()
