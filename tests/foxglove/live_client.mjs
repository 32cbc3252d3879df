// A Foxglove WebSocket viewer made of Foxglove's own client (@foxglove/ws-protocol): connects to
// a live run, subscribes to every advertised channel, decodes each message with protobufjs from
// the advertised schema, and prints one JSON line when the server closes: counts per topic and
// what the decoded messages showed. The run header (sent once, on subscribing) is unsubscribed
// from once it came; the other channels stay subscribed to the end. Usage: node live_client.mjs ws://HOST:PORT [--stall]
// --stall: print "subscribed" once subscribed and keep the socket open (the test then SIGSTOPs us).
import { createRequire } from "node:module";

import WebSocket from "ws";

const require = createRequire(import.meta.url);
const { FoxgloveClient } = require("@foxglove/ws-protocol");  // a CommonJS package
const protobuf = require("protobufjs");
const descriptor = require("protobufjs/ext/descriptor");

const [url, mode] = process.argv.slice(2);
const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
const decoders = new Map();  // subscription id -> { topic, decode }
const counts = {};
const problems = [];
const unsubscribed = new Set();
const seen = { serverInfo: null, lastStep: -1, stepsIncreasing: true, entities: new Set(), transforms: new Set() };
const timeout = setTimeout(() => finish("timeout: the server did not close within 120 s"), 120000);

client.on("serverInfo", (info) => (seen.serverInfo = info));
client.on("advertise", (channels) => {
  for (const ch of channels) {
    if (ch.encoding !== "protobuf") problems.push(`${ch.topic}: encoding ${ch.encoding}`);
    const set = descriptor.FileDescriptorSet.decode(Buffer.from(ch.schema, "base64"));
    const type = protobuf.Root.fromDescriptor(set).lookupType(ch.schemaName);
    const id = client.subscribe(ch.id);
    decoders.set(id, { topic: ch.topic, schema: ch.schemaName, decode: (b) => type.toObject(type.decode(b), { longs: Number, defaults: true }) });
    counts[ch.topic] = 0;
  }
  if (mode === "--stall") console.log("subscribed");
});
client.on("message", ({ subscriptionId, data }) => {
  const d = decoders.get(subscriptionId);
  if (!d) return problems.push(`message for unknown subscription ${subscriptionId}`);
  let m;
  try {
    m = d.decode(new Uint8Array(data.buffer, data.byteOffset, data.byteLength));
  } catch (e) {
    return problems.push(`${d.topic}: undecodable: ${e.message}`);
  }
  ++counts[d.topic];
  // The run header comes once, on subscribing: take it and unsubscribe, so that every channel
  // still subscribed is a streamed one.
  if (d.topic === "rovercosim/run_header") {
    client.unsubscribe(subscriptionId);
    unsubscribed.add(d.topic);
  }
  if (d.topic === "rovercosim/wheel_kinematics") {
    if (m.step <= seen.lastStep) seen.stepsIncreasing = false;
    seen.lastStep = m.step;
  }
  if (d.schema === "foxglove.SceneUpdate") for (const e of m.entities) seen.entities.add(`${e.id}@${e.frameId ?? e.frame_id}`);
  if (d.schema === "foxglove.FrameTransforms") {
    for (const t of m.transforms) seen.transforms.add(`${t.parentFrameId ?? t.parent_frame_id}->${t.childFrameId ?? t.child_frame_id}`);
  }
});
client.on("error", (e) => problems.push(`client error: ${e?.message ?? e}`));
client.on("close", () => finish());

function finish(problem) {
  if (problem) problems.push(problem);
  clearTimeout(timeout);
  console.log(JSON.stringify({
    server: seen.serverInfo?.name ?? null, counts, unsubscribed: [...unsubscribed], problems, last_step: seen.lastStep,
    steps_increasing: seen.stepsIncreasing, entities: [...seen.entities].sort(), transforms: [...seen.transforms].sort(),
  }));
  process.exit(0);
}
