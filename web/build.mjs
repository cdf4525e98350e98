// npm run build: bundle src/ into ../service/static/ (app.js, app.css, index.html), minified,
// three tree-shaken; no CDN, so the page works offline. Deterministic for the same lockfile.
// `node build.mjs DIR` writes into DIR instead (the freshness test compares it with service/static/).
import { build } from "esbuild";
import { copyFileSync, mkdirSync, readdirSync, rmSync, statSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const out = process.argv[2] ? resolve(process.argv[2]) : join(here, "..", "service", "static");
rmSync(out, { recursive: true, force: true });
mkdirSync(out, { recursive: true });

await build({
  entryPoints: [join(here, "src", "main.js")],
  outfile: join(out, "app.js"),
  bundle: true,
  minify: true,
  format: "esm",
  target: ["es2020"],
  legalComments: "eof", // three's MIT licence notice stays in the bundle
  logLevel: "warning",
});
await build({
  entryPoints: [join(here, "src", "app.css")],
  outfile: join(out, "app.css"),
  bundle: true,
  minify: true,
  logLevel: "warning",
});
copyFileSync(join(here, "src", "index.html"), join(out, "index.html"));

for (const name of readdirSync(out).sort()) {
  console.log(`${name.padEnd(12)} ${(statSync(join(out, name)).size / 1024).toFixed(1)} KiB`);
}
