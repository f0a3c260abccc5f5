// The figure gallery's data (www/js/gallery-data.js): every figure of Chapters 2–4, and every
// "differs because" note tied to a row of docs/VALIDATION.md §9.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { FIGURES, CLAIMS } from '../../www/js/gallery-data.js';

test('the gallery has every figure of Chapters 2–4, once', () => {
  const want = [...Array.from({ length: 4 }, (_, i) => `2.${i + 1}`), ...Array.from({ length: 25 }, (_, i) => `3.${i + 1}`), ...Array.from({ length: 44 }, (_, i) => `4.${i + 1}`)];
  assert.deepEqual(FIGURES.map(f => f.id), want);
  const diss = readFileSync('/work/shared/reference/dissertation.md', 'utf8');
  for (const f of FIGURES) assert.ok(f.caption && f.query && f.params, `Figure ${f.id} has caption, query, parameters`);
  // the captions are the dissertation's: most of their words are in its line "Figure N.M: …"
  const words = t => new Set(t.replace(/\$[^$]*\$/g, ' ').toLowerCase().match(/[a-z]{5,}/g) || []);
  for (const f of FIGURES) {
    const line = diss.split('\n').find(l => l.startsWith(`Figure ${f.id}:`));
    assert.ok(line, `Figure ${f.id} is in the dissertation`);
    const have = words(line), ours = [...words(f.caption)];
    assert.ok(ours.filter(w => have.has(w)).length >= 0.8 * ours.length, `caption of ${f.id} is the dissertation's: ${f.caption} / ${line}`);
  }
});

test('every gallery note names a row of docs/VALIDATION.md §9', () => {
  const v = readFileSync('docs/VALIDATION.md', 'utf8');
  const sec = v.slice(v.indexOf('## 9.'), v.indexOf('### The report'));
  const rows = sec.split('\n').filter(l => l.startsWith('| ')).map(l => l.split('|')[1].trim());
  for (const [k, [claim]] of Object.entries(CLAIMS)) assert.ok(rows.includes(claim), `CLAIMS.${k}: “${claim}” is a row of §9`);
  for (const f of FIGURES) if (f.claim) assert.ok(rows.includes(f.claim), `Figure ${f.id}: its claim is a row of §9`);
});
