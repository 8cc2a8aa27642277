#!/usr/bin/env python3
"""Checks that tests/function_length.py measures what the 80-line rule means on known files: a
definition with a wrapped signature, a member defined inside its class, a function in an unnamed
namespace, a lambda counted inside its function, and the exit codes (0, 1 too long, 2 bad input)."""
import os
import subprocess
import sys
import tempfile

GATE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "function_length.py")


def body(n):
    return "".join(f"  x += {i};\n" for i in range(n))


CASES = {
    # name: (source, the function's expected length in lines)
    "wrapped": ("namespace a {\ndouble wrapped(int x,\n               int y)\n{\n" + body(80) + "  return x;\n}\n}\n", 85),
    "member": ("struct S {\n  int member(int x) {\n" + body(10) + "    return x;\n  }\n};\n", 13),
    "anon": ("namespace {\nint anon(int x) {\n" + body(3) + "  auto f = [&](int y) {\n    return y + x;\n  };\n"
             "  return f(x);\n}\n}\n", 9),
}


def gate(*args):
    return subprocess.run([sys.executable, GATE, *args], capture_output=True, text=True)


def main():
    with tempfile.TemporaryDirectory() as tmp:
        for name, (src, _) in CASES.items():
            with open(os.path.join(tmp, name + ".cc"), "w") as f:
                f.write(src)
        top = gate("--top", "10", tmp)
        assert top.returncode == 0, top.stderr
        rows = {line.split()[-1].split("::")[-1]: int(line.split()[0]) for line in top.stdout.splitlines() if "  " in line}
        for name, (_, n) in CASES.items():
            assert rows.get(name) == n, f"{name}: measured {rows.get(name)}, expected {n}\n{top.stdout}"
        assert len(rows) == len(CASES), f"a lambda or a declaration was counted as a function:\n{top.stdout}"
        over = gate("--max", "80", tmp)
        assert over.returncode == 1 and "wrapped.cc:2: 85 lines" in over.stdout, over.stdout + over.stderr
        assert gate("--max", "85", tmp).returncode == 0
        missing = gate("--max", "80", os.path.join(tmp, "no_such_folder"))
        assert missing.returncode == 2 and "no_such_folder" in missing.stderr, missing.stderr
    print("function_length_test: ok")


if __name__ == "__main__":
    main()
