"""The manual stays true: every example in the manual (README.md and the
READMEs of c/, pipeline/, report/ and tests/, where its sections moved: MANUAL) and `taga --help`
runs as written, and every option of the command line and every make variable is documented.

What counts as an example (the rule): a line of a README code block (indented by four spaces)
whose first word is a program of the project, `build/taga`, `taga`, `.venv/bin/python` or
`make`. A line with `[`, `...` or ` | ` is a synopsis: its options are checked, not run. The
others run as written, each code block's lines in order, with bash, in a scratch copy of the
checkout (symbolic links to its files, its own runs/ and build/, `build/taga` and `taga` being
the simulator under test), so that they write nothing into the checkout. A run must exit 0 and
write summary.json into its --out folder (default runs/<name of the last file>), and every
runs/... path the line's comment names must exist afterwards. Only the examples in SKIP are not
run, each with its reason.

`taga --help` has no command to run, but it names parameter paths (`--set PATH=VALUE; PATH is
dotted (...)`): each must be a path of one of the two models, and `taga check MODEL --set
PATH=VALUE` must accept it with the value it has there. The README's inline paths get the same
existence check, against the models and the scenarios.
"""
from __future__ import annotations

import json
import os
import re
import shlex
import subprocess
from pathlib import Path

import pytest
from helpers import MODEL91, MODEL95, ROOT, SANITIZED

from pipeline.taga.client import yamltext

README = ROOT / "README.md"
# The manual: the top README and the READMEs of the folders it points to for the rest.
MANUAL = [README, *(ROOT / d / "README.md" for d in ("c", "pipeline", "report", "tests"))]
PROGRAMS = ("build/taga", "taga", ".venv/bin/python", "make")
# Examples that are not run, with the reason; each must still be in the manual (a test checks it).
SKIP = {
    "make test": "the whole test suite, of which this test is a part",
    "make report": "the whole pipeline (hours on two cores)",
    "make report CORES=8": "the whole pipeline (hours on two cores)",
    "make report QUICK=1 RESULTS=DIR": "the quick pipeline (minutes); tests/test_pipeline.py runs it",
    "make report MODEL=FILE": "the whole pipeline, on a model of the reader's choice",
    "make regress": "the whole pipeline's robustness sweeps (hours)",
    "make regress UPDATE=1": "rewrites pipeline/regress/baseline.yaml after the whole pipeline",
    "make regress QUICK=1": "the quick pipeline; tests/test_pipeline.py runs it",
    "make calibrate": "the CMA-ES calibration (hours); tests/test_calibrate.py runs `make calibrate` on a tiny search",
    "build/taga floquet params/models/taga1991.yaml --out runs/t91-floquet":
        "the same estimate (the defaults: eps 1, 4 phases; 15 s of CPU) that "
        "tests/test_limit_cycle.py::test_floquet_multipliers_of_the_1991_walker makes and checks",
}
# the parts of the checkout a scratch copy does not link: what the examples write, and version control
NOT_LINKED = {"runs", "results", "build", ".git", ".snakemake"}


# ---- reading the manual -------------------------------------------------------------------
def code_blocks(text: str) -> list[list[tuple[int, str]]]:
    """The README's indented code blocks, as (line number, line without its indent) lists."""
    blocks: list[list[tuple[int, str]]] = []
    cur: list[tuple[int, str]] = []
    prev_blank = True
    for no, line in enumerate(text.splitlines(), 1):
        if line.startswith("    ") and (cur or prev_blank):
            cur.append((no, line[4:]))
        elif cur:
            blocks.append(cur)
            cur = []
        prev_blank = not line.strip()
    if cur:
        blocks.append(cur)
    return blocks


def manual_text() -> str:
    return "\n".join(f.read_text() for f in MANUAL)


def manual_blocks() -> list[tuple[str, list[tuple[int, str]]]]:
    """Every code block of the manual with the README it is in (relative to the checkout)."""
    return [(str(f.relative_to(ROOT)), b) for f in MANUAL for b in code_blocks(f.read_text())]


def split_comment(line: str) -> tuple[str, str]:
    """A shell line and its trailing comment (` # ...`)."""
    m = re.search(r"\s#\s", line)
    return (line[:m.start()].strip(), line[m.end():].strip()) if m else (line.strip(), "")


def is_example(cmd: str) -> bool:
    return cmd.split(" ", 1)[0] in PROGRAMS


def is_synopsis(cmd: str) -> bool:
    return "[" in cmd or "..." in cmd or " | " in cmd


def examples() -> list[list[tuple[str, str, str]]]:
    """Per code block, its examples: (where: "FILE line N", command, comment)."""
    out = []
    for name, block in manual_blocks():
        ex = [(f"{name} line {no}", *split_comment(line)) for no, line in block]
        ex = [e for e in ex if is_example(e[1])]
        if ex:
            out.append(ex)
    return out


def runnable_blocks() -> list[list[tuple[int, str, str]]]:
    blocks = []
    for b in examples():
        run = [e for e in b if not is_synopsis(e[1]) and e[1] not in SKIP]
        if run:
            blocks.append(run)
    return blocks


def help_text(taga: Path) -> str:
    p = subprocess.run([str(taga), "--help"], capture_output=True, text=True, timeout=30)
    assert p.returncode == 0, p.stderr
    return p.stdout


def c_options() -> set[str]:
    """Every option the C command line compares an argument with (c/main.c): "--name" literals,
    and getopt_long's {"name", ..._argument, ...} entries should it use them."""
    src = (ROOT / "c" / "main.c").read_text()
    opts = set(re.findall(r'"(--[a-z][a-z-]*)=?"', src))
    opts |= {f"--{n}" for n in re.findall(r'\{\s*"([a-z][a-z-]*)"\s*,\s*(?:no|required|optional)_argument', src)}
    return opts


def make_variables() -> set[str]:
    """The make variables a user sets: those the Makefile gives a default with ?=, and those it
    uses without ever assigning them (RUN, MODEL, ...)."""
    text = (ROOT / "Makefile").read_text()
    defaults = set(re.findall(r"^([A-Z][A-Z0-9_]*)\s*\?=", text, re.M))
    assigned = set(re.findall(r"^([A-Z][A-Z0-9_]*)\s*(?::=|\?=|\+=|=)", text, re.M))
    used = set(re.findall(r"\$\(([A-Z][A-Z0-9_]*)\)", text))
    return defaults | (used - assigned - {"MAKE", "MAKECMDGOALS"})  # make's own


# ---- the parameter trees the paths are checked against -------------------------------------
@pytest.fixture(scope="module")
def trees(taga: Path) -> dict[str, dict]:
    """The resolved parameters of both models, of every scenario and of every optional input layer
    (params/inputs/, on the 1995 model), by file."""
    out = {}
    runs = [[f] for f in [MODEL91, MODEL95, *sorted((ROOT / "params" / "thesis").glob("*.yaml")),
                          *sorted((ROOT / "params" / "scenarios").glob("*.yaml"))]]
    runs += [[MODEL95, f] for f in sorted((ROOT / "params" / "inputs").glob("*.yaml"))]
    for files in runs:
        p = subprocess.run([str(taga), "resolve", *map(str, files)], capture_output=True, text=True, timeout=60,
                           cwd=ROOT)
        assert p.returncode == 0, p.stderr
        # the pipeline's one loader (libyaml under PyYAML's safe constructor): safe_load's tree, 9x faster
        out[str(files[-1].relative_to(ROOT))] = yamltext.load(p.stdout)
    return out


MISSING = object()


def lookup(tree, path: str):
    for k in path.split("."):
        if isinstance(tree, dict) and k in tree:
            tree = tree[k]
        elif isinstance(tree, list) and k.isdigit() and int(k) < len(tree):
            tree = tree[int(k)]
        else:
            return MISSING
    return tree


def dotted_paths(text: str, blocks: set[str]) -> list[str]:
    """The parameter paths a text names: dotted words whose first part is a block of the parameters."""
    found = re.findall(r"(?<![\w./-])([a-z_]+(?:\.[A-Za-z0-9_]+)+)(?![\w/])", text)
    return sorted({p for p in found if p.split(".")[0] in blocks})


# ---- taga --help ----------------------------------------------------------------------------
def test_every_parameter_path_in_the_help_is_one_of_a_model(taga, trees, run_taga):
    models = {k: v for k, v in trees.items() if k.startswith("params/models/")}
    blocks = set().union(*(t.keys() for t in models.values())) - {"source"}
    paths = dotted_paths(help_text(taga), blocks)
    assert "neurons.u0" in paths, f"the help's --set examples are no longer found: {paths}"
    bad = []
    for p in paths:
        where = {m: lookup(t, p) for m, t in models.items() if lookup(t, p) is not MISSING}
        if not where:
            r = run_taga("check", MODEL95, "--set", f"{p}=1")  # what a reader who tries it sees
            bad.append(f"{p}: no such path in {', '.join(models)} (taga check {MODEL95.name} --set {p}=1: "
                       f"exit {r.code}: {r.stderr.strip()[:300]})")
            continue
        for m, value in where.items():  # and the command the help suggests accepts it
            r = run_taga("check", ROOT / m, "--set", f"{p}={json.dumps(value)}")
            if r.code != 0:
                bad.append(f"taga check {m} --set {p}={json.dumps(value)}: exit {r.code}: {r.stderr.strip()}")
    assert not bad, "taga --help names paths that do not work:\n" + "\n".join(bad)


def test_every_command_line_option_is_in_the_help_and_the_readme(taga):
    opts = c_options()
    assert {"--set", "--out", "--duration", "--hash"} <= opts, f"options not found in c/main.c: {sorted(opts)}"
    helptext, readme = help_text(taga), manual_text()
    word = lambda o, t: re.search(rf"(?<![\w-]){re.escape(o)}(?![\w-])", t)  # noqa: E731
    missing = sorted(o for o in opts if not word(o, helptext))
    assert not missing, f"options missing from taga --help: {missing}"
    missing = sorted(o for o in opts if not word(o, readme))
    assert not missing, f"options missing from the manual (README.md and its folders'): {missing}"


def test_every_option_of_the_synopses_is_accepted(taga):
    opts = c_options()
    # the README's synopses of taga and their continuation lines (indented further)
    lines = [ln for _, b in manual_blocks() for _, ln in b
             if is_synopsis(ln) and (ln.split()[0] in ("taga", "build/taga") or ln.startswith(" "))]
    lines += help_text(taga).split("\n\n", 1)[0].splitlines()  # the help's usage: up to its first blank line
    used = {o for ln in lines for o in re.findall(r"(?<![\w-])(--[a-z][a-z-]*)", ln)}
    assert used and not used - opts, f"the synopses show options the command line does not take: {sorted(used - opts)}"


# ---- README.md ------------------------------------------------------------------------------
def test_every_parameter_path_in_the_readme_exists(trees):
    # `groups` is a resolved file's copy of the groups its changes name, not a block of parameters
    blocks = set().union(*(t.keys() for t in trees.values())) - {"source", "groups"}
    spans = " ".join(re.findall(r"`([^`]*)`", manual_text()))
    paths = dotted_paths(spans, blocks)
    assert len(paths) > 10, paths
    bad = [p for p in paths if all(lookup(t, p) is MISSING for t in trees.values())]
    assert not bad, f"the manual names parameter paths that no model or scenario has: {bad}"


def test_every_make_variable_is_in_the_readme_and_make_help():
    variables = make_variables()
    assert {"CORES", "QUICK", "RESULTS", "MODEL", "RUN", "BUILD"} <= variables, sorted(variables)
    readme = manual_text()
    helptext = subprocess.run(["make", "-s", "help"], cwd=ROOT, capture_output=True, text=True, timeout=60).stdout
    missing = [v for v in sorted(variables) if f"{v}=" not in readme]
    assert not missing, f"make variables missing from the manual: {missing}"
    missing = [v for v in sorted(variables) if f"{v}=" not in helptext]
    assert not missing, f"make variables missing from `make help`: {missing}"


def test_the_examples_are_found_and_every_skip_is_still_an_example():
    found = {cmd for b in examples() for _, cmd, _ in b}
    assert not set(SKIP) - found, f"SKIP lists examples the manual no longer has: {sorted(set(SKIP) - found)}"
    runnable = [cmd for b in runnable_blocks() for _, cmd, _ in b]
    assert any(c.startswith("build/taga run") for c in runnable) and any(c.startswith(".venv/bin/python") for c in runnable)


def scratch_checkout(where: Path, taga: Path) -> Path:
    """A copy of the checkout made of symbolic links, with its own runs/ and build/taga."""
    where.mkdir(parents=True, exist_ok=True)
    for p in ROOT.iterdir():
        if p.name not in NOT_LINKED:
            (where / p.name).symlink_to(p)
    (where / "build").mkdir()
    (where / "build" / "taga").symlink_to(taga)
    (where / "bin").mkdir()
    (where / "bin" / "taga").symlink_to(taga)
    return where


def run_folder(cmd: str) -> str | None:
    """The folder `taga run` writes (--out, else runs/<name of the last file>); None if not a run."""
    words = shlex.split(cmd)
    if words[0] not in ("build/taga", "taga") or len(words) < 2 or words[1] != "run":
        return None
    if "--out" in words:
        return words[words.index("--out") + 1]
    files = [w for w in words[2:] if w.endswith(".yaml")]
    return f"runs/{Path(files[-1]).stem}"


@pytest.mark.slow
@pytest.mark.skipif(SANITIZED, reason="the examples' full-length walks are run by the plain build")
@pytest.mark.parametrize("block", runnable_blocks(), ids=lambda b: b[0][0])
def test_readme_example_runs_as_written(block, taga, tmp_path):
    home = scratch_checkout(tmp_path / "checkout", taga)
    env = {**os.environ, "PATH": f"{home / 'bin'}:{os.environ['PATH']}", "TAGA_BIN": str(taga)}
    for no, cmd, comment in block:
        p = subprocess.run(["bash", "-c", cmd], cwd=home, env=env, capture_output=True, text=True, timeout=600)
        assert p.returncode == 0, f"{no}: `{cmd}` exits {p.returncode}:\n{p.stdout[-2000:]}\n{p.stderr[-2000:]}"
        out = run_folder(cmd)
        if out:
            assert (home / out / "summary.json").exists(), f"{no}: `{cmd}` wrote no {out}/summary.json"
        for path in re.findall(r"\bruns/[\w./-]*\w", comment):
            assert (home / path).exists(), f"{no}: `{cmd}` did not write {path}, as its comment says"


# ---- length -----------------------------------------------------------------------------------
README_WORDS = 7000  # the bound the house set for every README together (the parameter reference is not one)


def test_the_readmes_together_stay_short():
    """The READMEs were cut to 6,934 words and grew back past 7,000 in the commits after, unseen:
    the bound is now a test. Every README.md in git's index, words split at white space."""
    files = subprocess.run(["git", "ls-files", "*README.md", "README.md"], cwd=ROOT, capture_output=True, text=True,
                           check=True).stdout.split()
    if not files:
        pytest.skip("not a git checkout: no index to list the READMEs from")
    counts = {f: len((ROOT / f).read_text().split()) for f in files if (ROOT / f).is_file()}
    assert "README.md" in counts and "c/README.md" in counts, sorted(counts)
    total = sum(counts.values())
    assert total <= README_WORDS, f"the READMEs hold {total} words (at most {README_WORDS}): " + \
        ", ".join(f"{f} {n}" for f, n in sorted(counts.items(), key=lambda kv: -kv[1]))
