"""stable-baselines3's PPO on the drawer task, with the project's PPO settings
(learner.yaml's ppo: section), evaluated as `skillseq train` evaluates: the
greedy policy on the fixed scenes seed_base, seed_base + 1, ... every `--eval-every`
env steps and at the end. Writes OUT/eval.csv (eval.csv's columns),
OUT/episodes.csv (episode, env_steps, return, stage) and OUT/config.json.

    .venv/bin/python python/examples/sb3_ppo.py --seed 1 --steps 10000 --out results/sb3/seed1

SB3 has no Tuple actions: the policy acts through skillseq.wrappers.FlatBoxAction
(4 skill scores and each skill's (u, v), argmax-decoded; one Gaussian over 12
numbers where the project's H-PPO has a categorical skill head and a Gaussian per
skill) over TaskEnv(normalize_actions=True), with float32 observations; SB3's
VecNormalize does the observation and reward normalization of ppo:.
"""

import argparse
import csv
import json
import os

import numpy as np
import torch
import yaml
from stable_baselines3 import PPO
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.logger import Logger
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

import skillseq
import skillseq.wrappers as wrappers


def make_env(task=None):
    return wrappers.Float32Observation(wrappers.FlatBoxAction(skillseq.TaskEnv(task, normalize_actions=True)))


def ppo_settings(learner_path):
    with open(learner_path) as f:
        return yaml.safe_load(f)["ppo"]


def evaluate(model, vec_normalize, env, seeds):
    """Greedy (the mean action) on each scene; per-stage success as eval.csv has it."""
    reached, returns, steps = np.zeros(4), [], []
    for seed in seeds:
        obs, _ = env.reset(seed=int(seed))
        total, n, done, info = 0.0, 0, False, {}
        while not done:
            action, _ = model.predict(vec_normalize.normalize_obs(obs[None]), deterministic=True)
            obs, reward, terminated, truncated, info = env.step(action[0])
            total, n, done = total + reward, n + 1, terminated or truncated
        reached[:info["stage"]] += 1
        returns.append(total)
        steps.append(n)
    return reached / len(seeds), float(np.mean(returns)), float(np.mean(steps))


class Recorder(BaseCallback):
    """Training episodes to episodes.csv; a greedy evaluation every `every` steps to eval.csv."""

    def __init__(self, out, every, budget, eval_seeds, task):
        super().__init__()
        self.out, self.every, self.budget, self.eval_seeds = out, every, budget, eval_seeds
        self.eval_env = make_env(task)
        self.episode, self.ret = 0, 0.0
        self.episodes = open(os.path.join(out, "episodes.csv"), "w", newline="")
        self.episodes_csv = csv.writer(self.episodes, lineterminator="\n")
        self.episodes_csv.writerow(["episode", "env_steps", "return", "stage"])
        self.evals = open(os.path.join(out, "eval.csv"), "w", newline="")
        self.evals_csv = csv.writer(self.evals, lineterminator="\n")
        self.evals_csv.writerow(["env_steps", "episode", "success_1", "success_2", "success_3", "success_4",
                                 "mean_return", "mean_steps"])

    def _on_step(self):
        info = self.locals["infos"][0]
        self.ret += float(self.training_env.get_original_reward()[0])
        if self.locals["dones"][0]:
            self.episode += 1
            self.episodes_csv.writerow([self.episode, self.num_timesteps, f"{self.ret:.10g}", info["stage"]])
            self.ret = 0.0
        if self.num_timesteps % self.every == 0 or self.num_timesteps == self.budget:
            success, mean_return, mean_steps = evaluate(self.model, self.training_env, self.eval_env, self.eval_seeds)
            self.evals_csv.writerow([self.num_timesteps, self.episode] + [f"{s:.10g}" for s in success]
                                    + [f"{mean_return:.10g}", f"{mean_steps:.10g}"])
            self.evals.flush()
        return True

    def _on_training_end(self):
        self.episodes.close()
        self.evals.close()


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--steps", type=int, default=10000, help="env steps (skill calls)")
    p.add_argument("--eval-every", type=int, default=2000)
    p.add_argument("--eval-episodes", type=int, default=50)
    p.add_argument("--eval-seed-base", type=int, default=1000000000, help="learner.yaml's eval.seed_base")
    p.add_argument("--learner", default=os.path.join(skillseq.data_dir(), "experiments", "learner.yaml"))
    p.add_argument("--task", default=None)
    p.add_argument("--out", required=True)
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)
    torch.set_num_threads(1)  # one core, and the same floating-point sums every run
    c = ppo_settings(args.learner)
    config = {
        "seed": args.seed, "steps": args.steps, "eval_every": args.eval_every, "eval_episodes": args.eval_episodes,
        "eval_seed_base": args.eval_seed_base, "learner": os.path.abspath(args.learner), "ppo": c,
        "skillseq_git_revision": skillseq.git_revision(), "versions": {
            "stable_baselines3": __import__("stable_baselines3").__version__,
            "gymnasium": __import__("gymnasium").__version__, "torch": torch.__version__},
    }
    with open(os.path.join(args.out, "config.json"), "w") as f:
        json.dump(config, f, indent=2, sort_keys=True)
        f.write("\n")
    venv = VecNormalize(DummyVecEnv([lambda: make_env(args.task)]), norm_obs=c["normalize_observations"],
                        norm_reward=c["normalize_rewards"], clip_obs=c["clip_observations"],
                        clip_reward=c["clip_rewards"], gamma=c["gamma"])
    activation = {"tanh": torch.nn.Tanh, "relu": torch.nn.ReLU}[c["activation"]]
    model = PPO("MlpPolicy", venv, n_steps=c["rollout_steps"], batch_size=c["minibatch_size"], n_epochs=c["epochs"],
                gamma=c["gamma"], gae_lambda=c["gae_lambda"], clip_range=c["clip"], ent_coef=c["entropy_coef"],
                vf_coef=c["value_coef"], max_grad_norm=c["max_grad_norm"], normalize_advantage=c["normalize_advantages"],
                learning_rate=c["adam"]["learning_rate"], seed=args.seed, device="cpu",
                policy_kwargs={"net_arch": list(c["hidden"]), "activation_fn": activation,
                               "log_std_init": float(c["log_std_init"]),
                               "optimizer_kwargs": {"eps": c["adam"]["epsilon"],
                                                    "betas": (c["adam"]["beta1"], c["adam"]["beta2"])}})
    model.set_logger(Logger(folder=None, output_formats=[]))  # results go to --out; SB3's default leaves a /tmp/SB3-DATE folder
    seeds = args.eval_seed_base + np.arange(args.eval_episodes)
    model.learn(total_timesteps=args.steps, callback=Recorder(args.out, args.eval_every, args.steps, seeds, args.task))
    with open(os.path.join(args.out, "eval.csv")) as f:
        last = f.read().splitlines()[-1].split(",")
    print(f"sb3 ppo seed {args.seed}: {args.steps} steps; last eval ({args.eval_episodes} scenes) stage success "
          f"{' '.join(last[2:6])}, mean return {last[6]} -> {args.out}")


if __name__ == "__main__":
    main()
