// skinsim run viewer (docs/viewer.md). Plain JavaScript and canvas, no library.
// The data (viewer_data.cpp) holds every row of the run's traces; only drawing decimates
// (one min/max per pixel column), so a 600 s run draws as fast as a 30 s one.
'use strict';

(function () {
  const COLORS = {
    obstacle: '#707070', arm: '#1f4fbf', armEdge: '#0d2a6e', pathAll: '#9ab4e6',
    cursor: '#e6007e', hit: '#ff7f0e', leave: '#2ca02c', target: '#000000', beam: '255,140,0',
    modes: { move_to_target: '#1f4fbf', follow: '#d62728', reached: '#2ca02c',
      unreachable: '#9467bd' },
  };
  const SPEEDS = [0.1, 0.25, 0.5, 1, 2, 5, 10, 20, 50];
  const $ = (id) => document.getElementById(id);
  const statusEl = $('status');
  const errors = [];

  function fail(msg) {
    errors.push(String(msg));
    statusEl.className = 'error';
    statusEl.textContent = 'error: ' + errors.join('; ');
  }
  window.addEventListener('error', (e) => fail(e.message));
  window.addEventListener('unhandledrejection', (e) => fail(e.reason));

  // ---- decoding the packed series (viewer_pack.h) -----------------------------------
  // base64 decoded (natively where the browser can), then inflated by the browser.
  async function inflate(b64) {
    let u8;
    if (Uint8Array.fromBase64) {
      u8 = Uint8Array.fromBase64(b64);
    } else {
      const bin = atob(b64);
      u8 = new Uint8Array(bin.length);
      for (let i = 0; i < bin.length; ++i) u8[i] = bin.charCodeAt(i);
    }
    const ds = new DecompressionStream('deflate'), w = ds.writable.getWriter();
    w.write(u8);
    w.close();
    return new Uint8Array(await new Response(ds.readable).arrayBuffer());
  }

  function unpack(pack, bytes) {
    const out = {};
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    let pos = 0;
    for (const s of pack.series) {
      if (s.kind === 'f64') {
        const a = new Float64Array(s.count);
        for (let i = 0; i < s.count; ++i) a[i] = view.getFloat64(pos + 8 * i, true);
        pos += 8 * s.count;
        out[s.name] = a;
        continue;
      }
      // Zigzag LEB128; exact as long as |value| < 2^53 (times in ns: 104 days). Integer
      // arithmetic up to 28 bits, then doubles.
      const a = s.scale === 1 ? new Int32Array(s.count) : new Float64Array(s.count);
      let prev = 0;
      for (let i = 0; i < s.count; ++i) {
        let b = bytes[pos++], z = b & 0x7f;
        if (b & 0x80) {
          let shift = 7;
          do {
            b = bytes[pos++];
            z = shift < 28 ? z | ((b & 0x7f) << shift) : z + (b & 0x7f) * Math.pow(2, shift);
            shift += 7;
          } while (b & 0x80);
        }
        let v = z % 2 === 0 ? z / 2 : -(z + 1) / 2;
        if (s.delta) v += prev;
        prev = v;
        a[i] = s.scale === 1 ? v : v * s.scale;
      }
      out[s.name] = a;
    }
    return out;
  }

  // Last index i with a[i] <= x (-1 if none); `a` sorted ascending.
  function idxAt(a, x) {
    let lo = 0, hi = a.length;
    while (lo < hi) {
      const m = (lo + hi) >> 1;
      if (a[m] <= x) lo = m + 1; else hi = m;
    }
    return lo - 1;
  }

  const clamp = (x, a, b) => Math.min(b, Math.max(a, x));
  const deg = (r) => r * 180 / Math.PI;
  const rad = (d) => d * Math.PI / 180;

  // ---- state -----------------------------------------------------------------------
  let D, S;  // the JSON data object, the unpacked series
  const st = { t: 0, t0: 0, t1: 1, playing: false, speed: 1, view: [0, 1], frames: 0,
    frameMs: [], lastWall: 0, dirty: true, tlDirty: true };
  let events = [];
  let pairSamples = null;  // per pair: sample indices in time order

  function setupData(bytes) {
    S = unpack(D.pack, bytes);
    st.t0 = 0;
    let end = S['sig.t'].length ? S['sig.t'][S['sig.t'].length - 1] : 1;
    if (D.has_adc && S['adc.t'].length) end = Math.max(end, S['adc.t'][S['adc.t'].length - 1]);
    if (D.summary && D.summary.sim_time_s) end = Math.max(end, D.summary.sim_time_s);
    st.t1 = end > 0 ? end : 1;
    st.view = [st.t0, st.t1];
    const pairs = D.skin.sites.length;
    if (D.has_adc) {
      const p = S['adc.pair'], counts = new Int32Array(pairs);
      for (let i = 0; i < p.length; ++i) if (p[i] >= 0 && p[i] < pairs) counts[p[i]]++;
      pairSamples = [];
      for (let k = 0; k < pairs; ++k) pairSamples.push({ idx: new Int32Array(counts[k]),
        t: new Float64Array(counts[k]), n: 0 });
      const t = S['adc.t'];
      for (let i = 0; i < p.length; ++i) {
        const q = pairSamples[p[i]];
        if (!q) continue;
        q.idx[q.n] = i;
        q.t[q.n] = t[i];
        q.n++;
      }
    }
    events = buildEvents();
  }

  // Planner mode changes, hits, leaves and the ends of legs, in time order.
  function buildEvents() {
    const ev = [];
    const t = S['plan.t'], mode = S['plan.mode'], leg = S['plan.leg'];
    for (let i = 0; i < t.length; ++i) {
      if (i === 0 || mode[i] !== mode[i - 1] || leg[i] !== leg[i - 1])
        ev.push({ t: t[i], label: 'leg ' + leg[i] + ': ' + D.modes[mode[i]] });
      if (S['plan.hit'][i]) ev.push({ t: t[i], label: 'hit point H' });
      if (S['plan.leave'][i]) ev.push({ t: t[i], label: 'leave point L' });
    }
    if (D.summary && D.summary.legs)
      D.summary.legs.forEach((l, k) => ev.push({ t: l.end_s, label: 'leg ' + k + ' ends: ' + l.result }));
    ev.sort((a, b) => a.t - b.t);
    return ev;
  }

  // ---- the arm at time t --------------------------------------------------------------
  function poseAt(t) {
    const ts = S['sig.t'], a = S['sig.theta1'], b = S['sig.theta2'];
    const i = idxAt(ts, t);
    if (i < 0) return { i: 0, th1: a[0], th2: b[0] };
    if (i >= ts.length - 1) return { i, th1: a[i], th2: b[i] };
    const f = (t - ts[i]) / (ts[i + 1] - ts[i]);
    return { i, th1: a[i] + f * (a[i + 1] - a[i]), th2: b[i] + f * (b[i + 1] - b[i]) };
  }

  // Link frames as in skin_layout.h: link 1 from J1 along theta1, link 2 from the elbow.
  function frames(th1, th2) {
    const A = D.arm, c1 = Math.cos(th1), s1 = Math.sin(th1);
    const c12 = Math.cos(th1 + th2), s12 = Math.sin(th1 + th2);
    const elbow = [A.l1_m * c1, A.l1_m * s1];
    return { up: [c1, s1], fore: [c12, s12], elbow,
      wrist: [elbow[0] + A.l2_m * c12, elbow[1] + A.l2_m * s12] };
  }

  // ---- canvases ----------------------------------------------------------------------
  const ws = $('ws'), cs = $('cs'), tl = $('tl'), tlo = $('tl-over');
  let layout = null;

  function sizeCanvas(c, w, h) {
    const dpr = window.devicePixelRatio || 1;
    c.width = Math.round(w * dpr);
    c.height = Math.round(h * dpr);
    c.style.width = w + 'px';
    c.style.height = h + 'px';
    const ctx = c.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    return ctx;
  }

  function doLayout() {
    const W = Math.max(800, window.innerWidth), H = Math.max(560, window.innerHeight);
    const digital = D.digital.length;
    const tlH = clamp(Math.round(H * 0.46), 260, 60 + 5 * 52 + digital * 15 + 24);
    const top = Math.max(240, H - tlH - 30 - 12 - 20 - 8);
    const panel = Math.min(top, Math.floor((W - 12 - 210) / 2) - 4);
    layout = { W, H, panel, tlW: W - 14, tlH };
    layout.wsCtx = sizeCanvas(ws, panel, panel);
    layout.csCtx = sizeCanvas(cs, panel, panel);
    $('info').style.height = (panel - 12) + 'px';
    $('tl-wrap').style.height = tlH + 'px';
    $('tl-wrap').style.width = layout.tlW + 'px';
    layout.tlCtx = sizeCanvas(tl, layout.tlW, tlH);
    layout.tloCtx = sizeCanvas(tlo, layout.tlW, tlH);
    buildWorkspaceTransform();
    buildCspaceLayer();
    st.tlDirty = true;
    st.dirty = true;
  }

  // ---- workspace panel ----------------------------------------------------------------
  let wsT = null, wsTrail = null;

  // A polyline of recorder rows in pixels, kept only where it moved a pixel (drawing only).
  function trail(px, py) {
    const n = px.length, keep = [];
    let lx = -1e9, ly = -1e9;
    for (let i = 0; i < n; ++i) {
      if (Math.abs(px[i] - lx) + Math.abs(py[i] - ly) >= 1 || i === n - 1) {
        keep.push(i);
        lx = px[i]; ly = py[i];
      }
    }
    const idx = Int32Array.from(keep);
    return { idx, x: Float32Array.from(keep, (i) => px[i]), y: Float32Array.from(keep, (i) => py[i]) };
  }

  // The trail's points up to row `last`, then (x, y).
  function strokeTrail(ctx, tr, last, x, y) {
    const k = idxAt(tr.idx, last);
    ctx.beginPath();
    if (k < 0) ctx.moveTo(x, y); else ctx.moveTo(tr.x[0], tr.y[0]);
    for (let j = 1; j <= k; ++j) ctx.lineTo(tr.x[j], tr.y[j]);
    ctx.lineTo(x, y);
    ctx.stroke();
  }
  // Fits what the run shows: the arm at every recorded pose and at its targets (with the
  // beams' reach), and the obstacles.
  function buildWorkspaceTransform() {
    const A = D.arm, pad = D.skin.beam_length_m + A.upper_width_m;
    let x0 = -pad, x1 = pad, y0 = -pad, y1 = pad;
    const grow = (p, r) => {
      x0 = Math.min(x0, p[0] - r); x1 = Math.max(x1, p[0] + r);
      y0 = Math.min(y0, p[1] - r); y1 = Math.max(y1, p[1] + r);
    };
    const a = S['sig.theta1'], b = S['sig.theta2'];
    const poses = [[rad(D.start_deg[0]), rad(D.start_deg[1])]].concat(D.targets_deg.map((t) => [rad(t[0]), rad(t[1])]));
    for (let i = 0; i < a.length; ++i) poses.push([a[i], b[i]]);
    for (const q of poses) {
      const f = frames(q[0], q[1]);
      grow(f.elbow, pad);
      grow(f.wrist, pad);
      grow([f.elbow[0] - A.elbow_tail_m * f.fore[0], f.elbow[1] - A.elbow_tail_m * f.fore[1]], pad);
    }
    for (const o of D.obstacles) {
      const pts = o.circle ? [[o.circle[0] - o.circle[2], o.circle[1] - o.circle[2]],
        [o.circle[0] + o.circle[2], o.circle[1] + o.circle[2]]] : o.polygon;
      for (const p of pts) {
        x0 = Math.min(x0, p[0]); x1 = Math.max(x1, p[0]);
        y0 = Math.min(y0, p[1]); y1 = Math.max(y1, p[1]);
      }
    }
    const span = Math.max(x1 - x0, y1 - y0) * 1.04, size = layout.panel;
    const scale = size / span, cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
    wsT = { scale, x: (x) => size / 2 + (x - cx) * scale, y: (y) => size / 2 - (y - cy) * scale };
    const px = new Float32Array(a.length), py = new Float32Array(a.length);
    for (let i = 0; i < a.length; ++i) {
      const w = frames(a[i], b[i]).wrist;
      px[i] = wsT.x(w[0]); py[i] = wsT.y(w[1]);
    }
    wsTrail = trail(px, py);
  }

  function linkPolygon(f, link) {
    const A = D.arm;
    const ax = link === 1 ? f.up : f.fore, n = [-ax[1], ax[0]];
    const o = link === 1 ? [0, 0] : f.elbow;
    const s0 = link === 1 ? 0 : -A.elbow_tail_m, s1 = link === 1 ? A.l1_m : A.l2_m;
    const w = (link === 1 ? A.upper_width_m : A.fore_width_m) / 2;
    const p = (s, l) => [o[0] + s * ax[0] + l * n[0], o[1] + s * ax[1] + l * n[1]];
    return [p(s0, w), p(s1, w), p(s1, -w), p(s0, -w)];
  }

  function pathPoly(ctx, pts) {
    ctx.beginPath();
    pts.forEach((p, k) => (k ? ctx.lineTo(wsT.x(p[0]), wsT.y(p[1])) : ctx.moveTo(wsT.x(p[0]), wsT.y(p[1]))));
    ctx.closePath();
  }

  // The latest sample of every pair at t: [{code, v, sensing, i}] (null before the first).
  function readingsAt(t) {
    if (!pairSamples) return null;
    return pairSamples.map((q) => {
      const k = idxAt(q.t, t);
      if (k < 0) return null;
      const i = q.idx[k];
      return { i, code: S['adc.code'][i], v: S['adc.v'][i], sensing: S['adc.sensing'][i] };
    });
  }

  // How much light a reading says came back, 0..1: analog out (and the code) falls from
  // full scale (nothing seen) as the return grows (docs/receiver.md).
  function lightOf(r, full) {
    if (!r) return 0;
    const x = (full - r.code) / full;
    return x > 0.02 ? clamp(x, 0, 1) : 0;
  }

  function drawWorkspace(t, pose, readings, polled) {
    const ctx = layout.wsCtx, size = layout.panel;
    ctx.fillStyle = '#ffffff';
    ctx.fillRect(0, 0, size, size);
    // Grid every 0.25 m.
    ctx.strokeStyle = '#eeeeee';
    ctx.lineWidth = 1;
    for (let g = -2; g <= 2; g += 0.25) {
      ctx.beginPath(); ctx.moveTo(wsT.x(g), 0); ctx.lineTo(wsT.x(g), size); ctx.stroke();
      ctx.beginPath(); ctx.moveTo(0, wsT.y(g)); ctx.lineTo(size, wsT.y(g)); ctx.stroke();
    }
    ctx.fillStyle = COLORS.obstacle;
    for (const o of D.obstacles) {
      if (o.circle) {
        ctx.beginPath();
        ctx.arc(wsT.x(o.circle[0]), wsT.y(o.circle[1]), o.circle[2] * wsT.scale, 0, 2 * Math.PI);
        ctx.fill();
      } else {
        pathPoly(ctx, o.polygon);
        ctx.fill();
      }
    }
    // The leg's target pose as a dashed outline, its wrist as a ring.
    const leg = S['sig.leg'][pose.i] || 0, target = D.targets_deg[Math.min(leg, D.targets_deg.length - 1)];
    if (target) {
      const ft = frames(rad(target[0]), rad(target[1]));
      ctx.setLineDash([5, 4]);
      ctx.strokeStyle = COLORS.target;
      ctx.lineWidth = 1.2;
      for (const l of [1, 2]) { pathPoly(ctx, linkPolygon(ft, l)); ctx.stroke(); }
      ctx.setLineDash([]);
      ctx.beginPath();
      ctx.arc(wsT.x(ft.wrist[0]), wsT.y(ft.wrist[1]), 6, 0, 2 * Math.PI);
      ctx.lineWidth = 2;
      ctx.stroke();
    }
    // Wrist trail up to t.
    const f = frames(pose.th1, pose.th2);
    ctx.strokeStyle = COLORS.pathAll;
    ctx.lineWidth = 1.5;
    strokeTrail(ctx, wsTrail, pose.i, wsT.x(f.wrist[0]), wsT.y(f.wrist[1]));
    // Beams: a wedge per pair, lit by its latest reading (code / full scale).
    const full = Math.pow(2, D.skin.adc_bits) - 1, half = D.skin.beam_half_angle_rad;
    const len = D.skin.beam_length_m * wsT.scale;
    const sites = D.skin.sites;
    const sitePos = sites.map((s) => {
      const ax = s[0] === 1 ? f.up : f.fore, n = [-ax[1], ax[0]], o = s[0] === 1 ? [0, 0] : f.elbow;
      return { x: o[0] + s[1] * ax[0] + s[2] * n[0], y: o[1] + s[1] * ax[1] + s[2] * n[1],
        nx: s[3] * ax[0] + s[4] * n[0], ny: s[3] * ax[1] + s[4] * n[1] };
    });
    sitePos.forEach((p, k) => {
      const r = readings && readings[k];
      const level = lightOf(r, full);
      if (level <= 0 && k !== polled) return;
      const px = wsT.x(p.x), py = wsT.y(p.y), ang = Math.atan2(-p.ny, p.nx);
      ctx.beginPath();
      ctx.moveTo(px, py);
      ctx.arc(px, py, len, ang - half, ang + half);
      ctx.closePath();
      if (level > 0) {
        ctx.fillStyle = 'rgba(' + COLORS.beam + ',' + (0.1 + 0.6 * level).toFixed(3) + ')';
        ctx.fill();
      }
      if (r && r.sensing) {
        ctx.strokeStyle = 'rgb(' + COLORS.beam + ')';
        ctx.lineWidth = 1;
        ctx.stroke();
      }
      if (k === polled) {
        ctx.strokeStyle = COLORS.cursor;
        ctx.lineWidth = 1.5;
        ctx.stroke();
      }
    });
    for (const l of [1, 2]) {
      pathPoly(ctx, linkPolygon(f, l));
      ctx.fillStyle = COLORS.arm;
      ctx.fill();
      ctx.strokeStyle = COLORS.armEdge;
      ctx.lineWidth = 1;
      ctx.stroke();
    }
    sitePos.forEach((p, k) => {
      const r = readings && readings[k];
      ctx.fillStyle = r && r.sensing ? '#ff8c00' : (lightOf(r, full) > 0 ? '#ffd890' : '#cfd8ea');
      ctx.fillRect(wsT.x(p.x) - 1.5, wsT.y(p.y) - 1.5, 3, 3);
    });
    ctx.fillStyle = '#ffffff';
    for (const j of [[0, 0], f.elbow]) {
      ctx.beginPath(); ctx.arc(wsT.x(j[0]), wsT.y(j[1]), 3, 0, 2 * Math.PI); ctx.fill();
    }
    ctx.fillStyle = '#333';
    ctx.font = '12px "DejaVu Sans", sans-serif';
    ctx.fillText('workspace (x, y in m)', 6, 14);
    return f;
  }

  // ---- C-space panel -----------------------------------------------------------------
  let csLayer = null, csT = null, csPath = null;
  function buildCspaceLayer() {
    const C = D.cspace, A = D.arm, size = layout.panel, m = { l: 40, r: 8, t: 20, b: 30 };
    const w = size - m.l - m.r, h = size - m.t - m.b;
    const span1 = A.theta1_max_deg - A.theta1_min_deg, span2 = A.theta2_max_deg - A.theta2_min_deg;
    const sc = Math.min(w / span1, h / span2);
    const ox = m.l + (w - sc * span1) / 2, oy = m.t + (h - sc * span2) / 2;
    csT = { x: (d) => ox + (d - A.theta1_min_deg) * sc, y: (d) => oy + (A.theta2_max_deg - d) * sc, sc };
    const c = document.createElement('canvas');
    const dpr = window.devicePixelRatio || 1;
    c.width = Math.round(size * dpr); c.height = Math.round(size * dpr);
    const ctx = c.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = '#ffffff';
    ctx.fillRect(0, 0, size, size);
    // The map: one pixel a cell, scaled without smoothing; theta2 grows upwards.
    const img = document.createElement('canvas');
    img.width = C.n1; img.height = C.n2;
    const ictx = img.getContext('2d'), data = ictx.createImageData(C.n1, C.n2);
    for (let i2 = 0; i2 < C.n2; ++i2)
      for (let i1 = 0; i1 < C.n1; ++i1) {
        const k = i2 * C.n1 + i1, on = (csBits[k >> 3] >> (k & 7)) & 1, o = 4 * ((C.n2 - 1 - i2) * C.n1 + i1);
        const v = on ? 0x70 : 0xff;
        data.data[o] = v; data.data[o + 1] = v; data.data[o + 2] = v; data.data[o + 3] = 255;
      }
    ictx.putImageData(data, 0, 0);
    ctx.imageSmoothingEnabled = false;
    const st1 = C.step_deg, x0 = csT.x(C.theta1_min_deg - st1 / 2), y0 = csT.y(C.theta2_min_deg + (C.n2 - 0.5) * st1);
    ctx.drawImage(img, x0, y0, C.n1 * st1 * sc, C.n2 * st1 * sc);
    ctx.strokeStyle = '#999';
    ctx.strokeRect(csT.x(A.theta1_min_deg), csT.y(A.theta2_max_deg), span1 * sc, span2 * sc);
    ctx.fillStyle = '#333';
    ctx.font = '11px "DejaVu Sans", sans-serif';
    ctx.textAlign = 'center';
    for (let d = Math.ceil(A.theta1_min_deg / 45) * 45; d <= A.theta1_max_deg; d += 45)
      ctx.fillText(String(d), csT.x(d), csT.y(A.theta2_min_deg) + 13);
    ctx.fillText('theta1 (deg)', csT.x((A.theta1_min_deg + A.theta1_max_deg) / 2), size - 4);
    ctx.textAlign = 'right';
    for (let d = Math.ceil(A.theta2_min_deg / 45) * 45; d <= A.theta2_max_deg; d += 45)
      ctx.fillText(String(d), csT.x(A.theta1_min_deg) - 3, csT.y(d) + 4);
    ctx.save();
    ctx.translate(11, size / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.textAlign = 'center';
    ctx.fillText('theta2 (deg)', 0, 0);
    ctx.restore();
    ctx.textAlign = 'left';
    ctx.font = '12px "DejaVu Sans", sans-serif';
    ctx.fillText('configuration space: path, H, L', 6, 14);
    // The whole path, faint; the part up to the cursor is drawn each frame.
    const a = S['sig.theta1'], b = S['sig.theta2'];
    csPath = { x: new Float32Array(a.length), y: new Float32Array(a.length) };
    for (let i = 0; i < a.length; ++i) { csPath.x[i] = csT.x(deg(a[i])); csPath.y[i] = csT.y(deg(b[i])); }
    ctx.strokeStyle = COLORS.pathAll;
    ctx.lineWidth = 1;
    strokePrefix(ctx, a.length - 1, null);
    const pt = S['plan.t'], p1 = S['plan.theta1'], p2 = S['plan.theta2'];
    for (let i = 0; i < pt.length; ++i) {
      const x = csT.x(deg(p1[i])), y = csT.y(deg(p2[i]));
      if (S['plan.hit'][i]) {
        ctx.fillStyle = COLORS.hit;
        ctx.beginPath(); ctx.moveTo(x, y - 6); ctx.lineTo(x + 6, y); ctx.lineTo(x, y + 6); ctx.lineTo(x - 6, y);
        ctx.closePath(); ctx.fill();
        ctx.fillText('H', x + 7, y - 5);
      }
      if (S['plan.leave'][i]) {
        ctx.fillStyle = COLORS.leave;
        ctx.fillRect(x - 4.5, y - 4.5, 9, 9);
        ctx.fillText('L', x + 7, y + 12);
      }
    }
    ctx.strokeStyle = COLORS.target;
    ctx.lineWidth = 2;
    for (const p of [D.start_deg].concat(D.targets_deg)) {
      ctx.beginPath(); ctx.arc(csT.x(p[0]), csT.y(p[1]), 6, 0, 2 * Math.PI); ctx.stroke();
    }
    csLayer = c;
  }

  // Path points 0..last as polylines (one per mode when `modes`), one point a pixel.
  function strokePrefix(ctx, last, modes) {
    const mode = S['sig.mode'];
    let cur = -1, lx = -1e9, ly = -1e9;
    for (let i = 0; i <= last; ++i) {
      const m = modes ? mode[i] : 0;
      if (m !== cur) {
        if (cur !== -1) { ctx.lineTo(csPath.x[i], csPath.y[i]); ctx.stroke(); }
        if (modes) ctx.strokeStyle = COLORS.modes[D.modes[m]] || '#555';
        ctx.beginPath();
        ctx.moveTo(csPath.x[i], csPath.y[i]);
        cur = m; lx = csPath.x[i]; ly = csPath.y[i];
        continue;
      }
      const x = csPath.x[i], y = csPath.y[i];
      if (Math.abs(x - lx) + Math.abs(y - ly) < 1 && i !== last) continue;
      ctx.lineTo(x, y);
      lx = x; ly = y;
    }
    if (cur !== -1) ctx.stroke();
  }

  function drawCspace(pose) {
    const ctx = layout.csCtx, size = layout.panel;
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(csLayer, 0, 0);
    ctx.restore();
    ctx.lineWidth = 2;
    strokePrefix(ctx, pose.i, true);
    const x = csT.x(deg(pose.th1)), y = csT.y(deg(pose.th2));
    ctx.strokeStyle = COLORS.cursor;
    ctx.lineWidth = 1;
    ctx.beginPath(); ctx.moveTo(x, 20); ctx.lineTo(x, size - 30); ctx.moveTo(40, y); ctx.lineTo(size - 8, y);
    ctx.globalAlpha = 0.35; ctx.stroke(); ctx.globalAlpha = 1;
    ctx.lineWidth = 3;
    ctx.beginPath(); ctx.arc(x, y, 7, 0, 2 * Math.PI); ctx.stroke();
    ctx.fillStyle = COLORS.cursor;
    ctx.beginPath(); ctx.arc(x, y, 3, 0, 2 * Math.PI); ctx.fill();
  }

  // ---- timelines ---------------------------------------------------------------------
  const GUTTER = 118;
  let lanes = [];
  function buildLanes() {
    lanes = [
      { label: 'joint angles (deg)', series: [['sig.t', 'sig.theta1', '#1f4fbf', deg], ['sig.t', 'sig.theta2', '#d62728', deg]] },
      { label: 'commands (counts)', series: [['sig.t', 'sig.cmd1', '#1f4fbf'], ['sig.t', 'sig.cmd2', '#d62728']], step: true },
    ];
    if (D.has_adc) {
      lanes.push({ label: 'analog out (V)', series: [['adc.t', 'adc.v', '#2c7a2c']], min: 0 });
      lanes.push({ label: 'ADC code', series: [['adc.t', 'adc.code', '#8c4a00']], min: 0 });
    }
    lanes.push({ label: 'planner mode', mode: true });
    for (const d of D.digital) lanes.push({ label: d.name.split('.').pop(), digital: d, small: true });
    let y = 4;
    const big = (layout.tlH - 24 - 8 - lanes.filter((l) => l.small).length * 15) / lanes.filter((l) => !l.small).length;
    for (const l of lanes) {
      l.h = l.small ? 13 : Math.max(30, big - 6);
      l.y = y;
      y += l.h + (l.small ? 2 : 6);
      if (l.series) {
        let lo = Infinity, hi = -Infinity;
        for (const s of l.series) {
          const v = S[s[1]], f = s[3] || ((x) => x);
          for (let i = 0; i < v.length; ++i) { const x = f(v[i]); if (x < lo) lo = x; if (x > hi) hi = x; }
        }
        if (l.min !== undefined) lo = Math.min(lo, l.min);
        if (!(hi > lo)) { hi = lo + 1; }
        l.lo = lo; l.hi = hi;
      }
      if (l.digital) {
        const v = S[l.digital.id + '.v'];
        let hi = 1;
        for (let i = 0; i < v.length; ++i) if (v[i] > hi) hi = v[i];
        l.hi = hi;
      }
    }
    layout.axisY = y;
  }

  const tx = (t) => GUTTER + (t - st.view[0]) / (st.view[1] - st.view[0]) * (layout.tlW - GUTTER - 8);
  const xt = (x) => st.view[0] + (x - GUTTER) / (layout.tlW - GUTTER - 8) * (st.view[1] - st.view[0]);

  // Min and max of each block of `size` samples, once per series and size: a view holding
  // several blocks a pixel is drawn from these (every sample still counts: the extremes are
  // exact, only their column may be off by the block's width, under half a pixel).
  const BLOCKS = [4096, 256, 16], blockCache = new Map();
  function blocksOf(vs, size) {
    const key = vs.length + ':' + size;
    let perSeries = blockCache.get(vs);
    if (!perSeries) { perSeries = new Map(); blockCache.set(vs, perSeries); }
    let b = perSeries.get(key);
    if (b) return b;
    const finer = BLOCKS[BLOCKS.indexOf(size) + 1], src = finer ? blocksOf(vs, finer) : null;
    const nb = Math.ceil(vs.length / size), lo = new Float64Array(nb), hi = new Float64Array(nb);
    for (let k = 0; k < nb; ++k) {
      let a = Infinity, z = -Infinity;
      if (src) {  // from the next finer level
        const r = size / finer, e = Math.min(src.lo.length, (k + 1) * r);
        for (let j = k * r; j < e; ++j) { if (src.lo[j] < a) a = src.lo[j]; if (src.hi[j] > z) z = src.hi[j]; }
      } else {
        const e = Math.min(vs.length, (k + 1) * size);
        for (let i = k * size; i < e; ++i) { const v = vs[i]; if (v < a) a = v; if (v > z) z = v; }
      }
      lo[k] = a; hi[k] = z;
    }
    b = { lo, hi };
    perSeries.set(key, b);
    return b;
  }

  // One series over the view: per pixel column the min and max of the samples in it (and,
  // for step signals, the value held from the column before), a line where there is room.
  function drawEnvelope(ctx, ts, vs, f, y, step, color) {
    const x0 = GUTTER, x1 = layout.tlW - 8, n = ts.length;
    if (!n) return;
    let i = Math.max(0, idxAt(ts, st.view[0]));
    const iEnd = Math.min(n - 1, idxAt(ts, st.view[1]) + 1);
    ctx.strokeStyle = color;
    ctx.fillStyle = color;
    ctx.lineWidth = 1.2;
    const perPx = (iEnd - i) / (x1 - x0);
    if (perPx < 3) {  // sparse: the samples themselves
      ctx.beginPath();
      let first = true, py = 0;
      for (; i <= iEnd; ++i) {
        const x = tx(ts[i]), yy = y(f(vs[i]));
        if (first) { ctx.moveTo(x, yy); first = false; } else if (step) { ctx.lineTo(x, py); ctx.lineTo(x, yy); } else ctx.lineTo(x, yy);
        py = yy;
      }
      if (step) ctx.lineTo(x1, py);
      ctx.stroke();
      return;
    }
    let col = Math.floor(tx(ts[i])), lo = f(vs[i]), hi = lo, last = lo;
    const flush = (c) => {
      if (c < x0 || c > x1) return;
      const ya = y(hi), yb = y(lo);
      ctx.fillRect(c, ya, 1, Math.max(1, yb - ya));
    };
    const size = BLOCKS.find((b) => perPx > 2 * b);
    if (size) {  // blocks: a block goes to the column of its first sample
      const B = blocksOf(vs, size);
      for (let k = Math.floor(i / size); k * size <= iEnd; ++k) {
        const c = Math.floor(tx(ts[k * size])), a = f(B.lo[k]), z = f(B.hi[k]);
        if (c !== col) { flush(col); col = c; lo = hi = last; }
        if (a < lo) lo = a;
        if (z > hi) hi = z;
        last = f(vs[Math.min(vs.length - 1, (k + 1) * size - 1)]);
      }
      flush(col);
      return;
    }
    for (++i; i <= iEnd; ++i) {
      const c = Math.floor(tx(ts[i])), v = f(vs[i]);
      if (c !== col) {
        flush(col);
        for (let k = col + 1; step && k < c && k <= x1; ++k) { lo = hi = last; flush(k); }
        col = c;
        lo = hi = last;  // joined to the column before (a step holds, a line continues)
      }
      if (v < lo) lo = v;
      if (v > hi) hi = v;
      last = v;
    }
    flush(col);
  }

  function drawTimelines() {
    const w0 = performance.now();
    const ctx = layout.tlCtx, W = layout.tlW, H = layout.tlH;
    ctx.fillStyle = '#ffffff';
    ctx.fillRect(0, 0, W, H);
    ctx.font = '11px "DejaVu Sans", sans-serif';
    for (const l of lanes) {
      ctx.fillStyle = l.small ? '#fafafa' : '#f7f9fc';
      ctx.fillRect(GUTTER, l.y, W - GUTTER - 8, l.h);
      ctx.fillStyle = '#333';
      ctx.textAlign = 'right';
      ctx.fillText(l.label, GUTTER - 6, l.y + Math.min(l.h / 2 + 4, 12));
      if (l.series) {
        ctx.fillStyle = '#888';
        const y = (v) => l.y + l.h - 2 - (v - l.lo) / (l.hi - l.lo) * (l.h - 4);
        if (l.h > 40) { ctx.fillText(fmtNum(l.lo), GUTTER - 6, l.y + l.h - 1); ctx.fillText(fmtNum(l.hi), GUTTER - 6, l.y + 24); }
        for (const s of l.series) drawEnvelope(ctx, S[s[0]], S[s[1]], s[3] || ((x) => x), y, l.step, s[2]);
      } else if (l.mode) {
        drawModes(ctx, l);
      } else if (l.digital) {
        const id = l.digital.id, y = (v) => l.y + l.h - 1 - (v < 0 ? 0 : v / l.hi) * (l.h - 2);
        drawEnvelope(ctx, S[id + '.t'], S[id + '.v'], (x) => x, y, true, '#455a64');
      }
    }
    // Time axis.
    ctx.fillStyle = '#333';
    ctx.textAlign = 'center';
    const span = st.view[1] - st.view[0], stepT = niceStep(span / 10);
    ctx.strokeStyle = '#ddd';
    for (let t = Math.ceil(st.view[0] / stepT) * stepT; t <= st.view[1]; t += stepT) {
      const x = tx(t);
      ctx.beginPath(); ctx.moveTo(x, 2); ctx.lineTo(x, layout.axisY); ctx.stroke();
      ctx.fillText(fmtNum(t) + ' s', x, layout.axisY + 13);
    }
    st.tlDirty = false;
    st.timelineMs = performance.now() - w0;
  }

  function drawModes(ctx, l) {
    const t = S['plan.t'], m = S['plan.mode'];
    for (let i = 0; i < t.length;) {
      let j = i + 1;
      while (j < t.length && m[j] === m[i]) ++j;
      const a = Math.round(Math.max(tx(t[i]), GUTTER));
      const b = Math.round(Math.min(j < t.length ? tx(t[j]) : tx(st.t1), layout.tlW - 8));
      if (b >= GUTTER && a <= layout.tlW - 8) {
        ctx.fillStyle = COLORS.modes[D.modes[m[i]]] || '#999';
        ctx.fillRect(a, l.y + 4, Math.max(1, b - a), l.h - 8);
      }
      i = j;
    }
    for (const e of events) {
      const x = tx(e.t);
      if (x < GUTTER || x > layout.tlW - 8) continue;
      ctx.fillStyle = e.label.startsWith('hit') ? COLORS.hit : e.label.startsWith('leave') ? COLORS.leave : '#000';
      ctx.fillRect(x - 1, l.y, 2, l.h);
    }
  }

  function niceStep(x) {
    const p = Math.pow(10, Math.floor(Math.log10(x))), r = x / p;
    return (r < 1.5 ? 1 : r < 3.5 ? 2 : r < 7.5 ? 5 : 10) * p;
  }
  function fmtNum(v) {
    const a = Math.abs(v);
    return a >= 100 ? v.toFixed(0) : a >= 10 ? v.toFixed(1) : a >= 0.01 || a === 0 ? v.toFixed(2) : v.toExponential(1);
  }

  function drawTimelineCursor(t) {
    const ctx = layout.tloCtx;
    ctx.clearRect(0, 0, layout.tlW, layout.tlH);
    const x = tx(t);
    if (x < GUTTER || x > layout.tlW - 8) return;
    ctx.fillStyle = COLORS.cursor;
    ctx.fillRect(Math.round(x) - 1, 0, 2, layout.axisY);
  }

  // ---- info panel ----------------------------------------------------------------------
  function info(t, pose, f, readings, polled) {
    const i = pose.i, leg = S['sig.leg'][i], A = D.summary;
    const full = Math.pow(2, D.skin.adc_bits) - 1;
    const lit = readings ? readings.filter((r) => lightOf(r, full) > 0).length : 0;
    const sensing = readings ? readings.filter((r) => r && r.sensing).length : 0;
    const next = events.find((e) => e.t > t + 1e-9);
    const ppm = D.skin.pairs_per_module;
    let poll = 'no ADC samples';
    if (polled >= 0 && readings && readings[polled]) {
      const r = readings[polled];
      poll = 'module ' + Math.floor(polled / ppm) + ' pair ' + (polled % ppm) + ': code ' + r.code + ', ' + r.v.toFixed(3) + ' V';
    }
    const lines = [
      D.scenario + (A ? ': ' + A.result : ''),
      '',
      't        ' + t.toFixed(3) + ' s of ' + st.t1.toFixed(3),
      'leg      ' + leg + (D.targets_deg[leg] ? '  target (' + D.targets_deg[leg].join(', ') + ') deg' : ''),
      'mode     ' + D.modes[S['sig.mode'][i]],
      'theta    ' + deg(pose.th1).toFixed(2) + ', ' + deg(pose.th2).toFixed(2) + ' deg',
      'wrist    ' + f.wrist[0].toFixed(3) + ', ' + f.wrist[1].toFixed(3) + ' m',
      'commands ' + S['sig.cmd1'][i] + ', ' + S['sig.cmd2'][i],
      'clearance ' + (isFinite(S['sig.clearance'][i]) ? (S['sig.clearance'][i] * 1000).toFixed(1) + ' mm' : 'none'),
      'polled   ' + poll,
      'pairs    ' + lit + ' lit, ' + sensing + ' sensing',
      'next     ' + (next ? next.label + ' at ' + next.t.toFixed(3) + ' s' : '(none)'),
      '',
      'path: blue to the target, red following;',
      'orange H hit, green L leave, rings start/targets;',
      'beams: orange by the light returned, outlined',
      'when sensing; magenta: the polled pair',
      '',
      'Space play/pause   N/P next/prev event',
      'Left/Right step    Shift: 1 s   Home/End',
      '[ ] speed   + - 0 timeline zoom',
      'drag on the timeline: seek; wheel: zoom',
    ];
    if (A && A.legs) A.legs.forEach((l, k) => lines.splice(2 + k, 0, 'leg ' + k + ': ' + l.result + ' ' + l.start_s.toFixed(2) + '-' + l.end_s.toFixed(2) + ' s'));
    $('info').textContent = lines.join('\n');
  }

  // ---- frame ---------------------------------------------------------------------------
  function polledAt(t) {
    if (!D.has_adc) return -1;
    const k = idxAt(S['adc.t'], t);
    return k < 0 ? -1 : S['adc.pair'][k];
  }

  let last = null;
  function render() {
    const w0 = performance.now();
    const t = st.t, pose = poseAt(t), readings = readingsAt(t), polled = polledAt(t);
    const p0 = performance.now();
    const f = drawWorkspace(t, pose, readings, polled);
    const p1 = performance.now();
    drawCspace(pose);
    const p2 = performance.now();
    if (st.tlDirty) drawTimelines();
    drawTimelineCursor(t);
    const p3 = performance.now();
    info(t, pose, f, readings, polled);
    st.parts = [p0 - w0, p1 - p0, p2 - p1, p3 - p2, performance.now() - p3];
    $('clock').textContent = t.toFixed(3) + ' / ' + st.t1.toFixed(3) + ' s';
    const scrub = $('scrub');
    scrub.value = String(Math.round((t - st.t0) / (st.t1 - st.t0) * Number(scrub.max)));
    $('play').textContent = st.playing ? 'Pause' : 'Play';
    st.frames++;
    const ms = performance.now() - w0;
    st.frameMs.push(ms);
    if (st.frameMs.length > 240) st.frameMs.shift();
    last = { t, wrist: f.wrist, pose: [pose.th1, pose.th2], polled,
      sensing: readings ? readings.filter((r) => r && r.sensing).length : 0 };
    if (!errors.length) statusEl.textContent = 'ok t=' + t.toFixed(6) + ' frames=' + st.frames;
    st.dirty = false;
  }

  function tick(now) {
    if (st.playing) {
      const dt = st.lastWall ? (now - st.lastWall) / 1000 : 0;
      st.lastWall = now;
      seek(st.t + dt * st.speed, true);
      if (st.t >= st.t1) st.playing = false;
      st.dirty = true;
    }
    if (st.dirty) render();
    requestAnimationFrame(tick);
  }

  function seek(t, fromPlay) {
    st.t = clamp(t, st.t0, st.t1);
    // A zoomed timeline pages along with the cursor.
    const span = st.view[1] - st.view[0];
    if (st.t < st.view[0] || st.t > st.view[1]) {
      const a = fromPlay ? st.t : st.t - span / 2;
      st.view = [clamp(a, st.t0, Math.max(st.t0, st.t1 - span)), 0];
      st.view[1] = st.view[0] + span;
      st.tlDirty = true;
    }
    st.dirty = true;
  }

  function zoom(factor, around) {
    const span = clamp((st.view[1] - st.view[0]) * factor, 1e-4, st.t1 - st.t0);
    const c = around === undefined ? st.t : around;
    const f = (c - st.view[0]) / (st.view[1] - st.view[0]);
    let a = c - f * span;
    a = clamp(a, st.t0, st.t1 - span);
    st.view = [a, a + span];
    st.tlDirty = true;
    st.dirty = true;
  }

  function setPlaying(p) {
    st.playing = p;
    st.lastWall = 0;
    if (p && st.t >= st.t1) st.t = st.t0;
    st.dirty = true;
  }
  function stepEvent(dir) {
    const e = dir > 0 ? events.find((x) => x.t > st.t + 1e-9) : [...events].reverse().find((x) => x.t < st.t - 1e-9);
    if (e) seek(e.t);
    return e ? e.t : null;
  }
  function setSpeed(s) {
    st.speed = s;
    $('speed').value = String(s);
  }

  function bindUi() {
    const sel = $('speed');
    for (const s of SPEEDS) {
      const o = document.createElement('option');
      o.value = String(s); o.textContent = s + 'x';
      sel.appendChild(o);
    }
    sel.value = String(st.speed);
    sel.addEventListener('change', () => setSpeed(Number(sel.value)));
    $('play').addEventListener('click', () => setPlaying(!st.playing));
    $('next').addEventListener('click', () => stepEvent(1));
    $('prev').addEventListener('click', () => stepEvent(-1));
    const scrub = $('scrub');
    scrub.addEventListener('input', () => seek(st.t0 + Number(scrub.value) / Number(scrub.max) * (st.t1 - st.t0)));
    let dragging = false;
    const seekMouse = (e) => {
      const r = tlo.getBoundingClientRect(), x = e.clientX - r.left;
      if (x >= GUTTER) seek(xt(x));
    };
    tlo.addEventListener('mousedown', (e) => { dragging = true; seekMouse(e); });
    window.addEventListener('mousemove', (e) => { if (dragging) seekMouse(e); });
    window.addEventListener('mouseup', () => { dragging = false; });
    tlo.addEventListener('wheel', (e) => {
      e.preventDefault();
      const r = tlo.getBoundingClientRect();
      zoom(e.deltaY > 0 ? 1.25 : 0.8, xt(clamp(e.clientX - r.left, GUTTER, layout.tlW - 8)));
    }, { passive: false });
    tlo.addEventListener('dblclick', () => { st.view = [st.t0, st.t1]; st.tlDirty = st.dirty = true; });
    window.addEventListener('keydown', (e) => {
      if (e.target && e.target.tagName === 'SELECT') return;
      const frame = S['sig.t'].length > 1 ? S['sig.t'][1] - S['sig.t'][0] : 0.01;
      const k = e.key;
      if (k === ' ') setPlaying(!st.playing);
      else if (k === 'ArrowRight') seek(st.t + (e.shiftKey ? 1 : frame));
      else if (k === 'ArrowLeft') seek(st.t - (e.shiftKey ? 1 : frame));
      else if (k === 'n' || k === 'N') stepEvent(1);
      else if (k === 'p' || k === 'P') stepEvent(-1);
      else if (k === 'Home') seek(st.t0);
      else if (k === 'End') seek(st.t1);
      else if (k === ']') setSpeed(SPEEDS[Math.min(SPEEDS.length - 1, SPEEDS.indexOf(st.speed) + 1)]);
      else if (k === '[') setSpeed(SPEEDS[Math.max(0, SPEEDS.indexOf(st.speed) - 1)]);
      else if (k === '+' || k === '=') zoom(0.5);
      else if (k === '-') zoom(2);
      else if (k === '0') { st.view = [st.t0, st.t1]; st.tlDirty = st.dirty = true; }
      else return;
      e.preventDefault();
    });
    window.addEventListener('resize', () => { doLayout(); buildLanes(); });
  }

  // For tests and scripts: the page's state and controls (docs/viewer.md).
  window.skinsimViewer = {
    seek: (t) => { seek(t); render(); return st.t; },
    play: (speed) => { if (speed) setSpeed(speed); setPlaying(true); },
    pause: () => setPlaying(false),
    nextEvent: () => { const t = stepEvent(1); render(); return t; },
    prevEvent: () => { const t = stepEvent(-1); render(); return t; },
    events: () => events.map((e) => ({ t: e.t, label: e.label })),
    // Canvas pixels of the world's and the C-space's origins and their scales.
    geometry: () => ({ ws: { x0: wsT.x(0), y0: wsT.y(0), scale: wsT.scale },
      cs: { x0: csT.x(0), y0: csT.y(0), px_per_deg: csT.sc } }),
    state: () => {
      const ms = st.frameMs.slice().sort((a, b) => a - b);
      return Object.assign({}, last, { playing: st.playing, speed: st.speed, frames: st.frames,
        end: st.t1, errors: errors.slice(), frame_ms_median: ms.length ? ms[ms.length >> 1] : null,
        frame_ms_max: ms.length ? ms[ms.length - 1] : null,
        samples: D.has_adc ? S['adc.t'].length : 0, rows: S['sig.t'].length,
        timeline_ms: st.timelineMs, load_ms: st.loadMs, parts_ms: st.parts });
    },
  };

  let csBits = null;
  async function main() {
    const w0 = performance.now();
    D = JSON.parse($('skinsim-data').textContent);
    const w1 = performance.now();
    document.title = 'skinsim viewer: ' + D.scenario;
    $('title').textContent = D.scenario + (D.summary ? ' (' + D.summary.result + ')' : '');
    const [bytes, bits] = await Promise.all([inflate(D.pack.data), inflate(D.cspace.collides)]);
    csBits = bits;
    const w2 = performance.now();
    setupData(bytes);
    const w3 = performance.now();
    doLayout();
    buildLanes();
    st.loadMs = { parse: w1 - w0, inflate: w2 - w1, unpack: w3 - w2, layout: performance.now() - w3 };
    bindUi();
    const q = new URLSearchParams(location.search);
    if (q.has('speed')) setSpeed(Number(q.get('speed')));
    if (q.has('t')) seek(Number(q.get('t')));
    if (q.get('play') === '1') setPlaying(true);
    render();
    requestAnimationFrame(tick);
    window.skinsimViewer.ready = true;
  }
  main().catch((e) => fail(e && e.stack ? e.stack : e));
})();
