// End-to-end tests of the page (www/) against the real WebAssembly solver in www/pkg.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { BASE, launch, watch, openPage, shot, canvasStats, setValue, waitUpdate, perfCount, settled, whenReady } from './helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
after(async () => { if (browser) await browser.close(); });

const SMALL_SWEEP = 'n=5';
const eyePlot = '#eye-views .eye-view:nth-child(1) .eye-plot';
const energyData = page => page.evaluate(() => window.vitreousTest.chart('energy').data[1]);
const noProblems = (problems, what) => assert.deepEqual(problems, [], `${what}: console errors / exceptions / failed requests`);

test('the page loads with no console error', async () => {
  const { page, problems, wallMs } = await openPage(browser, SMALL_SWEEP);
  const perf = await page.evaluate(() => window.vitreousTest.perf);
  console.log(`# load: ready ${perf.loadMs.toFixed(0)} ms after navigation start (wasm init ${perf.wasmInitMs.toFixed(0)} ms, first solver ${perf.lastSolverMs.toFixed(0)} ms, first update ${perf.firstUpdateMs.toFixed(0)} ms); wall ${wallMs} ms`);
  assert.equal(await page.$eval('#banner', b => b.hidden), true, 'no error banner');
  await page.waitForFunction(() => document.body.dataset.sweep === 'done', null, { timeout: 120000 });
  await page.waitForTimeout(400);
  await shot(page, '01-load-full', { fullPage: true });
  await shot(page, '01-load-viewport');
  noProblems(problems, 'load');
  assert.deepEqual(await page.evaluate(() => window.vitreousTest.errors), []);
  await page.close();
});

test('once every answer is in, no busy indicator is left and nothing is dimmed', async () => {
  const { page, problems } = await openPage(browser, SMALL_SWEEP);
  await settled(page); // the card's converged models are built in their workers
  await page.waitForTimeout(300);
  const state = await page.evaluate(() => ({
    bar: !document.getElementById('busy').hidden,
    computing: document.body.classList.contains('computing'),
    opacity: [...document.querySelectorAll('#views .card')].map(c => getComputedStyle(c).opacity).filter(o => o !== '1'),
  }));
  assert.deepEqual(state, { bar: false, computing: false, opacity: [] }, 'busy state after every answer');
  noProblems(problems, 'busy state');
  await page.close();
});

test('the tractions on the retina are drawn for the shown model, with their peaks named', async () => {
  const { page, problems } = await openPage(browser, SMALL_SWEEP + '&model=fe&load=rotation');
  await settled(page);
  const t = await page.evaluate(() => ({ text: document.getElementById('traction-peaks').textContent, legend: [...document.querySelectorAll('#plot-traction .u-legend .u-series')].map(e => e.textContent) }));
  t.ink = (await canvasStats(page, '#plot-traction')).coloured;
  assert.match(t.text, /^Finite elements \(converged\), on the attached retina 0\.5 mm clear of a, b and the lens corners/, t.text);
  assert.match(t.text, /a’s half: largest pull [\d.]+ Pa at \+[\d.]+ mm \(t = [\d.]+ ms\), largest shear [\d.]+ Pa/, t.text);
  assert.ok(t.ink > 500, `the chart has coloured curves (${t.ink} pixels)`);
  assert.ok(t.legend.some(l => /largest pull σnn/.test(l)) && t.legend.some(l => /largest shear σnt/.test(l)), t.legend.join(' | '));
  noProblems(problems, 'tractions');
  await page.close();
});

test('the critical bond energy is drawn against δ beside the measured adhesion', async () => {
  const { page, problems } = await openPage(browser, SMALL_SWEEP);
  await page.waitForFunction(() => document.body.dataset.sweep === 'done', null, { timeout: 120000 });
  const b = await page.evaluate(() => ({ legend: [...document.querySelectorAll('#plot-bond .u-legend .u-series')].map(e => e.textContent), label: document.getElementById('plot-bond').getAttribute('aria-label') }));
  b.ink = (await canvasStats(page, '#plot-bond')).coloured;
  assert.ok(b.ink > 500, `the chart has coloured curves (${b.ink} pixels)`);
  assert.ok(b.legend.some(l => /measured retinal adhesion, Kita et al\. 1990/.test(l)), b.legend.join(' | '));
  assert.equal(b.legend.filter(l => /^γ_cr \d+°/.test(l.trim())).length, 9, 'one curve per amplitude');
  assert.match(b.label, /gives γ_cr = [\d.]+ mJ\/m², [\d.]+ times below the measured 180 mJ\/m²/, b.label);
  noProblems(problems, 'bond chart');
  await page.close();
});

test('the converged answer states the model’s own spread over the physics it cannot decide, and the damping law is a control', async () => {
  const { page, problems } = await openPage(browser, SMALL_SWEEP);
  await settled(page);
  const read = () => page.evaluate(() => ({ headline: document.getElementById('headline').textContent, spread: [...document.querySelectorAll('.answer .unc.spread')].map(e => e.textContent) }));
  const at = await read();
  // www/data/uncertainty.json's rows at δ 0.236, 20° (scripts/converged_tables.py): the physical
  // configuration leads (its variants read the dissertation's choices back), fe second
  assert.match(at.headline, /own spread over the physics it cannot yet decide is ×\d+/, at.headline);
  assert.equal(at.spread.length, 3, 'each converged row carries its own (physical, fe, fe-vonly)');
  assert.match(at.spread[0], /^The model’s own spread: ×\d+(\.\d+)? \(δ 0\.236, 20°\) — G max changes ×[\d.]+ with “Radial displacement on C4: u = 0 on C4/, at.spread[0]);
  assert.match(at.spread[0], /with “Retina beyond the detachment: clamped/, at.spread[0]);
  assert.match(at.spread[1], /^The model’s own spread: ×\d+(\.\d+)? \(δ 0\.236, 20°\) — G max changes ×[\d.]+ with “Radial displacement on C4: u free on C4/, at.spread[1]);
  for (const row of at.spread.slice(0, 2)) {
    assert.match(row, /with “Damping law: standard linear solid/, row);
    assert.match(row, /the numerics’ part [−+][\d.]+ % with 40 modes/, row);
  }
  // another damping law: the spread was measured at the defaults, and the card says so
  await page.click('#advanced summary');
  const n = await perfCount(page);
  await page.selectOption('#adv-damping_law', 'sls');
  await waitUpdate(page, n);
  await settled(page);
  const after = await read();
  assert.match(after.spread[0], /measured at the default inputs only \(×[\d.]+ there, δ 0\.236, 20°\); changed here: Damping law/, after.spread[0]);
  assert.doesNotMatch(after.headline, /own spread/, after.headline);
  assert.equal(await page.evaluate(() => window.vitreousTest.state().inputs.damping_law), 'sls');
  noProblems(problems, 'model spread');
  await page.close();
});

test('at the default case the headline states the precomputed verdict before any basis is built, and the live answer says the same', async () => {
  const verdicts = await (await fetch(new URL('data/verdicts.json', BASE))).json();
  const { inputs, cases } = verdicts.models.physical;
  const table = cases.find(c => c.detachment === inputs.detachment && c.amplitude_deg === inputs.amplitude_deg);
  assert.ok(table, 'the table holds the default case');
  const page = await browser.context.newPage();
  const problems = watch(page);
  // the solver's worker is held until the headline has been read: no converged basis can exist before
  /** @type {() => void} */
  let release = () => {};
  const held = new Promise(r => { release = r; });
  await page.route('**/js/solver-worker.js', async route => { await held; await route.continue(); });
  await page.goto(BASE + '?' + SMALL_SWEEP);
  await page.waitForFunction(() => window.vitreousTest && document.getElementById('headline'), null, { timeout: 60000 });
  const read = () => page.evaluate(() => ({
    source: document.getElementById('headline').dataset.source, headline: document.getElementById('headline').textContent,
    margin: (document.getElementById('margin') || { textContent: '' }).textContent, live: document.getElementById('verdict-live').textContent,
    drawer: document.getElementById('drawer-verdict').textContent,
  }));
  const early = await read();
  const before = await page.evaluate(() => ({ ready: window.vitreousTest.ready, solvers: window.vitreousTest.stats.solversCreated }));
  assert.deepEqual(before, { ready: false, solvers: 0 }, 'no basis built yet, no figure drawn');
  assert.equal(early.source, 'table', early.headline);
  assert.match(early.headline, table.propagates ? /^Grows — 2\.60 mm at 20°/ : /^Does not grow — 2\.60 mm at 20°/, early.headline);
  assert.ok(early.headline.includes(`γ_cr = ${Number((table.critical_bond_energy_j_m2 * 1e3).toPrecision(3))} mJ/m²`), `the table's γ_cr in ${early.headline}`);
  assert.ok(early.headline.includes(`is ${Number((100 * table.g_max_j_m2 / table.critical_j_m2).toPrecision(2))} % of 4γ`), `the table's margin in ${early.headline}`);
  assert.match(early.live, /^(Grows|Does not grow): 2\.60 mm at 20°\.$/, early.live);
  release();
  await whenReady(page);
  await settled(page);
  const live = await read();
  assert.equal(live.source, 'live');
  assert.deepEqual({ ...live, source: 'table' }, early, 'the live answer says what the table said, to the digits shown');
  noProblems(problems, 'precomputed verdict');
  await page.close();
});

test('a precomputed verdict that the solver contradicts is reported, and a damaged verdicts file only means waiting for the live answer', async () => {
  const verdicts = await (await fetch(new URL('data/verdicts.json', BASE))).json();
  const stale = structuredClone(verdicts);
  for (const c of stale.models.physical.cases) c.g_max_j_m2 *= 1.5;
  const damaged = { schema: 1, models: { physical: { inputs: verdicts.models.physical.inputs, cases: [{ detachment: 0.236, amplitude_deg: 20, g_max_j_m2: 'NaN' }] } } };
  for (const [file, expected] of [[stale, /verdicts\.json disagrees with the solver for physical at δ 0\.236, 20°/], [damaged, null]]) {
    const page = await browser.context.newPage();
    const problems = watch(page);
    await page.route('**/data/verdicts.json', r => r.fulfill({ contentType: 'application/json', body: JSON.stringify(file) }));
    /** @type {string[]} */
    const sources = [];
    await page.exposeFunction('__source', (/** @type {string} */ s) => sources.push(s));
    await page.addInitScript(() => new MutationObserver(() => { const h = document.getElementById('headline'); if (h) window.__source(h.dataset.source); }).observe(document, { childList: true, subtree: true }));
    await page.goto(BASE + '?' + SMALL_SWEEP);
    await whenReady(page);
    await settled(page);
    if (expected) {
      assert.ok(sources.includes('table'), 'the stale verdict was shown first');
      assert.equal(problems.length, 1, problems.join('\n'));
      assert.match(problems[0], expected);
    } else {
      assert.ok(!sources.includes('table'), 'a damaged case is not shown');
      noProblems(problems, 'damaged verdicts file');
    }
    await page.close();
  }
});

test('one short live region announces the verdict once per what-if; the card is not live', async () => {
  const { page, problems } = await openPage(browser, SMALL_SWEEP);
  await settled(page);
  const state = () => page.evaluate(() => ({ live: document.getElementById('verdict-live').textContent, cardLive: document.getElementById('summary').getAttribute('aria-live'), lead: document.querySelector('#headline .lead').textContent }));
  const s0 = await state();
  assert.equal(s0.cardLive, null, 'the card is not a live region');
  assert.match(s0.live, /^(Grows|Does not grow|Uncertain[^:]*): \d+\.\d\d mm at [\d.]+°\.$/, s0.live);
  assert.ok(s0.live.startsWith(s0.lead), `${s0.live} / ${s0.lead}`);
  // a preset click rewrites the card several times; the live region changes once
  await page.evaluate(() => { window.__liveChanges = 0; new MutationObserver(() => window.__liveChanges++).observe(document.getElementById('verdict-live'), { childList: true, characterData: true, subtree: true }); });
  const n = await perfCount(page);
  await page.click('#delta-presets [data-delta="0.436"]');
  await waitUpdate(page, n);
  await settled(page);
  const s1 = await state();
  assert.notEqual(s1.live, s0.live, 'the new case is announced');
  assert.equal(await page.evaluate(() => window.__liveChanges), 1, 'announced once');
  noProblems(problems, 'live region');
  await page.close();
});

test('a what-if in the bond energy, the damping, its law, the saccade onset or both moduli together builds no basis: the cached ones adopt it', async () => {
  const { page, problems } = await openPage(browser, SMALL_SWEEP + '&model=fe');
  await settled(page);
  await page.click('#advanced summary');
  const read = () => page.evaluate(() => ({ stats: window.vitreousTest.stats, energy: window.vitreousTest.answers().find(a => a.model === 'fe') }));
  const before = await read();
  for (const [id, value, changes] of [['#adv-bond_energy_j_m2', '0.001', 'critical_j_m2'], ['#adv-damping', '0.2', 'g_max_j_m2'], ['#adv-saccade_onset', 'smooth', 'g_max_j_m2'], ['#adv-damping_law', 'sls', 'g_max_j_m2']]) {
    const n = await perfCount(page);
    const prev = await read();
    if (id.endsWith('_onset') || id.endsWith('_law')) await page.selectOption(id, value); else await setValue(page, id, value);
    await waitUpdate(page, n);
    await settled(page);
    const now = await read();
    assert.deepEqual([now.stats.solversCreated, now.stats.workerBuilds], [before.stats.solversCreated, before.stats.workerBuilds], `${id} = ${value}: no basis built`);
    assert.notEqual(now.energy[changes], prev.energy[changes], `${id} = ${value}: ${changes} follows`);
  }
  // A modulus preset scales Ḡ₁ and, following it, Ḡ₂: the finite-element bases are rescaled in their
  // workers (ω ∝ √G), not rebuilt; the seed's models, a millisecond each, rebuild on the main thread.
  const n = await perfCount(page);
  const prev = await read();
  await page.click('[data-preset-for="adv-shear_modulus_pa"][data-value="2.8"]');
  await waitUpdate(page, n);
  await settled(page);
  const now = await read();
  assert.equal(now.stats.workerBuilds, before.stats.workerBuilds, 'Ḡ = 2.8 Pa: no finite-element basis built');
  assert.notEqual(now.energy.g_max_j_m2, prev.energy.g_max_j_m2, 'Ḡ = 2.8 Pa: G max follows');
  noProblems(problems, 'adopt');
  await page.close();
});

test('a new γ re-thresholds the G max table the page has: no basis, no sweep, the A_cr a fresh load with that γ gives', async () => {
  // fe's path comes from its precomputed table, the constrained model's from a live sweep
  const query = SMALL_SWEEP + '&model=fe,constrained', gamma = '0.0002';
  const read = page => page.evaluate(() => {
    const c = window.vitreousTest.chart('threshold');
    return {
      stats: window.vitreousTest.stats, sweep: document.body.dataset.sweep, labels: c.labels,
      // at display precision (the chart's read-out and the CSV give 3 significant digits)
      path: c.data.slice(1).map(s => s.map(y => (Number.isFinite(y) ? Number(y.toPrecision(3)) : null))),
      // "A_cr here" of the shown models, which lead the card
      here: [...document.querySelectorAll('#summary section.answer')].slice(0, 2).map(s => `${s.querySelector('h3').textContent}: ${[...s.querySelectorAll('dt')].find(dt => /A_cr/.test(dt.textContent))?.nextElementSibling?.textContent}`),
    };
  });
  // every answer of the card in (its bases built: none is left to count as built by the γ change)
  const answered = (page, timeout) => page.waitForFunction(() => document.body.dataset.sweep === 'done'
    && !/computing/.test(document.getElementById('summary').textContent)
    && [...document.querySelectorAll('#summary section.answer')].slice(0, 2).every(s => [...s.querySelectorAll('dd')].some(d => /°/.test(d.textContent) && !/refining/.test(d.textContent))), null, { timeout });
  const { page, problems } = await openPage(browser, query);
  await answered(page, 120000);
  const before = await read(page);
  await page.click('#advanced summary');
  const n = await perfCount(page);
  await setValue(page, '#adv-bond_energy_j_m2', gamma);
  await waitUpdate(page, n);
  // instant: the card's text follows in the update's next task, with no build or sweep to wait for
  await page.waitForFunction(h => JSON.stringify([...document.querySelectorAll('#summary section.answer')].slice(0, 2).map(s => s.textContent)) !== h, JSON.stringify(before.here), { timeout: 1000 }).catch(() => {});
  const now = await read(page);
  await page.waitForTimeout(1000); // longer than a sweep's 0.5 s start delay: one would have started by now
  const later = await read(page);
  assert.deepEqual([later.stats.solversCreated, later.stats.workerBuilds, later.stats.sweepsStarted], [before.stats.solversCreated, before.stats.workerBuilds, before.stats.sweepsStarted], 'γ = ' + gamma + ': no basis built, no sweep started');
  assert.equal(later.sweep, 'done');
  assert.notDeepEqual(now.path, before.path, 'the threshold path follows γ');
  assert.notEqual(now.here[0], before.here[0], 'the converged model\'s A_cr here follows γ');
  assert.ok(now.here.every(h => !/computing/.test(h)), `A_cr here is final at once: ${now.here.join(' | ')}`);
  assert.ok(now.path.flat().some(Number.isFinite), 'the new γ has critical amplitudes in 10°–50°');
  assert.deepEqual(later.path, now.path);
  // a fresh load with that γ in its link: its own sweep and rows, thresholded there
  const fresh = await openPage(browser, query + '&gamma=' + gamma);
  await answered(fresh.page, 120000);
  const f = await read(fresh.page);
  assert.deepEqual({ labels: f.labels, path: f.path, here: f.here }, { labels: now.labels, path: now.path, here: now.here }, 'the same A_cr as a fresh load');
  console.log(`# γ ${gamma}: A_cr here ${now.here.join(' | ')}`);
  noProblems(problems, 'γ re-threshold');
  noProblems(fresh.problems, 'γ fresh load');
  await page.close();
  await fresh.page.close();
});

test('the shear modulus presets set Ḡ₁ (and Ḡ₂ with it), each with its source', async () => {
  const { page, problems } = await openPage(browser, SMALL_SWEEP);
  await page.click('#advanced summary');
  const buttons = await page.$$eval('[data-preset-for="adv-shear_modulus_pa"]', bs => bs.map(b => ({ text: b.textContent, title: b.title })));
  assert.ok(buttons.length >= 3 && buttons.every(b => /\d{4}/.test(b.title)), JSON.stringify(buttons));
  const n = await perfCount(page);
  await page.click('[data-preset-for="adv-shear_modulus_pa"][data-value="2.8"]');
  await waitUpdate(page, n);
  const inputs = await page.evaluate(() => window.vitreousTest.state().inputs);
  assert.deepEqual([inputs.shear_modulus_pa, inputs.detached_shear_modulus_pa], [2.8, 2.8], 'porcine: Ḡ₁ and, following it, Ḡ₂');
  assert.equal(await page.$eval('#adv-shear_modulus_pa', e => e.value), '2.8');
  noProblems(problems, 'presets');
  await page.close();
});

test('a link sets the smooth onset: the control, the inputs and the saccade follow it', async () => {
  const { page, problems } = await openPage(browser, SMALL_SWEEP + '&onset=smooth');
  const r = await page.evaluate(() => ({ control: document.getElementById('adv-saccade_onset').value, inputs: window.vitreousTest.state().inputs.saccade_onset, caption: document.getElementById('saccade-caption').textContent }));
  assert.deepEqual([r.control, r.inputs], ['smooth', 'smooth']);
  // the symmetric minimum-jerk motion: peak 1.875 A/ts at half the duration (20°: 500 °/s at 37.5 of 75 ms)
  assert.match(r.caption, /peak velocity 500 °\/s at 50 % of the saccade.s duration \(37\.5 of 75 ms\)/, r.caption);
  noProblems(problems, 'smooth onset');
  await page.close();
});

test('the page says where the saccade law’s peak velocity falls with amplitude, from the solver’s own caveat', async () => {
  for (const [A, falls] of [[20, false], [47, true]]) {
    const { page, problems } = await openPage(browser, `${SMALL_SWEEP}&A=${A}`);
    const warn = await page.evaluate(() => ({ hidden: document.getElementById('amp-warn').hidden, text: document.getElementById('amp-warn').textContent }));
    assert.equal(!warn.hidden, falls, `A = ${A}°: ${warn.text}`);
    if (falls) assert.match(warn.text, /peak velocity \(524 °\/s\) falls as the amplitude grows/);
    noProblems(problems, `amplitude ${A}`);
    await page.close();
  }
});

test('inputs the converged model refuses give the seed’s verdict with the refusal, not a busy word', async () => {
  // ?d0=9.9: the lens distance is outside the mesh's 30–70 % of R̄, the seed's models still answer;
  // the headline read "Computing the converged model… — Finite elements: lens_distance_mm: …" for ever
  // (shown: the seed's model, which takes the lens distance; a link refuses a value the shown model cannot use)
  const { page, problems } = await openPage(browser, SMALL_SWEEP + '&model=constrained&d0=9.9');
  await settled(page);
  const headline = await page.evaluate(() => ({ text: window.vitreousTest.headline(), pending: document.getElementById('headline').classList.contains('pending') }));
  assert.ok(!headline.pending, `the headline is not pending: ${headline.text}`);
  assert.match(headline.text, /^(Grows|Does not grow|Uncertain)/, headline.text);
  assert.match(headline.text, /cannot answer: lens_distance_mm: .*lens distance from 3\.3 to 7\.7 mm/, headline.text);
  noProblems(problems, 'refused converged model');
  await page.close();
});

test('Ḡ₂ follows Ḡ₁ unless given, in a link and in the controls, as on the command line', async () => {
  // the CLI: `--shear-modulus 20` alone gives Ḡ₂ = 20 (tests/cli.rs); a link with G1 alone, the same
  const { page, problems } = await openPage(browser, SMALL_SWEEP + '&G1=20');
  assert.equal(await page.evaluate(() => window.vitreousTest.inputs().detached_shear_modulus_pa), 20, 'a link with G1 only');
  // (a link that sets an advanced input opens that panel already)
  await page.$eval('#advanced', d => { /** @type {HTMLDetailsElement} */ (d).open = true; });
  let n = await perfCount(page);
  await setValue(page, '#adv-shear_modulus_pa', 15);
  await waitUpdate(page, n);
  assert.equal(await page.evaluate(() => window.vitreousTest.inputs().detached_shear_modulus_pa), 15, 'Ḡ₁ typed: Ḡ₂ follows');
  assert.equal(await page.$eval('#adv-detached_shear_modulus_pa', e => Number(e.value)), 15, 'and its control shows it');
  n = await perfCount(page);
  await setValue(page, '#adv-detached_shear_modulus_pa', 7);
  await setValue(page, '#adv-shear_modulus_pa', 12);
  await waitUpdate(page, n);
  assert.equal(await page.evaluate(() => window.vitreousTest.inputs().detached_shear_modulus_pa), 7, 'a Ḡ₂ of its own stays');
  const linked = await openPage(browser, SMALL_SWEEP + '&G1=20&G2=5');
  assert.equal(await linked.page.evaluate(() => window.vitreousTest.inputs().detached_shear_modulus_pa), 5, 'a link giving both');
  noProblems(problems, 'follow');
  noProblems(linked.problems, 'follow, both given');
  await linked.page.close();
  await page.close();
});

test('the field canvas shows the eye outline and a non-uniform field', async () => {
  const { page, problems } = await openPage(browser, SMALL_SWEEP);
  const st = await canvasStats(page, eyePlot);
  // the outline and labels are dark; the heat map covers many distinct colours
  assert.ok(st.dark > 500, `dark outline pixels: ${st.dark}`);
  assert.ok(st.distinctColours > 30, `distinct heat-map colours: ${st.distinctColours}`);
  const f = await page.evaluate(() => {
    const e = window.vitreousTest.eye(0);
    let lo = Infinity, hi = -Infinity, n = 0;
    // the hover read-out's value under every pixel of the plot
    for (let y = 0; y < e.plotCss.height; y++) {
      for (let x = 0; x < e.plotCss.width; x++) {
        const [mx, my] = e.posToMm(x, y);
        const val = e.valueAt(mx, my);
        if (val === val) { n++; lo = Math.min(lo, val); hi = Math.max(hi, val); }
      }
    }
    return { lo, hi, n, min: e.min, max: e.max, outline: e.outline };
  });
  assert.ok(f.n > 10000, `raster pixels inside the eye: ${f.n}`);
  assert.ok(f.hi > f.lo, `field is not uniform: ${f.lo}…${f.hi}`);
  assert.ok(f.max > f.min);
  assert.ok(f.outline > 10, 'geometry outline has points');
  // hover read-out shows the value under the cursor (once every answer is in: the card above
  // the eye grows when the converged verdict replaces "computing…", moving the plot under the
  // pointer)
  await settled(page);
  await (await page.$(eyePlot)).scrollIntoViewIfNeeded();
  const box = await (await page.$(eyePlot)).boundingBox();
  await page.mouse.move(box.x + box.width * 0.4, box.y + box.height * 0.4);
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.5, { steps: 5 });
  // The read-out follows the cursor in a frame or two; a loaded machine may take longer than a
  // fixed wait (a 100 ms wait failed once under load), so wait for it, then check it.
  const readout = /x = .* mm, y = .* mm/;
  await page.waitForFunction(source => new RegExp(source).test(document.querySelector('#eye-views .readout')?.textContent ?? ''), readout.source, { timeout: 5000 }).catch(() => {});
  assert.match(await page.$eval('#eye-views .readout', e => e.textContent), readout);
  await (await page.$('#card-eye')).screenshot({ path: `${process.env.E2E_SCREENSHOTS || 'target/e2e-screenshots'}/02-eye-section.png` });
  noProblems(problems, 'field');
  await page.close();
});

test('changing the amplitude changes the energy-release plot without recomputing modes', async () => {
  const { page, problems } = await openPage(browser, SMALL_SWEEP);
  // measure on a quiet machine: the sweep worker done
  await page.waitForFunction(() => document.body.dataset.sweep === 'done', null, { timeout: 120000 });
  await page.waitForTimeout(3000);
  const before = await energyData(page);
  const px0 = await canvasStats(page, '#plot-energy');
  const solvers0 = await page.evaluate(() => window.vitreousTest.stats.solversCreated);
  const times = [];
  for (const A of [40, 25, 45, 15, 35, 30, 45]) {
    const n = await perfCount(page);
    await setValue(page, '#amp', A);
    await waitUpdate(page, n);
    times.push(await page.evaluate(() => window.vitreousTest.last));
    await page.waitForTimeout(300);
  }
  const after = await energyData(page);
  assert.notDeepEqual(after, before, 'energy release data changed');
  const px1 = await canvasStats(page, '#plot-energy');
  assert.notEqual(px1.hash, px0.hash, 'energy release pixels changed');
  assert.equal(await page.evaluate(() => window.vitreousTest.stats.solversCreated), solvers0, 'no new Solver for an amplitude change');
  for (const t of times) assert.equal(t.level, 2, 'amplitude-level update');
  const median = a => a.slice().sort((x, y) => x - y)[a.length >> 1];
  const withDraw = times.map(t => t.msWithDraw);
  console.log(`# redraw after amplitude change: median ${median(withDraw).toFixed(1)} ms, max ${Math.max(...withDraw).toFixed(1)} ms incl. chart drawing (all: ${withDraw.map(x => x.toFixed(0)).join(', ')}; synchronous part median ${median(times.map(t => t.ms)).toFixed(1)} ms); breakdown of the last: ${JSON.stringify(Object.fromEntries(Object.entries(times.at(-1).marks).map(([k, x]) => [k, +x.toFixed(1)])))}; load average ${(await import('node:os')).loadavg()[0].toFixed(1)} on ${(await import('node:os')).cpus().length} cores`);
  // the range slider moves too, and the time slider redraws at the cheapest level
  assert.equal(await page.$eval('#amp-range', e => e.value), '45');
  const n = await perfCount(page);
  await page.$eval('#time-range', e => { e.value = '300'; e.dispatchEvent(new Event('input', { bubbles: true })); });
  await waitUpdate(page, n);
  const tl = await page.evaluate(() => window.vitreousTest.last);
  assert.equal(tl.level, 1);
  console.log(`# redraw after time change: ${tl.msWithDraw.toFixed(1)} ms incl. drawing`);
  await shot(page, '03-amplitude-45', { fullPage: true });
  noProblems(problems, 'amplitude');
  await page.close();
});

test('a fast drag of the amplitude: every update shows the inputs of its own answers, and the last one the slider\'s', async () => {
  // fe computes in a worker: the slider moves on while an update waits for its answer (the
  // inputs on screen once named the newest amplitude beside an older answer, and the card then
  // reported a precomputed verdict as contradicted)
  const { page, problems } = await openPage(browser, 'model=fe&' + SMALL_SWEEP);
  await page.waitForFunction(() => document.body.dataset.sweep === 'done', null, { timeout: 120000 });
  await page.waitForTimeout(1500);
  const seen = await page.evaluate(async () => {
    const hook = window.vitreousTest, el = document.getElementById('amp-range');
    const out = [];
    let count = hook.count, dragging = true;
    const watch = () => {
      if (hook.count !== count) {
        count = hook.count;
        const angle = hook.chart('saccade').data[1].filter(Number.isFinite);
        out.push({ shown: hook.inputs().amplitude_deg, reached: Math.max(...angle) });
      }
      if (dragging || out.length === 0 || out.at(-1).shown !== 44) requestAnimationFrame(watch);
    };
    requestAnimationFrame(watch);
    for (let A = 20; A <= 44; A++) { el.value = String(A); el.dispatchEvent(new Event('input', { bubbles: true })); await new Promise(r => setTimeout(r, 4)); }
    el.dispatchEvent(new Event('change', { bubbles: true }));
    dragging = false;
    const t0 = performance.now();
    while (performance.now() - t0 < 10000 && !(out.length && out.at(-1).shown === 44)) await new Promise(r => setTimeout(r, 50));
    return out;
  });
  assert.ok(seen.length >= 2, `updates during the drag: ${seen.length}`);
  for (const s of seen) assert.ok(Math.abs(s.reached - s.shown) <= 1e-6 * s.shown, `the saccade drawn reaches ${s.reached}° where the inputs shown say ${s.shown}°`);
  assert.equal(seen.at(-1).shown, 44, 'the last update is the slider\'s amplitude');
  await page.waitForTimeout(1000);
  noProblems(problems, 'fast drag');
  await page.close();
});

test('the physical configuration\'s basis is built by two workers, one family each, and answers as one Solver built at once; without the second family the build solves it itself', async () => {
  const { page, problems } = await openPage(browser, SMALL_SWEEP + '&A=20&delta=0.3');
  await settled(page);
  const r = await page.evaluate(async () => {
    const h = window.vitreousTest;
    const inputs = h.inputs();
    const physical = h.answers().find(a => a.model === 'physical');
    const v = await import('./pkg/vitreous.js');
    const model = v.configure({ ...inputs, model: 'fe' }, 'physical');
    const whole = new v.Solver(model);
    const g = whole.energyRelease(20).g_max_j_m2;
    whole.free();
    // the worker's protocol with a second family that never came (the helper failed): it solves it
    const w = new Worker(new URL('js/solver-worker.js', location.href), { type: 'module' });
    const reply = type => new Promise(resolve => { const on = ev => { if (ev.data.type === type || ev.data.type === 'error') { w.removeEventListener('message', on); resolve(ev.data); } }; w.addEventListener('message', on); });
    const built = reply('built');
    w.postMessage({ type: 'build', id: 1, module: null, inputs: model, split: true });
    w.postMessage({ type: 'family', id: 2, other: null });
    const b = await built;
    const energy = reply('energy');
    w.postMessage({ type: 'energy', id: 3, amplitude_deg: 20 });
    const e = await energy;
    w.terminate();
    return { handed: h.stats.familiesHandedOver, shown: physical && physical.g_max_j_m2, whole: g, alone: e.energy ? e.energy.g_max_j_m2 : e.error, built: b.type, handedOver: b.handedOver };
  });
  assert.ok(r.handed >= 1, `a build took its second family from another worker: ${r.handed}`);
  assert.equal(r.shown, r.whole, 'the split build\'s G max is the one-Solver build\'s to the last bit');
  assert.equal(r.built, 'built');
  assert.equal(r.handedOver, false, 'the fallback build solved the second family itself');
  assert.equal(r.alone, r.whole, 'without the second family the build solves it: the same G max');
  noProblems(problems, 'split build');
  await page.close();
});

test('a step of the amplitude slider takes the answer its worker computed ahead, the same as a fresh page\'s, and never one for other inputs', async () => {
  // the physical configuration (the default model) computes in a worker, which computes the
  // slider's neighbouring steps while the page is still (WorkerBackend.speculate)
  const shown = page => page.evaluate(() => {
    const h = window.vitreousTest;
    return { A: h.inputs().amplitude_deg, energy: Array.from(h.chart('energy').data[1]), traction: Array.from(h.chart('traction').data[1] || []) };
  });
  const fresh = async query => {
    const { page, problems } = await openPage(browser, SMALL_SWEEP + '&' + query);
    const r = { ...(await shown(page)), eye: (await canvasStats(page, eyePlot)).hash };
    noProblems(problems, 'fresh page ' + query);
    await page.close();
    return r;
  };
  const { page, problems } = await openPage(browser, SMALL_SWEEP + '&A=20');
  // until the workers have computed ahead what they will: no new speculation for a second
  // (under load an update's frames can come later than its speculation, so no count is awaited)
  const aheadDone = async () => {
    let seen = -1;
    for (const t0 = Date.now(); Date.now() - t0 < 30000;) {
      const now = await page.evaluate(() => window.vitreousTest.stats.speculated);
      if (now === seen && now > 0) return;
      seen = now;
      await page.waitForTimeout(1000);
    }
    throw new Error('the workers went on speculating for 30 s');
  };
  const step = async () => {
    await settled(page); // the card's other models' bases built
    await aheadDone();
    const before = await page.evaluate(() => window.vitreousTest.stats);
    const n = await perfCount(page);
    await page.focus('#amp-range');
    await page.keyboard.press('ArrowRight');
    await waitUpdate(page, n);
    const after = await page.evaluate(() => window.vitreousTest.stats);
    await page.waitForTimeout(500);
    return { ...(await shown(page)), eye: (await canvasStats(page, eyePlot)).hash, hit: after.speculationHits - before.speculationHits, built: after.solversCreated - before.solversCreated };
  };
  const first = await step();
  assert.equal(first.A, 20.5, 'one step of 0.5°');
  assert.equal(first.hit, 1, 'the step found its amplitude computed ahead');
  assert.equal(first.built, 0, 'no basis built');
  const ref = await fresh('A=20.5');
  assert.deepEqual(first.energy, ref.energy, 'G(t) as a fresh page computes it');
  assert.deepEqual(first.traction, ref.traction, 'the tractions as a fresh page computes them');
  assert.equal(first.eye, ref.eye, 'the eye section as a fresh page draws it');
  // a what-if of the same basis (the damping): what was computed ahead for the old damping is dropped
  const m = await perfCount(page);
  await page.click('#advanced summary');
  await setValue(page, '#adv-damping', 0.5);
  await waitUpdate(page, m);
  const second = await step();
  assert.equal(second.A, 21);
  const ref2 = await fresh('A=21&mu=0.5');
  assert.deepEqual(second.energy, ref2.energy, 'G(t) for the new damping');
  assert.equal(second.eye, ref2.eye, 'the eye section for the new damping');
  // a new basis (δ): its worker is busy with the card's G max row when the speculation is due,
  // and computes the steps once it is free
  const k = await perfCount(page);
  await page.evaluate(() => window.vitreousTest.apply('n=5&A=21&mu=0.5&delta=0.3'));
  await waitUpdate(page, k);
  const third = await step();
  assert.equal(third.A, 21.5);
  assert.equal(third.hit, 1, 'after a new basis the step too was computed ahead');
  noProblems(problems, 'slider steps');
  await page.close();
});

test('a new amplitude moves the current-point markers and repaints only the charts whose data changed', async () => {
  const { page, problems } = await openPage(browser, SMALL_SWEEP + '&A=30');
  await page.waitForFunction(() => document.body.dataset.sweep === 'done', null, { timeout: 120000 });
  await page.waitForFunction(() => /Predicted progression/.test(document.getElementById('progression-text').textContent), null, { timeout: 60000 });
  // count each chart's repaints (the hook's draws) and keep its canvas to see none is replaced
  const NAMES = ['saccade', 'modal', 'energy', 'freq', 'gmax', 'threshold'];
  const draws = () => page.evaluate(names => Object.fromEntries(names.map(k => [k, window.vitreousTest.chart(k).draws])), NAMES);
  await page.evaluate(names => { window.__layers = Object.fromEntries(names.map(k => [k, window.vitreousTest.chart(k).layer])); }, NAMES);
  let d0 = await draws();
  const layer = k => canvasStats(page, `#plot-${k} canvas.layer`);
  const layers0 = { freq: await layer('freq'), gmax: await layer('gmax'), threshold: await layer('threshold') };
  let n = await perfCount(page);
  await setValue(page, '#amp', 45);
  await waitUpdate(page, n);
  const d1 = await draws();
  for (const k of ['freq', 'gmax', 'threshold']) {
    assert.equal(d1[k] - d0[k], 0, `${k}: uPlot not repainted (its data did not change)`);
    assert.ok(await page.evaluate(k => window.__layers[k] === window.vitreousTest.chart(k).layer, k), `${k}: same chart`);
  }
  for (const k of ['saccade', 'modal', 'energy']) assert.ok(d1[k] > d0[k], `${k}: repainted with its new data`);
  assert.equal((await layer('freq')).hash, layers0.freq.hash, 'the frequencies do not depend on the amplitude');
  assert.notEqual((await layer('gmax')).hash, layers0.gmax.hash, 'G max marker moved');
  assert.notEqual((await layer('threshold')).hash, layers0.threshold.hash, 'threshold marker moved');
  // the "now" marker's ring (radius 8 px) sits at the new amplitude, nothing at the old one, and the PNG export has it
  const ring = await page.evaluate(() => {
    const h = window.vitreousTest, c = h.chart('threshold');
    const d = h.inputs().detachment;
    const at = (canvas, A) => { const [x, y] = c.valToPx(d, A); return Array.from(canvas.getContext('2d').getImageData(Math.round(x + 8 * devicePixelRatio), Math.round(y), 1, 1).data); };
    // the PNG export (3×) has the marker too: its pixels around the marker's place
    const png = c.pngCanvas(1);
    return { now: at(c.layer, 45), before: at(c.layer, 30), pngDark: (() => { const { data } = png.getContext('2d').getImageData(0, 0, png.width, png.height); let n = 0; for (let i = 0; i < data.length; i += 4) if (data[i + 3] > 200 && Math.max(data[i], data[i + 1], data[i + 2]) < 60) n++; return n; })() };
  });
  const dark = ([r, g, b, a]) => a > 200 && Math.max(r, g, b) < 80;
  assert.ok(dark(ring.now), `marker ring at A = 45°: ${ring.now}`);
  assert.equal(ring.before[3], 0, `nothing left at A = 30°: ${ring.before}`);
  assert.ok(ring.pngDark > 100, `the PNG export has dark marks: ${ring.pngDark}`);
  // above 50° the threshold chart rescales so that the marker stays on the plot
  n = await perfCount(page);
  await setValue(page, '#amp', 60);
  await waitUpdate(page, n);
  const top = await page.evaluate(() => window.vitreousTest.chart('threshold').yMax);
  assert.ok(top >= 65, `threshold y-range reaches A + 5 = 65°: ${top}`);
  n = await perfCount(page);
  await setValue(page, '#amp', 45);
  await waitUpdate(page, n);
  // a new time moves the time lines only
  d0 = await draws();
  const timeLayers0 = { saccade: await layer('saccade'), modal: await layer('modal'), energy: await layer('energy') };
  n = await perfCount(page);
  await page.$eval('#time-range', e => { e.value = '300'; e.dispatchEvent(new Event('input', { bubbles: true })); });
  await waitUpdate(page, n);
  const d2 = await draws();
  for (const k of NAMES) assert.equal(d2[k] - d0[k], 0, `${k}: no uPlot repaint for a new time`);
  for (const k of ['saccade', 'modal', 'energy']) assert.notEqual((await layer(k)).hash, timeLayers0[k].hash, `${k}: time line moved`);
  noProblems(problems, 'markers');
  await page.close();
});

test('switching the model changes the field', async () => {
  const { page, problems } = await openPage(browser, SMALL_SWEEP + '&t=40');
  const fieldOf = () => page.evaluate(() => window.vitreousTest.eye(0).values);
  const c0 = await fieldOf();
  const h0 = (await canvasStats(page, eyePlot)).hash;
  let n = await perfCount(page);
  await page.check('input[name=model][value=full]');
  await waitUpdate(page, n);
  const c1 = await fieldOf();
  assert.notDeepEqual(c1, c0, 'field values differ between constrained and full');
  assert.notEqual((await canvasStats(page, eyePlot)).hash, h0, 'heat map pixels differ');
  await (await page.$('#card-eye')).screenshot({ path: `${process.env.E2E_SCREENSHOTS || 'target/e2e-screenshots'}/04-eye-full-model.png` });
  n = await perfCount(page);
  await page.check('input[name=model][value=constrained]');
  await waitUpdate(page, n);
  n = await perfCount(page);
  await page.selectOption('#compare', 'full');
  await waitUpdate(page, n);
  assert.equal(await page.$$eval('#eye-views .eye-view', els => els.length), 2, 'two eye sections side by side');
  const titles = await page.$$eval('#eye-views .eye-title', els => els.map(e => e.textContent));
  assert.match(titles[0], /Constrained/); assert.match(titles[1], /Full/);
  await (await page.$('#card-eye')).screenshot({ path: `${process.env.E2E_SCREENSHOTS || 'target/e2e-screenshots'}/05-eye-both-models.png` });
  // a mode shape through the mode selector
  n = await perfCount(page);
  await page.selectOption('#show', 'mode1');
  await waitUpdate(page, n);
  assert.match(await page.$eval('#eye-views .eye-title', e => e.textContent), /mode 1/);
  await (await page.$('#card-eye')).screenshot({ path: `${process.env.E2E_SCREENSHOTS || 'target/e2e-screenshots'}/06-mode-shape.png` });
  noProblems(problems, 'model');
  await page.close();
});

test('the time scrubber plays through and after the saccade', async () => {
  const { page, problems } = await openPage(browser, SMALL_SWEEP + '&t=0');
  await settled(page); // the result card's converged models are built first, in their workers
  const solvers0 = await page.evaluate(() => window.vitreousTest.stats.solversCreated);
  const t0 = await page.$eval('#time', e => Number(e.value));
  await page.selectOption('#speed', '1');
  await page.click('#play');
  assert.equal(await page.$eval('#play', e => e.getAttribute('aria-pressed')), 'true');
  // (the time is read while it plays: playback loops, so at the moment it is paused it may just
  // have wrapped round to 0 — seen once on a loaded machine)
  await page.waitForFunction(t => Number(document.getElementById('time').value) > t, t0, { timeout: 20000 });
  await page.waitForFunction(() => /after the saccade/.test(document.getElementById('time-phase').textContent), null, { timeout: 20000 });
  await page.click('#play');
  assert.equal(await page.evaluate(() => window.vitreousTest.stats.solversCreated), solvers0, 'playing does not recompute modes');
  const timeUpdates = await page.evaluate(() => window.vitreousTest.updates.filter(u => u.level === 1 && u.msWithDraw !== undefined).map(u => u.msWithDraw));
  const mean = timeUpdates.reduce((a, b) => a + b, 0) / timeUpdates.length;
  console.log(`# playback: ${timeUpdates.length} frames, mean redraw ${mean.toFixed(1)} ms, max ${Math.max(...timeUpdates).toFixed(1)} ms`);
  // holding the colour scale keeps the bar's limits while the time moves
  const nh = await perfCount(page);
  await page.check('#hold');
  await waitUpdate(page, nh);
  const lim0 = await page.evaluate(() => window.vitreousTest.eye(0).limits);
  const n = await perfCount(page);
  await page.$eval('#time-range', e => { e.value = '900'; e.dispatchEvent(new Event('input', { bubbles: true })); });
  await waitUpdate(page, n);
  assert.deepEqual(await page.evaluate(() => window.vitreousTest.eye(0).limits), lim0);
  await (await page.$('#card-eye')).screenshot({ path: `${process.env.E2E_SCREENSHOTS || 'target/e2e-screenshots'}/15-after-saccade-held-scale.png` });
  noProblems(problems, 'play');
  await page.close();
});

test('an invalid value shows its message next to the field and no exception', async () => {
  const { page, problems } = await openPage(browser, SMALL_SWEEP);
  const before = await energyData(page);
  let n = await perfCount(page);
  await setValue(page, '#amp', 500);
  await page.waitForFunction(() => document.getElementById('err-amplitude_deg').textContent.length > 0, null, { timeout: 10000 });
  const msg = await page.$eval('#err-amplitude_deg', e => e.textContent);
  console.log(`# amplitude 500 → "${msg}"`);
  assert.equal(await page.$eval('#amp', e => e.getAttribute('aria-invalid')), 'true');
  assert.deepEqual(await energyData(page), before, 'the last good result stays');
  assert.equal(await page.evaluate(() => window.vitreousTest.count), n, 'no new result drawn');
  // every result card is marked as showing the last valid inputs; the note saying so is not dimmed
  const stale = await page.evaluate(() => {
    const cards = [...document.querySelectorAll('#views > .card')];
    let note = document.getElementById('stale-note'), opacity = 1;
    for (let e = note; e; e = e.parentElement) opacity *= Number(getComputedStyle(e).opacity);
    return { unmarked: cards.filter(c => !c.classList.contains('stale')).map(c => c.id), shown: !note.hidden, opacity };
  });
  assert.deepEqual(stale, { unmarked: [], shown: true, opacity: 1 }, 'stale cards and note');
  await shot(page, '07-invalid-amplitude');
  // text that is not a number
  await setValue(page, '#amp', '');
  await page.waitForFunction(() => /number/i.test(document.getElementById('err-amplitude_deg').textContent), null, { timeout: 10000 });
  // back to a valid value clears the message
  n = await perfCount(page);
  await setValue(page, '#amp', 30);
  await waitUpdate(page, n);
  assert.equal(await page.$eval('#err-amplitude_deg', e => e.textContent), '');
  assert.equal(await page.$$eval('#views > .card.stale', cs => cs.length), 0, 'nothing stale once valid');
  // an advanced parameter out of range: its message sits next to it
  await page.click('#advanced summary');
  await setValue(page, '#adv-poisson', 0.7);
  await page.waitForFunction(() => document.getElementById('err-poisson').textContent.length > 0, null, { timeout: 10000 });
  console.log(`# poisson 0.7 → "${await page.$eval('#err-poisson', e => e.textContent)}"`);
  await (await page.$('#adv-poisson')).scrollIntoViewIfNeeded();
  await (await page.$('#adv-poisson >> xpath=..')).screenshot({ path: `${process.env.E2E_SCREENSHOTS || 'target/e2e-screenshots'}/08-invalid-advanced.png` });
  // a detachment outside the geometry's range
  await setValue(page, '#adv-poisson', 0.49);
  await setValue(page, '#delta', 0.95);
  await page.waitForFunction(() => document.getElementById('err-detachment').textContent.length > 0, null, { timeout: 10000 });
  console.log(`# detachment 0.95 → "${await page.$eval('#err-detachment', e => e.textContent)}"`);
  noProblems(problems, 'invalid input');
  assert.deepEqual(await page.evaluate(() => window.vitreousTest.errors), []);
  await page.close();
});

test('the threshold path appears and the progress bar completes', async () => {
  // a live sweep (the seed's constrained model; the converged one's path comes from its precomputed table)
  const { page, problems } = await openPage(browser, SMALL_SWEEP + '&A=35&model=constrained');
  await page.waitForFunction(() => {
    const p = document.getElementById('sweep-progress');
    return p.max === 5 && p.value === p.max && document.body.dataset.sweep === 'done';
  }, null, { timeout: 120000 });
  const ms = await page.evaluate(() => window.vitreousTest.perf.sweepMs);
  console.log(`# sweep 5 δ × 9 amplitudes: ${ms.toFixed(0)} ms`);
  const th = await page.evaluate(() => {
    const c = window.vitreousTest.chart('threshold');
    return { x: c.data[0], ys: c.data.slice(1), labels: c.labels };
  });
  assert.equal(th.x.length, 5, 'one point per δ');
  const finite = th.ys.flat().filter(y => y !== null && Number.isFinite(y));
  assert.ok(finite.length > 0, 'some δ has a critical amplitude in 10°–50°');
  assert.ok(th.labels.some(l => /stable|unstable/.test(l)), 'stability is shown');
  const freq = await page.evaluate(() => window.vitreousTest.chart('freq').data[0].length);
  assert.equal(freq, 5, 'frequencies against δ from the same sweep');
  await page.waitForFunction(() => /Predicted progression/.test(document.getElementById('progression-text').textContent), null, { timeout: 60000 });
  await (await page.$('#card-threshold')).screenshot({ path: `${process.env.E2E_SCREENSHOTS || 'target/e2e-screenshots'}/09-threshold-path.png` });
  await (await page.$('#card-gmax')).screenshot({ path: `${process.env.E2E_SCREENSHOTS || 'target/e2e-screenshots'}/10-gmax.png` });
  await (await page.$('#card-freq')).screenshot({ path: `${process.env.E2E_SCREENSHOTS || 'target/e2e-screenshots'}/11-frequencies.png` });
  noProblems(problems, 'sweep');
  await page.close();
});

test('the converged models\' A_cr here is final within the sweep\'s measured time, after load and after a what-if; the path\'s rows show as they land', async () => {
  // R̄ off its default: no precomputed table, so the physical configuration's path (the shown model)
  // is a live sweep in parallel workers; then another Poisson ratio, a real basis change for every
  // converged model. fe and fe-vonly are on the card but not shown (no sweep of their own).
  const { page, problems } = await openPage(browser, 'n=10&R=11.5&gamma=0.0002', { waitReady: false });
  // In the page: from t0 (navigation, or the what-if) to the sweep's end and to the moment every
  // converged model's "A_cr here" on a card drawn for the current inputs is neither "computing…"
  // nor a "refining…" estimate; and the most rows the threshold chart drew while the sweep ran.
  const watchFinal = (p, whatIf) => p.evaluate(q => new Promise(resolve => {
    const t0 = q ? performance.now() : 0;
    const started = window.vitreousTest ? window.vitreousTest.stats.sweepsStarted : 0;
    const old = q ? JSON.stringify(window.vitreousTest.inputs()) : null;
    if (q) window.vitreousTest.apply(q);
    const out = { sweepAt: null, finalAt: null, sweepMs: null, texts: [], seen: [], partial: 0, total: 0, workers: 0 };
    const iv = setInterval(() => {
      const t = performance.now() - t0, hook = window.vitreousTest, card = document.getElementById('summary');
      if (!hook || !hook.ready) return;
      const sweep = hook.sweep, live = hook.stats.sweepsStarted > started;
      if (live && sweep.state === 'running' && sweep.done < sweep.total) {
        const drawn = hook.chart('threshold')?.data[0].length || 0;
        if (drawn < sweep.total) out.partial = Math.max(out.partial, drawn);
      }
      if (out.sweepAt === null && live && sweep.state === 'done') { out.sweepAt = t; out.sweepMs = hook.perf.sweepMs; out.total = sweep.total; out.workers = sweep.workers; }
      const now = JSON.stringify(hook.inputs()), current = now !== old && card.dataset.inputs === now;
      const texts = [...card.querySelectorAll('section.answer')].filter(s => /converged/.test(s.querySelector('h3').textContent))
        .map(s => [...s.querySelectorAll('dt')].find(dt => /A_cr/.test(dt.textContent))?.nextElementSibling?.textContent || 'computing…');
      if (current) for (const x of texts) if (!out.seen.includes(x)) out.seen.push(x);
      if (out.finalAt === null && current && texts.length >= 2 && texts.every(x => !/computing|refining/.test(x))) { out.finalAt = t; out.texts = texts; }
      if ((out.sweepAt !== null && out.finalAt !== null) || t > 90000) { clearInterval(iv); resolve(out); }
    }, 50);
  }), whatIf);
  for (const [what, q] of [['load', null], ['what-if ν = 0.45', 'n=10&R=11.5&nu=0.45&gamma=0.0002']]) {
    const r = await watchFinal(page, q);
    console.log(`# ${what}: converged A_cr here final after ${r.finalAt?.toFixed(0)} ms, sweep done after ${r.sweepAt?.toFixed(0)} ms (its own measure ${r.sweepMs?.toFixed(0)} ms; ${await page.$eval('#sweep-status', e => e.textContent)}); up to ${r.partial} of ${r.total} rows drawn while it ran; ${r.texts.join(' | ')}`);
    console.log(`#   texts seen: ${r.seen.join(' | ')}`);
    assert.ok(r.sweepAt !== null, `${what}: the sweep finished`);
    assert.ok(r.workers >= 1, `${what}: the sweep ran in workers (${r.workers})`);
    assert.ok(r.partial > 0, `${what}: the path drew rows before the sweep was done`);
    assert.ok(r.finalAt !== null, `${what}: A_cr here became final (seen: ${r.seen.join(' | ')})`);
    // A_cr here comes from the bases the card builds at the current δ, never from the sweep
    assert.ok(r.finalAt <= r.sweepAt, `${what}: A_cr final at ${r.finalAt.toFixed(0)} ms, later than the sweep (${r.sweepAt.toFixed(0)} ms)`);
    assert.ok(r.seen.every(x => /computing|refining|°/.test(x)), `${what}: every text an estimate or an answer: ${r.seen.join(' | ')}`);
  }
  noProblems(problems, 'A_cr final');
  await page.close();
});

test('a running sweep can be cancelled and the page stays responsive', async () => {
  const { page, problems } = await openPage(browser, 'n=200&model=constrained');
  await page.waitForFunction(() => document.body.dataset.sweep === 'running' && document.getElementById('sweep-progress').value >= 1, null, { timeout: 60000 });
  // the main thread answers while the worker computes
  const t0 = Date.now();
  await page.evaluate(() => 1);
  assert.ok(Date.now() - t0 < 1000, 'main thread responsive during the sweep');
  await page.click('#sweep-cancel');
  await page.waitForFunction(() => document.body.dataset.sweep === 'cancelled', null, { timeout: 5000 });
  assert.match(await page.$eval('#sweep-status', e => e.textContent), /cancelled/);
  const v0 = await page.$eval('#sweep-progress', e => e.value);
  await page.waitForTimeout(700);
  assert.equal(await page.$eval('#sweep-progress', e => e.value), v0, 'no progress after cancel');
  noProblems(problems, 'cancel');
  await page.close();
});

test('new inputs stop a running sweep at once, and the sweep for them follows', async () => {
  const { page, problems } = await openPage(browser, 'n=200&model=constrained');
  await page.waitForFunction(() => document.body.dataset.sweep === 'running' && document.getElementById('sweep-progress').value >= 1, null, { timeout: 60000 });
  // every text the sweep's status line shows from here on
  const started = await page.evaluate(() => {
    window.statusSeen = [];
    const status = document.getElementById('sweep-status');
    new MutationObserver(() => window.statusSeen.push(status.textContent)).observe(status, { childList: true, characterData: true, subtree: true });
    window.vitreousTest.apply('n=200&model=constrained&R=11.5');
    return window.vitreousTest.stats.sweepsStarted;
  });
  await page.waitForFunction(n => window.vitreousTest.stats.sweepsStarted > n && window.vitreousTest.sweep.done >= 1, started, { timeout: 60000 });
  const seen = await page.evaluate(() => window.statusSeen);
  const stopped = seen.findIndex(t => /^stopped at \d+ \/ 200 rows: the inputs changed/.test(t));
  assert.ok(stopped >= 0, `the old sweep stopped: ${seen.slice(0, 4).join(' | ')}`);
  assert.ok(seen.slice(stopped + 1).some(t => /^running: 0 \/ 200 rows/.test(t)), `then the new one started: ${seen.slice(stopped, stopped + 3).join(' | ')}`);
  assert.equal(await page.evaluate(() => window.vitreousTest.stats.sweepsStarted), started + 1, 'one new sweep');
  assert.equal(await page.evaluate(() => window.vitreousTest.inputs().eye_radius_mm), 11.5);
  await page.click('#sweep-cancel');
  await page.waitForFunction(() => document.body.dataset.sweep === 'cancelled', null, { timeout: 5000 });
  noProblems(problems, 'superseded sweep');
  await page.close();
});

test('a shared URL restores the same inputs', async () => {
  const { page, problems } = await openPage(browser, SMALL_SWEEP);
  let n = await perfCount(page);
  await page.check('input[name=model][value=full]');
  await waitUpdate(page, n);
  for (const [sel, val] of [['#amp', 33], ['#delta', 0.3]]) {
    n = await perfCount(page);
    await setValue(page, sel, val);
    await waitUpdate(page, n);
  }
  await page.click('#advanced summary');
  n = await perfCount(page);
  await setValue(page, '#adv-shear_modulus_pa', 12);
  await waitUpdate(page, n);
  await page.selectOption('#quantity', 'sigma_rphi');
  await page.check('#arrows');
  await page.$eval('#time-range', e => { e.value = '250'; e.dispatchEvent(new Event('input', { bubbles: true })); });
  // the URL follows the view shortly after each change (debounced)
  await page.waitForFunction(() => ['t=', 'q=sigma_rphi', 'arrows=1', 'G1=12', 'model=full'].every(k => location.search.includes(k)), null, { timeout: 20000 });
  await page.waitForTimeout(300);
  const url = await page.evaluate(() => location.href);
  console.log(`# shared URL: ${url}`);
  const read = p => p.evaluate(() => ({
    model: document.querySelector('input[name=model]:checked').value,
    amp: document.getElementById('amp').value, delta: document.getElementById('delta').value,
    g1: document.getElementById('adv-shear_modulus_pa').value, q: document.getElementById('quantity').value,
    arrows: document.getElementById('arrows').checked, time: document.getElementById('time').value,
    inputs: window.vitreousTest.state().inputs,
  }));
  const a = await read(page);
  const second = await openPage(browser, url.split('?')[1]);
  const b = await read(second.page);
  assert.deepEqual(b, a, `restored view differs; problems: ${JSON.stringify([problems, second.problems])}`);
  assert.equal(a.model, 'full'); assert.equal(a.amp, '33'); assert.equal(a.delta, '0.3'); assert.equal(a.g1, '12');
  await shot(second.page, '12-restored-from-url', { fullPage: true });
  noProblems(problems, 'share (first page)');
  noProblems(second.problems, 'share (restored page)');
  await second.page.close();
  await page.close();
});

test('after Reset all and after a gallery link, the view\'s controls still set the view', async () => {
  // both replace the view object: a control that kept the one it was wired with changed nothing
  const { page, problems } = await openPage(browser, SMALL_SWEEP);
  const view = () => page.evaluate(() => window.vitreousTest.state().view);
  let n = await perfCount(page);
  await page.$eval('#reset-all', b => b.click());
  await waitUpdate(page, n);
  n = await perfCount(page);
  await page.selectOption('#quantity', 'sigma_rr');
  await waitUpdate(page, n);
  await page.check('#arrows');
  await page.waitForFunction(() => window.vitreousTest.state().view.arrows === true, null, { timeout: 20000 });
  assert.equal((await view()).quantity, 'sigma_rr', 'the quantity control after Reset all');
  const [title, label] = await page.evaluate(() => [window.vitreousTest.eye(0).title, document.querySelector('#quantity option[value=sigma_rr]').textContent.split(' — ')[1]]);
  assert.ok(title.includes(label), `the eye shows the chosen quantity: “${title}” names “${label}”`);
  n = await perfCount(page);
  await page.evaluate(() => window.vitreousTest.apply('model=constrained&A=20&delta=0.236&q=v&n=5'));
  await waitUpdate(page, n);
  await page.selectOption('#speed', '0.25');
  await page.waitForFunction(() => window.vitreousTest.state().view.speed === 0.25, null, { timeout: 20000 });
  noProblems(problems, 'view controls after a reset and a link');
  await page.close();
});

test('every plot exports PNG, CSV and JSON', async () => {
  const { readFileSync } = await import('node:fs');
  // Chromium holds back a tab's downloads after about ten in a row, so each card gets a fresh tab.
  let names = null;
  for (const card of ['eye', 'saccade', 'modal', 'energy', 'traction', 'freq', 'gmax', 'bond', 'threshold']) {
    const { page, problems } = await openPage(browser, SMALL_SWEEP);
    await page.waitForFunction(() => document.body.dataset.sweep === 'done', null, { timeout: 120000 });
    if (!names) {
      names = await page.$$eval('[data-export]', els => els.map(e => e.dataset.export));
      assert.equal(names.length, 36, `export buttons: ${names.length}`);
    }
    for (const kind of ['png', 'svg', 'csv', 'json']) {
      const name = `${card}:${kind}`;
      const [dl] = await Promise.all([page.waitForEvent('download', { timeout: 10000 }), page.click(`[data-export="${name}"]`)])
        .catch(e => { throw new Error(`${name}: ${e.message}`); });
      const buf = readFileSync(await dl.path());
      if (kind === 'png') assert.equal(buf.subarray(1, 4).toString(), 'PNG', `${name} is a PNG`);
      else if (kind === 'json') assert.ok(JSON.parse(buf.toString()), `${name} parses`);
      else if (kind === 'svg') assert.match(buf.toString(), /^<svg [^>]*xmlns="http:\/\/www.w3.org\/2000\/svg"/, `${name} is an SVG`);
      else {
        const rows = buf.toString().split('\n').filter(l => l && !l.startsWith('#'));
        assert.ok(rows.length > 2, `${name} has rows`);
        const header = rows[0].split(',');
        assert.equal(new Set(header).size, header.length, `${name}: a column name repeats: ${rows[0]}`);
        // a zero the arithmetic missed (−4.5e-55 µm beside microns) is written 0
        const noise = rows.slice(1).flatMap(r => r.split(',')).filter(c => /e-(?:[3-9]\d|\d{3})$/.test(c));
        assert.deepEqual(noise.slice(0, 5), [], `${name}: rounding noise of zero written as numbers`);
      }
      assert.ok(buf.length > 100, `${name} not empty`);
    }
    noProblems(problems, 'export ' + card);
    await page.close();
  }
});

test('the modal figure names the one model whose modes it holds; the held colour scale’s link has no rounding noise', async () => {
  const { readFileSync } = await import('node:fs');
  const { page, problems } = await openPage(browser, SMALL_SWEEP + '&model=fe,constrained');
  await settled(page);
  const [dl] = await Promise.all([page.waitForEvent('download', { timeout: 10000 }), page.click('[data-export="modal:csv"]')]);
  const comment = readFileSync(await dl.path()).toString().split('\n').filter(l => l.startsWith('#')).join(' ');
  assert.match(comment, /Finite elements \(converged\);/, comment);
  assert.doesNotMatch(comment, /&/, `one model only: ${comment}`);
  await page.check('#hold');
  await page.waitForFunction(() => /[?&]held=/.test(location.search), null, { timeout: 10000 });
  const held = new URL(page.url()).searchParams.get('held');
  assert.ok(held.split(',').every(x => !/e-(?:[3-9]\d|\d{3})$/.test(x)), `held=${held}`);
  noProblems(problems, 'modal figure');
  await page.close();
});

test('controls are labelled and keyboard operable; large-text mode', async () => {
  const { page, problems } = await openPage(browser, SMALL_SWEEP);
  const unlabelled = await page.$$eval('#controls input, #controls select, #views select', els => els.filter(el => {
    if (el.getAttribute('aria-label')) return false;
    if (el.id && document.querySelector(`label[for="${el.id}"]`)) return false;
    if (el.closest('label')) return false;
    return true;
  }).map(el => el.id || el.outerHTML));
  assert.deepEqual(unlabelled, [], 'every control has a label');
  // the glossary terms are no Tab stops of their own (they were a third of them); the keyboard
  // reaches every definition through the Glossary, one Tab stop in the toolbar
  await settled(page);
  const tabs = await page.evaluate(() => ({
    terms: document.querySelectorAll('.term').length,
    tabbable: [...document.querySelectorAll('.term')].filter(t => t.tabIndex >= 0).length,
    glossary: document.getElementById('glossary-btn').tabIndex >= 0,
  }));
  assert.ok(tabs.terms > 10 && tabs.tabbable === 0 && tabs.glossary, JSON.stringify(tabs));
  await page.focus('#glossary-btn');
  await page.keyboard.press('Enter');
  assert.ok(await page.$eval('#glossary', d => d.open && d.querySelectorAll('dt').length > 30), 'the Glossary opens from the keyboard with every term');
  await page.keyboard.press('Escape');
  // keyboard: focus the amplitude slider and press the arrow key
  const a0 = await page.$eval('#amp', e => Number(e.value));
  const n = await perfCount(page);
  await page.focus('#amp-range');
  await page.keyboard.press('ArrowRight');
  await waitUpdate(page, n);
  assert.equal(await page.$eval('#amp', e => Number(e.value)), a0 + 0.5);
  // keyboard probe on the eye section
  await page.focus('#eye-views .eye-plot');
  await page.keyboard.press('ArrowRight');
  assert.match(await page.$eval('#eye-views .readout', e => e.textContent), /mm.*=/);
  await page.check('#big');
  await page.waitForTimeout(600);
  assert.equal(await page.evaluate(() => document.body.classList.contains('big')), true);
  await page.setViewportSize({ width: 1920, height: 1080 });
  await page.waitForTimeout(600);
  await shot(page, '13-projector-mode');
  await page.setViewportSize({ width: 1366, height: 768 });
  await page.uncheck('#big');
  await page.waitForTimeout(600);
  await shot(page, '14-laptop-1366');
  noProblems(problems, 'a11y');
  await page.close();
});
