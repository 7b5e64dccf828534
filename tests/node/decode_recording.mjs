// Independent check of a recording: reads FILE.mcap with the ecosystem's own libraries
// (@mcap/core's stream reader with CRC validation AND its indexed reader, which follows the
// footer, summary, chunk indexes and message indexes), decodes every message with
// @foxglove/rosmsg2-serialization from the schema text in the file (@foxglove/rosmsg), and prints
// a JSON report on stdout. Exit status 1 on any inconsistency or decoding failure.
//   node decode_recording.mjs FILE.mcap
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { decompress as zstdDecompress } from "fzstd";
import lz4 from "lz4js";
import { open, readFile } from "node:fs/promises";

const decompressHandlers = {
  zstd: (buffer) => zstdDecompress(buffer),
  lz4: (buffer) => Uint8Array.from(lz4.decompress(buffer)),
};

const problems = [];
const file = process.argv[2];
const bytes = new Uint8Array(await readFile(file));

// 1. Stream reader: every record in file order, CRCs checked.
const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
stream.append(bytes);
const schemas = new Map();
const channels = new Map();
const readers = new Map();
const topics = {};
let header;
let streamMessages = 0;
let statistics;
for (let record; (record = stream.nextRecord()); ) {
  if (record.type === "Header") header = record;
  else if (record.type === "Schema") schemas.set(record.id, record);
  else if (record.type === "Channel") channels.set(record.id, record);
  else if (record.type === "Statistics") statistics = record;
  else if (record.type === "Message") {
    ++streamMessages;
    const channel = channels.get(record.channelId);
    const schema = schemas.get(channel.schemaId);
    if (!readers.has(channel.id)) {
      if (schema.encoding !== "ros2msg" || channel.messageEncoding !== "cdr")
        problems.push(`${channel.topic}: encoding ${schema.encoding}/${channel.messageEncoding}`);
      readers.set(channel.id, new MessageReader(parse(new TextDecoder().decode(schema.data), { ros2: true })));
    }
    const t = (topics[channel.topic] ??= { schema: schema.name, count: 0, first: undefined, checks: [] });
    ++t.count;
    let message;
    try {
      message = readers.get(channel.id).readMessage(record.data);
    } catch (e) {
      problems.push(`${channel.topic} message ${t.count}: ${e.message}`);
      continue;
    }
    if (record.publishTime > record.logTime + 1_000_000_000n)
      problems.push(`${channel.topic}: publish_time after log_time`);
    if (schema.name === "sensor_msgs/msg/Image") {
      if (message.data.length !== message.height * message.step)
        problems.push(`${channel.topic}: image data ${message.data.length} B for ${message.height} x ${message.step}`);
      message = { ...message, data: `<${message.data.length} bytes>` };
    }
    if (t.first === undefined) t.first = message;
  }
}
if (!stream.done()) problems.push("stream reader: file did not end cleanly");

// 2. Indexed reader: the summary and the indexes must lead to the same messages.
const handle = await open(file, "r");
const size = (await handle.stat()).size;
const readable = {
  size: async () => BigInt(size),
  read: async (offset, length) => {
    const out = new Uint8Array(Number(length));
    await handle.read(out, 0, Number(length), Number(offset));
    return out;
  },
};
const indexed = await McapIndexedReader.Initialize({ readable, decompressHandlers });
let indexedMessages = 0;
let lastLogTime = -1n;
for await (const message of indexed.readMessages()) {
  ++indexedMessages;
  if (message.logTime < lastLogTime) problems.push("indexed reader: messages out of log_time order");
  lastLogTime = message.logTime;
}
await handle.close();
if (indexedMessages !== streamMessages) problems.push(`indexed ${indexedMessages} != streamed ${streamMessages} messages`);
const stats = indexed.statistics ?? statistics;
if (!stats) problems.push("no Statistics record");
else if (Number(stats.messageCount) !== streamMessages)
  problems.push(`statistics say ${stats.messageCount} messages, ${streamMessages} found`);
if (header?.profile !== "ros2") problems.push(`profile '${header?.profile}', not ros2`);

const replacer = (_k, v) => (typeof v === "bigint" ? Number(v) : v);
console.log(
  JSON.stringify(
    {
      profile: header?.profile,
      library: header?.library,
      messages: streamMessages,
      indexed_messages: indexedMessages,
      chunks: indexed.chunkIndexes.length,
      channels: [...channels.values()].map((c) => ({ topic: c.topic, qos: c.metadata.get("offered_qos_profiles") })),
      topics,
      problems,
    },
    replacer,
    1,
  ),
);
process.exit(problems.length === 0 ? 0 : 1);
