#!/usr/bin/env python3
"""Checks that every requirement of the pinned PyPI packages is met in this
interpreter (they are installed with --no-deps; see the Makefile's venv).

Debian's python3-torch calls itself 1.13.0a0 (its metadata and
torch.__version__); its Debian version (dpkg) is what is checked for torch.
Usage: python_deps_check.py python/requirements-test.txt
"""

import importlib
import importlib.metadata as md
import re
import subprocess
import sys

from packaging.markers import default_environment
from packaging.requirements import Requirement
from packaging.version import Version

# Distributions whose own metadata misstates the version: the Debian package to ask instead.
DEBIAN_VERSION_OF = {"torch": "python3-torch"}

# Pins of which the project imports one module only: its requirements are not
# checked (the module must import instead). rliable: tests/claims_stats_check.py
# uses rliable.metrics (numpy and scipy); its library.py (arch's bootstrap) and
# plot_utils.py (seaborn) are never imported, and arch 5.3 has no wheel here.
ONLY_MODULE = {"rliable": "rliable.metrics"}


def installed_version(name):
    deb = DEBIAN_VERSION_OF.get(name.lower())
    if deb:
        out = subprocess.run(["dpkg-query", "-W", "-f=${Version}", deb], capture_output=True, text=True)
        if out.returncode == 0 and out.stdout:
            return Version(re.match(r"(?:\d+:)?([\d.]+)", out.stdout).group(1))
    return Version(md.version(name))


def main(pins_file):
    pins = []
    for line in open(pins_file):
        line = line.split("#", 1)[0].strip()
        if line:
            pins.append(Requirement(line))
    problems = []
    env = default_environment()
    for pin in pins:
        try:
            have = installed_version(pin.name)
        except md.PackageNotFoundError:
            problems.append(f"{pin.name}: not installed")
            continue
        if have not in pin.specifier:
            problems.append(f"{pin.name}: {have} installed, {pin} pinned")
        if pin.name in ONLY_MODULE:
            try:
                importlib.import_module(ONLY_MODULE[pin.name])
            except ImportError as e:
                problems.append(f"{pin.name}: {ONLY_MODULE[pin.name]} does not import ({e})")
            continue
        for text in md.requires(pin.name) or []:
            req = Requirement(text)
            if req.marker is not None and not req.marker.evaluate({**env, "extra": ""}):
                continue  # another Python, or an extra we do not use
            try:
                dep = installed_version(req.name)
            except md.PackageNotFoundError:
                problems.append(f"{pin.name} needs {req}: not installed (a Debian package in the Makefile, "
                                f"or a pin in {pins_file})")
                continue
            if not req.specifier.contains(dep, prereleases=True):
                problems.append(f"{pin.name} needs {req}: {dep} installed")
    if problems:
        print("python deps: " + "; ".join(problems), file=sys.stderr)
        return 1
    print(f"python deps: {len(pins)} pins and their requirements met ({sys.executable})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "python/requirements-test.txt"))
