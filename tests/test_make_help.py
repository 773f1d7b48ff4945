"""`make help` names every target the Makefile declares phony, and no target it names is missing.

The targets are read from the Makefile's `.PHONY:` lines (with their continuation lines), the
names from `make help`'s output: every word after `make ` that is not a variable or an option.
"""
from __future__ import annotations

import re
import subprocess

from helpers import ROOT


def phony_targets() -> set[str]:
    text = (ROOT / "Makefile").read_text().replace("\\\n", " ")
    return {t for line in re.findall(r"^\.PHONY\s*:(.*)$", text, re.M) for t in line.split()}


def help_targets() -> set[str]:
    p = subprocess.run(["make", "-s", "help"], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    return set(re.findall(r"(?<![\w-])make ([a-z][\w-]*)", p.stdout))


def test_make_help_lists_every_phony_target():
    phony = phony_targets()
    assert {"all", "build", "test", "test-c", "lint", "report", "help", "params-doc"} <= phony, sorted(phony)
    missing = sorted(phony - help_targets())
    assert not missing, f"targets of .PHONY that `make help` does not list: {missing}"


def test_every_target_make_help_names_is_a_target():
    text = (ROOT / "Makefile").read_text()
    unknown = sorted(t for t in help_targets() if not re.search(rf"^{re.escape(t)}\s*:(?!=)", text, re.M))
    assert not unknown, f"`make help` names targets the Makefile has no rule for: {unknown}"


def test_every_phony_target_has_a_recipe_or_prerequisites():
    """A target declared phony with neither (`make test-py` once did nothing, exit 0) is refused."""
    text = (ROOT / "Makefile").read_text()
    empty = []
    for t in sorted(phony_targets() - {"build-id-check"}):  # its empty rule is the point: always remade
        m = re.search(rf"^{re.escape(t)}\s*:(?!=)(.*)$\n?((?:\t.*\n?)*)", text, re.M)
        if not m or (not m[1].split("#")[0].strip() and not m[2].strip()):
            empty.append(t)
    assert not empty, f"phony targets without a recipe or prerequisites: {empty}"
