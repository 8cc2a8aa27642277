#!/usr/bin/env python3
"""The documentation against the code's tables.

1. docs/REFERENCE.md holds `apibrm help --markdown` (commands with every flag and default, config
   keys, domains) and `apibrm help --markdown-outputs` (every output table's columns) unchanged
   between their GENERATED markers (--update rewrites those blocks).
2. README's command table lists exactly the commands of `apibrm --help`, and its check commands
   are those of `apibrm help check`.
3. `apibrm check rate --help` lists exactly the flags of the check-rate table of REFERENCE.md, and
   every command's `--help` lists the flags of its REFERENCE table (plus --help).

  reference_test.py --bin build/release/apibrm [--src .] [--update]
"""
import argparse
import os
import re
import subprocess
import sys

BEGIN = "<!-- BEGIN GENERATED"
END = "<!-- END GENERATED -->"


def run(binary, *args):
    r = subprocess.run([binary, *args], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"reference_test: apibrm {' '.join(args)}: exit {r.returncode}: {r.stderr.strip()}")
    return r.stdout


def help_commands(text):
    """Command names of an overview help: the indented lines before the blank line that ends the list."""
    names = []
    for line in text.split("\n"):
        m = re.match(r"^  (\S+(?: [a-z][a-z-]*)?)\s{2,}", line)
        if m:
            names.append(m.group(1))
    return names


def readme_commands(readme):
    """The first column of README's command table (rows like | `apibrm check rate` | ... |)."""
    return re.findall(r"^\| `apibrm ([a-z][a-z -]*?)` \|", readme, re.M)


def reference_flags(reference, command):
    """The flags of the table under '### `apibrm COMMAND`' in REFERENCE.md."""
    m = re.search(r"^### `apibrm " + re.escape(command) + r"`\n(.*?)(?=^### |^## )", reference, re.M | re.S)
    if not m:
        return None
    return re.findall(r"^\| `(--?[a-z][a-z0-9-]*)", m.group(1), re.M)


def help_flags(text):
    return re.findall(r"^  (--?[a-z][a-z0-9-]*)", text, re.M)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", required=True)
    ap.add_argument("--src", default=".")
    ap.add_argument("--update", action="store_true", help="rewrite the generated block of docs/REFERENCE.md")
    a = ap.parse_args()
    ref_path = os.path.join(a.src, "docs", "REFERENCE.md")
    reference = open(ref_path, encoding="utf-8").read()
    readme = open(os.path.join(a.src, "README.md"), encoding="utf-8").read()
    failures = []
    # Each block between '<!-- BEGIN GENERATED: apibrm help ARGS (...) -->' and the next
    # '<!-- END GENERATED -->' is `apibrm help ARGS`, unchanged.
    blocks = list(re.finditer(r"^" + re.escape(BEGIN) + r": apibrm help (\S+)[^\n]*\n", reference, re.M))
    if not blocks:
        failures.append("docs/REFERENCE.md: no generated block")
    for m in reversed(blocks):
        j = reference.index(END, m.end())
        block = "\n" + run(a.bin, "help", m.group(1))
        if a.update:
            reference = reference[:m.end()] + block + reference[j:]
        elif reference[m.end():j] != block:
            failures.append(f"docs/REFERENCE.md: the generated block differs from `apibrm help {m.group(1)}` (run with --update)")
    if a.update:
        with open(ref_path, "w", encoding="utf-8") as f:
            f.write(reference)
        print(f"reference_test: docs/REFERENCE.md regenerated ({len(blocks)} blocks)")
    commands = help_commands(run(a.bin, "--help"))
    if sorted(readme_commands(readme)) != sorted(commands):
        failures.append(f"README's command table {sorted(readme_commands(readme))} != apibrm --help {sorted(commands)}")
    checks = help_commands(run(a.bin, "help", "check"))
    if sorted(c for c in readme_commands(readme) if c.startswith("check ")) != sorted(checks):
        failures.append(f"README's check commands != apibrm help check {sorted(checks)}")
    for c in commands:
        if c == "svr":
            shown = help_flags(run(a.bin, "help", "svr"))
        else:
            shown = [f for f in help_flags(run(a.bin, *c.split(), "--help")) if f != "--help"]
        listed = reference_flags(reference, c)
        if listed is None:
            failures.append(f"REFERENCE.md has no section for apibrm {c}")
        elif shown != listed:
            failures.append(f"apibrm {c} --help lists {shown}, REFERENCE.md lists {listed}")
    for f in failures:
        print("reference_test: " + f)
    if failures:
        sys.exit(1)
    print(f"reference_test: REFERENCE.md and README agree with the command, key and domain tables ({len(commands)} commands)")


if __name__ == "__main__":
    main()
