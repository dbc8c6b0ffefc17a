// Every file under a directory, for comparing what two runs wrote.
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join } from 'node:path';

/** { path relative to dir: base64 of its bytes } for every file under dir. */
export function files(dir, base = dir) {
  const out = {};
  for (const name of readdirSync(dir)) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) Object.assign(out, files(p, base));
    else out[p.slice(base.length + 1)] = readFileSync(p).toString('base64');
  }
  return out;
}
