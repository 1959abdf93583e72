#!/usr/bin/env python3
"""Runs the command lines of README.md and docs/**/*.md that are marked runnable, as a new
user would: in a fresh temporary folder, with `build/` there pointing at this build, so
`build/rdfl ...` works as printed (and `rdfl` too: the build folder is first on PATH).

A code block (fenced, or indented by four spaces) is runnable when the line before it
(blank lines aside) is a marker comment:

    <!-- doc-test -->
    <!-- doc-test append[train,compare,sweep]="--iterations 2 --restarts 1" skip="reproduce all" -->

- append[CMD,...]="FLAGS" appends FLAGS to every `rdfl CMD` line of the block (to keep a
  documented job short in CI without changing what the reader sees);
- skip="TEXT" skips lines containing TEXT (say why next to the marker);
- expect=N: the exit status every line of the block must have (default 0).

Lines starting with ./setup.sh (the set-up itself, which CI runs) and comment lines are
skipped (of "./setup.sh && CMD" only CMD runs); "\\" continuations are joined; a trailing "# comment" is left to the shell. The
blocks of one file run in order in one folder, so a later block may use an earlier
block's output. Usage: doc_commands.py BUILD_DIR SOURCE_DIR [FILE.md ...]
"""
import os
import re
import shlex
import subprocess
import sys
import tempfile

MARKER = re.compile(r"^\s*<!--\s*doc-test\b(.*?)-->\s*$")
APPEND = re.compile(r'append\[([a-z0-9_,-]+)\]="([^"]*)"')
SKIP = re.compile(r'skip="([^"]*)"')
EXPECT = re.compile(r"expect=(\d+)")


def blocks(path):
    """Yields (line number, options, [command lines]) for each marked block of `path`."""
    lines = open(path, encoding="utf-8").read().split("\n")
    i = 0
    while i < len(lines):
        m = MARKER.match(lines[i])
        i += 1
        if not m:
            continue
        opts = m.group(1)
        while i < len(lines) and not lines[i].strip():
            i += 1
        start = i + 1
        body = []
        if i < len(lines) and lines[i].lstrip().startswith("```"):
            i += 1
            while i < len(lines) and not lines[i].lstrip().startswith("```"):
                body.append(lines[i])
                i += 1
            i += 1
        else:
            while i < len(lines) and (lines[i].startswith("    ") or not lines[i].strip()):
                if lines[i].strip():
                    body.append(lines[i][4:])
                i += 1
        if not body:
            raise SystemExit(f"{path}:{start - 1}: a doc-test marker with no code block after it")
        yield start, opts, join_continuations(body)


def join_continuations(body):
    out, current = [], ""
    for line in body:
        if line.rstrip().endswith("\\"):
            current += line.rstrip()[:-1] + " "
            continue
        out.append((current + line).strip())
        current = ""
    if current:
        out.append(current.strip())
    return [l for l in out if l and not l.startswith("#")]


def with_appends(command, appends):
    """Adds the block's append flags after `rdfl [--plugin P] CMD ...` (before any `&&`, `|`, `#`)."""
    for part_sep in ("&&",):
        if part_sep in command:
            return f" {part_sep} ".join(with_appends(p.strip(), appends) for p in command.split(part_sep))
    words = command.split()
    for k, w in enumerate(words):
        if os.path.basename(w) in ("rdfl", "rdfl_benchmarks", "rdfl_reuse_bound"):
            rest = words[k + 1:]
            while rest[:1] == ["--plugin"]:
                rest = rest[2:]
            name = "rdfl_benchmarks" if w.endswith("rdfl_benchmarks") else (
                "rdfl_reuse_bound" if w.endswith("rdfl_reuse_bound") else (rest[0] if rest else ""))
            extra = appends.get(name)
            if not extra:
                return command
            cut = len(command)
            for stop in (" | ", " > ", " #"):
                pos = command.find(stop)
                if pos != -1:
                    cut = min(cut, pos)
            return command[:cut].rstrip() + " " + extra + command[cut:]
    return command


def main():
    build, source = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    files = sys.argv[3:] or [os.path.join(source, "README.md")] + sorted(
        os.path.join(d, f) for d, _, fs in os.walk(os.path.join(source, "docs")) for f in fs if f.endswith(".md"))
    env = dict(os.environ, PATH=build + os.pathsep + os.environ.get("PATH", ""))
    ran = failed = 0
    for path in files:
        marked = list(blocks(path))
        if not marked:
            continue
        with tempfile.TemporaryDirectory(prefix="rdfl-doc-") as work:
            os.symlink(build, os.path.join(work, "build"))
            for start, opts, commands in marked:
                appends = {}
                for names, flags in APPEND.findall(opts):
                    for name in names.split(","):
                        appends[name] = flags
                skips = SKIP.findall(opts)
                expect = int(EXPECT.search(opts).group(1)) if EXPECT.search(opts) else 0
                for command in commands:
                    # "./setup.sh && CMD": the set-up is CI's own first step; run CMD.
                    command = re.sub(r"^\./setup\.sh( --\S+)? && ", "", command)
                    if command.startswith("./setup.sh") or any(s in command for s in skips):
                        print(f"skip  {os.path.relpath(path, source)}:{start}: {command}")
                        continue
                    command = with_appends(command, appends)
                    ran += 1
                    p = subprocess.run(["bash", "-o", "pipefail", "-c", command], cwd=work, env=env,
                                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600)
                    status = "ok" if p.returncode == expect else "FAIL"
                    print(f"{status:5} {os.path.relpath(path, source)}:{start}: {command}  (exit {p.returncode})")
                    if p.returncode != expect:
                        failed += 1
                        print("      " + "\n      ".join(p.stdout.strip().split("\n")[-15:]))
    print(f"doc commands: {ran - failed} passed, {failed} failed")
    if ran == 0:
        print("no runnable doc commands found: the markers are missing")
        return 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
