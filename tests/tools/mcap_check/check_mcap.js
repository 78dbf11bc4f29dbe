// Reads an MCAP file written by dsloc with the official @mcap/core package (an independent
// reader): every record through McapStreamReader (chunk CRCs validated), the summary through
// McapIndexedReader (messages in log-time order through the chunk and message indexes), the data
// and summary CRCs recomputed with node's zlib, each message validated against its channel's
// schema and, for foxglove.* schemas, against the schema Foxglove publishes (@foxglove/schemas).
// Prints the message count per channel. Usage: node check_mcap.js FILE [--json]
// Exit 0: valid; 1: invalid (the reason on stderr); 77: the node packages are not installed.
"use strict";

const fs = require("fs");
const zlib = require("zlib");

let core, zstd, published;
try {
  core = require("@mcap/core");
  zstd = require("@foxglove/wasm-zstd");
  published = require("@foxglove/schemas/jsonschema");
} catch (e) {
  console.error("check_mcap: SKIP: node packages missing (run tools/install_deps.sh): " + e.message);
  process.exit(77);
}

function fail(msg) {
  console.error("check_mcap: FAIL: " + msg);
  process.exit(1);
}

// A small JSON Schema check: type, properties, required, items, oneOf of consts, base64 strings.
// `strict`: no properties beyond the schema's (catches misspelled Foxglove fields).
function validate(schema, value, path, strict) {
  if (schema.oneOf) {
    if (!schema.oneOf.some((o) => o.const === value)) fail(`${path}: ${value} is none of the enum values`);
    return;
  }
  const types = schema.type === undefined ? [] : [].concat(schema.type);
  const typeOf = (v) =>
    v === null ? "null" : Array.isArray(v) ? "array" : Number.isInteger(v) && typeof v === "number" ? "integer" : typeof v;
  if (types.length > 0) {
    const t = typeOf(value);
    const ok = types.some((want) => want === t || (want === "number" && t === "integer"));
    if (!ok) fail(`${path}: expected ${types.join("|")}, got ${t}`);
  }
  if (typeof value === "number" && !Number.isFinite(value)) fail(`${path}: not finite`);
  if (schema.minimum !== undefined && value < schema.minimum) fail(`${path}: below ${schema.minimum}`);
  if (schema.maximum !== undefined && value > schema.maximum) fail(`${path}: above ${schema.maximum}`);
  if (schema.contentEncoding === "base64" && !/^[A-Za-z0-9+/]*={0,2}$/.test(value)) fail(`${path}: not base64`);
  if (value && typeof value === "object" && !Array.isArray(value)) {
    for (const r of schema.required || []) if (!(r in value)) fail(`${path}: missing '${r}'`);
    for (const [k, v] of Object.entries(value)) {
      const sub = schema.properties && schema.properties[k];
      if (sub) validate(sub, v, `${path}.${k}`, strict);
      else if (strict && schema.properties) fail(`${path}: '${k}' is not a field of the schema`);
    }
  }
  if (Array.isArray(value) && schema.items) value.forEach((v, i) => validate(schema.items, v, `${path}[${i}]`, strict));
}

// Every property of `ours` exists in `theirs` with a compatible type (our schema is a subset).
function compareSchemas(ours, theirs, path) {
  if (theirs.oneOf) {
    if (!(ours.type === "integer")) fail(`${path}: the published enum is an integer, ours is ${ours.type}`);
    return;
  }
  if (ours.type !== undefined && theirs.type !== undefined && ours.type !== theirs.type) {
    fail(`${path}: type ${ours.type}, published ${theirs.type}`);
  }
  for (const [k, v] of Object.entries(ours.properties || {})) {
    if (!theirs.properties || !theirs.properties[k]) fail(`${path}.${k}: not in the published schema`);
    compareSchemas(v, theirs.properties[k], `${path}.${k}`);
  }
  for (const r of theirs.required || []) {
    if (ours.properties && !(r in ours.properties)) fail(`${path}: published required field '${r}' missing`);
  }
  if (ours.items && theirs.items) compareSchemas(ours.items, theirs.items, `${path}[]`);
}

function publishedSchema(name) {
  if (!name.startsWith("foxglove.")) return undefined;
  const s = published[name.slice("foxglove.".length)];
  if (!s) fail(`schema ${name}: Foxglove publishes no such schema`);
  return s;
}

async function main() {
  const file = process.argv[2];
  const asJson = process.argv.includes("--json");
  if (!file) fail("usage: node check_mcap.js FILE [--json]");
  await zstd.isLoaded;
  const decompressHandlers = {
    zstd: (buffer, size) => zstd.decompress(buffer, Number(size)),
  };
  const bytes = new Uint8Array(fs.readFileSync(file));

  // 1. Every record in file order (chunks included and opened, chunk CRCs validated).
  const stream = new core.McapStreamReader({ includeChunks: true, decompressHandlers, validateCrcs: true });
  stream.append(bytes);
  const recordCounts = {};
  const streamMessages = {};
  let compressions = new Set();
  for (let r; (r = stream.nextRecord()); ) {
    recordCounts[r.type] = (recordCounts[r.type] || 0) + 1;
    if (r.type === "Chunk") compressions.add(r.compression || "none");
    if (r.type === "Message") streamMessages[r.channelId] = (streamMessages[r.channelId] || 0) + 1;
  }
  if (!stream.done()) fail("the stream reader did not reach a valid footer");
  for (const t of ["Header", "Schema", "Channel", "Message", "Chunk", "MessageIndex", "DataEnd",
                   "Statistics", "ChunkIndex", "SummaryOffset", "Footer"]) {
    if (!recordCounts[t]) fail(`no ${t} record`);
  }

  // 2. The summary and the indexes.
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  };
  const reader = await core.McapIndexedReader.Initialize({ readable, decompressHandlers });
  // reader.dataEndOffset: where the DataEnd record starts; its CRC covers everything before it.
  const dataEndAt = Number(reader.dataEndOffset);
  if (reader.dataSectionCrc === undefined || reader.dataSectionCrc === 0) fail("no data section CRC");
  if (zlib.crc32(bytes.subarray(0, dataEndAt)) !== reader.dataSectionCrc) fail("data section CRC mismatch");
  const footerAt = bytes.length - 8 - 29;
  if (reader.footer.summaryCrc === 0) fail("no summary CRC");
  if (zlib.crc32(bytes.subarray(Number(reader.footer.summaryStart), footerAt + 25)) !== reader.footer.summaryCrc) {
    fail("summary CRC mismatch");
  }
  for (const op of [3, 4, 11, 8]) {
    if (!reader.summaryOffsetsByOpcode.has(op)) fail(`no Summary Offset for opcode ${op}`);
  }
  if (!reader.statistics) fail("no Statistics");
  if (reader.chunkIndexes.length !== recordCounts.Chunk) fail("Chunk Index count != chunk count");

  // 3. Schemas: our own against the published Foxglove ones.
  const schemas = new Map();
  for (const [id, s] of reader.schemasById) {
    if (s.encoding !== "jsonschema") fail(`schema ${s.name}: encoding ${s.encoding}`);
    const ours = JSON.parse(new TextDecoder().decode(s.data));
    if (ours.title !== s.name) fail(`schema ${s.name}: title ${ours.title}`);
    const theirs = publishedSchema(s.name);
    if (theirs) compareSchemas(ours, theirs, s.name);
    schemas.set(id, { name: s.name, ours, theirs });
  }

  // 4. Every message in log-time order, parsed and validated.
  const counts = new Map();
  let last = -1n;
  let total = 0;
  for await (const m of reader.readMessages({ validateCrcs: true })) {
    if (m.logTime < last) fail("messages not in log-time order");
    last = m.logTime;
    const ch = reader.channelsById.get(m.channelId);
    if (ch.messageEncoding !== "json") fail(`${ch.topic}: message encoding ${ch.messageEncoding}`);
    const s = schemas.get(ch.schemaId);
    if (!s) fail(`${ch.topic}: no schema`);
    let value;
    try {
      value = JSON.parse(new TextDecoder().decode(m.data));
    } catch (e) {
      fail(`${ch.topic} message ${m.sequence}: not JSON: ${e.message}`);
    }
    const where = `${ch.topic}#${m.sequence}`;
    validate(s.ours, value, where, true);
    if (s.theirs) validate(s.theirs, value, where + " (published " + s.name + ")", true);
    const c = counts.get(ch.id) || { topic: ch.topic, schema: s.name, count: 0 };
    c.count++;
    counts.set(ch.id, c);
    total++;
  }
  const stats = reader.statistics;
  if (BigInt(total) !== stats.messageCount) fail(`read ${total} messages, Statistics say ${stats.messageCount}`);
  for (const [id, c] of counts) {
    if (BigInt(c.count) !== stats.channelMessageCounts.get(id)) fail(`${c.topic}: count differs from Statistics`);
    if (c.count !== streamMessages[id]) fail(`${c.topic}: indexed and stream readers disagree`);
  }
  const rows = [...counts.values()].sort((a, b) => (a.topic < b.topic ? -1 : 1));
  if (asJson) {
    console.log(JSON.stringify({ file, bytes: bytes.length, messages: total, chunks: recordCounts.Chunk,
      compression: [...compressions], channels: rows, records: recordCounts }));
  } else {
    console.log(`${file}: valid MCAP, ${bytes.length} bytes, ${total} messages in ${recordCounts.Chunk} chunks (${[...compressions].join(",")})`);
    for (const r of rows) console.log(`  ${r.topic.padEnd(20)} ${r.schema.padEnd(24)} ${r.count}`);
  }
}

main().catch((e) => fail(e.stack || String(e)));
