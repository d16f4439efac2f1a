#!/usr/bin/env python3
"""Every relative link (and #anchor) in README.md and docs/*.md resolves.

Anchors are GitHub's heading slugs (lower case, punctuation dropped, spaces to
hyphens, -1, -2 ... for repeats); links inside code blocks are ignored.
Usage: docs_links_check.py REPO_ROOT
"""
import glob
import os
import re
import sys


def slug(heading):
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


def anchors(path):
    out, seen, in_code = set(), {}, False
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("```"):
                in_code = not in_code
                continue
            m = None if in_code else re.match(r"^(#{1,6})\s+(.*?)\s*#*\s*$", line)
            if m:
                s = slug(m.group(2))
                n = seen.get(s, 0)
                seen[s] = n + 1
                out.add(s if n == 0 else f"{s}-{n}")
    return out


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "."
    files = [os.path.join(root, "README.md")] + sorted(glob.glob(os.path.join(root, "docs", "*.md")))
    files += sorted(glob.glob(os.path.join(root, "docs", "results", "*.md")))
    bad = links = 0
    for f in files:
        with open(f, encoding="utf-8") as fh:
            text = re.sub(r"```.*?```", "", fh.read(), flags=re.S)
        for m in re.finditer(r"\[[^\]]*\]\(([^)\s]+)\)", text):
            target = m.group(1)
            if re.match(r"[a-z]+:", target):
                continue
            links += 1
            path, _, frag = target.partition("#")
            resolved = os.path.normpath(os.path.join(os.path.dirname(f), path)) if path else f
            if not os.path.exists(resolved):
                print(f"{os.path.relpath(f, root)}: broken link {target} (no {os.path.relpath(resolved, root)})")
                bad += 1
            elif frag and (not resolved.endswith(".md") or frag not in anchors(resolved)):
                print(f"{os.path.relpath(f, root)}: broken anchor {target}")
                bad += 1
    print(f"docs-links: {links} relative links in {len(files)} pages, {bad} broken")
    return 1 if bad or links == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
