// Decoding a recording chunk, mirroring mwturtle/recording/chunk.py; the byte layout is in
// docs/recording.md: a 48-byte header (and the directory of tables beyond version 1's), the
// names as UTF-8 JSON, then every table column by column, each array padded to a multiple of
// 8 bytes. The tables are declarations (js/tables.js for version 1's, generated from Python's
// registry; the header's directory for the others): nothing here names a column.

import { VERSION_1_TABLES } from "./tables.js";

export const SCHEMA_VERSION = 1;
export const HEADER_SIZE = 48;
const ALIGNMENT = 8;
const MAGIC = "MWTR";
// The typed array of each wire dtype (WIRE_DTYPES in mwturtle/recording/tables.py).
const TYPED_ARRAYS = {
  u1: Uint8Array,
  i1: Int8Array,
  "<u2": Uint16Array,
  "<i2": Int16Array,
  "<u4": Uint32Array,
  "<i4": Int32Array,
  "<f4": Float32Array,
  "<f8": Float64Array,
};
// Keys of a decoded chunk that are not tables (RESERVED_NAMES in tables.py).
const NOT_TABLES = new Set(["names", "counts", "declarations", "tickFrom", "tickTo", "horizon", "pageWidth", "pageHeight"]);

/**
 * Give a declared table ({name, columns: [[name, dtype]...], index}) as the player uses it:
 * {name, columns: {column: typed-array type}, index: {column: the table it numbers}, ticked}.
 */
export function wireTable(declared) {
  const columns = {};
  for (const [name, dtype] of declared.columns) {
    if (!(dtype in TYPED_ARRAYS)) throw new Error(`recording chunk has a bad table directory (${dtype})`);
    columns[name] = TYPED_ARRAYS[dtype];
  }
  const first = declared.columns[0];
  const ticked = first !== undefined && first[0] === "tick" && first[1] === "<i4";
  return { name: declared.name, columns, index: declared.index || {}, ticked };
}

export const TABLES_OF_VERSION_1 = VERSION_1_TABLES.map(wireTable);
// Column name -> typed array constructor, in wire order, for each of version 1's tables.
export const WIRE_TABLES = Object.fromEntries(TABLES_OF_VERSION_1.map((table) => [table.name, table.columns]));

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

/** Give the tables beyond version 1's that a header's directory lists, with their counts. */
function readDirectory(buffer, offset, length) {
  if (length === 0) return [];
  let listing;
  try {
    listing = JSON.parse(new TextDecoder("utf-8").decode(new Uint8Array(buffer, offset, length)));
  } catch (error) {
    throw new Error(`recording chunk has a bad table directory (${error.message})`);
  }
  const known = new Set([...Object.keys(WIRE_TABLES), ...listing.map((entry) => entry.name)]);
  const seen = new Set(Object.keys(WIRE_TABLES));
  return listing.map((entry) => {
    const table = wireTable(entry);
    // As in Python: a new name, rows of ticks, indexes into tables the chunk holds, a count.
    const numbered = Object.values(table.index).every((name) => known.has(name));
    if (NOT_TABLES.has(table.name) || seen.has(table.name) || !table.ticked || !numbered) {
      throw new Error(`recording chunk has a bad table directory (${table.name})`);
    }
    if (!Number.isInteger(entry.count) || entry.count < 0) {
      throw new Error(`recording chunk has a bad table directory (${table.name} count)`);
    }
    seen.add(table.name);
    return { table, count: entry.count };
  });
}

/**
 * Give the chunk in `data`: {tickFrom, tickTo, horizon, pageWidth, pageHeight, names,
 * counts, declarations, and one entry per table}, each table an object of typed-array
 * columns (views of the bytes, not copies); `declarations` lists every table's (as
 * `wireTable` gives it), version 1's first. Throws for bytes that are not a chunk of this
 * schema version.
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
  if (headerSize < HEADER_SIZE || headerSize > length) throw new Error("recording chunk is truncated");
  const header = {
    tickFrom: view.getInt32(8, true),
    tickTo: view.getInt32(12, true),
    horizon: view.getInt32(16, true),
    pageWidth: view.getFloat32(20, true),
    pageHeight: view.getFloat32(24, true),
  };
  const namesLength = view.getUint32(28, true);
  const listed = TABLES_OF_VERSION_1.map((table, index) => ({ table, count: view.getUint32(32 + 4 * index, true) }));
  listed.push(...readDirectory(buffer, base + HEADER_SIZE, headerSize - HEADER_SIZE));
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
  const counts = {};
  const tables = {};
  for (const { table, count } of listed) {
    counts[table.name] = count;
    tables[table.name] = {};
    for (const [column, Type] of Object.entries(table.columns)) tables[table.name][column] = take(Type, count);
  }
  return { ...header, names, counts, declarations: listed.map(({ table }) => table), ...tables };
}
