"""The paper's high level in pure Python: tabular Q-learning over skill
histories (Li et al. §III-B, eq. 1) choosing the next skill, epsilon-greedy.

The state is the sequence of skills executed so far in the episode; the
low level here is not learned: each chosen skill takes the oracle's parameters
for it in the current state (env.expert_parameters), so what is learned is
the order Pull, Grasp, Put, Push.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/q_table.py --episodes 30
"""

import argparse
from collections import defaultdict

import numpy as np

import skillseq


class SkillHistoryQ:
    """Q(h, a) over skill histories h (tuples of skill indices) and skills a."""

    def __init__(self, n_skills, epsilon=0.15, learning_rate=0.1, gamma=0.9, rng=None):
        self.n = n_skills
        self.epsilon, self.lr, self.gamma = epsilon, learning_rate, gamma
        self.q = defaultdict(lambda: np.zeros(n_skills))
        self.rng = rng or np.random.default_rng()

    def act(self, history, greedy=False):
        if not greedy and self.rng.random() < self.epsilon:
            return int(self.rng.integers(self.n))
        values = self.q[history]
        best = np.flatnonzero(values == values.max())
        return int(self.rng.choice(best))  # ties at random

    def update(self, history, skill, reward, next_history, ended):
        # Eq. 1 with the max term dropped once the episode ended by itself.
        target = reward + (0.0 if ended else self.gamma * self.q[next_history].max())
        self.q[history][skill] += self.lr * (target - self.q[history][skill])


def run_episode(env, agent, seed, greedy=False, learn=True):
    env.reset(seed=seed)
    history, total, done = (), 0.0, False
    while not done:
        skill = agent.act(history, greedy)
        x, y = env.expert_parameters(skill)
        _, reward, terminated, truncated, info = env.step((skill, x, y))
        next_history = history + (skill,)
        if learn:
            agent.update(history, skill, reward, next_history, terminated)
        history, total, done = next_history, total + reward, terminated or truncated
    return total, env.stage, history


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--episodes", type=int, default=30)
    p.add_argument("--seed", type=int, default=1)
    args = p.parse_args()
    env = skillseq.TaskEnv()
    agent = SkillHistoryQ(len(skillseq.skill_names), rng=np.random.default_rng(args.seed))
    for e in range(args.episodes):
        total, stage, history = run_episode(env, agent, seed=args.seed * 100000 + e)
        names = " ".join(skillseq.skill_names[s] for s in history)
        print(f"episode {e + 1:3d}: return {total:6.1f}  stage {stage}  {names}")
    total, stage, history = run_episode(env, agent, seed=10**9, greedy=True, learn=False)
    print(f"greedy on a new scene: return {total:g}, stage {stage}: "
          + " ".join(skillseq.skill_names[s] for s in history))


if __name__ == "__main__":
    main()
