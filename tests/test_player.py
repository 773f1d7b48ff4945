"""The report's animation player (report/player.py, report/templates/player.js) in headless
Chromium from Debian (`make test` installs it): the page loads offline, every player draws its
frames and plays, and the console stays silent. Also run on the quick report's index.html by
tests/test_pipeline.py (check_players)."""
from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import jinja2
import numpy as np
import pytest
from helpers import ROOT

from pipeline.taga.client.trace import Trace
from report import player as P

CHROMIUM = shutil.which("chromium")
needs_chromium = pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed (make test installs it: "
                                                              "apt-get install chromium)")


def walker_trace(duration: float = 4.0, dt: float = 0.01) -> Trace:
    """A walker moving forward at 1 m/s, its legs swinging: enough for the player."""
    t = np.arange(0.0, duration + 1e-9, dt)
    x = t * 1.0
    cols: dict[str, np.ndarray] = {"t": t}
    swing = 0.3 * np.sin(2 * np.pi * t)

    def seg(name: str, top: tuple[np.ndarray, np.ndarray], bot: tuple[np.ndarray, np.ndarray]) -> None:
        cols[f"{name}_top_x"], cols[f"{name}_top_y"] = top
        cols[f"{name}_bot_x"], cols[f"{name}_bot_y"] = bot
    hip = (x, np.full_like(t, 0.9))
    seg("hat", (x, np.full_like(t, 1.6)), hip)
    for side, s in (("r", 1.0), ("l", -1.0)):
        knee = (x + s * swing * 0.5, np.full_like(t, 0.45))
        seg(f"{side}_thigh", hip, knee)
        seg(f"{side}_shank", knee, (x + s * swing, np.full_like(t, 0.02)))
    names = list(cols)
    return Trace(names, np.stack([cols[n] for n in names], axis=1))


def page(scenes: dict[str, dict]) -> str:
    """A page of players with the report's own markup and script."""
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(ROOT / "report" / "templates"), autoescape=True)
    t = env.from_string('{% from "player.html.j2" import player %}<!DOCTYPE html><html lang="en"><head>'
                        '<meta charset="utf-8"><title>players</title></head><body>'
                        '{% for k, s in scenes.items() %}{{ player(k, s) }}{% endfor %}'
                        '<script>{% include "player.js" %}</script></body></html>')
    return t.render(scenes=scenes)


def run_chromium(html: Path, budget_ms: int = 3000) -> tuple[str, str]:
    """(DOM after the page ran for budget_ms of virtual time, Chromium's log) of html#play, with
    the network shut (a proxy nobody listens on)."""
    p = subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--enable-logging=stderr", "--v=0",
                        "--proxy-server=127.0.0.1:9", "--proxy-bypass-list=<-loopback>",
                        f"--virtual-time-budget={budget_ms}", "--dump-dom", f"{html.resolve().as_uri()}#play"],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr[-2000:]
    return p.stdout, p.stderr


def check_players(html: Path, expected: int | None = None) -> None:
    """Every player of a page loads offline, draws and plays; no console output, no error."""
    text = html.read_text()
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", text), "the page loads something from the network"
    dom, log = run_chromium(html)
    assert not re.findall(r"CONSOLE.*", log), re.findall(r"CONSOLE.*", log)
    assert "data-player-errors" not in dom, re.findall(r'data-player-errors="[^"]*"', dom)
    n = int(re.search(r'data-players="(\d+)"', dom).group(1))
    canvases = re.findall(r"<canvas[^>]*>", dom)
    assert n == len(canvases) == text.count('<figure class="player" data-scene=') > 0
    if expected is not None:
        assert n == expected
    for c in canvases:
        drawn = int(re.search(r'data-frames-drawn="(\d+)"', c).group(1))
        frame = int(re.search(r'data-frame="(\d+)"', c).group(1))
        ink = int(re.search(r'data-ink="(\d+)"', c).group(1))
        assert drawn > 10 and frame > 10 and ink > 200, c  # it played: frames advanced, and drew a walker


def test_scene_holds_the_walker_in_millimetres():
    tr = walker_trace()
    s = P.scene(tr, "walk", (1.0, 1.1))
    assert len(s["t"]) == len(s["frames"]) == 101  # 4 s at 25 frames per second
    assert s["t"][:3] == [0.0, 0.04, 0.08] and s["mark"] == [1.0, 1.1]
    assert [x["side"] for x in s["segments"]] == ["", "r", "r", "l", "l"]
    assert s["frames"][25][:4] == [1000, 1600, 1000, 900]  # hat at t = 1 s: top (1.0, 1.6) m, bottom (1.0, 0.9) m


@pytest.mark.slow  # headless chromium: 4 s; left out of `make test-fast`
@needs_chromium
def test_player_plays_offline_in_headless_chromium(tmp_path):
    tr = walker_trace()
    html = tmp_path / "index.html"
    html.write_text(page({"a": P.scene(tr, "walk a", (1.0, 1.1)), "b": P.scene(tr, "walk b", None)}))
    check_players(html, expected=2)


@pytest.mark.slow  # headless chromium: 1.5 s; left out of `make test-fast`
@needs_chromium
def test_a_broken_scene_is_reported_not_silent(tmp_path):
    """The check itself sees an error: a scene whose JSON is damaged."""
    html = tmp_path / "index.html"
    html.write_text(page({"a": P.scene(walker_trace(), "walk", None)}).replace('"frames": [[', '"frames": [[x', 1))
    dom, _ = run_chromium(html)
    assert "data-player-errors" in dom
