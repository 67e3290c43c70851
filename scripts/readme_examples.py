#!/usr/bin/env python3
"""Runs every example of README.md exactly as written (issue 23).

    readme_examples.py --sinew build/apps/sinew --python-path build/python [--readme README.md]

Takes the ```sh block of the "## Commands" section (continuation lines joined,
comments after '#' are shell comments and stay) and every ```python block, and
runs them in order, one by one, in a fresh working folder in which `data`,
`fuzz`, `scripts` and `examples` are links to the repository's folders, so
commands see the same relative paths as in a checkout and write their results
(results/...) into the working folder, not into the repository. `sinew` is the
built binary (its folder first on PATH). Fails on the first example that exits
non-zero, printing the command, its exit status and the tail of its output.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time


def blocks(text, lang):
    """Code blocks ```lang ... ``` of `text`, as (first line number, body)."""
    out, lines, i = [], text.splitlines(), 0
    while i < len(lines):
        if lines[i].strip() == "```" + lang:
            start, body = i + 2, []
            i += 1
            while i < len(lines) and lines[i].strip() != "```":
                body.append(lines[i])
                i += 1
            out.append((start, body))
        i += 1
    return out


def section(text, title):
    """The text of the '## title' section (up to the next '## ')."""
    m = re.search(r"^## " + re.escape(title) + r"\s*$(.*?)(?=^## |\Z)", text, re.M | re.S)
    if not m:
        sys.exit("readme_examples: error: README has no '## %s' section" % title)
    return m.group(1), text[: m.start()].count("\n") + 1


def commands(body, first_line):
    """Shell commands of a block, backslash continuations joined: (line, command)."""
    cmds, cur, at = [], "", None
    for k, line in enumerate(body):
        if at is None:
            at = first_line + k
        stripped = line.rstrip()
        if stripped.endswith("\\"):
            cur += stripped[:-1] + " "
            continue
        cur += line
        if cur.strip() and not cur.strip().startswith("#"):
            cmds.append((at, cur.strip()))
        cur, at = "", None
    return cmds


def run(cmd, cwd, env, line, timeout):
    t0 = time.monotonic()
    p = subprocess.run(cmd, shell=True, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       timeout=timeout, executable="/bin/bash")
    dt = time.monotonic() - t0
    print("README.md:%d: exit %d in %.1f s: %s" % (line, p.returncode, dt, cmd.split("#")[0].strip()[:110]))
    if p.returncode != 0:
        out = p.stdout.decode(errors="replace")
        print("readme_examples: FAIL: README.md:%d exited %d:\n%s" % (line, p.returncode, out[-3000:]))
        return False
    return True


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sinew", required=True, help="the built sinew binary")
    ap.add_argument("--python-path", required=True, help="folder holding the built 'sinew' Python package")
    ap.add_argument("--readme", default=os.path.join(os.path.dirname(__file__), "..", "README.md"))
    ap.add_argument("--timeout", type=float, default=600, help="per example [s]")
    a = ap.parse_args()
    repo = os.path.dirname(os.path.abspath(a.readme))
    text = open(a.readme, encoding="utf-8").read()
    cmd_text, cmd_line = section(text, "Commands")
    sh = blocks(cmd_text, "sh")
    if not sh:
        sys.exit("readme_examples: error: README's Commands section has no ```sh block")
    examples = commands(sh[0][1], cmd_line + sh[0][0])
    py = [(start, "\n".join(body)) for start, body in blocks(text, "python")]
    if len(examples) < 5:
        sys.exit("readme_examples: error: only %d commands found in the Commands block" % len(examples))

    work = tempfile.mkdtemp(prefix="sinew-readme-")
    try:
        for d in ("data", "fuzz", "scripts", "examples"):
            if os.path.isdir(os.path.join(repo, d)):
                os.symlink(os.path.join(repo, d), os.path.join(work, d))
        env = dict(os.environ)
        env["PATH"] = os.path.dirname(os.path.abspath(a.sinew)) + os.pathsep + env.get("PATH", "")
        env["PYTHONPATH"] = os.path.abspath(a.python_path)
        if os.path.basename(a.sinew) != "sinew":
            sys.exit("readme_examples: error: --sinew must be the 'sinew' binary, got " + a.sinew)
        for line, cmd in examples:
            if not run(cmd, work, env, line, a.timeout):
                return 1
        for line, code in py:
            path = os.path.join(work, "example_%d.py" % line)
            with open(path, "w", encoding="utf-8") as f:
                f.write(code + "\n")
            if not run("/usr/bin/python3 " + path, work, env, line, a.timeout):
                return 1
        print("readme_examples: OK: %d commands and %d Python blocks ran as written" % (len(examples), len(py)))
        return 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
