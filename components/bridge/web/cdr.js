// CDR (XCDR1, plain) decoding of the few messages the live page draws. Offsets align to the
// element size counted from the end of the 4-byte encapsulation header, as ROS 2 and both DDS
// vendors serialise them.
export class CdrReader {
  constructor(bytes) {
    this.bytes = bytes;
    this.view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    if (bytes.byteLength < 4 || bytes[0] !== 0) throw new Error("not plain CDR");
    this.little = bytes[1] === 1;
    this.offset = 4;
  }
  align(n) {
    this.offset += (n - ((this.offset - 4) % n)) % n;
  }
  need(n) {
    if (this.offset + n > this.bytes.byteLength) throw new Error("CDR message cut");
  }
  u8() {
    this.need(1);
    return this.view.getUint8(this.offset++);
  }
  u32() {
    this.align(4);
    this.need(4);
    const v = this.view.getUint32(this.offset, this.little);
    this.offset += 4;
    return v;
  }
  i32() {
    this.align(4);
    this.need(4);
    const v = this.view.getInt32(this.offset, this.little);
    this.offset += 4;
    return v;
  }
  f64() {
    this.align(8);
    this.need(8);
    const v = this.view.getFloat64(this.offset, this.little);
    this.offset += 8;
    return v;
  }
  string() {
    const n = this.u32();
    this.need(n);
    const s = new TextDecoder().decode(this.bytes.subarray(this.offset, this.offset + Math.max(0, n - 1)));
    this.offset += n;
    return s;
  }
  sequence(read) {
    const n = this.u32();
    if (n > this.bytes.byteLength) throw new Error("CDR sequence longer than the message");
    const out = new Array(n);
    for (let i = 0; i < n; ++i) out[i] = read(this);
    return out;
  }
  octets() {
    const n = this.u32();
    this.need(n);
    const out = this.bytes.subarray(this.offset, this.offset + n);
    this.offset += n;
    return out;
  }
}

const header = (r) => ({ stamp: r.i32() + r.u32() * 1e-9, frame_id: r.string() });
const point2 = (r) => ({ x: r.f64(), y: r.f64() });
const vector3 = (r) => ({ x: r.f64(), y: r.f64(), z: r.f64() });

export const decoders = {
  "sensor_msgs/msg/Image": (r) => ({
    header: header(r),
    height: r.u32(),
    width: r.u32(),
    encoding: r.string(),
    is_bigendian: r.u8(),
    step: r.u32(),
    data: r.octets(),
  }),
  "sonoservo_msgs/msg/ImageGeometry": (r) => ({
    header: header(r),
    width_px: r.u32(),
    height_px: r.u32(),
    spacing_x: r.f64(),
    spacing_y: r.f64(),
    origin_x: r.f64(),
    origin_y: r.f64(),
  }),
  "sonoservo_msgs/msg/Contour": (r) => ({
    header: header(r),
    frame_sequence: r.u32(),
    section_id: r.u32(),
    points: r.sequence(point2),
  }),
  "sonoservo_msgs/msg/ServoFeatures": (r) => ({
    header: header(r),
    frame_sequence: r.u32(),
    target_id: r.u32(),
    names: r.sequence((x) => x.string()),
    s: r.sequence((x) => x.f64()),
    s_star: r.sequence((x) => x.f64()),
    error: r.sequence((x) => x.f64()),
  }),
  "geometry_msgs/msg/TwistStamped": (r) => ({ header: header(r), linear: vector3(r), angular: vector3(r) }),
  "sonoservo_msgs/msg/ServoStatus": (r) => ({
    header: header(r),
    state: r.u8(),
    target_id: r.u32(),
    iteration: r.u32(),
    error_norm: r.f64(),
    fault_reason: r.string(),
  }),
};

export function decode(schemaName, bytes) {
  const decoder = decoders[schemaName];
  return decoder ? decoder(new CdrReader(bytes)) : undefined;
}
