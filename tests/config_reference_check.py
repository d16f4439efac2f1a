#!/usr/bin/env python3
"""Keeps docs/config-reference.md complete and free of stale keys.

    python3 tests/config_reference_check.py REPO_ROOT [--doc FILE]

Collects every leaf key, as its dotted path, of the three shipped config files
that say they show every key with its default:

    data/scenes/drawer.yaml         (scene)
    data/task.yaml                  (task)
    data/experiments/learner.yaml   (learner)

Key rule: a mapping adds its key to the path (`physics.dt`, flow mappings too:
`low_level.adam.beta1`); a scalar, an empty value or a list of scalars is a
leaf (`table.x`, `control.home`, `low_level.hidden` name the whole list); the
mapping items of a list collapse into `key[]` (`methods[].seeds`: the union of
the items' keys), and `key` itself is a leaf too if the list also has scalar
items (`methods: [improved, {name: ..}]` gives `methods` and `methods[].name`).

The doc is read as Markdown tables: a row's key is the backticked text of its
first cell (`| `physics.dt` | ...`). Each file's keys are looked up in its own
section: the `## ` heading that names the file (`data/task.yaml`) up to the
next `## ` heading, subsections included. The check fails (exit 1) if

  * a key of a file has no row in that file's section (missing);
  * a row in a file's section names a key the file does not have (stale),
    except in a table marked `<!-- code-only -->` on a line of its own above it
    (keys the loader reads that the shipped file leaves out, e.g. ik.preferred);
  * a code-only row names a key the shipped file does have (mislabelled);
  * a key has two rows in one section.

Rows outside the three file sections (experiment configs) and code-only rows
are not compared with the YAML files; instead the last component of each such
key (`seeds` for `methods[].seeds`) must occur as a string literal ("seeds")
in some .cpp or .h file of the repository, which catches a key renamed or
removed in the loaders. Comparing with yaml-cpp would need the build; this
script reads the files with PyYAML (Debian's python3-yaml, from make deps).
"""

import argparse
import os
import re
import sys

import yaml

FILES = [
    ("scene", "data/scenes/drawer.yaml"),
    ("task", "data/task.yaml"),
    ("learner", "data/experiments/learner.yaml"),
]
CODE_ONLY_MARK = "<!-- code-only -->"
SOURCE_EXTS = (".cpp", ".h")
SKIP_DIRS = {".git", "results", "node_modules"}


def leaf_keys(node, prefix=""):
    """Dotted leaf keys of a loaded YAML node (the rule in the module docstring)."""
    if isinstance(node, dict):
        if not node and prefix:
            return [prefix]
        out = []
        for k, v in node.items():
            out += leaf_keys(v, "%s.%s" % (prefix, k) if prefix else str(k))
        return out
    if isinstance(node, list) and any(isinstance(x, dict) for x in node):
        out = [prefix] if not all(isinstance(x, dict) for x in node) else []
        for item in node:
            if isinstance(item, dict):
                for k in leaf_keys(item, prefix + "[]"):
                    if k not in out:
                        out.append(k)
        return out
    return [prefix]


def file_keys(path):
    with open(path, encoding="utf-8") as f:
        return leaf_keys(yaml.safe_load(f) or {})


def doc_rows(doc_text):
    """The doc's '## ' headings, and (line, heading, code_only, key) of every table row
    whose first cell is one backticked key; fenced code blocks are skipped."""
    headings, rows = [], []
    section = None
    code_only_next = in_table = in_code_only_table = in_fence = False
    for n, line in enumerate(doc_text.splitlines(), 1):
        s = line.strip()
        if s.startswith("```"):
            in_fence = not in_fence
            continue
        if in_fence:
            continue
        if s.startswith("## "):
            section = s[3:]
            headings.append(section)
        if s == CODE_ONLY_MARK:
            code_only_next = True
            continue
        if s.startswith("|"):
            if not in_table:  # the mark applies to the table that follows it
                in_table, in_code_only_table, code_only_next = True, code_only_next, False
            first = s.strip("|").split("|")[0].strip()
            m = re.fullmatch(r"`([^`]+)`", first)
            if m:
                rows.append((n, section, in_code_only_table, m.group(1)))
            continue
        in_table = in_code_only_table = False
        if s:
            code_only_next = False
    return headings, rows


def source_literals(root):
    """Every string literal's text in the repository's .cpp and .h files (build trees skipped)."""
    found = set()
    lit = re.compile(r'"([A-Za-z0-9_.\-\[\]]+)"')
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = [d for d in dirnames if d not in SKIP_DIRS and not d.startswith("build")]
        for name in filenames:
            if name.endswith(SOURCE_EXTS):
                try:
                    with open(os.path.join(dirpath, name), encoding="utf-8", errors="replace") as f:
                        found.update(lit.findall(f.read()))
                except OSError:
                    pass
    return found


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("root", help="repository root")
    ap.add_argument("--doc", help="the reference to check (default: ROOT/docs/config-reference.md)")
    a = ap.parse_args(argv)
    doc_path = a.doc or os.path.join(a.root, "docs", "config-reference.md")
    problems = []
    try:
        with open(doc_path, encoding="utf-8") as f:
            doc = f.read()
    except OSError as e:
        print("config-reference: cannot read %s: %s" % (doc_path, e))
        return 1
    headings, rows = doc_rows(doc)

    documented = 0
    counts = []
    in_a_file_section = set()  # indices into rows
    for label, rel in FILES:
        try:
            keys = file_keys(os.path.join(a.root, rel))
        except (OSError, yaml.YAMLError) as e:
            problems.append("%s: cannot read keys: %s" % (rel, e))
            continue
        tag = "`%s`" % rel
        if not any(tag in h for h in headings):
            problems.append("%s: no '## ' heading names %s" % (doc_path, tag))
        mine = [i for i, r in enumerate(rows) if r[1] is not None and tag in r[1]]
        in_a_file_section.update(mine)
        keyset = set(keys)
        seen = {}
        for n, _, code_only, key in (rows[i] for i in mine):
            if key in seen:
                problems.append("%s:%d: `%s` has a row already (line %d)" % (doc_path, n, key, seen[key]))
            seen.setdefault(key, n)
            if code_only and key in keyset:
                problems.append("%s:%d: `%s` is in a code-only table but %s has it" % (doc_path, n, key, rel))
            if not code_only and key not in keyset:
                problems.append("%s:%d: stale: `%s` is not a key of %s (drop the row, or mark its table %s)"
                                % (doc_path, n, key, rel, CODE_ONLY_MARK))
        missing = [k for k in keys if k not in seen]
        for k in missing:
            problems.append("missing: `%s` (%s) has no row in the section headed %s" % (k, rel, tag))
        documented += len(keys) - len(missing)
        counts.append("%s %d" % (label, len(keys)))

    # Keys not in the shipped files: their last component must still be a literal in the sources.
    others = [r for i, r in enumerate(rows) if r[2] or i not in in_a_file_section]
    literals = source_literals(a.root) if others else set()
    for n, _, _, key in others:
        leaf = key.split(".")[-1].replace("[]", "")
        if leaf not in literals:
            problems.append('%s:%d: stale: `%s`: no .cpp or .h file under %s has the literal "%s"'
                            % (doc_path, n, key, a.root, leaf))

    missing_n = sum(1 for p in problems if p.startswith("missing:"))
    stale_n = sum(1 for p in problems if ": stale: " in p)
    for p in problems:
        print(p)
    print("config-reference: %d keys documented, %d missing, %d stale (%s; %d more checked against the sources)"
          % (documented, missing_n, stale_n, ", ".join(counts), len(others)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
