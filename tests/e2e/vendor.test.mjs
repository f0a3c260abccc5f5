// The vendored uPlot is the one package-lock.json pins (www/vendor is what the page loads offline).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, existsSync } from 'node:fs';

test('www/vendor/uplot matches the locked uplot package', () => {
  const lock = JSON.parse(readFileSync('package-lock.json', 'utf8'));
  const version = lock.packages['node_modules/uplot'].version;
  const vendored = readFileSync('www/vendor/uplot/uPlot.esm.js', 'utf8');
  assert.match(vendored, new RegExp(`\\(v${version.replace(/\./g, '\\.')}\\)`), `vendored uPlot is v${version}`);
  assert.ok(existsSync('www/vendor/uplot/LICENSE'));
  if (existsSync('node_modules/uplot/dist/uPlot.esm.js')) {
    assert.equal(vendored, readFileSync('node_modules/uplot/dist/uPlot.esm.js', 'utf8'));
    assert.equal(readFileSync('www/vendor/uplot/uPlot.min.css', 'utf8'), readFileSync('node_modules/uplot/dist/uPlot.min.css', 'utf8'));
  }
});

test('the page loads nothing from the network', () => {
  const html = readFileSync('www/index.html', 'utf8');
  assert.doesNotMatch(html, /(src|href)="(https?:)?\/\//, 'no CDN or remote asset in index.html');
});
