// tools/validate_model_schema.js — validates model, project and study files against schemas/model.schema.json,
// schemas/project.schema.json or schemas/study.schema.json (any schema, by its path) with an independent
// validator (ajv, JSON Schema draft 2020-12), so the schemas and the C++ reader cannot drift apart.
// Usage: node validate_model_schema.js SCHEMA.json FILE.yaml...
// Every *.schema.json beside SCHEMA.json is loaded too (the project schema refers to the model schema).
// A project's "${...}" expressions are evaluated first (as rodforge does, with its parameters and Math's
// functions) so that the schema sees the numbers they stand for.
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
const path = require('path');
const ajv = new Ajv2020({ allErrors: true, strict: false });
const dir = path.dirname(schemaPath);
for (const f of fs.readdirSync(dir))
  if (f.endsWith('.schema.json') && path.join(dir, f) !== path.normalize(schemaPath))
    ajv.addSchema(JSON.parse(fs.readFileSync(path.join(dir, f), 'utf8')));
const validate = ajv.compile(JSON.parse(fs.readFileSync(schemaPath, 'utf8')));

// Replaces "${expr}" in strings by the expression's value over `params` (muParser's names: _pi, _e, and the
// Math functions); a string that is one expression becomes a number.
function substitute(node, params) {
  if (typeof node === 'string') {
    const names = Object.keys(params);
    const evaluate = (expr) => {
      const args = [...names, '_pi', '_e', ...Object.getOwnPropertyNames(Math)];
      const values = [...names.map((n) => params[n]), Math.PI, Math.E,
        ...Object.getOwnPropertyNames(Math).map((n) => Math[n])];
      return Function(...args, `"use strict"; return (${expr.replace(/\^/g, '**')});`)(...values);
    };
    const whole = node.match(/^\$\{([^}]*)\}$/);
    if (whole) return evaluate(whole[1]);
    return node.replace(/\$\{([^}]*)\}/g, (_, e) => String(evaluate(e)));
  }
  if (Array.isArray(node)) return node.map((x) => substitute(x, params));
  if (node && typeof node === 'object') {
    const out = {};
    for (const [k, v] of Object.entries(node)) out[k] = substitute(v, params);
    return out;
  }
  return node;
}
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
  if (doc && typeof doc === 'object' && doc.parameters && typeof doc.parameters === 'object') {
    const params = {};
    for (const [k, v] of Object.entries(doc.parameters)) params[k] = substitute(v, params);
    doc = substitute(doc, params);
    doc.parameters = params;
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
