// The `sinew view` page: three.js (inlined at __THREE__) draws the view data
// (inlined at __DATA__, format sinew-view-1, see page.cpp toJson). Writes
// <pre id="sinew-check"> after its first render for scripts/check_page.py.
#include "view_internal.hpp"

namespace sinew::viewer {

const char* const kPageTemplate = R"HTML(<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>sinew view</title>
<style>
body{margin:0;background:#15181c;color:#ddd;font:13px sans-serif;overflow:hidden}
#ui{position:absolute;top:8px;left:8px;background:rgba(0,0,0,.65);padding:8px 10px;border-radius:4px;max-width:46%}
#legend{position:absolute;top:8px;right:8px;background:rgba(0,0,0,.65);padding:8px 10px;border-radius:4px;width:250px}
#bar{height:12px;border-radius:2px;margin:4px 0 2px}
.sw{display:inline-block;width:12px;height:12px;vertical-align:middle;margin-right:5px;border-radius:2px}
#notes{color:#e8b060;font-size:12px}
button,select{font:12px sans-serif}
</style></head><body>
<div id="ui"><b id="title"></b><br><span id="info"></span><br>
<button id="play">pause</button> <input id="slider" type="range" min="0" value="0" style="width:300px">
<div id="notes"></div></div>
<div id="legend"><b>legend</b><br>
muscles coloured by <select id="mode"></select>
<div id="bar"></div><div style="display:flex;justify-content:space-between"><span>0</span><span id="barmid"></span><span id="barmax"></span></div>
<div><span class="sw" style="background:#ffe060"></span>geodesic points on wrap surfaces</div>
<div><span class="sw" style="background:#d8ccb0"></span>bodies (capsules between joint centres)</div>
<div><span class="sw" style="background:#4a8ad0"></span>wrap surfaces</div>
<div id="rxlegend"><span class="sw" style="background:#ff40ff"></span><span id="rxscale"></span></div>
<div><span class="sw" style="background:#ff4040"></span>x <span class="sw" style="background:#40ff40"></span>y
<span class="sw" style="background:#4060ff"></span>z: ground axes, <span id="axlen"></span></div>
<div style="color:#999;margin-top:4px">drag: rotate, wheel: zoom, right-drag: pan</div></div>
<script>
__THREE__
</script>
<script>
"use strict";
const DATA = __DATA__;
const F = DATA.frames, NF = F.length, NM = DATA.muscles.length;
const V3 = (a) => new THREE.Vector3(a[0], a[1], a[2]);
const renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
renderer.setPixelRatio(window.devicePixelRatio || 1);
renderer.setSize(innerWidth, innerHeight);
renderer.setClearColor(0x15181c);
document.body.appendChild(renderer.domElement);
const scene = new THREE.Scene();
// Up is against gravity.
const g = V3(DATA.gravity || [0, -9.81, 0]);
const UP = g.lengthSq() > 0 ? g.clone().normalize().negate() : new THREE.Vector3(0, 1, 0);
// Bounds over all frames: muscle points, body origins.
const box = new THREE.Box3();
for (const f of F) {
  for (const b of f.b) box.expandByPoint(new THREE.Vector3(b[9], b[10], b[11]));
  for (const m of f.m) for (const l of m.p) for (const p of l) box.expandByPoint(V3(p));
}
if (box.isEmpty()) box.expandByPoint(new THREE.Vector3(0, 0, 0));
const centre = box.getCenter(new THREE.Vector3());
const extent = Math.max(box.getSize(new THREE.Vector3()).length(), 0.05);
const camera = new THREE.PerspectiveCamera(40, innerWidth / innerHeight, extent / 200, extent * 50);
camera.up.copy(UP);
const side = Math.abs(UP.z) < 0.9 ? new THREE.Vector3(0, 0, 1) : new THREE.Vector3(1, 0, 0);
camera.position.copy(centre).addScaledVector(side, 1.7 * extent).addScaledVector(UP, 0.3 * extent)
  .addScaledVector(new THREE.Vector3().crossVectors(UP, side), 0.6 * extent);
const controls = new THREE.OrbitControls(camera, renderer.domElement);
controls.target.copy(centre);
controls.update();
scene.add(new THREE.HemisphereLight(0xffffff, 0x303040, 0.8));
const sun = new THREE.DirectionalLight(0xffffff, 0.6);
sun.position.copy(UP).multiplyScalar(3 * extent).addScaledVector(side, 2 * extent);
scene.add(sun);
// Ground grid (perpendicular to up, below everything) and axes at the origin.
const grid = new THREE.GridHelper(2 * extent, 20, 0x505860, 0x30363c);
grid.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), UP);
const low = Math.min(...[0, 1, 2, 3, 4, 5, 6, 7].map(i => new THREE.Vector3(i & 1 ? box.max.x : box.min.x,
  i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z).dot(UP)));
grid.position.copy(centre).addScaledVector(UP, low - centre.dot(UP));
scene.add(grid);
const axlen = Math.pow(10, Math.floor(Math.log10(0.25 * extent)));
scene.add(new THREE.AxesHelper(axlen));
document.getElementById('axlen').textContent = axlen + ' m long';
function poseMatrix(X) {
  return new THREE.Matrix4().set(X[0], X[1], X[2], X[9], X[3], X[4], X[5], X[10], X[6], X[7], X[8], X[11], 0, 0, 0, 1);
}
// Bodies: one group each, posed per frame; surfaces hang on their body's group.
const boneMat = new THREE.MeshPhongMaterial({color: 0xd8ccb0, shininess: 20, transparent: true, opacity: 0.55});
const groups = {};
const ground = new THREE.Group(); scene.add(ground); groups.ground = ground;
DATA.bodies.forEach(b => {
  const grp = new THREE.Group(); grp.matrixAutoUpdate = false; scene.add(grp); groups[b.name] = grp;
  for (const s of b.solids) {
    const a = V3(s.a), c = V3(s.b), r = s.r;
    const ball = (p) => { const o = new THREE.Mesh(new THREE.SphereBufferGeometry(r, 16, 12), boneMat); o.position.copy(p); grp.add(o); };
    ball(a);
    if (s.type !== 'capsule' || a.distanceTo(c) < 1e-9) continue;
    ball(c);
    const cyl = new THREE.Mesh(new THREE.CylinderBufferGeometry(r, r, a.distanceTo(c), 16), boneMat);
    cyl.position.copy(a).add(c).multiplyScalar(0.5);
    cyl.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), c.clone().sub(a).normalize());
    grp.add(cyl);
  }
});
const wrapMat = new THREE.MeshPhongMaterial({color: 0x4a8ad0, transparent: true, opacity: 0.35, side: THREE.DoubleSide, depthWrite: false});
const wireMat = new THREE.LineBasicMaterial({color: 0x6aa8f0, transparent: true, opacity: 0.5});
function surfaceObject(s) {
  const P = s.params || {}, o = new THREE.Group();
  let geo = null;
  if (s.shape === 'cylinder') {
    geo = new THREE.CylinderBufferGeometry(P.radius, P.radius, P.length > 0 ? P.length : 0.3 * extent, 24, 1, true);
    geo.rotateX(Math.PI / 2);  // three's cylinder axis is y, the surface's z
  } else if (s.shape === 'sphere') geo = new THREE.SphereBufferGeometry(P.radius, 24, 16);
  else if (s.shape === 'ellipsoid') { geo = new THREE.SphereBufferGeometry(1, 24, 16); geo.scale(P.radii[0], P.radii[1], P.radii[2]); }
  else if (s.shape === 'torus') geo = new THREE.TorusBufferGeometry(P.major_radius, P.minor_radius, 16, 48);
  else if (s.shape === 'elliptic_torus') {  // tube radii a (in the torus plane) and b (along its axis)
    const R = P.major_radius, ta = P.tube_radii[0], tb = P.tube_radii[1];
    geo = new THREE.ParametricBufferGeometry((u, v, p) => { const U = 2 * Math.PI * u, W = 2 * Math.PI * v;
      p.set((R + ta * Math.cos(W)) * Math.cos(U), (R + ta * Math.cos(W)) * Math.sin(U), tb * Math.sin(W)); }, 48, 16);
  }
  if (geo) {
    o.add(new THREE.Mesh(geo, wrapMat));
    o.add(new THREE.LineSegments(new THREE.WireframeGeometry(geo), wireMat));
  }
  for (const w of (P.wire || [])) o.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(w.map(V3)), wireMat));
  o.matrixAutoUpdate = false; o.matrix.copy(poseMatrix(s.X_BS));
  return o;
}
DATA.surfaces.forEach(s => (groups[s.body] || ground).add(surfaceObject(s)));
// Muscles: instanced cylinders, one per segment of the polylines; geodesic points.
const mradius = Math.max(0.0015, 0.004 * extent);
const unitCyl = new THREE.CylinderBufferGeometry(1, 1, 1, 8); unitCyl.translate(0, 0.5, 0);
const muscles = DATA.muscles.map((name, i) => {
  let n = 1, ng = 1;
  for (const f of F) {
    n = Math.max(n, f.m[i].p.reduce((s, l) => s + Math.max(0, l.length - 1), 0));
    ng = Math.max(ng, f.m[i].g.reduce((s, l) => s + l.length, 0));
  }
  // A geometry of its own: r111 binds instance attributes once per geometry and program.
  const mesh = new THREE.InstancedMesh(unitCyl.clone(), new THREE.MeshPhongMaterial({color: 0x888888}), n);
  mesh.frustumCulled = false;  // its bounds are the unit cylinder's, not the path's
  scene.add(mesh);
  const pg = new THREE.BufferGeometry();
  pg.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * ng), 3));
  const pts = new THREE.Points(pg, new THREE.PointsMaterial({color: 0xffe060, size: 2.5 * mradius}));
  pts.frustumCulled = false; scene.add(pts);
  return {mesh, pts};
});
// Reactions: arrows scaled so that the largest is a third of the scene.
let fmax = 0;
for (const f of F) for (const r of f.r) fmax = Math.max(fmax, V3(r[1]).length());
const rscale = fmax > 0 ? 0.33 * extent / fmax : 0;
const arrows = DATA.reactions.map(() => { const a = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 1, 0xff40ff); scene.add(a); return a; });
document.getElementById('rxscale').textContent = DATA.reactions.length ?
  DATA.reactions.length + ' joint reaction force(s) on the child, arrow ' + (0.1 * extent).toPrecision(2) + ' m = ' + (rscale ? (0.1 * extent / rscale).toPrecision(3) : 0) + ' N' : 'no joint reactions in this result';
// Colour scale: blue (0) to red (max).
const modes = [];
if (DATA.colour_by === 'activation' || DATA.colour_by === 'tension') modes.push([DATA.colour_by, DATA.colour_max, DATA.colour_by === 'tension' ? 'N' : '']);
if (DATA.force_max > 0 && DATA.colour_by !== 'tension') modes.push(['force', DATA.force_max, 'N']);
if (!modes.length) modes.push(['none', 1, '']);
const sel = document.getElementById('mode');
modes.forEach((m, k) => sel.add(new Option(m[0], k)));
const hsl = (t) => 'hsl(' + (240 * (1 - t)).toFixed(0) + ',85%,52%)';
document.getElementById('bar').style.background = 'linear-gradient(to right,' + [0, .25, .5, .75, 1].map(hsl).join(',') + ')';
function setLegend() {
  const m = modes[+sel.value];
  document.getElementById('barmax').textContent = m[0] === 'none' ? '' : (+m[1].toPrecision(3)) + (m[2] ? ' ' + m[2] : '');
  document.getElementById('barmid').textContent = m[0] === 'none' ? 'no values' : '';
}
sel.onchange = () => { setLegend(); draw(); };
setLegend();
document.getElementById('title').textContent = DATA.title;
document.getElementById('notes').textContent = (DATA.notes || []).join('; ');
const M4 = new THREE.Matrix4(), Q = new THREE.Quaternion(), S = new THREE.Vector3(), Y = new THREE.Vector3(0, 1, 0);
let frame = 0, playing = true, drawn = 0;
const slider = document.getElementById('slider'); slider.max = NF - 1;
function draw() {
  const f = F[frame], mode = modes[+sel.value];
  DATA.bodies.forEach((b, k) => { groups[b.name].matrix.copy(poseMatrix(f.b[k])); groups[b.name].matrixWorldNeedsUpdate = true; });
  muscles.forEach((mu, i) => {
    const m = f.m[i];
    let n = 0;
    for (const l of m.p) for (let k = 0; k + 1 < l.length; ++k) {
      const a = V3(l[k]), d = V3(l[k + 1]).sub(a), len = d.length();
      Q.setFromUnitVectors(Y, len > 0 ? d.divideScalar(len) : Y);
      M4.compose(a, Q, S.set(mradius, len, mradius));
      mu.mesh.setMatrixAt(n++, M4);
    }
    mu.mesh.count = n; mu.mesh.instanceMatrix.needsUpdate = true;
    const val = mode[0] === 'force' ? m.f : m.v;
    mu.mesh.material.color.set(mode[0] === 'none' ? '#909090' : hsl(Math.min(1, Math.max(0, val / mode[1]))));
    const pos = mu.pts.geometry.attributes.position;
    let k = 0;
    for (const gl of m.g) for (const p of gl) pos.setXYZ(k++, p[0], p[1], p[2]);
    mu.pts.geometry.setDrawRange(0, k); pos.needsUpdate = true;
  });
  arrows.forEach((a, k) => {
    const r = f.r[k], v = V3(r[1]), len = v.length() * rscale;
    a.visible = len > 1e-9;
    if (!a.visible) return;
    a.position.copy(V3(r[0])); a.setDirection(v.normalize());
    a.setLength(len, Math.min(0.25 * len, 0.04 * extent), Math.min(0.12 * len, 0.02 * extent));
  });
  renderer.render(scene, camera);
  const m0 = NM ? f.m[0] : null;
  document.getElementById('info').textContent = 'frame ' + (frame + 1) + ' / ' + NF + ', t = ' + f.t.toFixed(3) + ' s, ' +
    NM + ' muscle(s), ' + DATA.bodies.length + ' bodies' + (m0 ? '; ' + DATA.muscles[0] + ' L = ' + m0.L.toFixed(4) + ' m' : '');
  slider.value = frame;
  if (++drawn === 1) {
    const rep = {kind: DATA.kind, rendered: renderer.info.render.calls > 0, frames: NF, muscles: NM, cables: NM, bodies: DATA.bodies.length,
      surfaces: DATA.surfaces.length, reactions: DATA.reactions.length, calls: renderer.info.render.calls,
      triangles: renderer.info.render.triangles, first_time: F[0].t, last_time: F[NF - 1].t, colour_by: DATA.colour_by};
    window.sinewView = Object.assign({renderer, scene, camera}, rep);
    const el = document.createElement('pre');
    el.id = 'sinew-check'; el.style.display = 'none'; el.textContent = JSON.stringify(rep);
    document.body.appendChild(el);
  }
}
let t0 = null;
function tick(ts) {
  if (playing && NF > 1) {
    if (t0 === null) t0 = ts - 1000 * (F[frame].t - F[0].t);
    const t = F[0].t + ((ts - t0) / 1000) % (F[NF - 1].t - F[0].t || 1);
    let k = frame;
    if (F[k].t > t) k = 0;
    while (k + 1 < NF && F[k + 1].t <= t) ++k;
    frame = k;
  }
  draw();
  requestAnimationFrame(tick);
}
document.getElementById('play').onclick = e => { playing = !playing; t0 = null; e.target.textContent = playing ? 'pause' : 'play'; };
slider.oninput = () => { playing = false; document.getElementById('play').textContent = 'play'; frame = +slider.value; draw(); };
addEventListener('resize', () => { camera.aspect = innerWidth / innerHeight; camera.updateProjectionMatrix(); renderer.setSize(innerWidth, innerHeight); });
draw();
requestAnimationFrame(tick);
</script></body></html>
)HTML";

}  // namespace sinew::viewer
