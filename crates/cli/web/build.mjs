// `npm run build`: bundles src/replay.js and three.js into dist/replay.js, one minified IIFE
// (ES modules do not load from file://). Its first line records the three.js version and a
// hash of the sources (FNV-1a 64 over SOURCES, in order): crates/cli/src/replay/page.rs
// recomputes it in a test, so a source changed without a rebuild fails.
import { build } from "esbuild";
import { readFileSync, writeFileSync, mkdirSync } from "node:fs";

export const SOURCES = ["src/replay.js", "build.mjs", "package.json", "package-lock.json"];

function fnv1a64(bytes, h) {
  const prime = 0x100000001b3n;
  const mask = (1n << 64n) - 1n;
  for (const b of bytes) {
    h ^= BigInt(b);
    h = (h * prime) & mask;
  }
  return h;
}

let h = 0xcbf29ce484222325n;
for (const f of SOURCES) h = fnv1a64(readFileSync(f), h);
const three = JSON.parse(readFileSync("node_modules/three/package.json", "utf8")).version;
const header = `/* lunar-leap replay bundle: three ${three}; sources fnv1a64 ${h.toString(16).padStart(16, "0")} */\n`;

const out = await build({
  entryPoints: ["src/replay.js"],
  bundle: true,
  minify: true,
  format: "iife",
  target: "es2020",
  legalComments: "eof",
  write: false,
});
mkdirSync("dist", { recursive: true });
const js = out.outputFiles[0].text.replace(/<\/script/gi, "<\\/script");
writeFileSync("dist/replay.js", header + js);
console.log(`dist/replay.js: ${(header.length + js.length) / 1000} kB`);
