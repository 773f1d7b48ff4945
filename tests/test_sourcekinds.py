"""The report's count of values by source: each value once, from the file that set it last."""
from __future__ import annotations

from pathlib import Path

from helpers import ROOT

from pipeline.taga.analysis.sourcekinds import source_kinds, value_sources


def write(p: Path, text: str) -> Path:
    p.write_text(text)
    return p


def test_an_overridden_value_counts_once_with_the_overriding_source(tmp_path):
    write(tmp_path / "base.yaml", """
neurons:
  source: {tau: "Taga 1991 (0.05 s)", u0: "Taga 1991 (5.5)"}
  tau: [0.05, 0.05, 0.025]
  u0: 5.5
impedance:
  - {source: "Taga 1991 (b1)", joint: r_hip, k: 1.0, b: 10.0}
  - {source: "choice: a second row", joint: l_hip, k: 2.0, b: 20.0}
world:
  source: "thesis 4.2"
  g: 9.81
""")
    write(tmp_path / "mid.yaml", """
extends: base.yaml
impedance:
  - {source: "choice: one row only", joint: r_hip, k: 3.0, b: 30.0}
""")
    child = write(tmp_path / "child.yaml", """
extends: mid.yaml
set:
  source: "calibrated: x.free.yaml, seed 1, generation 7"
  neurons.u0: 2.0
  neurons.tau.2: 0.03
  world: {g: 9.0}
""")
    v = value_sources(child)
    assert v["neurons.u0"].startswith("calibrated")
    assert v["neurons.tau.2"].startswith("calibrated")
    assert v["neurons.tau.0"] == "Taga 1991 (0.05 s)"
    assert v["world.g"].startswith("calibrated")
    # the list replaced whole: the base's two rows are gone, the mid file's one row counts
    assert v["impedance.0.k"] == "choice: one row only"
    assert not any(p.startswith("impedance.1") for p in v)
    assert source_kinds(child) == {"Taga 1991": 2, "calibrated": 3, "choice": 3}


def test_the_shipped_model_counts_its_calibrated_values_as_calibrated():
    kinds = source_kinds(ROOT / "params" / "models" / "taga1995-human-card.yaml")
    v = value_sources(ROOT / "params" / "models" / "taga1995-human-card.yaml")
    assert v["neurons.u0"].startswith("calibrated")
    assert v["corrections.forces.0.force.0"].startswith("calibrated")
    assert kinds["calibrated"] >= 70
    assert "none" not in kinds
