// The page of `heeltoe view` in a real headless Chromium (Debian's /usr/bin/chromium, driven by playwright-core; no
// browser is downloaded). ctest runs it on the page of a shipped run (tests/CMakeLists.txt, viewer_browser_*):
//   node browser.mjs --page RUN.html [--expected FEET.json] [--screenshot FILE.png [--shot-at T]] [--chromium PATH]
//                    [--modules DIR]   (the npm packages: playwright-core, pngjs)
// Checks: the page loads without a console error or page error; the canvas is not blank (a screenshot whose pixels
// are not all the background); frames advance while playing; the next-event step lands on the next event's time; the
// drawn feet (read back through window.heeltoe.feet()) are where FEET.json — computed by Pinocchio from the CSV,
// expected_feet.py — says, to 1e-6 m. Prints the time to the first frame. Exit 0 when all hold, 1 otherwise, 77
// (skipped) without a Chromium.
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : fallback;
};
const page = option('--page');
const expectedFile = option('--expected');
const screenshot = option('--screenshot');
const shotAt = option('--shot-at');
const chromiumPath = option('--chromium', '/usr/bin/chromium');
const modules = option('--modules');
if (!page) {
  console.error('usage: node browser.mjs --page RUN.html [--expected FEET.json] [--screenshot FILE] [--modules DIR]');
  process.exit(2);
}
if (!existsSync(chromiumPath)) {
  console.log(`no Chromium at ${chromiumPath} (tools/setup.sh installs Debian's with HEELTOE_WITH_BROWSER=1): skipped`);
  process.exit(77);
}
const require = createRequire(modules ? `${resolve(modules)}/` : import.meta.url);
const { chromium } = require('playwright-core');
const { PNG } = require('pngjs');

let failures = 0, passes = 0;
const check = (ok, what) => {
  if (ok) passes++; else failures++;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
};

// Root needs --no-sandbox. WebGL then runs on headless Chromium's own software path; the SwiftShader flags
// (--use-angle=swiftshader --enable-unsafe-swiftshader) work too but start 3-4 times slower here (docs/viewer.md).
const browser = await chromium.launch({
  executablePath: chromiumPath,
  args: ['--no-sandbox'],
});
try {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const tab = await context.newPage();
  const problems = [];
  tab.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  tab.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  // The page must need nothing from outside: any request but the file itself is a failure.
  const url = pathToFileURL(resolve(page)).href;
  tab.on('request', (r) => { if (r.url() !== url && !r.url().startsWith('data:') && !r.url().startsWith('blob:')) problems.push(`fetched ${r.url()}`); });
  const loadStart = Date.now();
  await tab.goto(url);
  await tab.waitForFunction(() => window.heeltoe && (window.heeltoe.ready === false || window.heeltoe.firstFrameMs() !== null),
    null, { timeout: 30000 });
  const ready = await tab.evaluate(() => window.heeltoe.ready);
  check(ready === true, `the page starts (${ready ? 'ready' : await tab.evaluate(() => window.heeltoe.error)})`);
  if (!ready) throw new Error('not ready');
  const firstFrame = await tab.evaluate(() => window.heeltoe.firstFrameMs());
  const timings = await tab.evaluate(() => window.heeltoe.timings());
  const steps = Object.entries(timings).map(([k, v]) => `${k} ${v.toFixed(0)}`).join(', ');
  console.log(`time to the first frame: ${firstFrame.toFixed(0)} ms after navigation (ms: ${steps}; ${Date.now() - loadStart} ms wall from goto)`);

  // A frame that is not all background.
  await tab.waitForTimeout(300);
  const shot = await tab.locator('#view').screenshot();
  const png = PNG.sync.read(shot);
  const background = [0xee, 0xf1, 0xf5];
  let differing = 0;
  for (let i = 0; i < png.data.length; i += 4)
    if (Math.abs(png.data[i] - background[0]) + Math.abs(png.data[i + 1] - background[1]) + Math.abs(png.data[i + 2] - background[2]) > 24) differing++;
  const share = differing / (png.width * png.height);
  check(share > 0.02, `the canvas shows the scene: ${(100 * share).toFixed(1)} % of ${png.width}×${png.height} pixels are not background`);

  // Playing advances time and frames (polled: a loaded machine draws software WebGL slowly).
  const before = await tab.evaluate(() => ({ t: window.heeltoe.time(), frames: window.heeltoe.renderedFrames() }));
  await tab.evaluate(() => { window.heeltoe.seek(window.heeltoe.start); window.heeltoe.setSpeed(1); window.heeltoe.play(); });
  await tab.waitForFunction((f) => window.heeltoe.renderedFrames() > f + 3 && window.heeltoe.time() > window.heeltoe.start,
    before.frames, { timeout: 20000 }).catch(() => {});
  const after = await tab.evaluate(() => ({ t: window.heeltoe.time(), frames: window.heeltoe.renderedFrames() }));
  await tab.evaluate(() => window.heeltoe.pause());
  check(after.frames > before.frames + 3 && after.t > before.t, `playing advances: t ${before.t} → ${after.t} s, ${after.frames - before.frames} frames drawn`);

  // Next and previous event.
  const events = await tab.evaluate(() => window.heeltoe.events());
  if (events.length > 0) {
    const from = 0.5 * (events[0].t + events[events.length - 1].t);
    const target = events.find((e) => e.t > from + 1e-9);
    const landed = await tab.evaluate((t) => { window.heeltoe.seek(t); return window.heeltoe.nextEvent(); }, from);
    check(target && landed === target.t, `next event from t = ${from}: ${landed} s (the event file's next: ${target && target.t} s)`);
    const back = await tab.evaluate(() => window.heeltoe.previousEvent());
    const previous = [...events].reverse().find((e) => e.t < landed - 1e-9);
    check(previous && back === previous.t, `previous event: ${back} s (expected ${previous && previous.t} s)`);
  }

  // The drawn feet against the CSV's kinematics, computed elsewhere.
  if (expectedFile) {
    const expected = JSON.parse(readFileSync(expectedFile, 'utf8'));
    for (const instant of expected.instants) {
      const feet = await tab.evaluate((t) => { window.heeltoe.seek(t); return window.heeltoe.feet(); }, instant.t);
      let worst = 0;
      for (const want of instant.feet) {
        const got = feet.find((f) => f.name === want.name);
        if (!got) { worst = Infinity; continue; }
        for (const end of ['heel', 'toe'])
          for (let k = 0; k < 3; k++) worst = Math.max(worst, Math.abs(got[end][k] - want[end][k]));
      }
      check(worst <= 1e-6, `feet at t = ${instant.t} s: largest difference from ${expected.by} ${worst.toExponential(2)} m`);
    }
  }
  // The picture of the page (docs/img/viewer_feedback.png is one), at --shot-at T or at the start.
  if (screenshot) {
    await tab.evaluate((t) => { window.heeltoe.pause(); window.heeltoe.seek(t); }, shotAt === undefined ? 0 : Number(shotAt));
    await tab.waitForTimeout(400);
    writeFileSync(screenshot, await tab.screenshot());
  }
  for (const p of problems) console.log(`  ${p}`);
  check(problems.length === 0, `no console error, page error or outside request (${problems.length})`);
} catch (error) {
  check(false, `the test ran to its end (${error.message})`);
} finally {
  await browser.close();
}
console.log(`${passes} passed, ${failures} failed`);
process.exit(failures === 0 ? 0 : 1);
