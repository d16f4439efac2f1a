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
    (keys the loader reads that the shipped file leaves out, e.g. ik.damping);
  * a code-only row names a key the shipped file does have (mislabelled);
  * a key has two rows in one section.

Rows outside the three file sections (experiment configs) and code-only rows
are not compared with the YAML files; instead the last component of each such
key (`seeds` for `methods[].seeds`) must occur as a string literal ("seeds")
in some .cpp or .h file of the repository, which catches a key renamed or
removed in the loaders. Comparing with yaml-cpp would need the build; this
stays a stdlib-only script.

PyYAML is used when it is installed; the small reader below parses the files
otherwise, and when both are available their key sets must agree (so the
fallback stays correct for these files).
"""

import argparse
import os
import re
import sys

FILES = [
    ("scene", "data/scenes/drawer.yaml"),
    ("task", "data/task.yaml"),
    ("learner", "data/experiments/learner.yaml"),
]
CODE_ONLY_MARK = "<!-- code-only -->"
SOURCE_EXTS = (".cpp", ".h")
SKIP_DIRS = {".git", "results", "node_modules"}


# --------------------------------------------------------------------------
# A small YAML reader: block mappings and sequences by indentation, flow
# mappings and lists, comments, plain and quoted scalars. Enough for the
# shipped config files; no anchors, tags, multi-line or block scalars.


class YamlError(Exception):
    pass


def _strip_comment(line):
    """The line without a trailing comment (a '#' at the start or after a blank, outside quotes)."""
    quote = None
    for i, ch in enumerate(line):
        if quote:
            if ch == quote:
                quote = None
        elif ch in "'\"":
            quote = ch
        elif ch == "#" and (i == 0 or line[i - 1] in " \t"):
            return line[:i].rstrip()
    return line.rstrip()


class _Flow:
    """Recursive-descent parser of one flow value: {..}, [..] or a scalar."""

    def __init__(self, text):
        self.s = text
        self.i = 0

    def ws(self):
        while self.i < len(self.s) and self.s[self.i] in " \t":
            self.i += 1

    def value(self, stops):
        self.ws()
        if self.i >= len(self.s):
            return None
        ch = self.s[self.i]
        if ch == "{":
            return self.mapping()
        if ch == "[":
            return self.sequence()
        return self.scalar(stops)

    def scalar(self, stops):
        self.ws()
        if self.i < len(self.s) and self.s[self.i] in "'\"":
            q = self.s[self.i]
            end = self.s.find(q, self.i + 1)
            if end < 0:
                raise YamlError("unterminated quote in %r" % self.s)
            out = self.s[self.i + 1:end]
            self.i = end + 1
            return out
        start = self.i
        while self.i < len(self.s) and self.s[self.i] not in stops:
            self.i += 1
        return self.s[start:self.i].strip()

    def mapping(self):
        self.i += 1  # {
        out = {}
        while True:
            self.ws()
            if self.i >= len(self.s):
                raise YamlError("unterminated '{' in %r" % self.s)
            if self.s[self.i] == "}":
                self.i += 1
                return out
            key = self.scalar(":,}")
            self.ws()
            if self.i < len(self.s) and self.s[self.i] == ":":
                self.i += 1
                out[key] = self.value(",}")
            else:
                out[key] = None
            self.ws()
            if self.i < len(self.s) and self.s[self.i] == ",":
                self.i += 1

    def sequence(self):
        self.i += 1  # [
        out = []
        while True:
            self.ws()
            if self.i >= len(self.s):
                raise YamlError("unterminated '[' in %r" % self.s)
            if self.s[self.i] == "]":
                self.i += 1
                return out
            out.append(self.value(",]"))
            self.ws()
            if self.i < len(self.s) and self.s[self.i] == ",":
                self.i += 1


def _flow(text):
    p = _Flow(text)
    v = p.value("")
    p.ws()
    if p.i != len(p.s):
        raise YamlError("trailing text after a flow value: %r" % text)
    return v


def _balanced(text):
    depth = 0
    quote = None
    for ch in text:
        if quote:
            if ch == quote:
                quote = None
        elif ch in "'\"":
            quote = ch
        elif ch in "[{":
            depth += 1
        elif ch in "]}":
            depth -= 1
    return depth <= 0


def _split_key(content):
    """(key, rest) of a 'key: rest' line, or None if it is not a mapping entry."""
    m = re.match(r"""^("[^"]*"|'[^']*'|[^'"\[\]{}#,:][^:]*?)\s*:(\s+|$)(.*)$""", content)
    if not m:
        return None
    key = m.group(1)
    if key[:1] in "'\"":
        key = key[1:-1]
    return key, m.group(3)


def mini_yaml_load(text):
    lines = []
    for raw in text.splitlines():
        if raw.strip() in ("---", "..."):
            continue
        line = _strip_comment(raw)
        if not line.strip():
            continue
        if "\t" in line[: len(line) - len(line.lstrip())]:
            raise YamlError("tab in indentation: %r" % raw)
        lines.append((len(line) - len(line.lstrip(" ")), line.strip()))
    # Join flow values that span lines.
    joined = []
    for indent, content in lines:
        if joined and not _balanced(joined[-1][1]):
            joined[-1] = (joined[-1][0], joined[-1][1] + " " + content)
        else:
            joined.append((indent, content))
    lines = joined

    def value_of(rest, i, indent):
        """The value after 'key:' (rest), with the lines below it; returns (value, next i)."""
        if rest:
            if rest[0] in "[{":
                return _flow(rest), i
            return _flow(rest) if rest[0] in "'\"" else rest, i
        if i < len(lines) and (lines[i][0] > indent or (lines[i][0] == indent and lines[i][1].startswith("- "))):
            return block(i, lines[i][0])
        return None, i

    def block(i, indent):
        if lines[i][1] == "-" or lines[i][1].startswith("- "):
            out = []
            while i < len(lines) and lines[i][0] == indent and (lines[i][1] == "-" or lines[i][1].startswith("- ")):
                item = lines[i][1][1:].lstrip()
                item_indent = indent + (len(lines[i][1]) - len(item))
                i += 1
                if not item:
                    v, i = value_of("", i, indent)
                    out.append(v)
                    continue
                kv = _split_key(item) if item[0] not in "[{" else None
                if kv is None:
                    out.append(_flow(item) if item[0] in "[{'\"" else item)
                    continue
                # A mapping item: its first key on the dash line, the rest below at item_indent.
                first = {}
                v, i = value_of(kv[1], i, item_indent)
                first[kv[0]] = v
                if i < len(lines) and lines[i][0] == item_indent:
                    more, i = block(i, item_indent)
                    if not isinstance(more, dict):
                        raise YamlError("expected a mapping in a list item near %r" % item)
                    first.update(more)
                out.append(first)
            return out, i
        out = {}
        while i < len(lines) and lines[i][0] == indent:
            kv = _split_key(lines[i][1])
            if kv is None:
                raise YamlError("expected 'key: value', got %r" % lines[i][1])
            if kv[0] in out:
                raise YamlError("duplicate key %r" % kv[0])
            i += 1
            out[kv[0]], i = value_of(kv[1], i, indent)
        if i < len(lines) and lines[i][0] > indent:
            raise YamlError("unexpected indentation at %r" % lines[i][1])
        return out, i

    if not lines:
        return {}
    root, i = block(0, lines[0][0])
    if i != len(lines):
        raise YamlError("unexpected text at %r" % lines[i][1])
    return root


# --------------------------------------------------------------------------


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
        text = f.read()
    mini = leaf_keys(mini_yaml_load(text))
    try:
        import yaml  # noqa: PLC0415 (optional)
    except ImportError:
        return mini, None
    full = leaf_keys(yaml.safe_load(text) or {})
    if sorted(full) != sorted(mini):
        only_y = sorted(set(full) - set(mini))
        only_m = sorted(set(mini) - set(full))
        return full, "the fallback reader disagrees with PyYAML on %s (PyYAML only: %s; fallback only: %s)" % (
            path, ", ".join(only_y) or "-", ", ".join(only_m) or "-")
    return full, None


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
            keys, disagreement = file_keys(os.path.join(a.root, rel))
        except (OSError, YamlError) as e:
            problems.append("%s: cannot read keys: %s" % (rel, e))
            continue
        if disagreement:
            problems.append(disagreement)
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
