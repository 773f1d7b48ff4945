// The report's animation player (report/player.py writes the scenes): no network, no library.
// Each figure of class "player" holds a canvas and its controls; its scene (data-scene: ID) is
// the JSON of <script type="application/json" id="ID">. Playback runs on a timer against the
// clock (Date.now), at the speed chosen. The view follows the walker's hips, with
// a tick on the ground every 0.5 m; the scheduled change is shaded. Opened as index.html#play,
// every player starts at once (the report's test in headless Chromium). Each canvas records
// what it drew in data-frames-drawn, data-frame and data-ink (pixels not white), and errors
// are collected in document.body.dataset.playerErrors.
(function () {
  "use strict";
  var COLORS = { r: "#1f77b4", l: "#ff7f0e", "": "#111111" };
  var errors = [];
  window.addEventListener("error", function (e) {
    errors.push(String(e.message));
    document.body.dataset.playerErrors = errors.join(" | ");
  });

  function hips(scene, f) {
    var fr = scene.frames[f], xs = [];
    scene.segments.forEach(function (s, k) {
      if (/thigh$/.test(s.name)) { xs.push(fr[4 * k]); }
    });
    if (!xs.length) { xs.push(fr[0]); }
    return xs.reduce(function (a, b) { return a + b; }, 0) / xs.length / 1000;
  }

  function ink(ctx, w, h) {
    var d = ctx.getImageData(0, 0, w, h).data, n = 0;
    for (var i = 0; i < d.length; i += 4) {
      if (d[i] < 200 || d[i + 1] < 200 || d[i + 2] < 200) { n += 1; }
    }
    return n;
  }

  function Player(fig) {
    var scene = JSON.parse(document.getElementById(fig.dataset.scene).textContent);
    var canvas = fig.querySelector("canvas"), ctx = canvas.getContext("2d", { willReadFrequently: true });
    var slider = fig.querySelector("input[type=range]"), button = fig.querySelector("button");
    var speedSel = fig.querySelector("select"), label = fig.querySelector(".time");
    var n = scene.frames.length, frame = 0, playing = false, last = null, drawn = 0, clock = 0;
    var scale = canvas.height / 2.1;  // pixels per metre: 2.1 m of height in view
    slider.max = String(Math.max(0, n - 1));

    function draw(f) {
      var W = canvas.width, H = canvas.height, x0 = hips(scene, f), ground = H - 0.2 * scale;
      var t = scene.t[f], m = scene.mark;
      ctx.fillStyle = (m && t >= m[0] && t <= Math.max(m[1], m[0] + 0.1)) ? "#fde2e2" : "#ffffff";
      ctx.fillRect(0, 0, W, H);
      function px(x) { return W / 2 + (x - x0) * scale; }
      function py(y) { return ground - y * scale; }
      ctx.strokeStyle = "#777777"; ctx.lineWidth = 1;
      ctx.beginPath(); ctx.moveTo(0, ground); ctx.lineTo(W, ground); ctx.stroke();
      var half = W / 2 / scale;
      for (var g = Math.ceil((x0 - half) * 2) / 2; g <= x0 + half; g += 0.5) {
        ctx.beginPath(); ctx.moveTo(px(g), ground); ctx.lineTo(px(g), ground + 6); ctx.stroke();
      }
      var fr = scene.frames[f];
      ctx.lineWidth = 3; ctx.lineCap = "round";
      scene.segments.forEach(function (s, k) {
        var a = fr.slice(4 * k, 4 * k + 4).map(function (v) { return v / 1000; });
        ctx.strokeStyle = COLORS[s.side] || "#111111"; ctx.fillStyle = ctx.strokeStyle;
        if (a[0] === a[2] && a[1] === a[3]) {
          ctx.beginPath(); ctx.arc(px(a[0]), py(a[1]), 5, 0, 2 * Math.PI); ctx.fill();
        } else {
          ctx.beginPath(); ctx.moveTo(px(a[0]), py(a[1])); ctx.lineTo(px(a[2]), py(a[3])); ctx.stroke();
        }
      });
      ctx.fillStyle = "#111111"; ctx.font = "13px sans-serif";
      ctx.fillText("t = " + t.toFixed(2) + " s   x = " + x0.toFixed(2) + " m", 8, 18);
      frame = f; drawn += 1;
      slider.value = String(f);
      if (label) { label.textContent = t.toFixed(2) + " s"; }
      canvas.dataset.frame = String(f);
      canvas.dataset.framesDrawn = String(drawn);
      canvas.dataset.ink = String(ink(ctx, W, H));
    }

    function tick() {
      if (!playing) { return; }
      var now = Date.now();
      if (last === null) { last = now; }
      var speed = parseFloat(speedSel ? speedSel.value : "1") || 1;
      clock += (now - last) / 1000 * speed;  // the simulated time shown
      last = now;
      var f = frame;
      while (f < n - 1 && scene.t[f + 1] <= clock) { f += 1; }
      if (f !== frame) { draw(f); }
      if (f >= n - 1) { stop(); return; }
      window.setTimeout(tick, 1000 / 30);
    }

    function play() {
      if (frame >= n - 1) { draw(0); }
      clock = scene.t[frame];
      playing = true; last = null; button.textContent = "pause";
      window.setTimeout(tick, 0);
    }

    function stop() { playing = false; button.textContent = "play"; }

    button.addEventListener("click", function () { if (playing) { stop(); } else { play(); } });
    slider.addEventListener("input", function () { stop(); draw(parseInt(slider.value, 10) || 0); });
    if (n) { draw(0); }
    this.play = play;
  }

  function start() {
    var players = [];
    Array.prototype.forEach.call(document.querySelectorAll("figure.player"), function (fig) {
      try {
        players.push(new Player(fig));
      } catch (e) {
        errors.push(String(e)); document.body.dataset.playerErrors = errors.join(" | ");
      }
    });
    document.body.dataset.players = String(players.length);
    if (window.location.hash === "#play") { players.forEach(function (p) { p.play(); }); }
  }

  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", start);
  } else {
    start();
  }
})();
