// The live page in a real browser: Debian's chromium, headless, driven by playwright-core. Opens
// the page the bridge serves, takes two screenshots SECONDS apart and reads the page's canvases and
// counters each time. Prints a JSON report; exit 1 unless the image and the plots moved between the
// two and the contours were drawn.
//   node live_page.mjs http://127.0.0.1:PORT/ SECONDS OUT_DIR
import { chromium } from "playwright-core";

const [url, secondsText, outDir] = process.argv.slice(2);
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"],
});
const page = await browser.newPage({ viewport: { width: 1200, height: 800 } });
const consoleErrors = [];
page.on("pageerror", (e) => consoleErrors.push(e.message));
await page.goto(url);

const probe = () =>
  page.evaluate(() => {
    const hash = (id) => {
      const c = document.getElementById(id);
      const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
      let h = 0;
      for (let i = 0; i < d.length; i += 4) h = (Math.imul(h, 31) + d[i] + 3 * d[i + 1] + 7 * d[i + 2]) | 0;
      return h;
    };
    const image = document.getElementById("image");
    const d = image.getContext("2d").getImageData(0, 0, image.width, image.height).data;
    let green = 0, red = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (d[i + 1] > 200 && d[i] < 100 && d[i + 2] < 100) ++green;
      if (d[i] > 200 && d[i + 1] < 100 && d[i + 2] < 100) ++red;
    }
    return {
      live: window.sonoservoLive,
      status: document.getElementById("status").textContent,
      hashes: { image: hash("image"), errors: hash("errors"), velocities: hash("velocities") },
      greenPixels: green,
      redPixels: red,
    };
  });

await page.waitForTimeout(4000);
await page.screenshot({ path: `${outDir}/live_1.png` });
const first = await probe();
await page.waitForTimeout(Number(secondsText) * 1000);
await page.screenshot({ path: `${outDir}/live_2.png` });
const second = await probe();
await browser.close();

const problems = [...consoleErrors];
for (const k of ["image", "errors", "velocities"])
  if (first.hashes[k] === second.hashes[k]) problems.push(`${k} did not change between the screenshots`);
for (const kind of ["image", "contour", "features", "twist", "status"])
  if (!second.live.messages[kind]) problems.push(`no ${kind} message reached the page`);
if (second.greenPixels < 20) problems.push("no current contour drawn");
if (second.redPixels < 20) problems.push("no desired contour drawn");
console.log(JSON.stringify({ first, second, problems }, null, 1));
process.exit(problems.length ? 1 : 0);
