// SPDX-License-Identifier: GPL-3.0-or-later
// The interactive replay (resources/report/replay.html): reads the run data from the page's
// JSON block and draws the arm, its desired ghost, the tip trails, the torque and error plots.
// Every piece of scene text reaches the page through textContent or fillText, never as markup.
'use strict';
(function () {
  const data = JSON.parse(document.getElementById('replay-data').textContent);
  const runs = data.runs;
  const n = data.links;
  const colours = ['#1a73e8', '#d93025', '#188038', '#e37400', '#9334e6', '#007b83'];
  const frameTimes = data.desired.t;  // the timeline: one frame per kept trace row
  const frames = frameTimes.length;
  let frame = 0;
  let selected = 0;
  let playing = false;
  let lastTick = 0;
  let playTime = 0;

  const armCanvas = document.getElementById('arm');
  const torqueCanvas = document.getElementById('torques');
  const errorCanvas = document.getElementById('errors');
  const slider = document.getElementById('slider');
  const speed = document.getElementById('speed');
  const runSelect = document.getElementById('run');
  const playButton = document.getElementById('play');
  const readout = document.getElementById('readout');

  // Joint positions of frame f of a flat q array (F·n values): θ_i = q_1 + … + q_i,
  // p_i = p_{i−1} + L_i·(cos θ_i, sin θ_i), p_0 = base.
  function joints(q, f) {
    const points = [[data.base[0], data.base[1]]];
    let theta = 0, x = data.base[0], y = data.base[1];
    for (let i = 0; i < n; ++i) {
      theta += q[f * n + i];
      x += data.lengths[i] * Math.cos(theta);
      y += data.lengths[i] * Math.sin(theta);
      points.push([x, y]);
    }
    return points;
  }

  // The world window: the reach of the arm around its base and every obstacle, with a margin.
  const bounds = (function () {
    let xmin = data.base[0] - data.reach, xmax = data.base[0] + data.reach;
    let ymin = data.base[1] - data.reach, ymax = data.base[1] + data.reach;
    const grow = function (x, y) { xmin = Math.min(xmin, x); xmax = Math.max(xmax, x); ymin = Math.min(ymin, y); ymax = Math.max(ymax, y); };
    for (const o of data.obstacles) {
      if (o.type === 'circle') { grow(o.center[0] - o.radius, o.center[1] - o.radius); grow(o.center[0] + o.radius, o.center[1] + o.radius); }
      else if (o.type === 'box') { const r = Math.hypot(o.size[0], o.size[1]) / 2; grow(o.center[0] - r, o.center[1] - r); grow(o.center[0] + r, o.center[1] + r); }
      else { for (const p of o.points) grow(p[0], p[1]); }
    }
    const margin = 0.05 * Math.max(xmax - xmin, ymax - ymin);
    return { xmin: xmin - margin, xmax: xmax + margin, ymin: ymin - margin, ymax: ymax + margin };
  })();

  function worldTransform(canvas) {
    const scale = Math.min(canvas.width / (bounds.xmax - bounds.xmin), canvas.height / (bounds.ymax - bounds.ymin));
    const ox = (canvas.width - scale * (bounds.xmax - bounds.xmin)) / 2 - scale * bounds.xmin;
    const oy = (canvas.height + scale * (bounds.ymax - bounds.ymin)) / 2 + scale * bounds.ymin;
    return { scale: scale, x: function (wx) { return ox + scale * wx; }, y: function (wy) { return oy - scale * wy; } };
  }

  function drawPolyline(ctx, tr, points) {
    ctx.beginPath();
    points.forEach(function (p, k) { if (k === 0) ctx.moveTo(tr.x(p[0]), tr.y(p[1])); else ctx.lineTo(tr.x(p[0]), tr.y(p[1])); });
    ctx.stroke();
  }

  function runFrame(run, f) { return Math.min(f, run.t.length - 1); }

  function drawArm() {
    const ctx = armCanvas.getContext('2d');
    const tr = worldTransform(armCanvas);
    ctx.clearRect(0, 0, armCanvas.width, armCanvas.height);
    // obstacles
    ctx.fillStyle = '#9aa0a6';
    ctx.strokeStyle = '#5f6368';
    ctx.lineWidth = 1;
    for (const o of data.obstacles) {
      ctx.beginPath();
      if (o.type === 'circle') {
        ctx.arc(tr.x(o.center[0]), tr.y(o.center[1]), tr.scale * o.radius, 0, 2 * Math.PI);
      } else {
        let points = o.points;
        if (o.type === 'box') {
          const c = Math.cos(o.angle), s = Math.sin(o.angle), hx = o.size[0] / 2, hy = o.size[1] / 2;
          points = [[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]].map(function (p) {
            return [o.center[0] + c * p[0] - s * p[1], o.center[1] + s * p[0] + c * p[1]];
          });
        }
        points.forEach(function (p, k) { if (k === 0) ctx.moveTo(tr.x(p[0]), tr.y(p[1])); else ctx.lineTo(tr.x(p[0]), tr.y(p[1])); });
        ctx.closePath();
      }
      ctx.fill();
      ctx.stroke();
      if (o.name) {
        const at = o.type === 'polygon' ? o.points[0] : o.center;
        ctx.fillStyle = '#202124';
        ctx.font = '12px sans-serif';
        ctx.fillText(o.name, tr.x(at[0]) + 4, tr.y(at[1]) - 4);
        ctx.fillStyle = '#9aa0a6';
      }
    }
    // the desired ghost
    const width = Math.max(2, tr.scale * data.width);
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    ctx.strokeStyle = 'rgba(60, 64, 67, 0.25)';
    ctx.lineWidth = width;
    drawPolyline(ctx, tr, joints(data.desired.q, frame));
    // each run: its tip trail up to now, then its arm
    runs.forEach(function (run, r) {
      const f = runFrame(run, frame);
      const trail = [];
      for (let k = 0; k <= f; ++k) trail.push([run.tipX[k], run.tipY[k]]);
      ctx.strokeStyle = colours[r % colours.length];
      ctx.globalAlpha = 0.6;
      ctx.lineWidth = 1.5;
      drawPolyline(ctx, tr, trail);
      ctx.globalAlpha = r === selected ? 1.0 : 0.55;
      ctx.lineWidth = width;
      const points = joints(run.q, f);
      drawPolyline(ctx, tr, points);
      ctx.fillStyle = '#202124';
      for (const p of points) { ctx.beginPath(); ctx.arc(tr.x(p[0]), tr.y(p[1]), Math.max(1.5, width / 4), 0, 2 * Math.PI); ctx.fill(); }
      ctx.globalAlpha = 1.0;
    });
    ctx.fillStyle = '#202124';
    ctx.font = '14px sans-serif';
    ctx.fillText('t = ' + frameTimes[frame].toFixed(3) + ' s', 10, 20);
  }

  // A plot of series against time: the series are either one value per time or, when the
  // trace was decimated, a (minimum, maximum) pair per time bucket (the envelope keeps peaks).
  const plotMargin = { left: 60, right: 10, top: 10, bottom: 24 };
  function plotRange(series) {
    let lo = Infinity, hi = -Infinity;
    for (const s of series) for (const v of s.values) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
    if (!isFinite(lo)) { lo = 0; hi = 1; }
    if (hi - lo < 1e-300) { hi = lo + 1; }
    return { lo: lo, hi: hi };
  }
  function tEnd() { return frameTimes[frames - 1] || 1; }
  function plotX(canvas, t) { return plotMargin.left + (canvas.width - plotMargin.left - plotMargin.right) * t / tEnd(); }
  function drawPlot(canvas, series) {
    const ctx = canvas.getContext('2d');
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    const range = plotRange(series);
    const h = canvas.height - plotMargin.top - plotMargin.bottom;
    const y = function (v) { return plotMargin.top + h * (range.hi - v) / (range.hi - range.lo); };
    ctx.strokeStyle = '#dadce0';
    ctx.strokeRect(plotMargin.left, plotMargin.top, canvas.width - plotMargin.left - plotMargin.right, h);
    ctx.fillStyle = '#5f6368';
    ctx.font = '11px sans-serif';
    ctx.fillText(range.hi.toPrecision(3), 2, plotMargin.top + 10);
    ctx.fillText(range.lo.toPrecision(3), 2, plotMargin.top + h);
    ctx.fillText('0 s', plotMargin.left, canvas.height - 6);
    ctx.fillText(tEnd().toFixed(2) + ' s', canvas.width - plotMargin.right - 40, canvas.height - 6);
    for (const s of series) {
      ctx.strokeStyle = s.colour;
      ctx.lineWidth = 1;
      ctx.beginPath();
      const per = s.envelope ? 2 : 1;
      for (let k = 0; k < s.t.length; ++k) {
        const x = plotX(canvas, s.t[k]);
        for (let j = 0; j < per; ++j) {
          const v = s.values[per * k + j];
          if (k === 0 && j === 0) ctx.moveTo(x, y(v)); else ctx.lineTo(x, y(v));
        }
      }
      ctx.stroke();
    }
    // the cursor at the slider's time
    ctx.strokeStyle = '#202124';
    ctx.beginPath();
    const cx = plotX(canvas, frameTimes[frame]);
    ctx.moveTo(cx, plotMargin.top);
    ctx.lineTo(cx, plotMargin.top + h);
    ctx.stroke();
  }
  function jointColour(i) { return 'hsl(' + Math.round(300 * i / Math.max(1, n - 1)) + ', 70%, 45%)'; }
  function drawPlots() {
    const run = runs[selected];
    // a long arm's plot holds some of its joints (plot.tauJoints, 0-based): coloured by joint
    const torques = run.plot.tau.map(function (values, k) {
      return { t: run.plot.t, values: values, envelope: run.plot.envelope, colour: jointColour(run.plot.tauJoints[k]) };
    });
    drawPlot(torqueCanvas, torques);
    drawPlot(errorCanvas, runs.map(function (r, k) {
      return { t: r.plot.t, values: r.plot.tipError, envelope: r.plot.envelope, colour: colours[k % colours.length] };
    }));
  }

  function showReadout() {
    const run = runs[selected];
    const f = runFrame(run, frame);
    const p = function (v) { return v.toPrecision(17); };
    readout.dataset.t = p(run.t[f]);
    readout.dataset.tipX = p(run.tipX[f]);
    readout.dataset.tipY = p(run.tipY[f]);
    readout.dataset.a1 = p(run.a1[f]);
    readout.dataset.a2 = p(run.a2[f]);
    readout.dataset.alpha0 = p(run.alpha0[f]);
    readout.textContent = run.controller + '  t = ' + run.t[f].toFixed(4) + ' s  λ = (' +
      [run.a1[f], run.a2[f], run.alpha0[f]].map(function (v) { return v.toFixed(5); }).join(', ') +
      ') rad  tip = (' + run.tipX[f].toFixed(5) + ', ' + run.tipY[f].toFixed(5) + ') m';
  }

  function show(f) {
    frame = Math.max(0, Math.min(frames - 1, f));
    slider.value = String(frame);
    drawArm();
    drawPlots();
    showReadout();
  }

  // The frame nearest to time t [s].
  function frameAt(t) {
    let lo = 0, hi = frames - 1;
    while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (frameTimes[mid] <= t) lo = mid; else hi = mid; }
    return Math.abs(frameTimes[hi] - t) < Math.abs(t - frameTimes[lo]) ? hi : lo;
  }
  function fromHash() {
    const match = /^#t=([-+0-9.eE]+)$/.exec(window.location.hash);
    if (!match) return false;
    const t = Number(match[1]);
    if (!isFinite(t)) return false;
    playing = false;
    playButton.textContent = 'Play';
    playTime = t;
    show(frameAt(t));
    return true;
  }

  function tick(now) {
    if (!playing) return;
    playTime += (now - lastTick) / 1000 * Number(speed.value);
    lastTick = now;
    if (playTime >= tEnd()) { playTime = tEnd(); playing = false; playButton.textContent = 'Play'; }
    show(frameAt(playTime));
    if (playing) window.requestAnimationFrame(tick);
  }
  playButton.addEventListener('click', function () {
    playing = !playing;
    playButton.textContent = playing ? 'Pause' : 'Play';
    if (playing) {
      if (frame >= frames - 1) playTime = 0; else playTime = frameTimes[frame];
      lastTick = performance.now();
      window.requestAnimationFrame(tick);
    }
  });
  slider.addEventListener('input', function () { playTime = frameTimes[Number(slider.value)]; show(Number(slider.value)); });
  for (const canvas of [torqueCanvas, errorCanvas]) {
    canvas.addEventListener('click', function (event) {
      const box = canvas.getBoundingClientRect();
      const x = (event.clientX - box.left) * canvas.width / box.width;
      const t = (x - plotMargin.left) / (canvas.width - plotMargin.left - plotMargin.right) * tEnd();
      playTime = Math.max(0, Math.min(tEnd(), t));
      show(frameAt(playTime));
    });
  }
  window.addEventListener('hashchange', fromHash);

  // the run selector, the legend and the summary table (all text through textContent)
  const legend = document.getElementById('legend');
  const body = document.querySelector('#summary-table tbody');
  const number = function (v, digits) { return v === null || v === undefined ? '–' : v.toExponential(digits); };
  runs.forEach(function (run, r) {
    const option = document.createElement('option');
    option.value = String(r);
    option.textContent = run.controller;
    runSelect.appendChild(option);
    const item = document.createElement('span');
    const swatch = document.createElement('i');
    swatch.style.background = colours[r % colours.length];
    item.appendChild(swatch);
    item.appendChild(document.createTextNode(run.controller + ' (' + run.status + ')'));
    legend.appendChild(item);
    const row = document.createElement('tr');
    const s = run.summary;
    for (const cell of [run.controller, run.status, number(s.maxPostureError, 3), number(s.rmsPostureError, 3),
                        number(s.maxTipError, 3), number(s.maxAbsTorque, 3),
                        s.spectralRadius === null ? '–' : s.spectralRadius.toFixed(6)]) {
      const td = document.createElement('td');
      td.textContent = cell;
      row.appendChild(td);
    }
    body.appendChild(row);
  });
  const ghost = document.createElement('span');
  const ghostSwatch = document.createElement('i');
  ghostSwatch.style.background = 'rgba(60, 64, 67, 0.25)';
  ghost.appendChild(ghostSwatch);
  ghost.appendChild(document.createTextNode('desired'));
  legend.appendChild(ghost);
  runSelect.addEventListener('change', function () {
    selected = Number(runSelect.value);
    document.getElementById('torque-run').textContent = '(' + runs[selected].controller + ')';
    show(frame);
  });
  document.getElementById('torque-run').textContent = '(' + runs[0].controller + ')';
  slider.max = String(frames - 1);
  if (!fromHash()) show(0);
})();
