// Reads an MCAP file with the official TypeScript reader (@mcap/core) and prints, as JSON on
// stdout, what it saw: schemas, channels, statistics and every message decoded with protobufjs
// from the FileDescriptorSet embedded in the file. Usage: node check.mjs FILE.mcap [--stream-only]
// --stream-only skips McapIndexedReader (which needs the summary) for files cut by a crash.
import { open, readFile } from "node:fs/promises";
import { createRequire } from "node:module";

import { crc32 } from "@foxglove/crc";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { FileHandleReadable } from "@mcap/nodejs";

const require = createRequire(import.meta.url);
const protobuf = require("protobufjs");
const descriptor = require("protobufjs/ext/descriptor");

const toObjectOptions = { longs: String, enums: String, defaults: true, arrays: true };

// One protobufjs Type per schema, built only from the bytes stored in the file.
function makeDecoders(schemasById) {
  const decoders = new Map();
  for (const [id, schema] of schemasById) {
    if (schema.encoding !== "protobuf") throw new Error(`schema ${id}: encoding ${schema.encoding}`);
    const set = descriptor.FileDescriptorSet.decode(schema.data);
    const root = protobuf.Root.fromDescriptor(set);
    const type = root.lookupType(schema.name);
    decoders.set(id, (bytes) => type.toObject(type.decode(bytes), toObjectOptions));
  }
  return decoders;
}

function describe(schemasById, channelsById, messages, statistics) {
  const decoders = makeDecoders(schemasById);
  const out = {
    schemas: [...schemasById.values()].map((s) => ({ id: s.id, name: s.name, encoding: s.encoding })),
    channels: [...channelsById.values()].map((c) => ({
      id: c.id,
      topic: c.topic,
      messageEncoding: c.messageEncoding,
      schemaName: schemasById.get(c.schemaId)?.name ?? "",
      schemaEncoding: schemasById.get(c.schemaId)?.encoding ?? "",
      metadata: Object.fromEntries(c.metadata),
    })),
    messages: messages.map((m) => ({
      channelId: m.channelId,
      sequence: m.sequence,
      logTime: m.logTime.toString(),
      publishTime: m.publishTime.toString(),
      value: decoders.get(channelsById.get(m.channelId).schemaId)(m.data),
    })),
  };
  if (statistics) {
    out.statistics = {
      messageCount: statistics.messageCount.toString(),
      schemaCount: statistics.schemaCount,
      channelCount: statistics.channelCount,
      chunkCount: statistics.chunkCount,
      channelMessageCounts: Object.fromEntries(
        [...statistics.channelMessageCounts].map(([k, v]) => [k, v.toString()]),
      ),
    };
  }
  return out;
}

async function readIndexed(path) {
  const handle = await open(path, "r");
  try {
    const reader = await McapIndexedReader.Initialize({ readable: new FileHandleReadable(handle) });
    const messages = [];
    for await (const m of reader.readMessages({ validateCrcs: true })) messages.push(m);
    const view = describe(reader.schemasById, reader.channelsById, messages, reader.statistics);
    view.chunkIndexes = reader.chunkIndexes.length;
    // The reader keeps the Data End CRC but does not check it; check it with the same CRC
    // package @mcap/core uses: it covers every byte before the Data End record.
    const dataEnd = Number(reader.dataEndOffset);
    const head = Buffer.alloc(dataEnd);
    await handle.read(head, 0, dataEnd, 0);
    view.dataSectionCrc = reader.dataSectionCrc ?? 0;
    view.dataSectionCrcOk = reader.dataSectionCrc !== undefined && crc32(head) === reader.dataSectionCrc;
    return view;
  } finally {
    await handle.close();
  }
}

async function readStream(path) {
  const bytes = await readFile(path);
  const reader = new McapStreamReader({ validateCrcs: true });
  // Feed in odd-sized pieces, as a live stream would arrive.
  for (let off = 0; off < bytes.length; off += 4093) reader.append(bytes.subarray(off, off + 4093));
  const schemas = new Map();
  const channels = new Map();
  const messages = [];
  let statistics;
  let dataEnd = false;
  for (let rec; (rec = reader.nextRecord()); ) {
    if (rec.type === "Schema") schemas.set(rec.id, rec);
    else if (rec.type === "Channel") channels.set(rec.id, rec);
    else if (rec.type === "Message") messages.push(rec);
    else if (rec.type === "Statistics") statistics = rec;
    else if (rec.type === "DataEnd") dataEnd = true;
  }
  const view = describe(schemas, channels, messages, statistics);
  view.done = reader.done();
  view.dataEnd = dataEnd;
  return view;
}

const [path, flag] = process.argv.slice(2);
if (!path) {
  console.error("usage: node check.mjs FILE.mcap [--stream-only]");
  process.exit(2);
}
const result = {};
if (flag !== "--stream-only") result.indexed = await readIndexed(path);
result.stream = await readStream(path);
process.stdout.write(JSON.stringify(result, null, 1) + "\n");
