// Writes MCAP files with the official TypeScript writer (@mcap/core McapWriter) so our reader
// can be checked against files it did not write: PREFIX_chunked.mcap (small chunks, indexes,
// statistics) and PREFIX_unchunked.mcap (messages directly in the data section). Both carry an
// attachment and a metadata record, which our reader must step over.
// Usage: node write_ts.mjs PREFIX. Content is a pure function of the index i (see
// conformance_writer.cpp, mode "readts", which regenerates it).
import { open } from "node:fs/promises";

import { McapWriter } from "@mcap/core";
import { FileHandleWritable } from "@mcap/nodejs";

const kMessages = 700;
const enc = new TextEncoder();

async function writeFile(path, useChunks) {
  const handle = await open(path, "w");
  const writer = new McapWriter({ writable: new FileHandleWritable(handle), useChunks, chunkSize: 4096 });
  await writer.start({ profile: "", library: "mcap-ts-conformance" });
  const schemaId = await writer.registerSchema({
    name: "ts.Sample",
    encoding: "jsonschema",
    data: enc.encode('{"type":"object"}'),
  });
  const a = await writer.registerChannel({
    topic: "/ts/a", schemaId, messageEncoding: "json", metadata: new Map([["k", "v"]]),
  });
  const b = await writer.registerChannel({ topic: "/ts/b", schemaId, messageEncoding: "json", metadata: new Map() });
  for (let i = 0; i < kMessages; ++i) {
    const logTime = BigInt(1_000_000 * i + 5);
    await writer.addMessage({
      channelId: i % 3 === 0 ? b : a,
      sequence: i,
      logTime,
      publishTime: logTime + 1n,
      data: enc.encode(JSON.stringify({ i, s: "x".repeat(i % 50) })),
    });
    if (i === 100) {
      await writer.addAttachment({
        name: "calib.txt", logTime: 1n, createTime: 2n, mediaType: "text/plain", data: enc.encode("wheel radius 0.25"),
      });
    }
    if (i === 200) await writer.addMetadata({ name: "run", metadata: new Map([["run_id", "ts-run"]]) });
  }
  await writer.end();
  await handle.close();
}

const prefix = process.argv[2];
if (!prefix) {
  console.error("usage: node write_ts.mjs PREFIX");
  process.exit(2);
}
await writeFile(`${prefix}_chunked.mcap`, true);
await writeFile(`${prefix}_unchunked.mcap`, false);
