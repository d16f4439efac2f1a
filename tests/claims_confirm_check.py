#!/usr/bin/python3
"""The confirmatory study's pre-registration came first and stayed as it was.

- confirm_prereg.yaml and confirm.yaml are unchanged since the commit that added
  the pre-registration (in history and in the working tree);
- every run of the study under docs/results/claims_confirm/runs/ records a clean
  git revision that is in this repository and descends from that commit.

Usage: claims_confirm_check.py SOURCE_DIR. Exit 0 when it holds, 1 when not, 77
(skipped) outside a git clone (a tarball has no history to check).
"""
import os
import subprocess
import sys

PREREG = "data/experiments/claims/confirm_prereg.yaml"
STUDY = "data/experiments/claims/confirm.yaml"
RUNS = "docs/results/claims_confirm/runs"


def git(src, *args, check=True):
    r = subprocess.run(["git", "-C", src, *args], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise SystemExit(f"claims_confirm_check: git {' '.join(args)} failed: {r.stderr.strip()}")
    return r


def run_revision(config_path):
    """(git_revision, git_dirty) from a run's config.yaml (its run: block)."""
    rev, dirty = None, None
    with open(config_path) as f:
        for line in f:
            s = line.strip()
            if s.startswith("git_revision:"):
                rev = s.split(":", 1)[1].strip().strip('"')
            elif s.startswith("git_dirty:"):
                dirty = s.split(":", 1)[1].strip() == "true"
    return rev, dirty


def main():
    src = sys.argv[1]
    if git(src, "rev-parse", "--git-dir", check=False).returncode != 0:
        print("claims_confirm_check: not a git clone; skipped")
        return 77
    if git(src, "rev-parse", "--is-shallow-repository").stdout.strip() == "true":
        print("claims_confirm_check: a shallow clone lacks the history to check; skipped")
        return 77
    added = git(src, "log", "--diff-filter=A", "--format=%H", "--", PREREG).stdout.split()
    if not added:
        print(f"claims_confirm_check: {PREREG} was never committed")
        return 1
    prereg_commit = added[-1]  # the first addition
    problems = []
    for f in (PREREG, STUDY):
        if git(src, "diff", "--quiet", prereg_commit, "--", f, check=False).returncode != 0:
            problems.append(f"{f} changed since the pre-registration's commit {prereg_commit[:12]}")
    runs = 0
    root = os.path.join(src, RUNS)
    for dirpath, _, files in sorted(os.walk(root)):
        if "config.yaml" not in files:
            continue
        runs += 1
        cfg = os.path.join(dirpath, "config.yaml")
        rel = os.path.relpath(cfg, src)
        rev, dirty = run_revision(cfg)
        if not rev:
            problems.append(f"{rel}: no git_revision recorded")
            continue
        if dirty is not False:
            problems.append(f"{rel}: revision {rev[:12]} was built from a dirty tree")
        if git(src, "cat-file", "-e", rev + "^{commit}", check=False).returncode != 0:
            problems.append(f"{rel}: revision {rev[:12]} is not a commit of this repository")
            continue
        if git(src, "merge-base", "--is-ancestor", prereg_commit, rev, check=False).returncode != 0:
            problems.append(f"{rel}: revision {rev[:12]} does not descend from the pre-registration {prereg_commit[:12]}")
    for p in problems:
        print("claims_confirm_check: " + p)
    if problems:
        return 1
    print(f"claims_confirm_check: pre-registered at {prereg_commit[:12]}, unchanged since; "
          f"{runs} runs, every one at a later clean revision")
    return 0


if __name__ == "__main__":
    sys.exit(main())
