// The vtr console page: the live state over server-sent events (/api/stream), commands as
// POST /api/command, routes and passes from /api/routes and /api/passes (docs/console.md).
// No library: the page must work on a robot with no internet.
'use strict';

const token = new URLSearchParams(location.search).get('token') || '';
const $ = (id) => document.getElementById(id);
const view = {
  state: null,
  layout: null,         // {route, submaps: [{id, index, path}]}
  track: [],            // points of the pass running: {d, x, y, lat, true_lat, head, inl, ms, loc, handoff}
  trackPass: 0,
  earlier: [],          // [{pass_id, points}] of this session, drawn faded
  lastPoint: null,
  mapFit: null,
};

function api(path, options = {}) {
  const headers = Object.assign({'Content-Type': 'application/json'}, options.headers || {});
  if (token) headers.Authorization = 'Bearer ' + token;
  return fetch(path, Object.assign({}, options, {headers}));
}

async function getJson(path) {
  const res = await api(path);
  if (!res.ok) throw new Error(path + ': ' + res.status);
  return res.json();
}

async function command(body) {
  const message = $('message');
  try {
    const res = await api('/api/command', {method: 'POST', body: JSON.stringify(body)});
    const answer = await res.json();
    message.textContent = (answer.accepted ? '' : 'refused (' + answer.code + '): ') + answer.reason;
    message.className = 'message' + (answer.accepted ? ' ok' : '');
    return answer;
  } catch (e) {
    message.textContent = 'no answer: ' + e;
    message.className = 'message';
    return null;
  }
}

const fmt = (x, d = 2) => (x === null || x === undefined || Number.isNaN(x)) ? '-' : Number(x).toFixed(d);

const count = (n, one, many) => n + ' ' + (n === 1 ? one : many);

/// The obstacle check of a repeat frame (state.repeat.obstacle, docs/console.md) as one line:
/// "detouring 0.8 m right (1 stop, 2 detours)"; a detour's offset is + left.
function obstacleText(r) {
  const ob = r && r.obstacle;
  if (!ob || ob.state === 'off') return r ? 'not checked' : '-';
  const side = (m) => fmt(Math.abs(m), 1) + ' m ' + (m < 0 ? 'right' : 'left');
  const counts = [];
  if (ob.stops) counts.push(count(ob.stops, 'stop', 'stops'));
  if (ob.detours) counts.push(count(ob.detours, 'detour', 'detours'));
  return (ob.state === 'detouring' ? 'detouring ' + side(ob.detour_offset_m) : ob.state) +
      (ob.distance_m !== null ? ', ' + fmt(ob.distance_m, 2) + ' m ahead' : '') +
      (ob.state === 'stopped' ? ', waiting ' + fmt(ob.stopped_s, 0) + ' s' : '') +
      (ob.no_room ? ', no room to go around' : '') +
      (counts.length ? ' (' + counts.join(', ') + ')' : '');
}

/// Visual odometry's state on a repeat frame (docs/repeat.md, "VO state"): nothing while it
/// tracks, else ", VO predicted by the command (0.4 m)" or ", VO lost: standing".
function voText(r) {
  if (!r.vo_state || r.vo_state === 'tracked') return '';
  if (r.vo_state === 'lost') return ', VO lost: standing (' + fmt(r.predicted_distance_m, 1) + ' m predicted)';
  return ', VO predicted by the command (' + fmt(r.predicted_distance_m, 1) + ' m)';
}

function showState(s) {
  view.state = s;
  const mode = $('mode');
  mode.textContent = s.mode + (s.paused_from ? ' (' + s.paused_from + ')' : '');
  mode.className = 'mode-' + s.mode;
  $('route').textContent = s.route || '-';
  $('pass').textContent = s.pass_id || '-';
  const r = s.repeat, t = s.teach;
  $('submap').textContent = r ? (r.submap + 1) + ' of ' + r.submaps : t ? t.submaps + ' written' : '-';
  $('distance').textContent = r ? fmt(r.route_distance_m, 1) + ' m' : t ? fmt(t.length_m, 1) + ' m' : '-';
  $('togo').textContent = r ? fmt(r.route_to_go_m, 1) + ' m' : '-';
  $('localized').textContent = r ? (r.starting ? 'starting' : r.localized ? 'yes' : 'no') +
      ' (' + r.inliers + ' inliers)' : t ? (t.tracked ? 'VO tracked' : 'VO predicted') + ' (' + t.vo_inliers + ')' : '-';
  $('vo-alone').textContent = r ? fmt(r.unlocalized_distance_m, 1) + ' of ' +
      fmt(s.limits.max_unlocalized_distance_m, 1) + ' m' + voText(r) : '-';
  $('obstacle').textContent = obstacleText(r);
  $('lateral').textContent = r ? fmt(r.lateral_error_m, 3) + ' m, ' + fmt(r.heading_error_deg, 1) + '°' : '-';
  $('true-lateral').textContent = s.truth && s.truth.lateral_error_m !== null ? fmt(s.truth.lateral_error_m, 3) + ' m' : '-';
  $('command').textContent = 'v ' + fmt(s.command.v, 2) + ' m/s, ω ' + fmt(s.command.omega, 2) + ' rad/s';
  $('frames').textContent = s.counters.processed + ' processed, ' + s.counters.dropped + ' dropped, ' +
      fmt(s.times_ms.pipeline, 1) + ' ms';
  $('robot').textContent = s.robot ? s.robot.driver + ', ' + fmt(s.robot.sim_speed, 2) + '× real time, changes ' +
      s.robot.changes + (s.robot.pending_changes ? ' (next: ' + s.robot.pending_changes + ')' : '') : '-';
  const o = s.last_outcome;
  $('outcome').textContent = o ? 'pass ' + o.pass_id + ' (' + o.pass_kind + '): ' + o.kind +
      (o.code !== 'none' ? ' [' + o.code + ']' : '') + ' ' + o.reason : '-';
  const f = s.last_refusal;
  $('refusal').textContent = f ? f.command + ': ' + f.code + ', ' + f.reason : '-';
  $('where').textContent = (s.console.world ? 'simulator ' + s.console.world + ', ' : '') + 'maps ' +
      s.console.maps + (s.console.read_only ? ', read-only' : '');
  if (s.pass_id && s.pass_id !== view.trackPass) startTrack(s.pass_id);
  if (s.point && s.pass_id === view.trackPass) addPoint(s.point);
  if (r && s.route && (!view.layout || view.layout.route !== s.route)) loadLayout(s.route);
  drawMap();
}

function startTrack(id) {
  if (view.track.length) view.earlier.push({pass_id: view.trackPass, points: view.track});
  if (view.earlier.length > 6) view.earlier.shift();
  view.track = [];
  view.trackPass = id;
  view.lastPoint = null;
}

function addPoint(p) {
  const last = view.lastPoint;
  if (last && last.d === p.d && last.x === p.x && last.y === p.y && last.inl === p.inl) return;
  view.lastPoint = p;
  view.track.push(p);
  drawPlots();
}

async function loadLayout(route) {
  view.layout = {route, submaps: []};
  try {
    const info = await getJson('/api/routes/' + encodeURIComponent(route));
    view.layout = {route, submaps: (info.layout && info.layout.submaps) || []};
    view.mapFit = null;
    drawMap();
  } catch (e) { /* the route may be being taught */ }
}

function fitMap(canvas) {
  const xs = [], ys = [];
  const add = (x, y) => { if (x !== undefined && x !== null) { xs.push(x); ys.push(y); } };
  if (view.layout) for (const s of view.layout.submaps) for (const p of s.path) add(p[0], p[1]);
  for (const p of view.track) add(p.x, p.y);
  const pose = view.state && view.state.map_pose;
  if (pose) add(pose.x, pose.y);
  if (!xs.length) return null;
  const minX = Math.min(...xs) - 2, maxX = Math.max(...xs) + 2;
  const minY = Math.min(...ys) - 2, maxY = Math.max(...ys) + 2;
  const scale = Math.min(canvas.width / (maxX - minX), canvas.height / (maxY - minY));
  return {scale, cx: (minX + maxX) / 2, cy: (minY + maxY) / 2};
}

function drawMap() {
  const canvas = $('map'), g = canvas.getContext('2d');
  g.clearRect(0, 0, canvas.width, canvas.height);
  const fit = fitMap(canvas);
  if (!fit) return;
  const X = (x) => canvas.width / 2 + (x - fit.cx) * fit.scale;
  const Y = (y) => canvas.height / 2 - (y - fit.cy) * fit.scale;
  const current = view.state && view.state.repeat ? view.state.repeat.submap_id : null;
  if (view.layout) for (const s of view.layout.submaps) {
    g.strokeStyle = s.id === current ? '#2563eb' : '#9ca3af';
    g.lineWidth = s.id === current ? 4 : 2;
    g.beginPath();
    s.path.forEach((p, i) => i ? g.lineTo(X(p[0]), Y(p[1])) : g.moveTo(X(p[0]), Y(p[1])));
    g.stroke();
  }
  const line = (points, colour) => {
    for (let i = 1; i < points.length; ++i) {
      const a = points[i - 1], b = points[i];
      if (a.x === undefined || b.x === undefined) continue;
      g.strokeStyle = colour(b);
      g.lineWidth = 2;
      g.beginPath(); g.moveTo(X(a.x), Y(a.y)); g.lineTo(X(b.x), Y(b.y)); g.stroke();
    }
  };
  for (const e of view.earlier) line(e.points, () => '#cbd5e1');
  const stopped = view.state && view.state.mode === 'stopped';
  line(view.track, (p) => stopped ? '#dc2626' : p.loc ? '#16a34a' : '#f59e0b');
  const pose = view.state && view.state.map_pose;
  canvas.dataset.robotX = pose ? pose.x : '';
  canvas.dataset.robotY = pose ? pose.y : '';
  if (!pose) return;
  const a = pose.yaw_deg * Math.PI / 180, x = X(pose.x), y = Y(pose.y);
  g.fillStyle = '#111';
  g.beginPath();
  g.moveTo(x + 12 * Math.cos(a), y - 12 * Math.sin(a));
  g.lineTo(x + 7 * Math.cos(a + 2.5), y - 7 * Math.sin(a + 2.5));
  g.lineTo(x + 7 * Math.cos(a - 2.5), y - 7 * Math.sin(a - 2.5));
  g.closePath();
  g.fill();
}

function plot(canvas, series, handoffs) {
  const g = canvas.getContext('2d'), w = canvas.width, h = canvas.height, pad = 30;
  g.clearRect(0, 0, w, h);
  g.fillStyle = '#374151';
  g.fillText(canvas.dataset.title, pad, 12);
  const all = series.flatMap((s) => s.points).filter((p) => p[1] !== null && p[1] !== undefined);
  canvas.dataset.points = all.length;
  if (!all.length) return;
  let x0 = Math.min(...all.map((p) => p[0])), x1 = Math.max(...all.map((p) => p[0]));
  let y0 = Math.min(...all.map((p) => p[1])), y1 = Math.max(...all.map((p) => p[1]));
  if (x1 - x0 < 1) x1 = x0 + 1;
  if (y1 - y0 < 1e-3) { y0 -= 0.5; y1 += 0.5; }
  const X = (x) => pad + (x - x0) / (x1 - x0) * (w - pad - 6);
  const Y = (y) => h - 16 - (y - y0) / (y1 - y0) * (h - 34);
  g.strokeStyle = '#e5e7eb';
  g.beginPath(); g.moveTo(pad, Y(0)); g.lineTo(w - 6, Y(0)); g.stroke();
  g.strokeStyle = '#d1d5db';
  for (const d of handoffs) { g.beginPath(); g.moveTo(X(d), 16); g.lineTo(X(d), h - 16); g.stroke(); }
  for (const s of series) {
    g.strokeStyle = s.colour;
    g.lineWidth = 1.5;
    g.beginPath();
    let drawing = false;
    for (const p of s.points) {
      if (p[1] === null || p[1] === undefined) { drawing = false; continue; }
      drawing ? g.lineTo(X(p[0]), Y(p[1])) : g.moveTo(X(p[0]), Y(p[1]));
      drawing = true;
    }
    g.stroke();
  }
  g.fillStyle = '#6b7280';
  g.fillText(fmt(y1, 2), 2, 22);
  g.fillText(fmt(y0, 2), 2, h - 16);
  g.fillText(fmt(x0, 0) + ' m', pad, h - 3);
  g.fillText(fmt(x1, 0) + ' m', w - 40, h - 3);
}

function drawPlots() {
  const t = view.track;
  const handoffs = t.filter((p) => p.handoff).map((p) => p.d);
  const pts = (f) => t.map((p) => [p.d, f(p)]);
  plot($('plot-lateral'), [{colour: '#2563eb', points: pts((p) => p.lat)},
                           {colour: '#9333ea', points: pts((p) => p.true_lat)}], handoffs);
  plot($('plot-heading'), [{colour: '#2563eb', points: pts((p) => p.head)}], handoffs);
  plot($('plot-inliers'), [{colour: '#16a34a', points: pts((p) => p.inl)}], handoffs);
  plot($('plot-ms'), [{colour: '#b45309', points: pts((p) => p.ms)}], handoffs);
}

const cameraImage = new Image();
function showFrame(f) {
  cameraImage.onload = () => {
    const canvas = $('camera'), g = canvas.getContext('2d');
    canvas.width = f.width; canvas.height = f.height;
    g.drawImage(cameraImage, 0, 0);
    for (const [u, v, inlier] of f.features) {
      g.strokeStyle = inlier ? '#22c55e' : (f.kind === 'teach' ? '#60a5fa' : '#ef4444');
      g.beginPath(); g.arc(u, v, 3, 0, 2 * Math.PI); g.stroke();
    }
    canvas.dataset.frames = String(Number(canvas.dataset.frames || 0) + 1);
  };
  cameraImage.src = 'data:image/jpeg;base64,' + f.jpeg;
}

function cell(row, text, link) {
  const td = row.insertCell();
  if (link) { const a = document.createElement('a'); a.href = link + (token ? '?token=' + token : ''); a.textContent = text; a.target = '_blank'; td.appendChild(a); }
  else td.textContent = text;
  return td;
}

async function loadRoutes() {
  try {
    const {routes} = await getJson('/api/routes');
    const table = $('routes'), select = $('route-select'), chosen = select.value;
    table.innerHTML = '<tr><th>route</th><th>length</th><th>submaps</th><th>state</th><th>passes</th></tr>';
    select.innerHTML = '';
    for (const r of routes) {
      const row = table.insertRow();
      cell(row, r.name);
      if (r.error) { cell(row, 'does not open: ' + r.error); continue; }
      cell(row, fmt(r.length_m, 1) + ' m');
      cell(row, r.submaps);
      cell(row, r.complete ? 'complete' : 'unfinished');
      const passes = cell(row, '');
      for (const p of r.passes) {
        const mark = p.outcome === 'completed' ? '✓' : p.outcome.split(':')[0];
        const item = document.createElement(p.report ? 'a' : 'span');
        item.textContent = p.id + ' ' + p.kind + ' ' + mark + ' ';
        item.title = p.outcome + (p.changes ? ', changes ' + p.changes : '') + ', ' + p.started_utc;
        if (p.report) { item.href = p.report + (token ? '?token=' + token : ''); item.target = '_blank'; }
        passes.appendChild(item);
      }
      const option = document.createElement('option');
      option.value = option.textContent = r.name;
      select.appendChild(option);
    }
    if (chosen) select.value = chosen;
  } catch (e) { /* shown by the link pill */ }
}

async function loadPasses() {
  try {
    const {passes} = await getJson('/api/passes');
    const table = $('passes');
    table.innerHTML = '<tr><th>pass</th><th>route</th><th>kind</th><th>outcome</th><th>report</th></tr>';
    for (const p of passes.slice(-10).reverse()) {
      const row = table.insertRow();
      cell(row, p.pass_id); cell(row, p.route); cell(row, p.kind + (p.reverse ? ' (reverse)' : ''));
      cell(row, p.outcome ? p.outcome.kind + (p.outcome.code !== 'none' ? ' [' + p.outcome.code + ']' : '') : 'running');
      p.report ? cell(row, 'report', p.report) : cell(row, '-');
    }
    return passes;
  } catch (e) { return []; }
}

async function loadTracks() {
  const passes = await loadPasses();
  for (const p of passes.slice(-4)) {
    try {
      const t = await getJson('/api/passes/' + p.pass_id + '/track');
      if (p.outcome) view.earlier.push({pass_id: p.pass_id, points: t.points});
      else { view.trackPass = p.pass_id; view.track = t.points; }
    } catch (e) { /* gone */ }
  }
  drawPlots();
  drawMap();
}

function connect() {
  const link = $('link');
  const source = new EventSource('/api/stream' + (token ? '?token=' + encodeURIComponent(token) : ''));
  source.onopen = () => { link.textContent = 'live'; link.className = 'pill ok'; };
  source.onerror = () => { link.textContent = 'reconnecting…'; link.className = 'pill bad'; };
  source.addEventListener('state', (e) => showState(JSON.parse(e.data)));
  source.addEventListener('frame', (e) => showFrame(JSON.parse(e.data)));
  source.addEventListener('outcome', () => { loadRoutes(); setTimeout(loadPasses, 1500); setTimeout(loadRoutes, 3000); });
}

function changesList() {
  return [...document.querySelectorAll('#changes input[type=checkbox]:checked')].map((c) => c.value);
}

$('btn-stop').onclick = () => {
  window.stopPressedAt = Date.now();  // when the button was pressed (the browser test reads it)
  command({command: 'stop'});
};
$('btn-teach').onclick = () => command({command: 'teach', route: $('teach-name').value.trim(), replace: $('teach-replace').checked});
$('btn-end-teach').onclick = async () => { await command({command: 'end_teach'}); setTimeout(loadRoutes, 500); };
$('btn-cancel-teach').onclick = () => command({command: 'cancel_teach'});
$('btn-repeat').onclick = () => command({command: 'repeat', route: $('route-select').value, reverse: false});
$('btn-repeat-reverse').onclick = () => command({command: 'repeat', route: $('route-select').value, reverse: true});
$('btn-pause').onclick = () => command({command: 'pause'});
$('btn-turn-back').onclick = () => command({command: 'turn_back'});
$('btn-resume').onclick = () => command({command: 'resume'});
$('btn-reset').onclick = () => command({command: 'reset', at: $('reset-at').value,
  lateral_m: Number($('reset-lateral').value), heading_deg: Number($('reset-heading').value)});
$('btn-changes').onclick = () => command({command: 'changes', list: changesList(), seed: Number($('changes-seed').value)});

loadRoutes();
loadTracks();
connect();
