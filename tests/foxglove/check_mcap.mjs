// Reads a run's telemetry.mcap with @mcap/core and checks its 3D scene against Foxglove's own
// schemas: the .proto files @foxglove/schemas generates (in GEN_DIR/foxglove/) are loaded with
// protobufjs, every foxglove.* type of the recording's embedded schema must have the same fields
// (names, numbers, types, labels), and every foxglove.* message must decode with the generated
// types. Prints one JSON line; exits 1 on the first problem.
// Usage: node check_mcap.mjs TELEMETRY.mcap GEN_DIR
import { open } from "node:fs/promises";
import path from "node:path";
import { createRequire } from "node:module";

import { McapIndexedReader } from "@mcap/core";
import { FileHandleReadable } from "@mcap/nodejs";

const require = createRequire(import.meta.url);
const protobuf = require("protobufjs");
const descriptor = require("protobufjs/ext/descriptor");

const [mcapPath, genDir] = process.argv.slice(2);
function fail(msg) {
  console.error("check_mcap: " + msg);
  process.exit(1);
}

// The generated schemas: each file imports "foxglove/X.proto" relative to genDir.
const published = new protobuf.Root();
published.resolvePath = (origin, target) =>
  target.startsWith("google/protobuf/") ? target : path.join(genDir, target);
published.loadSync(["foxglove/SceneUpdate.proto", "foxglove/FrameTransforms.proto"], { keepCase: true });
published.resolveAll();

function fieldsOf(type) {
  return Object.values(type.fields)
    .map((f) => `${f.id} ${f.name} ${f.repeated ? "repeated " : ""}${f.resolvedType ? f.resolvedType.fullName.replace(/^\./, "") : f.type}`)
    .sort();
}
// Every message type reachable from `type`, by full name.
function closure(type, out = new Map()) {
  const name = type.fullName.replace(/^\./, "");
  if (out.has(name)) return out;
  out.set(name, type);
  for (const f of Object.values(type.fields)) if (f.resolvedType instanceof protobuf.Type) closure(f.resolvedType, out);
  for (const nested of type.nestedArray) if (nested instanceof protobuf.Type) closure(nested, out);
  return out;
}

const handle = await open(mcapPath, "r");
const reader = await McapIndexedReader.Initialize({ readable: new FileHandleReadable(handle) });
const decoders = new Map();
let compared = 0;
for (const [id, ch] of reader.channelsById) {
  const schema = reader.schemasById.get(ch.schemaId);
  if (!schema.name.startsWith("foxglove.")) continue;
  const embedded = protobuf.Root.fromDescriptor(descriptor.FileDescriptorSet.decode(schema.data));
  embedded.resolveAll();
  for (const [name, type] of closure(embedded.lookupType(schema.name))) {
    if (!name.startsWith("foxglove.")) continue;
    const theirs = published.lookupType(name);
    const a = fieldsOf(type).join("\n"), b = fieldsOf(theirs).join("\n");
    if (a !== b) fail(`${name}: the recording's fields differ from @foxglove/schemas'\nours:\n${a}\ntheirs:\n${b}`);
    ++compared;
  }
  const type = published.lookupType(schema.name);
  decoders.set(id, { name: schema.name, decode: (bytes) => type.toObject(type.decode(bytes), { defaults: true }) });
}
if (decoders.size !== 2) fail(`expected 2 foxglove.* channels (scene, transforms), found ${decoders.size}`);
const counts = {};
const entities = new Set();
for await (const m of reader.readMessages({ validateCrcs: true })) {
  const d = decoders.get(m.channelId);
  if (!d) continue;
  let v;
  try {
    v = d.decode(m.data);
  } catch (e) {
    fail(`${d.name} at log time ${m.logTime}: does not decode with @foxglove/schemas' type: ${e.message}`);
  }
  counts[d.name] = (counts[d.name] ?? 0) + 1;
  if (d.name === "foxglove.SceneUpdate") {
    for (const e of v.entities) entities.add(e.id);
    const wheels = v.entities.find((e) => e.id === "wheels");
    if (!wheels || wheels.cylinders.length !== 6) fail("a scene frame without its six wheels");
  } else if (v.transforms.length !== 2) {
    fail(`FrameTransforms with ${v.transforms.length} transforms, expected world->ground and ground->body`);
  }
}
await handle.close();
for (const name of decoders.values()) if (!counts[name.name]) fail(`no ${name.name} message`);
console.log(JSON.stringify({ types_compared: compared, counts, entities: [...entities].sort() }));
