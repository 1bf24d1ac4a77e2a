#!/usr/bin/env node
// Runs the Khronos glTF-Validator on one file, prints its report as JSON and exits 1
// when the report has errors (2 on usage or I/O problems).
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

async function main() {
  const file = process.argv[2];
  if (!file) {
    console.error('usage: validate-gltf.js FILE.glb|FILE.gltf');
    return 2;
  }
  const data = new Uint8Array(fs.readFileSync(file));
  const dir = path.dirname(path.resolve(file));
  const report = await validator.validateBytes(data, {
    uri: path.basename(file),
    // Resolve external resources next to the file, and never outside its folder.
    externalResourceFunction: (uri) => new Promise((resolve, reject) => {
      const target = path.resolve(dir, decodeURIComponent(uri));
      if (!target.startsWith(dir + path.sep)) return reject(new Error('outside folder'));
      fs.readFile(target, (err, bytes) => (err ? reject(err) : resolve(new Uint8Array(bytes))));
    }),
  });
  console.log(JSON.stringify(report, null, 2));
  return report.issues.numErrors > 0 ? 1 : 0;
}

main().then((code) => process.exit(code), (err) => {
  console.error(`validate-gltf: ${err.message || err}`);
  process.exit(2);
});
