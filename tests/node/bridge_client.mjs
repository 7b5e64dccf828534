// A Foxglove WebSocket client built from the ecosystem's own library (@foxglove/ws-protocol over
// `ws`), not the project's: connects to `sonoservo bridge`, waits for the wanted topics to be
// advertised, subscribes, decodes every message with @foxglove/rosmsg2-serialization from the
// advertised ros2msg schema, and prints a JSON report. It also sends one malformed request and
// records the server's status answer.
//   node bridge_client.mjs ws://127.0.0.1:PORT SECONDS TOPIC...
import wsProtocol from "@foxglove/ws-protocol";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import WebSocket from "ws";

const { FoxgloveClient } = wsProtocol;

const [url, secondsText, ...topics] = process.argv.slice(2);
const seconds = Number(secondsText);
const report = { serverInfo: null, advertised: [], topics: {}, statuses: [], problems: [] };
const byChannel = new Map();
const bySubscription = new Map();

const socket = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
const client = new FoxgloveClient({ ws: socket });
let started;
client.on("serverInfo", (info) => (report.serverInfo = { name: info.name, capabilities: info.capabilities }));
client.on("status", (s) => report.statuses.push(s));
client.on("error", (e) => report.problems.push(`client error: ${e.message ?? e}`));
client.on("advertise", (channels) => {
  for (const c of channels) {
    report.advertised.push(c.topic);
    byChannel.set(c.id, c);
    if (!topics.includes(c.topic)) continue;
    if (c.encoding !== "cdr" || c.schemaEncoding !== "ros2msg") report.problems.push(`${c.topic}: ${c.encoding}/${c.schemaEncoding}`);
    const reader = new MessageReader(parse(c.schema, { ros2: true }));
    const id = client.subscribe(c.id);
    bySubscription.set(id, { channel: c, reader });
    report.topics[c.topic] = { schema: c.schemaName, count: 0, first: null, firstAt: null, lastAt: null };
    started ??= Date.now();
  }
});
client.on("message", ({ subscriptionId, timestamp, data }) => {
  const s = bySubscription.get(subscriptionId);
  if (!s) return report.problems.push(`message for unknown subscription ${subscriptionId}`);
  const t = report.topics[s.channel.topic];
  try {
    const m = s.reader.readMessage(new Uint8Array(data.buffer, data.byteOffset, data.byteLength));
    ++t.count;
    t.lastAt = Date.now();
    t.firstAt ??= t.lastAt;
    if (t.first === null) t.first = m.data instanceof Uint8Array ? { ...m, data: `<${m.data.length} bytes>` } : m;
    if (typeof timestamp !== "bigint" || timestamp <= 0n) report.problems.push("bad receive timestamp");
  } catch (e) {
    report.problems.push(`${s.channel.topic}: ${e.message}`);
  }
});
client.on("open", () => {
  // A malformed request: the server must answer with an error status and keep the connection.
  setTimeout(() => socket.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: "x", channelId: 1 }] })), 500);
});

const deadline = Date.now() + (seconds + 10) * 1000;
while (Date.now() < deadline && (started === undefined || Date.now() - started < seconds * 1000))
  await new Promise((r) => setTimeout(r, 100));
client.close();
for (const topic of topics) if (!report.topics[topic]?.count) report.problems.push(`no message on ${topic}`);
const replacer = (_k, v) => (typeof v === "bigint" ? Number(v) : v);
console.log(JSON.stringify(report, replacer, 1));
process.exit(report.problems.length ? 1 : 0);
