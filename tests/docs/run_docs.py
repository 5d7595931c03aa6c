#!/usr/bin/env python3
"""Docs are tests: run every shell command of one markdown file (README.md, docs/*.md).

Usage (CTest runs it once per file, as docs.README, docs.CALIBRATION, ...):
    run_docs.py --source=SRC --build=BUILD --shared=SHARED [--scratch=DIR] [--list] FILE.md

Conventions of the docs (docs/DOCS_TESTS.md says the same for writers):
  * A fenced block whose info string starts with `sh` or `bash` is run. The blocks of a file
    run in order in ONE bash process (so `B=build/sdhcal` and the files an earlier block made
    carry on), with `set -eE -o pipefail`: the first command that exits non-zero fails the file.
  * ```sh norun   (any further word `norun` in the info string; GitHub renders only the first
    word) marks a block that is not run. The text beside it says why (the ./dev set-up
    commands, a Slurm cluster, a benchmark that takes minutes).
  * ```text (output), ```yaml, ```json, ```python, ```cpp ... are never run. A fence without an
    info string is an error: every block says what it is.
  * The binary is spelled `build/sdhcal` (or `$B` after `B=build/sdhcal`): a bare `sdhcal` as a
    command in an sh block, after `$ ` in a text transcript, or as the first word of inline
    code that carries `--` flags, is an error (`sdhcal reco` naming a command is fine).

Where the commands run: a fresh scratch folder BUILD/docs-tests/<FILE> (deleted and made
again for every run) holding
  * `build` -> BUILD (the build folder CTest runs in), so `build/sdhcal` is the binary under
    test, whatever the build folder is called;
  * symlinks to the source tree's configs/, workflow/, tests/, dev and .ci/ (what documented
    commands read), and docs/ as a tree of empty folders (so an `--output=docs/img/...` of a
    documented command writes into the scratch folder, never into the source tree); nothing
    else of the source tree is reachable, so an output cannot land in a code folder;
  * `../shared` resolves to the real shared data folder: BUILD/docs-tests/shared -> SHARED.

Rewrite rules (small overrides so that the suite stays short; the docs' text is never edited;
each rule applies to the lines of sh blocks only, and the log lists every line it changed):
  R1  --events=N                    becomes --events=min(N, 400)
  R2  build/sdhcal demo / $B demo   without --events gets --events=200
  R3  snakemake ...                 gets `--configfile workflow/config_test.yaml
                                    docs_test_campaign.yaml` right after the word (a file the
                                    harness writes into the scratch folder):
                                    the test campaign of tests/cluster/slurm_local.sh (pi- and
                                    e-, 2 energies x 2 files x 200 events) with `sdhcal:` set
                                    to BUILD/sdhcal (the campaign's default, the repository's
                                    build/sdhcal, is not the binary under test).
The blocks run with /usr/bin and /bin first on PATH (Debian's python3, with the packages
./dev installs). A failure prints the file, the line of the block and of the command, the command, its exit
code and its stderr, then the last lines of the file's stdout.
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import time

RUN_LANGS = {"sh", "bash"}
# The source entries a documented command may read, linked into the scratch folder. Only these:
# with a link to a code folder (report/, io/, ...), an output of the same name (say
# --output_dir=report) would land inside the source tree.
LINKED = ("configs", "workflow", "tests", "dev", ".ci")
MAX_EVENTS = 400  # the README's calibration needs a two-step peak at 4 energies
DEMO_EVENTS = 200

FENCE = re.compile(r"^(?P<indent> {0,12})(?P<fence>`{3,}|~{3,})(?P<info>.*)$")
# A bare `sdhcal` in command position: at the start, or after ; | & ( $( `, or after do/then/
# else/time, and not part of a path (build/sdhcal) or a longer word (sdhcal_version).
BARE = re.compile(r"(?:^|[;|&(`]|\$\(|\b(?:do|then|else|time|exec)\b)\s*sdhcal(?=\s|$)")
EVENTS = re.compile(r"--events=(\d+)")
DEMO = re.compile(r"((?:\bbuild/sdhcal|\$\{?B\}?)\s+demo)\b")
SNAKEMAKE = re.compile(r"(?:^|(?<=[;|&(\s]))snakemake(?=\s|$)")


class Block:
    def __init__(self, line, info, lines):
        self.line = line            # 1-based line of the opening fence
        self.info = info.split()
        self.lines = lines          # (line number, text) of the content, indent removed

    @property
    def lang(self):
        return self.info[0] if self.info else ""

    @property
    def runs(self):
        return self.lang in RUN_LANGS and "norun" not in self.info[1:]


def parse_blocks(text):
    """The fenced code blocks of a markdown text, and the errors of unclosed fences."""
    blocks, errors = [], []
    lines = text.split("\n")
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m or (m.group("fence")[0] == "`" and "`" in m.group("info")):
            i += 1
            continue
        indent, fence, info = len(m.group("indent")), m.group("fence"), m.group("info").strip()
        start, body = i + 1, []
        i += 1
        while i < len(lines):
            c = FENCE.match(lines[i])
            if c and c.group("fence")[0] == fence[0] and len(c.group("fence")) >= len(fence) \
                    and not c.group("info").strip():
                break
            raw = lines[i]
            body.append((i + 1, raw[indent:] if raw[:indent].strip() == "" else raw.lstrip()))
            i += 1
        else:
            errors.append(f"line {start}: the block opened here is never closed")
        blocks.append(Block(start, info, body))
        i += 1
    return blocks, errors


def strip_comment(line):
    """The line without a shell comment (a # at the start or after a blank, outside quotes)."""
    quote = None
    for k, ch in enumerate(line):
        if quote:
            if ch == quote:
                quote = None
        elif ch in "'\"":
            quote = ch
        elif ch == "#" and (k == 0 or line[k - 1] in " \t"):
            return line[:k]
    return line


INLINE = re.compile(r"(?<!`)`([^`]+)`(?!`)")


def lint_inline(path, text, blocks):
    """Inline code outside the blocks that is a command (`sdhcal CMD --flag...`, possibly over
    a line break) must spell the binary build/sdhcal too; a bare `sdhcal reco` naming a
    command in prose is fine."""
    lines = text.split("\n")
    for b in blocks:  # blank the blocks (fences included), keeping the line numbers
        for n in range(b.line, min(b.line + len(b.lines) + 2, len(lines) + 1)):
            lines[n - 1] = ""
    prose = "\n".join(lines)
    errors = []
    for m in INLINE.finditer(prose):
        code = " ".join(m.group(1).split())
        # `sdhcal reco --input=...` is a command; `sdhcal reco: error: ...` is its output.
        if re.match(r"sdhcal\s+[a-z][a-z-]*\s.*--\w", code):
            n = prose.count("\n", 0, m.start()) + 1
            errors.append(f"{path}:{n}: a bare `sdhcal` command in inline code; write "
                          f"build/sdhcal: `{code}`")
    return errors


def lint(path, blocks):
    errors = []
    for b in blocks:
        if not b.info:
            errors.append(f"{path}:{b.line}: a code block without an info string: tag it "
                          "```sh (runs), ```sh norun (with the reason in the text) or ```text")
            continue
        for n, text in b.lines:
            if b.lang in RUN_LANGS:
                code = strip_comment(text)
            elif b.lang in ("text", "console") and text.startswith("$ "):
                code = text[2:]
            else:
                continue
            if BARE.search(code):
                errors.append(f"{path}:{n}: a bare `sdhcal` command; write build/sdhcal "
                              f"(or $B after B=build/sdhcal): {text.strip()}")
    return errors


def rewrite(text, snakemake_configs):
    """The line as the harness runs it (rules R1-R3 of the header)."""
    out = EVENTS.sub(lambda m: f"--events={min(int(m.group(1)), MAX_EVENTS)}", text)
    if DEMO.search(strip_comment(out)) and "--events" not in out:
        out = DEMO.sub(lambda m: f"{m.group(1)} --events={DEMO_EVENTS}", out, count=1)
    if SNAKEMAKE.search(strip_comment(out)):
        out = SNAKEMAKE.sub("snakemake --configfile " + " ".join(snakemake_configs), out,
                            count=1)
    return out


def make_scratch(source, build, shared, scratch):
    root = os.path.dirname(scratch)
    os.makedirs(root, exist_ok=True)
    link = os.path.join(root, "shared")
    if os.path.islink(link) or os.path.exists(link):
        if os.path.realpath(link) != os.path.realpath(shared):
            os.remove(link)
    if not os.path.lexists(link):
        try:
            os.symlink(os.path.realpath(shared), link)
        except FileExistsError:  # another file's test (ctest -j) made it first: the same link
            pass
    if os.path.lexists(scratch):
        shutil.rmtree(scratch)
    os.makedirs(scratch)
    build_real = os.path.realpath(build)
    for name in LINKED:
        if os.path.lexists(os.path.join(source, name)):
            os.symlink(os.path.join(source, name), os.path.join(scratch, name))
    os.symlink(build_real, os.path.join(scratch, "build"))
    for dirpath, dirnames, _ in os.walk(os.path.join(source, "docs")):
        rel = os.path.relpath(dirpath, source)
        os.makedirs(os.path.join(scratch, rel), exist_ok=True)


# Line 1 of the script (line 1 of a markdown file is never inside a block). The ERR trap
# records the failing line, exit code and command; the DEBUG trap echoes every command to
# stdout as FILE:LINE: $ COMMAND and puts a marker with its line into stderr, so that the
# stderr of the failing command can be told from the rest.
PRELUDE = (
    "set -eE -o pipefail; "
    "__doc_err() { printf '%s\\t%s\\t%s\\n' \"$2\" \"$1\" \"$3\" > \"$__DOC_FAIL\"; exit \"$1\"; }; "
    "trap '__doc_err $? $LINENO \"$BASH_COMMAND\"' ERR; "
    "trap '[[ $BASH_COMMAND == __doc_* ]] || { printf \"\\036%s\\n\" \"$LINENO\" >&2; "
    "printf \"%s:%s: $ %s\\n\" \"$__DOC_FILE\" \"$LINENO\" \"$BASH_COMMAND\"; }' DEBUG"
)


def build_script(blocks, nlines, snakemake_configs):
    """One bash script whose line L is line L of the markdown file (so $LINENO is the file's
    line): the run blocks' lines (rewritten), blank lines elsewhere, the prelude on line 1."""
    script = [""] * (nlines + 1)
    changed = []
    for b in blocks:
        if not b.runs:
            continue
        for n, text in b.lines:
            new = rewrite(text, snakemake_configs)
            if new != text:
                changed.append((n, text.strip(), new.strip()))
            script[n] = new
    script[1] = PRELUDE
    return "\n".join(script[1:]) + "\n", changed


def split_stderr(text):
    """The stderr stream as (line, text) chunks, split at the DEBUG trap's markers."""
    chunks, line, cur = [], None, []
    for part in text.split("\n"):
        if part.startswith("\036"):
            chunks.append((line, "\n".join(cur)))
            line, cur = part[1:], []
        else:
            cur.append(part)
    chunks.append((line, "\n".join(cur)))
    return chunks


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--source", required=True)
    ap.add_argument("--build", required=True)
    ap.add_argument("--shared", required=True)
    ap.add_argument("--scratch")
    ap.add_argument("--list", action="store_true", help="print the blocks and rewrites, run nothing")
    ap.add_argument("file")
    a = ap.parse_args()

    source = os.path.realpath(a.source)
    path = a.file if os.path.isabs(a.file) else os.path.join(source, a.file)
    rel = os.path.relpath(path, source)
    name = os.path.splitext(os.path.basename(path))[0]
    scratch = os.path.abspath(a.scratch or os.path.join(a.build, "docs-tests", name))
    with open(path, encoding="utf-8") as f:
        text = f.read()
    blocks, errors = parse_blocks(text)
    errors = [f"{rel}:{e}" for e in errors] + lint(rel, blocks) + lint_inline(rel, text, blocks)
    campaign = os.path.join(scratch, "docs_test_campaign.yaml")
    configs = ["workflow/config_test.yaml", os.path.basename(campaign)]
    script, changed = build_script(blocks, text.count("\n") + 1, configs)
    runs = [b for b in blocks if b.runs]
    norun = [b for b in blocks if b.lang in RUN_LANGS and not b.runs]
    print(f"{rel}: {len(blocks)} code blocks, {len(runs)} run, {len(norun)} marked norun "
          f"(lines {', '.join(str(b.line) for b in norun) or 'none'})")
    for n, old, new in changed:
        print(f"{rel}:{n}: rewritten: {new}")
    if errors:
        print("\n".join(errors), file=sys.stderr)
        print(f"FAILED: {rel}: {len(errors)} problem(s) in the code blocks", file=sys.stderr)
        return 1
    if a.list or not runs:
        return 0

    if not os.path.exists(os.path.join(a.build, "sdhcal")):
        print(f"FAILED: {a.build}/sdhcal does not exist: build it first", file=sys.stderr)
        return 1
    if not os.path.isdir(a.shared):
        print(f"FAILED: the shared data folder {a.shared} does not exist", file=sys.stderr)
        return 1
    make_scratch(source, a.build, a.shared, scratch)
    with open(campaign, "w") as f:
        f.write("# written by tests/docs/run_docs.py (rule R3): the binary under test\n")
        f.write(f"sdhcal: {os.path.realpath(os.path.join(a.build, 'sdhcal'))}\n")
    script_path = os.path.join(scratch, ".docs_test.sh")
    with open(script_path, "w") as f:
        f.write(script)
    fail_path = os.path.join(scratch, ".docs_test.fail")
    out_path = os.path.join(scratch, ".docs_test.stdout")
    err_path = os.path.join(scratch, ".docs_test.stderr")
    # Debian's programs first, as on the fresh Debian machine the docs are written for: the
    # python3 of a documented command is the one ./dev installs packages for (python3-pandas),
    # not a python3 of another installation that happens to come first on this PATH.
    path = "/usr/bin:/bin:" + os.environ.get("PATH", "")
    env = dict(os.environ, PATH=path, __DOC_FAIL=fail_path, __DOC_FILE=rel)
    t0 = time.monotonic()
    with open(out_path, "w") as out, open(err_path, "w") as err:
        rc = subprocess.call(["bash", "--noprofile", "--norc", script_path], cwd=scratch,
                             env=env, stdout=out, stderr=err, stdin=subprocess.DEVNULL)
    seconds = time.monotonic() - t0
    with open(out_path, errors="replace") as f:
        stdout = f.read()
    with open(err_path, errors="replace") as f:
        stderr = f.read()
    commands = [l for l in stdout.split("\n") if l.startswith(rel + ":")]
    if rc == 0:
        print(f"{rel}: {len(commands)} commands passed in {seconds:.1f} s "
              f"(scratch folder {scratch})")
        return 0

    line, cmd = "?", "?"
    if os.path.exists(fail_path):
        with open(fail_path) as f:
            fields = f.read().rstrip("\n").split("\t", 2)
        if len(fields) == 3:
            line, rc_text, cmd = fields
            rc = int(rc_text)
    block = max((b.line for b in runs if b.line <= int(line)), default="?") \
        if line.isdigit() else "?"
    chunks = split_stderr(stderr)
    mine = [t for l, t in chunks if l == line and t.strip()]
    own = mine[-1] if mine else "(nothing on stderr)"
    print(f"FAILED: {rel}:{line} (the block at line {block}): exit code {rc}", file=sys.stderr)
    print(f"  command: {cmd}", file=sys.stderr)
    print("  its stderr:", file=sys.stderr)
    for l in own.strip("\n").split("\n")[-40:]:
        print("    " + l, file=sys.stderr)
    tail = []
    for l in stdout.rstrip("\n").split("\n"):
        if not tail or l != tail[-1]:  # the DEBUG trap echoes the failing command twice
            tail.append(l)
    tail = tail[-15:]
    print("  the last lines of stdout (commands are echoed as FILE:LINE: $ ...):", file=sys.stderr)
    for l in tail:
        print("    " + l, file=sys.stderr)
    print(f"  scratch folder: {scratch}", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
