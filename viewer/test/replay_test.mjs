// Headless check of a replay page (made by `mot ... --html`, or by test/make_page.mjs).
//   usage: node viewer/test/replay_test.mjs PAGE.html OUT.png [kneeLinkName]
// Chromium: $CHROMIUM or /usr/bin/chromium (WebGL through SwiftShader, no GPU needed).
// Exits 0 after printing "replay test: OK", 1 with a message on the first failed check, 2 on bad usage.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import puppeteer from 'puppeteer-core';

const [pagePath, outPng, kneeArg = 'l_knee'] = process.argv.slice(2);
if (!pagePath || !outPng) {
  console.error('usage: node replay_test.mjs PAGE.html OUT.png [kneeLinkName]');
  process.exit(2);
}
if (!fs.existsSync(pagePath)) {
  console.error(`replay test: FAILED: no such page ${pagePath}`);
  process.exit(1);
}

class CheckFailed extends Error {}
function check(ok, what, numbers) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}${numbers ? ': ' + numbers : ''}`);
  if (!ok) throw new CheckFailed(`${what}${numbers ? ' (' + numbers + ')' : ''}`);
}
const pct = (x) => (100 * x).toFixed(2) + ' %';

const executablePath = process.env.CHROMIUM || '/usr/bin/chromium';
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'mot-viewer-test-'));
let browser;
let code = 0;
try {
  browser = await puppeteer.launch({
    executablePath,
    headless: true,
    protocolTimeout: 120000,
    args: [
      '--no-sandbox',
      '--disable-gpu',
      '--disable-quic',
      '--no-first-run',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
      '--use-angle=swiftshader',
      '--enable-unsafe-swiftshader',
      `--user-data-dir=${profile}`,
    ],
  });
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 720, deviceScaleFactor: 1 });
  const problems = [];
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(`console error: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`page error: ${e && e.message ? e.message : e}`));
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url().slice(0, 120)} (${r.failure()?.errorText})`));
  page.on('response', (r) => {
    if (r.status() >= 400) problems.push(`request failed: ${r.url().slice(0, 120)} (HTTP ${r.status()})`);
  });
  const requests = [];
  page.on('request', (r) => requests.push(r.url()));

  const url = pathToFileURL(path.resolve(pagePath)).href;
  console.log(`page: ${url}`);
  await page.goto(url, { waitUntil: 'load', timeout: 60000 });
  const hasApi = await page.evaluate(() => typeof window.motReplay === 'object' && window.motReplay !== null);
  check(hasApi, 'viewer script ran (window.motReplay exists)', hasApi ? '' : 'missing: was the bundle inlined into the page?');
  await page.waitForFunction(() => window.motReplay && (window.motReplay.ready || window.motReplay.error), {
    timeout: 60000,
  });
  const state = await page.evaluate(() => ({
    ready: window.motReplay.ready,
    error: window.motReplay.error,
    frames: window.motReplay.frames,
    links: window.motReplay.links,
    plots: document.querySelectorAll('canvas.plot').length,
    view: (() => {
      const c = document.getElementById('view');
      return { w: c.width, h: c.height, cw: c.clientWidth, ch: c.clientHeight };
    })(),
  }));
  check(state.ready === true, 'viewer ready', state.error ? `error shown: ${state.error}` : `${state.frames} frames`);
  const F = state.frames;
  console.log(`     ${F} frames, ${state.links.length} links, ${state.plots} plots, view ${state.view.cw}x${state.view.ch} CSS px`);

  // a. no errors, no network (the page must be self-contained: only the page itself is requested)
  const extra = requests.filter((u) => u !== url && !u.startsWith('data:') && !u.startsWith('blob:'));
  check(problems.length === 0, 'a. no console errors, page errors or failed requests', problems.length ? problems.join(' | ') : '0');
  check(extra.length === 0, 'a. no requests besides the page', extra.length ? extra.slice(0, 5).join(' ') : '0');

  // pixel helpers, in the page: the WebGL canvas (preserveDrawingBuffer) drawn into a 2-D canvas
  await page.evaluate(() => {
    window.__grab = (x, y, w, h) => {
      const v = document.getElementById('view');
      const s = v.width / v.clientWidth;
      const X = Math.max(0, Math.round(x * s));
      const Y = Math.max(0, Math.round(y * s));
      const W = Math.max(1, Math.min(v.width - X, Math.round(w * s)));
      const H = Math.max(1, Math.min(v.height - Y, Math.round(h * s)));
      const c = document.createElement('canvas');
      c.width = v.width;
      c.height = v.height;
      const ctx = c.getContext('2d', { willReadFrequently: true });
      ctx.drawImage(v, 0, 0);
      return ctx.getImageData(X, Y, W, H).data;
    };
    window.__regions = {};
    window.__capture = (key, x, y, w, h) => {
      window.__regions[key] = window.__grab(x, y, w, h);
      return window.__regions[key].length / 4;
    };
    window.__diff = (a, b) => {
      const A = window.__regions[a];
      const B = window.__regions[b];
      if (A.length !== B.length) return 1;
      let n = 0;
      for (let i = 0; i < A.length; i += 4) {
        if (
          Math.abs(A[i] - B[i]) > 24 ||
          Math.abs(A[i + 1] - B[i + 1]) > 24 ||
          Math.abs(A[i + 2] - B[i + 2]) > 24
        ) {
          n++;
        }
      }
      return n / (A.length / 4);
    };
  });

  // b. the 3-D view is not blank
  const blank = await page.evaluate(() => {
    const v = document.getElementById('view');
    const px = window.__grab(0, 0, v.clientWidth, v.clientHeight);
    const counts = new Map();
    for (let i = 0; i < px.length; i += 4) {
      const k = (px[i] << 16) | (px[i + 1] << 8) | px[i + 2];
      counts.set(k, (counts.get(k) || 0) + 1);
    }
    let bg = 0;
    let best = -1;
    for (const [k, c] of counts) if (c > best) { best = c; bg = k; }
    const n = px.length / 4;
    return { n, other: (n - best) / n, bg: '#' + bg.toString(16).padStart(6, '0'), colours: counts.size };
  });
  check(
    blank.other >= 0.02,
    'b. 3-D view not blank (pixels differing from the background)',
    `${pct(blank.other)} of ${blank.n} px differ from ${blank.bg}, ${blank.colours} colours (need >= 2 %)`,
  );

  if (F === 1) {
    console.log('note: one frame: skipping c (motion) and d (plot cursors)');
  } else {
    // c. the knee link moves on screen, and rendering is deterministic
    let knee = kneeArg;
    if (!state.links.includes(knee)) {
      const alt = state.links.find((n) => /knee/i.test(n));
      if (!alt) throw new CheckFailed(`c. no link "${kneeArg}" and none whose name contains "knee" (links: ${state.links.join(', ')})`);
      console.log(`     no link "${kneeArg}": using "${alt}"`);
      knee = alt;
    }
    const p0 = await page.evaluate((k) => (window.motReplay.seek(0), window.motReplay.project(k)), knee);
    const p1 = await page.evaluate((k, F) => (window.motReplay.seek(F - 1), window.motReplay.project(k)), knee, F);
    const side = 120;
    const cx = (p0.x + p1.x) / 2;
    const cy = (p0.y + p1.y) / 2;
    const vw = state.view.cw;
    const vh = state.view.ch;
    const rx = Math.round(Math.min(Math.max(cx - side / 2, 0), vw - side));
    const ry = Math.round(Math.min(Math.max(cy - side / 2, 0), vh - side));
    console.log(
      `     knee "${knee}" at (${p0.x.toFixed(1)}, ${p0.y.toFixed(1)}) frame 0, (${p1.x.toFixed(1)}, ${p1.y.toFixed(1)}) frame ${F - 1}; ` +
        `region ${side}x${side} at (${rx}, ${ry})`,
    );
    const fr = await page.evaluate(
      (rx, ry, side, F) => {
        const m = window.motReplay;
        m.seek(0);
        const f0 = m.frame();
        window.__capture('first', rx, ry, side, side);
        m.seek(F - 1);
        const f1 = m.frame();
        window.__capture('last', rx, ry, side, side);
        m.seek(F - 1);
        window.__capture('again', rx, ry, side, side);
        return { f0, f1, moved: window.__diff('first', 'last'), repeat: window.__diff('last', 'again') };
      },
      rx, ry, side, F,
    );
    check(fr.f0 === 0 && fr.f1 === F - 1, 'c. seek sets the frame', `frame() = ${fr.f0} and ${fr.f1}`);
    check(fr.moved > 0.05, 'c. knee region changes between the first and last frame', `${pct(fr.moved)} of pixels changed (need > 5 %)`);
    check(fr.repeat < 0.005, 'c. rendering is deterministic (last frame twice)', `${pct(fr.repeat)} of pixels changed (need < 0.5 %)`);

    // c. the same through the page's own control, as a user moves it: the slider, by keyboard (Home, End)
    await page.focus('#slider');
    await page.keyboard.press('Home');
    const home = await page.evaluate((rx, ry, side) => {
      window.__capture('home', rx, ry, side, side);
      return { frame: window.motReplay.frame(), label: document.getElementById('time').textContent, cursor: window.motReplay.cursorX(0) };
    }, rx, ry, side);
    await page.keyboard.press('End');
    const end = await page.evaluate((rx, ry, side) => {
      window.__capture('end', rx, ry, side, side);
      return { frame: window.motReplay.frame(), label: document.getElementById('time').textContent, cursor: window.motReplay.cursorX(0),
               moved: window.__diff('home', 'end') };
    }, rx, ry, side);
    check(home.frame === 0 && end.frame === F - 1, 'c. the slider moves the replay (keyboard Home, End)', `frame ${home.frame} -> ${end.frame}, "${home.label}" -> "${end.label}"`);
    check(end.moved > 0.05, 'c. the knee region changes when the slider goes from t = 0 to the end', `${pct(end.moved)} of pixels changed (need > 5 %)`);
    if (state.plots > 0) check(end.cursor - home.cursor > 50, 'c. the plot cursor follows the slider', `x = ${home.cursor.toFixed(1)} -> ${end.cursor.toFixed(1)} px`);

    // d. every plot's time cursor follows the frame
    if (state.plots === 0) console.log('note: no plots: skipping d');
    for (let k = 0; k < state.plots; k++) {
      const xs = await page.evaluate(
        (k, F) => {
          const m = window.motReplay;
          m.seek(0);
          const a = m.cursorX(k);
          m.seek(F - 1);
          return [a, m.cursorX(k)];
        },
        k, F,
      );
      const ok = Number.isFinite(xs[0]) && Number.isFinite(xs[1]) && xs[1] - xs[0] > 50;
      check(ok, `d. plot ${k} cursor moves right`, `x = ${xs[0]?.toFixed?.(1)} px at frame 0, ${xs[1]?.toFixed?.(1)} px at frame ${F - 1} (need > 50 px apart)`);
    }
  }

  // e. screenshot at the middle frame
  const mid = Math.floor(F / 2);
  const tm = await page.evaluate((f) => (window.motReplay.seek(f), window.motReplay.time()), mid);
  await new Promise((r) => setTimeout(r, 100));
  fs.mkdirSync(path.dirname(path.resolve(outPng)), { recursive: true });
  await page.screenshot({ path: outPng, fullPage: true });
  check(fs.existsSync(outPng) && fs.statSync(outPng).size > 0, 'e. screenshot written', `${outPng} at frame ${mid} (t = ${tm} s), ${fs.statSync(outPng).size} bytes`);

  check(problems.length === 0, 'a. still no errors after seeking', problems.length ? problems.join(' | ') : '0');
  console.log('replay test: OK');
} catch (e) {
  code = 1;
  if (e instanceof CheckFailed) console.error(`replay test: FAILED: ${e.message}`);
  else console.error(`replay test: FAILED: ${e && e.stack ? e.stack : e}`);
} finally {
  if (browser) await browser.close().catch(() => {});
  fs.rmSync(profile, { recursive: true, force: true });
}
process.exit(code);
