"""docs/REFERENCE.md's promises about the Python module, walked mechanically:

- every call its table writes as `name(arg, key=default, ...)` exists, with exactly those arguments in
  that order and those defaults (the signature pybind11 reports);
- every attribute or method it lists for a class (`QHat`: `values(states)`, `support`, ...) exists;
- every module-level function and class the module has appears in the table (nothing undocumented).
"""
import ast
import os
import re

import pytest

SRC = os.environ.get("APIBRM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


def python_rows():
    text = open(os.path.join(SRC, "docs", "REFERENCE.md"), encoding="utf-8").read()
    section = text[text.index("## The Python module"):]
    return [line for line in section.split("\n") if line.startswith("| `")]


def python_table():
    """The first column of each row: the calls and members."""
    return [row.split("|")[1] for row in python_rows()]


def documented_calls():
    """(owner, name, args) of every `name(args)` in the table's first column; owner: a class or None."""
    calls = []
    for cell in python_table():
        owner = None
        m = re.match(r"\s*`(\w+)(?:\([^`]*\))?`:", cell)
        if m:
            owner = m.group(1)
        for name, args in re.findall(r"`((?:\w+\.)?\w+)\(([^`]*)\)`", cell):
            if "." in name:
                owner, name = name.split(".")
            calls.append((owner, name, args))
    return calls


def parse_args(text):
    """'x, y, kernel="rbf", **params' → [('x', None), ('y', None), ('kernel', 'rbf'), ('**params', None)]."""
    out = []
    for part in re.split(r",\s*(?![^\[]*\])", text.strip()) if text.strip() else []:
        if "=" in part:
            k, v = part.split("=", 1)
            out.append((k.strip(), ast.literal_eval(v.strip())))
        else:
            out.append((part.strip(), None))
    return out


def signature_args(doc, name):
    """The arguments of pybind11's first signature line 'name(a: T, b: T = 1, ...) -> R'."""
    line = next(l for l in doc.split("\n") if l.startswith(name + "("))
    inner = line[len(name) + 1:line.rindex(") ->")]
    out = []
    for part in re.split(r",\s*(?![^\[]*\])", inner) if inner else []:
        key, _, default = part.partition(" = ")
        key = key.split(":")[0].strip()
        if key == "self":
            continue
        if key.startswith("**"):
            out.append((key, None))
            continue
        out.append((key, ast.literal_eval(default) if default else None))
    return out


def same_default(a, b):
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool) and not isinstance(b, bool):
        return float(a) == float(b)
    return a == b


@pytest.mark.parametrize("owner,name,args", documented_calls(), ids=lambda v: str(v))
def test_every_documented_call_has_its_arguments_and_defaults(apibrm, owner, name, args):
    cls = getattr(apibrm, owner) if owner else None
    target = getattr(cls, name) if cls is not None and name != owner and hasattr(cls, name) else getattr(apibrm, name)
    if isinstance(target, type):
        target = target.__init__
    documented = parse_args(args)
    actual = signature_args(target.__doc__, "__init__" if name == owner or isinstance(getattr(apibrm, name, None), type) else name)
    star = lambda k: "**" if k.startswith("**") else k  # any name of the keyword catch-all
    assert [star(k) for k, _ in documented] == [star(k) for k, _ in actual], f"{name}: REFERENCE {documented} != module {actual}"
    for (k, d), (_, a) in zip(documented, actual):
        if d is not None or a is not None:
            assert same_default(d, a), f"{name}({k}=): REFERENCE {d!r} != module {a!r}"


def test_every_listed_member_exists(apibrm):
    for cell in python_table():
        m = re.match(r"\s*`(\w+)(?:\([^`]*\))?`:(.*)", cell)
        if not m:
            continue
        cls = getattr(apibrm, m.group(1))
        for member in re.findall(r"`(\w+)(?:\(|`)", m.group(2)):
            if member != m.group(1) and not hasattr(apibrm, member):
                assert hasattr(cls, member), f"{m.group(1)}.{member} is in REFERENCE but not in the module"


def test_everything_the_module_offers_is_documented(apibrm):
    names = set()
    for row in python_rows():
        names.update(re.findall(r"`(?:\w+\.)?(\w+)", row))
    public = {n for n in dir(apibrm) if not n.startswith("_")}
    undocumented = sorted(n for n in public if n not in names and not isinstance(getattr(apibrm, n), (int, float, str)))
    assert not undocumented, f"in the module but not in REFERENCE's Python table: {undocumented}"
