// The viewer: a decomposition's glTF file (parts, axes, control profiles) shown with
// three.js, and its JSON for the values under the pointer. The model comes from
// window.GCD_MODEL (model.js, written by `gcd view`) or from files the user picks.
//
// URL parameters, for screenshots and tests: unlit=1 draws the parts in their flat colours;
// axes=0 and profiles=0 hide those at start; see-through=1 starts with see-through parts;
// panel=0 hides the panels.

import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const parameters = new URLSearchParams(window.location.search);
if (parameters.get('panel') === '0') {
  for (const id of ['panel', 'pointer']) document.getElementById(id).style.display = 'none';
  document.body.classList.add('bare');
}
const container = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ antialias: !parameters.has('unlit'), preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
container.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf4f4f4);
scene.add(new THREE.HemisphereLight(0xffffff, 0x666666, 2.0));
const sun = new THREE.DirectionalLight(0xffffff, 1.5);
scene.add(sun);
const camera = new THREE.PerspectiveCamera(35, 1, 0.001, 1000);
const controls = new OrbitControls(camera, renderer.domElement);
controls.addEventListener('change', render);

const state = { root: null, decomposition: null, byKind: { part: [], axis: [], profiles: [] }, partObjects: new Map() };

function render() {
  sun.position.copy(camera.position);
  renderer.render(scene, camera);
}

function resize() {
  const width = container.clientWidth, height = container.clientHeight;
  renderer.setSize(width, height);
  camera.aspect = width / Math.max(height, 1);
  camera.updateProjectionMatrix();
  render();
}
window.addEventListener('resize', resize);

function frame(object) {
  const box = new THREE.Box3().setFromObject(object);
  const centre = box.getCenter(new THREE.Vector3());
  const radius = box.getSize(new THREE.Vector3()).length() / 2 || 1;
  const distance = radius / Math.sin(THREE.MathUtils.degToRad(camera.fov / 2));
  camera.position.copy(centre).add(new THREE.Vector3(0.6, 0.45, 1).normalize().multiplyScalar(distance));
  camera.near = distance / 100;
  camera.far = distance * 10;
  camera.updateProjectionMatrix();
  controls.target.copy(centre);
  controls.update();
}

function partRecord(id) {
  const parts = state.decomposition ? state.decomposition.parts : [];
  return parts.find((part) => part.id === id);
}

function formatValue(value) {
  return value === null || value === undefined ? 'n/a' : Number(value).toFixed(4);
}

function describePart(id) {
  const part = partRecord(id);
  if (!part) return `part ${id}`;
  return `part ${id}: cylindricity ${formatValue(part.cylindricity)} (Es ${formatValue(part.straightness)}, ` +
    `Ev ${formatValue(part.profile_variation)}), ${part.faces} faces` + (part.is_measured ? '' : ', not described');
}

// every node of the glTF file carries its kind and part in its extras
function collect(root) {
  root.traverse((object) => {
    const kind = object.userData && object.userData.kind;
    if (!kind || !state.byKind[kind]) return;
    const holder = object.isMesh || object.isLine ? object : object.children.find((c) => c.isMesh || c.isLine) || object;
    state.byKind[kind].push(object);
    if (kind === 'part') {
      holder.userData.part = object.userData.part;
      state.partObjects.set(object.userData.part, object);
      if (parameters.get('unlit') === '1' && holder.material)
        holder.material = new THREE.MeshBasicMaterial({ color: holder.material.color, side: THREE.DoubleSide });
    }
  });
}

function setKindVisible(kind, visible) {
  for (const object of state.byKind[kind]) object.visible = visible && (kind !== 'part' || object.userData.shown !== false);
  render();
}

function buildPartList() {
  const list = document.getElementById('parts');
  list.textContent = '';
  const ids = [...state.partObjects.keys()].sort((a, b) => a - b);
  for (const id of ids) {
    const part = partRecord(id);
    const label = document.createElement('label');
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.checked = true;
    box.addEventListener('change', () => {
      const object = state.partObjects.get(id);
      object.userData.shown = box.checked;
      object.visible = box.checked && document.getElementById('show-parts').checked;
      render();
    });
    const swatch = document.createElement('span');
    swatch.className = 'swatch';
    if (part && part.color) swatch.style.background = `rgb(${part.color.join(',')})`;
    label.append(box, swatch, `part ${id}` + (part ? ` · ${formatValue(part.cylindricity)}` : ''));
    list.appendChild(label);
  }
}

function show(gltf, decomposition, name) {
  if (state.root) scene.remove(state.root);
  state.root = gltf.scene;
  state.decomposition = decomposition;
  state.byKind = { part: [], axis: [], profiles: [] };
  state.partObjects = new Map();
  scene.add(state.root);
  collect(state.root);
  document.getElementById('title').textContent = name || 'gcd viewer';
  document.getElementById('summary').textContent = decomposition
    ? `${decomposition.faces} faces, ${decomposition.parts.length} parts, objective ${formatValue(decomposition.statistics.objective)}`
    : `${state.partObjects.size} parts`;
  for (const kind of ['axes', 'profiles']) {
    if (parameters.get(kind) === '0') document.getElementById(`show-${kind}`).checked = false;
  }
  if (parameters.get('see-through') === '1') {
    document.getElementById('see-through').checked = true;
    document.getElementById('see-through').dispatchEvent(new Event('change'));
  }
  setKindVisible('axis', document.getElementById('show-axes').checked);
  setKindVisible('profiles', document.getElementById('show-profiles').checked);
  buildPartList();
  frame(state.root);
  resize();
  window.gcdViewer = { ready: true, parts: state.partObjects.size };
}

function load(buffer, decomposition, name) {
  new GLTFLoader().parse(buffer, '', (gltf) => show(gltf, decomposition, name),
    (error) => { console.error('cannot read the glTF file:', error); });
}

function decodeBase64(text) {
  const bytes = Uint8Array.from(atob(text), (c) => c.charCodeAt(0));
  return bytes.buffer;
}

document.getElementById('show-parts').addEventListener('change', (e) => setKindVisible('part', e.target.checked));
document.getElementById('show-axes').addEventListener('change', (e) => setKindVisible('axis', e.target.checked));
document.getElementById('show-profiles').addEventListener('change', (e) => setKindVisible('profiles', e.target.checked));

// the axes and profiles are inside the parts: see-through parts show them
document.getElementById('see-through').addEventListener('change', (e) => {
  for (const object of state.byKind.part) {
    object.traverse((child) => {
      if (!child.material) return;
      child.material.transparent = e.target.checked;
      child.material.opacity = e.target.checked ? 0.3 : 1;
      child.material.depthWrite = !e.target.checked;
    });
  }
  render();
});

document.getElementById('files').addEventListener('change', async (e) => {
  const files = [...e.target.files];
  const glb = files.find((f) => f.name.endsWith('.glb'));
  const json = files.find((f) => f.name.endsWith('.json'));
  if (!glb) return;
  const decomposition = json ? JSON.parse(await json.text()) : null;
  load(await glb.arrayBuffer(), decomposition, glb.name.replace(/\.glb$/, ''));
});

const raycaster = new THREE.Raycaster();
const pointer = new THREE.Vector2();
renderer.domElement.addEventListener('pointermove', (event) => {
  const rectangle = renderer.domElement.getBoundingClientRect();
  pointer.set(((event.clientX - rectangle.left) / rectangle.width) * 2 - 1,
    -((event.clientY - rectangle.top) / rectangle.height) * 2 + 1);
  raycaster.setFromCamera(pointer, camera);
  const visible = state.byKind.part.filter((object) => object.visible);
  const hit = raycaster.intersectObjects(visible, true)[0];
  const text = hit ? describePart(hit.object.userData.part ?? hit.object.parent.userData.part) : 'point at a part';
  document.getElementById('pointer').textContent = text;
});

resize();
if (window.GCD_MODEL) load(decodeBase64(window.GCD_MODEL.glb), window.GCD_MODEL.decomposition, window.GCD_MODEL.name);
