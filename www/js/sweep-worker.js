// Module worker for the long computations: the threshold sweep (one thresholdRow per
// detachment size, posting progress after each) and the predicted progression.
// Cancel = the page terminates this worker.
let v = null;

// module: the page's compiled WebAssembly.Module (saves compiling again here), or null
async function solver(module) {
  if (!v) {
    const mod = await import('../pkg/vitreous.js');
    await mod.default(module ? { module_or_path: module } : undefined);
    v = mod;
  }
  return v;
}

function errInfo(e) {
  return { message: e && e.message ? e.message : String(e), field: e && e.field ? e.field : null };
}

self.onmessage = async ev => {
  const msg = ev.data;
  let w;
  try {
    w = await solver(msg.module);
  } catch (e) {
    self.postMessage({ type: 'error', id: msg.id, error: errInfo(e) });
    return;
  }
  if (msg.type === 'sweep') {
    // msg: {id, jobs: [{model, inputs}], detachments: number[], amplitudes: number[]}
    const amps = Float64Array.from(msg.amplitudes);
    const ds = msg.detachments;
    const total = ds.length * msg.jobs.length;
    let done = 0;
    for (const job of msg.jobs) {
      const acr = new Float64Array(ds.length).fill(NaN);
      for (let i = 0; i < ds.length; i++) {
        const t0 = performance.now();
        let row = null, error = null;
        try {
          const r = w.thresholdRow(job.inputs, ds[i], amps);
          row = { detachment: r.detachment, g_max_j_m2: Array.from(r.g_max_j_m2), critical_amplitude_deg: r.critical_amplitude_deg ?? NaN, frequency_hz: Array.from(r.frequency_hz) };
          acr[i] = r.critical_amplitude_deg ?? NaN;
        } catch (e) {
          error = errInfo(e);
        }
        done++;
        self.postMessage({ type: 'row', id: msg.id, model: job.model, index: i, row, error, done, total, ms: performance.now() - t0 });
      }
      let stability = null, stabilityError = null;
      try {
        stability = Array.from(w.thresholdStability(Float64Array.from(ds), acr));
      } catch (e) {
        stabilityError = errInfo(e);
      }
      self.postMessage({ type: 'stability', id: msg.id, model: job.model, stability, error: stabilityError });
    }
    self.postMessage({ type: 'done', id: msg.id });
  } else if (msg.type === 'progression') {
    // msg: {id, jobs: [{model, inputs}], amplitudes}
    // first the threshold row at the current δ (quick: the summary's A_cr), then the progression
    for (const job of msg.jobs) {
      try {
        const r = w.thresholdRow(job.inputs, job.inputs.detachment, Float64Array.from(msg.amplitudes));
        self.postMessage({ type: 'row-now', id: msg.id, model: job.model, row: { detachment: r.detachment, g_max_j_m2: Array.from(r.g_max_j_m2), critical_amplitude_deg: r.critical_amplitude_deg ?? NaN } });
      } catch (e) {
        self.postMessage({ type: 'row-now', id: msg.id, model: job.model, error: errInfo(e) });
      }
    }
    for (const job of msg.jobs) {
      try {
        const p = w.progression(job.inputs);
        self.postMessage({ type: 'progression', id: msg.id, model: job.model, result: { detachment: Array.from(p.detachment), stopped_at: p.stopped_at, reason: p.reason } });
      } catch (e) {
        self.postMessage({ type: 'progression', id: msg.id, model: job.model, error: errInfo(e) });
      }
    }
    self.postMessage({ type: 'done', id: msg.id });
  }
};
