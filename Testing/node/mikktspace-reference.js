// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Runs the MikkTSpace reference (npm package `mikktspace`, a WebAssembly build of it) on a
// file of unindexed triangles and writes its tangents.
//
//   node mikktspace-reference.js <input> <output>
//
// <input>:  int32 triangle count n, then float32 positions [9n], normals [9n], uvs [6n]
// <output>: int32 value count m (12n, or 0 when the reference fails), then float32 [m]:
//           x, y, z, w per triangle corner
// Prints the milliseconds generateTangents took.
'use strict';
const fs = require('fs');
const { generateTangents } = require('mikktspace');

const [input, output] = process.argv.slice(2);
if (!input || !output) {
  console.error('usage: node mikktspace-reference.js <input> <output>');
  process.exit(2);
}
const bytes = fs.readFileSync(input);
const n = bytes.readInt32LE(0);
if (bytes.length !== 4 + 96 * n) {
  console.error(`${input}: expected ${4 + 96 * n} bytes for ${n} triangles, found ${bytes.length}`);
  process.exit(1);
}
const floats = (offset, count) =>
  new Float32Array(bytes.buffer.slice(bytes.byteOffset + 4 + 4 * offset, bytes.byteOffset + 4 + 4 * (offset + count)));
const positions = floats(0, 9 * n);
const normals = floats(9 * n, 9 * n);
const uvs = floats(18 * n, 6 * n);

const start = process.hrtime.bigint();
const tangents = n > 0 ? generateTangents(positions, normals, uvs) : new Float32Array(0);
const milliseconds = Number(process.hrtime.bigint() - start) / 1e6;

const header = Buffer.alloc(4);
header.writeInt32LE(tangents.length, 0);
fs.writeFileSync(output, Buffer.concat([header, Buffer.from(tangents.buffer, tangents.byteOffset, tangents.byteLength)]));
console.log(milliseconds.toFixed(1));
