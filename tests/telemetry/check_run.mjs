// Reads a run's telemetry.mcap with the official TypeScript reader (@mcap/core, indexed and
// streaming), decodes every message with protobufjs from the FileDescriptorSet embedded in the
// file, and checks the values against the run's timeseries.csv, exactly (the CSV holds
// shortest round-trip decimals). Usage: node check_run.mjs TELEMETRY.mcap TIMESERIES.csv
// Prints one JSON line with counts; exits 1 on the first mismatch.
import { open, readFile } from "node:fs/promises";
import { createRequire } from "node:module";

import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { FileHandleReadable } from "@mcap/nodejs";

const require = createRequire(import.meta.url);
const protobuf = require("protobufjs");
const descriptor = require("protobufjs/ext/descriptor");

const [mcapPath, csvPath] = process.argv.slice(2);
if (!mcapPath || !csvPath) {
  console.error("usage: node check_run.mjs TELEMETRY.mcap TIMESERIES.csv");
  process.exit(2);
}
function fail(msg) {
  console.error("check_run: " + msg);
  process.exit(1);
}

const TOPICS = {
  "rovercosim/run_header": "rovercosim.telemetry.RunHeader",
  "rovercosim/wheel_kinematics": "rovercosim.telemetry.WheelKinematics",
  "rovercosim/wheel_contacts": "rovercosim.telemetry.WheelContacts",
  "rovercosim/sensor_readings": "rovercosim.telemetry.SensorReadings",
  "rovercosim/actuator_commands": "rovercosim.telemetry.ActuatorCommands",
  // The 3D scene in Foxglove's schemas (tests/foxglove checks them against @foxglove/schemas).
  "rovercosim/scene": "foxglove.SceneUpdate",
  "rovercosim/tf": "foxglove.FrameTransforms",
};
const SCENE_TOPICS = new Set(["rovercosim/scene", "rovercosim/tf"]);

const handle = await open(mcapPath, "r");
const reader = await McapIndexedReader.Initialize({ readable: new FileHandleReadable(handle) });
const decoders = new Map();
for (const [id, schema] of reader.schemasById) {
  if (schema.encoding !== "protobuf") fail(`schema ${id} encoding ${schema.encoding}`);
  const root = protobuf.Root.fromDescriptor(descriptor.FileDescriptorSet.decode(schema.data));
  const type = root.lookupType(schema.name);
  decoders.set(id, (bytes) => type.toObject(type.decode(bytes), { longs: String, defaults: true, arrays: true }));
}
const topicOf = new Map();
for (const [id, ch] of reader.channelsById) {
  const want = TOPICS[ch.topic];
  if (!want) fail(`unexpected channel ${ch.topic}`);
  if (ch.messageEncoding !== "protobuf") fail(`${ch.topic}: message encoding ${ch.messageEncoding}`);
  const schema = reader.schemasById.get(ch.schemaId);
  if (!schema || schema.name !== want) fail(`${ch.topic}: schema ${schema?.name}, expected ${want}`);
  topicOf.set(id, ch.topic);
}
if (topicOf.size !== 7) fail(`found ${topicOf.size} channels, expected 7`);

// Field access that works whether protobufjs kept snake_case names or camelCased them.
const camel = (s) => s.replace(/_([a-zA-Z0-9])/g, (_, c) => c.toUpperCase());
function field(obj, name) {
  if (name in obj) return obj[name];
  if (camel(name) in obj) return obj[camel(name)];
  fail(`decoded message has no field ${name}: ${Object.keys(obj).join(",")}`);
}

const byStep = new Map();
let messages = 0;
let header;
let sceneMessages = 0;
for await (const m of reader.readMessages({ validateCrcs: true })) {
  ++messages;
  const topic = topicOf.get(m.channelId);
  const value = decoders.get(reader.channelsById.get(m.channelId).schemaId)(m.data);
  if (topic === "rovercosim/run_header") {
    header = value;
    continue;
  }
  if (SCENE_TOPICS.has(topic)) {  // decoded above; one frame every 50 steps, sequence = step
    if (BigInt(m.sequence) % 50n !== 0n) fail(`${topic}: frame at step ${m.sequence}, expected every 50 steps`);
    ++sceneMessages;
    continue;
  }
  const step = BigInt(field(value, "step"));
  if (BigInt(m.sequence) !== step) fail(`${topic}: sequence ${m.sequence} != step ${step}`);
  if (!byStep.has(step)) byStep.set(step, {});
  byStep.get(step)[topic.split("/")[1]] = { value, logTime: m.logTime };
}
await handle.close();
if (!header) fail("no run header");
if (!field(header, "scenario_json").includes("{")) fail("run header has no scenario JSON");
if (BigInt(reader.statistics.messageCount) !== BigInt(messages)) fail("statistics message count differs");

// The streaming reader (what a crashed file is read with) sees the same number of messages.
const stream = new McapStreamReader({ validateCrcs: true });
stream.append(await readFile(mcapPath));
let streamed = 0;
for (let rec; (rec = stream.nextRecord()); ) if (rec.type === "Message") ++streamed;
if (streamed !== messages) fail(`stream reader saw ${streamed} messages, indexed ${messages}`);

const lines = (await readFile(csvPath, "utf8")).trim().split("\n");
const cols = lines[0].split(",");
const W = ["FL", "FR", "ML", "MR", "RL", "RR"];
const B = ["starboard", "port", "rear"];
// CSV column -> [topic, field, index].
const map = [["step", "wheel_kinematics", "step", -1], ["time_s", "wheel_kinematics", "time_s", -1]];
const wheelFields = [
  ["x_m", "wheel_kinematics", "position_x_m"], ["y_m", "wheel_kinematics", "position_y_m"],
  ["v_lon_m_s", "wheel_kinematics", "v_lon_m_s"], ["v_lat_m_s", "wheel_kinematics", "v_lat_m_s"],
  ["omega_rad_s", "wheel_kinematics", "omega_rad_s"], ["sinkage_m", "wheel_kinematics", "sinkage_m"],
  ["normal_N", "wheel_contacts", "force_normal_N"], ["drawbar_N", "wheel_contacts", "force_lon_N"],
  ["lateral_N", "wheel_contacts", "force_lat_N"], ["torque_Nm", "wheel_contacts", "resisting_torque_Nm"],
  ["slip", "wheel_contacts", "slip"], ["passes", "wheel_contacts", "passes"],
  ["sensed_normal_N", "sensor_readings", "leg_normal_N"], ["speed_cmd_rad_s", "actuator_commands", "wheel_speed_rad_s"],
];
for (const [suffix, topic, f] of wheelFields) W.forEach((w, i) => map.push([`${w}_${suffix}`, topic, f, i]));
B.forEach((b, i) => {
  map.push([`${b}_angle_rad`, "sensor_readings", "bogie_angle_rad", i]);
  map.push([`${b}_torque_Nm`, "sensor_readings", "bogie_torque_Nm", i]);
  map.push([`${b}_torque_cmd_Nm`, "actuator_commands", "bogie_torque_Nm", i]);
});
["x", "y", "z"].forEach((a, i) => map.push([`body_${a}_m`, "sensor_readings", "body_position_m", i]));
["qw", "qx", "qy", "qz"].forEach((a, i) => map.push([`body_${a}`, "sensor_readings", "body_orientation_wxyz", i]));
["vx", "vy", "vz"].forEach((a, i) => map.push([`body_${a}_m_s`, "sensor_readings", "body_velocity_m_s", i]));
map.push(["winch_tension_N", "sensor_readings", "winch_tension_N", -1]);
map.push(["payload_position_m", "sensor_readings", "payload_position_m", -1]);
const colIndex = new Map(cols.map((c, i) => [c, i]));
for (const [c] of map) if (!colIndex.has(c)) fail(`CSV has no column ${c}`);

if (byStep.size !== lines.length - 1) fail(`${byStep.size} steps in the MCAP, ${lines.length - 1} in the CSV`);
let values = 0;
for (let r = 1; r < lines.length; ++r) {
  const cells = lines[r].split(",");
  const step = BigInt(cells[0]);
  const rec = byStep.get(step);
  if (!rec) fail(`step ${step} missing from the MCAP`);
  for (const t of ["wheel_kinematics", "wheel_contacts", "sensor_readings", "actuator_commands"]) {
    if (!rec[t]) fail(`step ${step}: no ${t}`);
  }
  const tNs = BigInt(Math.round(Number(cells[1]) * 1e9));
  if (rec.wheel_kinematics.logTime !== tNs) fail(`step ${step}: log time ${rec.wheel_kinematics.logTime} != ${tNs}`);
  for (const [c, topic, f, i] of map) {
    let v = field(rec[topic].value, f);
    if (i >= 0) {
      if (v.length !== 6 && v.length !== 3 && v.length !== 4) fail(`step ${step}: ${f} has ${v.length} values`);
      v = v[i];
    }
    const expected = Number(cells[colIndex.get(c)]);
    if (Number(v) !== expected) fail(`step ${step} ${c}: MCAP ${v}, CSV ${expected}`);
    ++values;
  }
  if (field(rec.wheel_contacts.value, "jacobian").length !== 96) fail(`step ${step}: jacobian size`);
}
if (sceneMessages === 0) fail("no scene frames");
console.log(JSON.stringify({ channels: topicOf.size, schemas: reader.schemasById.size, messages, steps: byStep.size, scene_messages: sceneMessages, values_checked: values }));
