// Writes a recording with the ecosystem's own libraries, not the project's: @mcap/core's McapWriter
// (ros2 profile, lz4 chunks) and @foxglove/rosmsg2-serialization's MessageWriter, with the ROS 2
// definitions written out here. 200 TwistStamped on /robot/cmd_twist at 100 Hz (linear.x = i mm/s,
// header.stamp = i ms), a PoseStamped on /robot/probe_pose every 10th (position.x = i x 0.1 mm),
// 5 messages of a type the project does not know on /acme/gadget, and one cut TwistStamped.
//   node write_recording.mjs OUT.mcap
import { McapWriter } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageWriter } from "@foxglove/rosmsg2-serialization";
import lz4 from "lz4js";
import { open } from "node:fs/promises";

const header = `builtin_interfaces/Time stamp
string frame_id
`;
const time = `int32 sec
uint32 nanosec
`;
const vector3 = `float64 x
float64 y
float64 z
`;
const sep = "=".repeat(80);
const twistStamped = `std_msgs/Header header
geometry_msgs/Twist twist
${sep}
MSG: std_msgs/Header
${header}${sep}
MSG: builtin_interfaces/Time
${time}${sep}
MSG: geometry_msgs/Twist
geometry_msgs/Vector3 linear
geometry_msgs/Vector3 angular
${sep}
MSG: geometry_msgs/Vector3
${vector3}`;
const poseStamped = `std_msgs/Header header
geometry_msgs/Pose pose
${sep}
MSG: std_msgs/Header
${header}${sep}
MSG: builtin_interfaces/Time
${time}${sep}
MSG: geometry_msgs/Pose
geometry_msgs/Point position
geometry_msgs/Quaternion orientation
${sep}
MSG: geometry_msgs/Point
${vector3}${sep}
MSG: geometry_msgs/Quaternion
float64 x
float64 y
float64 z
float64 w
`;
const qos = (reliability) => `- history: 1
  depth: 10
  reliability: ${reliability}
  durability: 2
  deadline:
    sec: 2147483647
    nsec: 4294967295
  lifespan:
    sec: 2147483647
    nsec: 4294967295
  liveliness: 1
  liveliness_lease_duration:
    sec: 2147483647
    nsec: 4294967295
  avoid_ros_namespace_conventions: false
`;

const handle = await open(process.argv[2], "w");
let position = 0n;
const writable = {
  position: () => position,
  write: async (buffer) => {
    await handle.write(buffer);
    position += BigInt(buffer.byteLength);
  },
};
const writer = new McapWriter({
  writable,
  chunkSize: 4096,
  compressChunk: (data) => ({ compression: "lz4", compressedData: Uint8Array.from(lz4.compress(data)) }),
});
await writer.start({ profile: "ros2", library: "sonoservo tests/node/write_recording.mjs" });
const enc = new TextEncoder();
const twistSchema = await writer.registerSchema({
  name: "geometry_msgs/msg/TwistStamped",
  encoding: "ros2msg",
  data: enc.encode(twistStamped),
});
const poseSchema = await writer.registerSchema({
  name: "geometry_msgs/msg/PoseStamped",
  encoding: "ros2msg",
  data: enc.encode(poseStamped),
});
const twistChannel = await writer.registerChannel({
  topic: "/robot/cmd_twist",
  schemaId: twistSchema,
  messageEncoding: "cdr",
  metadata: new Map([["offered_qos_profiles", qos(1)]]),
});
const poseChannel = await writer.registerChannel({
  topic: "/robot/probe_pose",
  schemaId: poseSchema,
  messageEncoding: "cdr",
  metadata: new Map([["offered_qos_profiles", qos(1)]]),
});
// A type the player does not know (skipped with a warning) and, below, one cut message (not published).
const gadgetSchema = await writer.registerSchema({ name: "acme_msgs/msg/Gadget", encoding: "ros2msg", data: enc.encode("int32 x\n") });
const gadgetChannel = await writer.registerChannel({
  topic: "/acme/gadget",
  schemaId: gadgetSchema,
  messageEncoding: "cdr",
  metadata: new Map([["offered_qos_profiles", qos(1)]]),
});
const twistWriter = new MessageWriter(parse(twistStamped, { ros2: true }));
const poseWriter = new MessageWriter(parse(poseStamped, { ros2: true }));
const t0 = 1_700_000_000_000_000_000n;
for (let i = 0; i < 200; ++i) {
  const logTime = t0 + BigInt(i) * 10_000_000n;
  const stamp = { sec: 1000 + Math.floor(i / 1000), nanosec: (i % 1000) * 1_000_000 };
  const twist = {
    header: { stamp, frame_id: "probe" },
    twist: { linear: { x: i * 1e-3, y: -i * 1e-3, z: 0.5 }, angular: { x: 0, y: 0, z: i * 1e-4 } },
  };
  await writer.addMessage({ channelId: twistChannel, sequence: i, logTime, publishTime: logTime, data: twistWriter.writeMessage(twist) });
  if (i % 10 === 0) {
    const pose = {
      header: { stamp, frame_id: "world" },
      pose: { position: { x: i * 1e-4, y: 0.01, z: 0.02 }, orientation: { x: 0, y: 0, z: 0, w: 1 } },
    };
    await writer.addMessage({ channelId: poseChannel, sequence: i / 10, logTime, publishTime: logTime, data: poseWriter.writeMessage(pose) });
  }
}
const gadgetWriter = new MessageWriter(parse("int32 x\n", { ros2: true }));
for (let i = 0; i < 5; ++i)
  await writer.addMessage({ channelId: gadgetChannel, sequence: i, logTime: t0 + BigInt(i), publishTime: t0, data: gadgetWriter.writeMessage({ x: i }) });
const cut = twistWriter.writeMessage({ header: { stamp: { sec: 0, nanosec: 0 }, frame_id: "probe" }, twist: { linear: { x: 9, y: 9, z: 9 }, angular: { x: 9, y: 9, z: 9 } } });
await writer.addMessage({ channelId: twistChannel, sequence: 999, logTime: t0 + 1_990_000_000n, publishTime: t0, data: cut.subarray(0, 20) });
await writer.end();
await handle.close();
