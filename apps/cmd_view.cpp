// `sinew view RESULT_DIR [--out FILE]`: a self-contained HTML page (no network)
// animating a `sinew simulate` scene result (paths.json) in 3D: bodies, surface
// wireframes and the cable path (straight segments + geodesics), drawn on a 2D
// canvas with an orthographic projection; drag to rotate, wheel to zoom.
#include <sinew/forward/simulate.hpp>
#include <sinew/models/io.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_common.hpp"
#include "command.hpp"

namespace {

const char* kPage = R"HTML(<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>sinew view</title>
<style>body{margin:0;background:#111;color:#ddd;font:13px sans-serif}#c{display:block}
#ui{position:absolute;top:8px;left:8px;background:rgba(0,0,0,.6);padding:6px 10px;border-radius:4px}</style>
</head><body><canvas id="c"></canvas>
<div id="ui"><b>sinew view</b> <span id="info"></span><br>
<button id="play">pause</button> <input id="slider" type="range" min="0" value="0" style="width:320px"></div>
<script>
"use strict";
const DATA = __DATA__;
const cv = document.getElementById('c'), ctx = cv.getContext('2d');
let yaw = 0.6, pitch = 0.4, zoom = 1, frame = 0, playing = true, framesDrawn = 0;
window.sinewView = {frames: DATA.frames.length, drawn: () => framesDrawn};
const slider = document.getElementById('slider');
slider.max = DATA.frames.length - 1;
function resize() { cv.width = innerWidth; cv.height = innerHeight; }
addEventListener('resize', resize); resize();
// Scene scale from all path points of all frames.
let lo = [1e9, 1e9, 1e9], hi = [-1e9, -1e9, -1e9];
for (const f of DATA.frames) for (const c of f.cables) {
  for (const s of c.segments) for (const p of s) for (let i = 0; i < 3; ++i) { lo[i] = Math.min(lo[i], p[i]); hi[i] = Math.max(hi[i], p[i]); }
}
const centre = lo.map((v, i) => (v + hi[i]) / 2);
const extent = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-3);
function mul(R, v) { return [R[0]*v[0]+R[1]*v[1]+R[2]*v[2], R[3]*v[0]+R[4]*v[1]+R[5]*v[2], R[6]*v[0]+R[7]*v[1]+R[8]*v[2]]; }
// Camera: "up" is against gravity (z up for gravity -z), yaw about up, then pitch.
const G = DATA.gravity || [0, -9.81, 0], gn = Math.hypot(G[0], G[1], G[2]) || 1;
const UP = G.map(v => -v / gn);
const AX = Math.abs(UP[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
function cross(a, b) { return [a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0]]; }
function dot(a, b) { return a[0]*b[0] + a[1]*b[1] + a[2]*b[2]; }
const E2 = cross(UP, AX).map(v => v / Math.hypot(...cross(UP, AX))), E1 = cross(E2, UP);  // horizontal basis
function project(p) {
  const d = [p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]];
  const h1 = dot(d, E1), h2 = dot(d, E2), v = dot(d, UP);
  const cy = Math.cos(yaw), sy = Math.sin(yaw), cp = Math.cos(pitch), sp = Math.sin(pitch);
  const x1 = cy * h1 - sy * h2, z1 = sy * h1 + cy * h2;  // yaw about up
  const y2 = cp * v - sp * z1;                          // pitch about the screen x axis
  const s = zoom * 0.8 * Math.min(cv.width, cv.height) / extent;
  return [cv.width / 2 + s * x1, cv.height / 2 - s * y2];
}
function line(pts, colour, width) {
  if (pts.length < 2) return;
  ctx.strokeStyle = colour; ctx.lineWidth = width; ctx.beginPath();
  pts.forEach((p, i) => { const q = project(p); if (i) ctx.lineTo(q[0], q[1]); else ctx.moveTo(q[0], q[1]); });
  ctx.stroke();
}
// Wireframe curves of a surface in its own frame S.
function surfaceCurves(s) {
  const P = s.params, curves = [], N = 32, TAU = 2 * Math.PI;
  const ring = (f) => { const c = []; for (let k = 0; k <= N; ++k) c.push(f(TAU * k / N)); return c; };
  if (s.shape === 'sphere') {
    const r = P.radius;
    for (let j = 1; j < 6; ++j) { const z = r * Math.cos(Math.PI * j / 6), q = r * Math.sin(Math.PI * j / 6); curves.push(ring(a => [q * Math.cos(a), q * Math.sin(a), z])); }
    for (let j = 0; j < 6; ++j) { const b = Math.PI * j / 6; curves.push(ring(a => [r * Math.sin(a) * Math.cos(b), r * Math.sin(a) * Math.sin(b), r * Math.cos(a)])); }
  } else if (s.shape === 'cylinder') {
    const r = P.radius, h = 0.6 * extent;
    for (let j = -4; j <= 4; ++j) curves.push(ring(a => [r * Math.cos(a), r * Math.sin(a), h * j / 8]));
    for (let j = 0; j < 8; ++j) { const a = TAU * j / 8; curves.push([[r * Math.cos(a), r * Math.sin(a), -h / 2], [r * Math.cos(a), r * Math.sin(a), h / 2]]); }
  } else if (s.shape === 'torus' || s.shape === 'elliptic_torus') {
    const R = P.major_radius, a = s.shape === 'torus' ? P.minor_radius : P.tube_radii[0], b = s.shape === 'torus' ? P.minor_radius : P.tube_radii[1];
    for (let j = 0; j < 12; ++j) { const u = TAU * j / 12; curves.push(ring(v => [(R + a * Math.cos(v)) * Math.cos(u), (R + a * Math.cos(v)) * Math.sin(u), b * Math.sin(v)])); }
    for (let j = 0; j < 6; ++j) { const v = TAU * j / 6; curves.push(ring(u => [(R + a * Math.cos(v)) * Math.cos(u), (R + a * Math.cos(v)) * Math.sin(u), b * Math.sin(v)])); }
  } else if (s.shape === 'ellipsoid') {
    const [a, b, c] = P.radii;
    for (let j = 1; j < 6; ++j) { const t = Math.PI * j / 6; curves.push(ring(u => [a * Math.sin(t) * Math.cos(u), b * Math.sin(t) * Math.sin(u), c * Math.cos(t)])); }
  }
  if (s.wire) for (const c of s.wire) curves.push(c);  // sampled by sinew simulate (e.g. patches)
  return curves;
}
const wire = DATA.surfaces.map(s => ({s, curves: surfaceCurves(s)}));
function bodyPose(f, name) { return name === 'ground' ? {position: [0, 0, 0], rotation: [1,0,0,0,1,0,0,0,1]} : f.bodies[name]; }
function toGround(f, s, p) {
  const X = s.X_BS, pb = [X[0]*p[0]+X[1]*p[1]+X[2]*p[2]+X[3], X[4]*p[0]+X[5]*p[1]+X[6]*p[2]+X[7], X[8]*p[0]+X[9]*p[1]+X[10]*p[2]+X[11]];
  const B = bodyPose(f, s.body), q = mul(B.rotation, pb);
  return [q[0] + B.position[0], q[1] + B.position[1], q[2] + B.position[2]];
}
function draw() {
  const f = DATA.frames[frame];
  ctx.fillStyle = '#111'; ctx.fillRect(0, 0, cv.width, cv.height);
  for (const w of wire) for (const c of w.curves) line(c.map(p => toGround(f, w.s, p)), '#3a5a7a', 1);
  for (const c of f.cables) {
    for (const s of c.segments) line(s, '#f0c040', 2.5);
    for (const g of c.geodesics) line(g.points, '#ff5050', 3);
  }
  for (const b of DATA.bodies) {
    if (b.type !== 'point_mass') continue;
    const q = project(f.bodies[b.name].position);
    ctx.fillStyle = '#80ff80'; ctx.beginPath(); ctx.arc(q[0], q[1], 7, 0, 2 * Math.PI); ctx.fill();
  }
  const c0 = f.cables[0];
  document.getElementById('info').textContent = 't = ' + f.time.toFixed(3) + ' s' + (c0 ? ', ' + c0.name + ': L = ' + c0.length.toFixed(4) + ' m, T = ' + c0.tension.toFixed(2) + ' N' : '');
  slider.value = frame; ++framesDrawn;
  if (framesDrawn === 1) {
    const rep = {frames: DATA.frames.length, surfaces: DATA.surfaces.length, cables: f.cables.length,
                 bodies: DATA.bodies.length, wire_curves: wire.reduce((n, w) => n + w.curves.length, 0),
                 first_time: DATA.frames[0].time, last_time: DATA.frames[DATA.frames.length - 1].time};
    const el = document.createElement('pre');
    el.id = 'sinew-check'; el.style.display = 'none'; el.textContent = JSON.stringify(rep);
    document.body.appendChild(el);
  }
}
let last = 0;
function tick(ts) {
  const dt = DATA.frames.length > 1 ? (DATA.frames[1].time - DATA.frames[0].time) * 1000 : 1e9;
  if (playing && ts - last >= dt) { frame = (frame + 1) % DATA.frames.length; last = ts; }
  draw(); requestAnimationFrame(tick);
}
let drag = null;
cv.addEventListener('mousedown', e => drag = [e.clientX, e.clientY]);
addEventListener('mouseup', () => drag = null);
addEventListener('mousemove', e => { if (!drag) return; yaw += 0.01 * (e.clientX - drag[0]); pitch += 0.01 * (e.clientY - drag[1]); drag = [e.clientX, e.clientY]; });
cv.addEventListener('wheel', e => { zoom *= Math.exp(-0.001 * e.deltaY); e.preventDefault(); });
document.getElementById('play').onclick = e => { playing = !playing; e.target.textContent = playing ? 'pause' : 'play'; };
slider.oninput = () => { frame = +slider.value; };
requestAnimationFrame(tick);
</script></body></html>
)HTML";

int run(int argc, char** argv) {
  CLI::App app{"Writes a self-contained HTML page animating a `sinew simulate` scene result (paths.json).",
               "sinew view"};
  std::string dir, out;
  app.add_option("result", dir, "result directory of `sinew simulate` (or its paths.json)")->required();
  app.add_option("--out", out, "HTML file (default RESULT/view.html)")->check(sinew::app::checkOutputPath);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return sinew::app::parseFailure(app, e);
  }
  namespace fs = std::filesystem;
  const fs::path paths = fs::is_directory(dir) ? fs::path(dir) / "paths.json" : fs::path(dir);
  std::ifstream in(paths);
  if (!in) throw sinew::forward::SceneError(paths.string() + ": cannot open (run `sinew simulate SCENE --out DIR`)");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e99999
    throw sinew::forward::SceneError(paths.string() + ": invalid JSON: " + e.what());
  }
  if (!j.is_object() || j.value("format", "") != "sinew-simulate-paths-1" || !j.contains("frames") ||
      j["frames"].empty())
    throw sinew::forward::SceneError(paths.string() + ": expected a sinew-simulate-paths-1 file with frames");
  if (out.empty()) out = (paths.parent_path() / "view.html").string();
  std::string page = kPage;
  // Embed the data; "</" is escaped so the JSON cannot end the script element.
  std::string data = j.dump();
  for (std::size_t p = 0; (p = data.find("</", p)) != std::string::npos; p += 3) data.replace(p, 2, "<\\/");
  page.replace(page.find("__DATA__"), 8, data);
  sinew::models::writeTextFileAtomically(out, page);
  std::printf("wrote %s (%zu frames)\n", out.c_str(), j["frames"].size());
  return 0;
}

const bool registered =
    sinew::app::registerCommand({"view", "HTML page animating a `sinew simulate` result (offline, no network)", &run});

}  // namespace
