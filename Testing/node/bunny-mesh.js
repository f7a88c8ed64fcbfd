// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Writes the Stanford bunny (npm package `bunny`) for the C++ tests.
//
//   node bunny-mesh.js <output>
//
// <output>: int32 point count p, int32 triangle count n, float32 positions [3p],
//           int32 point ids [3n]
'use strict';
const fs = require('fs');
const bunny = require('bunny');

const output = process.argv[2];
if (!output) {
  console.error('usage: node bunny-mesh.js <output>');
  process.exit(2);
}
const header = new Int32Array([bunny.positions.length, bunny.cells.length]);
const positions = new Float32Array(bunny.positions.flat());
const cells = new Int32Array(bunny.cells.flat());
fs.writeFileSync(output, Buffer.concat([header, positions, cells].map((a) => Buffer.from(a.buffer))));
