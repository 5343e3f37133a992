// tools/validate_model_schema.js — validates model files against schemas/model.schema.json with an
// independent validator (ajv, JSON Schema draft 2020-12), so the schema and the C++ reader cannot drift
// apart. Usage: node validate_model_schema.js SCHEMA.json FILE.yaml...
// Prints "FILE: valid" or one line per error (FILE: /json/pointer: message); exits 1 if any is invalid.
'use strict';
const fs = require('fs');
const Ajv2020 = require('ajv/dist/2020');
const YAML = require('yaml');

const [schemaPath, ...files] = process.argv.slice(2);
if (!schemaPath || files.length === 0) {
  console.error('usage: node validate_model_schema.js SCHEMA.json FILE.yaml...');
  process.exit(2);
}
const ajv = new Ajv2020({ allErrors: true, strict: false });
const validate = ajv.compile(JSON.parse(fs.readFileSync(schemaPath, 'utf8')));
let failed = false;
for (const file of files) {
  let doc;
  try {
    // YAML 1.2 core schema, as the C++ reader resolves scalars.
    doc = YAML.parse(fs.readFileSync(file, 'utf8'), { schema: 'core', merge: true });
  } catch (e) {
    console.log(`${file}: YAML error: ${e.message}`);
    failed = true;
    continue;
  }
  if (validate(doc)) {
    console.log(`${file}: valid`);
  } else {
    failed = true;
    for (const err of validate.errors) {
      const extra = err.params && err.params.additionalProperty ? ` '${err.params.additionalProperty}'` : '';
      console.log(`${file}: ${err.instancePath || '/'}: ${err.message}${extra}`);
    }
  }
}
process.exit(failed ? 1 : 0);
