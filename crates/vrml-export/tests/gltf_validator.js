// Validate .glb files with the Khronos glTF validator: one JSON line per file,
// {"file", "errors", "warnings", "messages": [...]} (the errors' codes, pointers and messages).
// Usage: node gltf_validator.js VALIDATOR_DIR FILE...
const path = require('path');
const fs = require('fs');
const validator = require(path.join(process.argv[2], 'node_modules', 'gltf-validator'));
(async () => {
  for (const file of process.argv.slice(3)) {
    try {
      const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
        maxIssues: 20,
        externalResourceFunction: () => Promise.reject(new Error('no external resources')),
      });
      const errors = report.issues.messages.filter((m) => m.severity === 0);
      console.log(JSON.stringify({
        file,
        errors: report.issues.numErrors,
        warnings: report.issues.numWarnings,
        messages: errors.slice(0, 5).map((m) => `${m.code} ${m.pointer || ''}: ${m.message}`),
        warning_codes: report.issues.messages.filter((m) => m.severity === 1).map((m) => m.code),
      }));
    } catch (e) {
      console.log(JSON.stringify({ file, errors: 1, warnings: 0, messages: [`validator failed: ${e}`] }));
    }
  }
})();
