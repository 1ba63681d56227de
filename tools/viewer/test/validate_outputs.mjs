// Checks what `gcd decompose` wrote under each PREFIX given:
//   node validate_outputs.mjs SCHEMA PREFIX...
// PREFIX.json against the JSON Schema (ajv); PREFIX.glb through the Khronos glTF validator
// with no error, then read back: a node per part with as many triangles as the part has
// faces, its axis and control profiles as line primitives.
import fs from 'node:fs';

// an npm package of the viewer's, or the command that installs them when it is missing
async function load(name) {
  try {
    return (await import(name)).default;
  } catch (error) {
    if (error.code !== 'ERR_MODULE_NOT_FOUND') throw error;
    console.error(`FAILED: ${name} is not installed: run scripts/install_viewer.sh (the viewer's npm packages)`);
    process.exit(1);
  }
}
const Ajv2020 = await load('ajv/dist/2020.js');
const validator = await load('gltf-validator');

const [schemaPath, ...prefixes] = process.argv.slice(2);
const ajv = new Ajv2020({ allErrors: true, strict: true });
const validate = ajv.compile(JSON.parse(fs.readFileSync(schemaPath, 'utf8')));
let failed = false;
const fail = (message) => { console.error('FAILED:', message); failed = true; };

// the JSON chunk of a binary glTF file
function gltfJson(bytes) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (view.getUint32(0, true) !== 0x46546c67) throw new Error('not a binary glTF file');
  const length = view.getUint32(12, true);
  return JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + length)));
}

for (const prefix of prefixes) {
  const decomposition = JSON.parse(fs.readFileSync(`${prefix}.json`, 'utf8'));
  if (!validate(decomposition)) fail(`${prefix}.json: ${ajv.errorsText(validate.errors)}`);

  const bytes = new Uint8Array(fs.readFileSync(`${prefix}.glb`));
  const report = await validator.validateBytes(bytes);
  const { numErrors, numWarnings } = report.issues;
  if (numErrors > 0) fail(`${prefix}.glb: ${JSON.stringify(report.issues.messages.slice(0, 5))}`);

  const gltf = gltfJson(bytes);
  const nodesOf = (kind) => gltf.nodes.filter((node) => node.extras && node.extras.kind === kind);
  const triangles = (node) => gltf.accessors[gltf.meshes[node.mesh].primitives[0].indices].count / 3;
  const overlapping = decomposition.parameters.overlapping_cover;
  let triangleCount = 0;
  for (const part of decomposition.parts) {
    const node = nodesOf('part').find((n) => n.extras.part === part.id);
    if (!node) { fail(`${prefix}.glb: no node for part ${part.id}`); continue; }
    if (node.name !== `part ${part.id}`) fail(`${prefix}.glb: node "${node.name}" for part ${part.id}`);
    triangleCount += triangles(node);
    // in an overlapping cover a face goes to the cheapest part that covers it
    if (!overlapping && triangles(node) !== part.faces)
      fail(`${prefix}.glb: part ${part.id} has ${triangles(node)} triangles, the JSON ${part.faces} faces`);
    const axis = nodesOf('axis').find((n) => n.extras.part === part.id);
    if (part.axis.length >= 2 && (!axis || gltf.meshes[axis.mesh].primitives[0].mode !== 3))
      fail(`${prefix}.glb: part ${part.id} has no line strip for its axis`);
    const profiles = nodesOf('profiles').find((n) => n.extras.part === part.id);
    if (part.control_profiles.length > 0 && (!profiles || gltf.meshes[profiles.mesh].primitives[0].mode !== 1))
      fail(`${prefix}.glb: part ${part.id} has no lines for its control profiles`);
  }
  if (triangleCount !== decomposition.faces)
    fail(`${prefix}.glb: ${triangleCount} triangles for ${decomposition.faces} faces`);
  console.log(`${prefix}: JSON valid against the schema; glTF validator: ${numErrors} errors, ` +
    `${numWarnings} warnings; ${decomposition.parts.length} parts, ${triangleCount} triangles read back`);
}
process.exit(failed ? 1 : 0);
