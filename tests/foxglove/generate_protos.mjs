// Writes the .proto files of the Foxglove schemas rovercosim uses (foxglove.SceneUpdate,
// foxglove.FrameTransforms and what they import) as @foxglove/schemas generates them: the
// source of the project's copy in idl/foxglove/, and what the test compares that copy with.
// Usage: node generate_protos.mjs OUT_DIR   (writes OUT_DIR/foxglove/NAME.proto)
import fs from "node:fs";
import path from "node:path";
import { createRequire } from "node:module";

const require = createRequire(import.meta.url);
const { generateProto, foxgloveMessageSchemas, foxgloveEnumSchemas } = require("@foxglove/schemas/internal");

export const ROOTS = ["SceneUpdate", "FrameTransforms"];

// Every message schema reachable from the roots through nested fields.
function closure(roots) {
  const seen = new Set();
  const visit = (name) => {
    if (seen.has(name)) return;
    const schema = foxgloveMessageSchemas[name];
    if (!schema || schema.protoEquivalent) return;  // google.protobuf.Timestamp, Duration: protobuf's own
    seen.add(name);
    for (const f of schema.fields) if (f.type.type === "nested") visit(f.type.schema.name);
  };
  roots.forEach(visit);
  return [...seen].sort();
}

const out = process.argv[2];
if (!out) {
  console.error("usage: node generate_protos.mjs OUT_DIR");
  process.exit(2);
}
fs.mkdirSync(path.join(out, "foxglove"), { recursive: true });
for (const name of closure(ROOTS)) {
  const schema = foxgloveMessageSchemas[name];
  const enums = Object.values(foxgloveEnumSchemas).filter((e) => e.parentSchemaName === name);
  fs.writeFileSync(path.join(out, "foxglove", `${name}.proto`), generateProto(schema, enums));
}
console.log(closure(ROOTS).join(" "));
