// Decoding a recording chunk, mirroring `decode` in mwturtle/recording_schema.py; the byte
// layout is in docs/recording.md: a 48-byte header, the names as UTF-8 JSON, then the four
// tables column by column, every array padded to a multiple of 8 bytes.

export const SCHEMA_VERSION = 1;
export const HEADER_SIZE = 48;
const ALIGNMENT = 8;
const MAGIC = "MWTR";

// Column name -> typed array constructor, in wire order (WIRE_TABLES in recording_schema.py).
export const WIRE_TABLES = {
  frames: { tick: Int32Array, start: Uint32Array },
  rows: {
    turtle: Int32Array,
    x: Float32Array,
    y: Float32Array,
    heading: Float32Array,
    size: Float32Array,
    color: Float32Array,
    visible: Uint8Array,
  },
  segments: {
    tick: Int32Array,
    start_tick: Int32Array,
    turtle: Int32Array,
    x0: Float32Array,
    y0: Float32Array,
    x1: Float32Array,
    y1: Float32Array,
    color: Float32Array,
    width: Float32Array,
  },
  events: { tick: Int32Array, kind: Int32Array, turtle: Int32Array, mark: Uint32Array, value: Float64Array },
};

export const EVENT_KINDS = { new: 1, remove: 2, clean: 3, observer: 4, background: 5 };
export const WHITE = 9; // the page's colour until a "background" event says otherwise

/** Give the bytes as an ArrayBuffer slice starting 8-byte aligned (copied only if needed). */
function alignedBuffer(data) {
  if (data instanceof ArrayBuffer) return { buffer: data, offset: 0, length: data.byteLength };
  if (ArrayBuffer.isView(data)) {
    if (data.byteOffset % ALIGNMENT === 0) {
      return { buffer: data.buffer, offset: data.byteOffset, length: data.byteLength };
    }
    const copy = new Uint8Array(data.byteLength);
    copy.set(new Uint8Array(data.buffer, data.byteOffset, data.byteLength));
    return { buffer: copy.buffer, offset: 0, length: copy.byteLength };
  }
  throw new Error("a recording chunk must be an ArrayBuffer or a typed array");
}

/** Give the bytes of a base64 string (the offline player and the no-buffer transport). */
export function base64ToBytes(text) {
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let index = 0; index < binary.length; index += 1) bytes[index] = binary.charCodeAt(index);
  return bytes;
}

/**
 * Give the chunk in `data`: {tickFrom, tickTo, horizon, pageWidth, pageHeight, names,
 * frames, rows, segments, events}, each table an object of typed-array columns (views of
 * the bytes, not copies). Throws for bytes that are not a chunk of this schema version.
 */
export function decodeChunk(data) {
  const { buffer, offset: base, length } = alignedBuffer(data);
  if (length < HEADER_SIZE) throw new Error("not a mwturtle recording chunk");
  const view = new DataView(buffer, base, length);
  const magic = String.fromCharCode(...new Uint8Array(buffer, base, 4));
  if (magic !== MAGIC) throw new Error("not a mwturtle recording chunk");
  const version = view.getUint16(4, true);
  if (version !== SCHEMA_VERSION) {
    throw new Error(`recording schema ${version}; this player reads ${SCHEMA_VERSION}`);
  }
  const headerSize = view.getUint16(6, true);
  const header = {
    tickFrom: view.getInt32(8, true),
    tickTo: view.getInt32(12, true),
    horizon: view.getInt32(16, true),
    pageWidth: view.getFloat32(20, true),
    pageHeight: view.getFloat32(24, true),
  };
  const namesLength = view.getUint32(28, true);
  const counts = {
    frames: view.getUint32(32, true),
    rows: view.getUint32(36, true),
    segments: view.getUint32(40, true),
    events: view.getUint32(44, true),
  };
  let offset = headerSize;
  const take = (Type, count) => {
    const size = Type.BYTES_PER_ELEMENT * count;
    if (offset + size > length) throw new Error("recording chunk is truncated");
    const array = new Type(buffer, base + offset, count);
    offset += size + ((ALIGNMENT - (size % ALIGNMENT)) % ALIGNMENT);
    return array;
  };
  const nameBytes = take(Uint8Array, namesLength);
  const names = JSON.parse(new TextDecoder("utf-8").decode(nameBytes));
  const tables = {};
  for (const [table, columns] of Object.entries(WIRE_TABLES)) {
    tables[table] = {};
    for (const [column, Type] of Object.entries(columns)) {
      tables[table][column] = take(Type, counts[table]);
    }
  }
  return { ...header, names, counts, ...tables };
}
