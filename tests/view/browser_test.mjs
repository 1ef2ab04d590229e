// SPDX-License-Identifier: BSD-3-Clause
// Browser test of the HTML replay: writes it with `sast view`, opens it from disk in headless
// Chromium (Debian's /usr/bin/chromium driven by playwright-core from web/node_modules), waits
// for the viewer's ready signal and fails on any console error or network request. Screenshots
// of the first and the last frame must not be blank and must differ where objects moved; the
// goal ghosts must show; play must advance the frames.
// With --timed 1 the plan is timed: its frames must carry times and play advance the clock.
// Usage: node browser_test.mjs --sast SAST --web WEB_DIR --problem P.yaml [--plan PLAN.json] [--timed 1] --out DIR
import { execFileSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join, resolve } from 'node:path';

const args = {};
for (let i = 2; i + 1 < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, '')] = process.argv[i + 1];
for (const key of ['sast', 'web', 'problem', 'out']) {
  if (!args[key]) {
    console.error(`browser_test.mjs: missing --${key}`);
    process.exit(2);
  }
}
const { chromium } = createRequire(resolve(args.web, 'package.json'))('playwright-core');

const failures = [];
let checks = 0;
function check(ok, what) {
  checks += 1;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures.push(what);
}

mkdirSync(args.out, { recursive: true });
const html = resolve(args.out, 'view.html');
execFileSync(args.sast, ['view', args.problem, ...(args.plan ? [args.plan] : []), '-o', html], { stdio: 'inherit' });

const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1000, height: 640 } });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(e.message));
  const requests = [];
  await page.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith('file:') || url.startsWith('data:')) return route.continue();
    requests.push(url);
    return route.abort();
  });
  await page.goto(`file://${html}`);
  await page.waitForFunction(() => window.__sastReady === true, null, { timeout: 120000 });
  check(await page.evaluate(() => document.documentElement.dataset.sastReady === 'true'), 'ready signal');

  const info = await page.evaluate(() => {
    const { data, frameCount } = window.sastViewer;
    const first = data.arrangements[data.frames[0].arrangement];
    const last = data.arrangements[data.frames[frameCount - 1].arrangement];
    const moved = first.map((p, o) => Math.hypot(p[0] - last[o][0], p[1] - last[o][1], p[2] - last[o][2]) > 0.02);
    return { frameCount, moved, robot: data.robot !== null };
  });
  console.log(`frames: ${info.frameCount}, objects moved: ${info.moved.filter(Boolean).length}/${info.moved.length}`);
  check(info.frameCount >= 2, 'at least two frames');

  const canvas = page.locator('#sast-view canvas');
  const shoot = async (frame, name) => {
    const positions = await page.evaluate((f) => {
      window.sastViewer.setFrame(f);
      return window.sastViewer.data.objects.map((_, o) => window.sastViewer.objectScreenPosition(o));
    }, frame);
    const png = await canvas.screenshot();
    writeFileSync(join(args.out, name), png);
    return { png: png.toString('base64'), positions };
  };
  const first = await shoot(0, 'first.png');
  const last = await shoot(info.frameCount - 1, 'last.png');
  await page.locator('label', { hasText: 'goal ghosts' }).locator('input').check();
  const ghosts = await shoot(0, 'first_goal_ghosts.png');
  await page.locator('label', { hasText: 'goal ghosts' }).locator('input').uncheck();

  // Pixel analysis on a blank page: decode the PNGs onto a 2D canvas.
  const analysis = await (await browser.newPage()).evaluate(async ({ a, b, c, pa, pb }) => {
    const load = async (b64) => {
      const image = new Image();
      image.src = `data:image/png;base64,${b64}`;
      await image.decode();
      const canvas = document.createElement('canvas');
      canvas.width = image.width;
      canvas.height = image.height;
      const context = canvas.getContext('2d');
      context.drawImage(image, 0, 0);
      return context.getImageData(0, 0, image.width, image.height);
    };
    const [A, B, C] = [await load(a), await load(b), await load(c)];
    const background = [0xe9, 0xed, 0xf2];
    const differs = (x, y, i) => Math.max(Math.abs(x[i] - y[i]), Math.abs(x[i + 1] - y[i + 1]), Math.abs(x[i + 2] - y[i + 2])) > 24;
    const nonBackground = (img) => {
      let n = 0;
      const d = img.data;
      for (let i = 0; i < d.length; i += 4) {
        if (Math.max(Math.abs(d[i] - background[0]), Math.abs(d[i + 1] - background[1]), Math.abs(d[i + 2] - background[2])) > 24) n += 1;
      }
      return n / (img.width * img.height);
    };
    // Fraction of differing pixels between two images in a square around (x, y).
    const diffAround = (X, Y, x, y, r) => {
      let n = 0;
      let m = 0;
      for (let v = Math.round(y) - r; v <= Math.round(y) + r; v++) {
        for (let u = Math.round(x) - r; u <= Math.round(x) + r; u++) {
          if (u < 0 || v < 0 || u >= X.width || v >= X.height) continue;
          const i = 4 * (v * X.width + u);
          m += 1;
          if (differs(X.data, Y.data, i)) n += 1;
        }
      }
      return m ? n / m : 0;
    };
    let total = 0;
    for (let i = 0; i < A.data.length; i += 4) if (differs(A.data, B.data, i)) total += 1;
    return {
      width: A.width,
      height: A.height,
      filledFirst: nonBackground(A),
      filledLast: nonBackground(B),
      changed: total / (A.width * A.height),
      atStart: pa.map((p) => diffAround(A, B, p.x, p.y, 6)),
      atEnd: pb.map((p) => diffAround(A, B, p.x, p.y, 6)),
      ghostAtEnd: pb.map((p) => diffAround(A, C, p.x, p.y, 6)),
    };
  }, { a: first.png, b: last.png, c: ghosts.png, pa: first.positions, pb: last.positions });

  console.log(`canvas ${analysis.width}x${analysis.height}: non-background ${(100 * analysis.filledFirst).toFixed(1)}% / ` +
    `${(100 * analysis.filledLast).toFixed(1)}%, first vs last differ in ${(100 * analysis.changed).toFixed(2)}% of pixels`);
  check(analysis.filledFirst > 0.2 && analysis.filledLast > 0.2, 'first and last frame are not blank (>20% drawn)');
  check(analysis.changed > 0.001, 'first and last frame differ');
  info.moved.forEach((moved, o) => {
    if (!moved) return;
    const s = analysis.atStart[o];
    const e = analysis.atEnd[o];
    const g = analysis.ghostAtEnd[o];
    check(s > 0.5 && e > 0.5, `object ${o} moved: its start and goal spots changed (${s.toFixed(2)}, ${e.toFixed(2)})`);
    check(g > 0.3, `object ${o}: its goal ghost shows (${g.toFixed(2)})`);
  });

  await page.evaluate(() => window.sastViewer.setFrame(0));
  await page.locator('#sast-play').click();
  const advanced = await page.waitForFunction(() => window.sastViewer.frame > 0, null, { timeout: 120000 })
    .then(() => true, () => false);
  check(advanced, 'play advances the frames');

  if (args.timed) {
    // A timed plan plays in real time: every frame has its time, never decreasing, and play
    // advances the clock shown with the frame label.
    const timing = await page.evaluate(() => {
      const { data, timed } = window.sastViewer;
      const times = data.frames.map((f) => f.t);
      return { timed, increasing: times.every((t, i) => i === 0 || t >= times[i - 1]), end: times[times.length - 1] };
    });
    console.log(`timed: ${timing.timed}, ${timing.end.toFixed(2)} s`);
    check(timing.timed && timing.increasing && timing.end > 1, 'the timed plan\'s frames have increasing times');
    const clock = await page.waitForFunction(() => window.sastViewer.seconds > 0, null, { timeout: 120000 })
      .then(() => true, () => false);
    check(clock, 'play advances the plan\'s clock');
    check(/ s · /.test(await page.locator('.sast-frame-label').textContent()), 'the frame label shows the time');
  }

  check(errors.length === 0, `no console errors${errors.length ? `: ${errors.join(' | ')}` : ''}`);
  check(requests.length === 0, `no network requests${requests.length ? `: ${requests.join(' ')}` : ''}`);
} finally {
  await browser.close();
}
console.log(`${checks - failures.length} passed, ${failures.length} failed`);
process.exit(failures.length ? 1 : 0);
