// Validates every manifest in deploy/k8s against the Kubernetes schemas bundled in the npm
// package kubernetes-models (offline: no API server). Exits non-zero naming the first problem.
import { readFileSync, readdirSync } from "node:fs";
import { join, dirname } from "node:path";
import { fileURLToPath } from "node:url";
import { parseAllDocuments } from "yaml";
import * as core from "kubernetes-models/v1";
import * as apps from "kubernetes-models/apps/v1";
import * as batch from "kubernetes-models/batch/v1";

const groups = { v1: core, "apps/v1": apps, "batch/v1": batch };
const folder = process.argv[2] ?? dirname(fileURLToPath(import.meta.url));
let count = 0;
for (const file of readdirSync(folder).filter((f) => f.endsWith(".yaml")).sort()) {
  for (const doc of parseAllDocuments(readFileSync(join(folder, file), "utf8"))) {
    if (doc.errors.length) throw new Error(`${file}: YAML error: ${doc.errors[0].message}`);
    const object = doc.toJSON();
    if (!object) continue;
    const model = groups[object.apiVersion]?.[object.kind];
    if (!model) throw new Error(`${file}: unsupported ${object.apiVersion} ${object.kind}`);
    try {
      new model(object).validate();
    } catch (error) {
      throw new Error(`${file}: ${object.kind} ${object.metadata?.name}: ${error.message}`);
    }
    console.log(`ok: ${file}: ${object.kind} ${object.metadata.name}`);
    count++;
  }
}
if (count === 0) throw new Error(`no manifests in ${folder}`);
