// What the page costs the browser per update, measured in the headless Chromium of the tests:
// a curve message of 512 bins (the server's most: the whole binned curve) set and drawn; and a presenter frame (an SVG of the grid, as the server sends it)
// set as the image and decoded.
//
//   node tests/ui/browser/page_bench.mjs --rlbridge build/tools/rlbridge \
//       --modules build/tests/ui/browser/npm/node_modules --out build/tests/ui/browser/bench

import path from 'node:path';
import { parseArguments, run, withUiPage } from './ui_session.mjs';

const kRepetitions = 200;

async function main() {
  const options = parseArguments(process.argv.slice(2), { chromium: '/usr/bin/chromium' }, ['rlbridge', 'modules', 'out']);
  return withUiPage({ ...options, out: path.resolve(options.out), viewport: { width: 1500, height: 980 } },
                    async (page, url) => {
    await page.goto(url);
    await page.waitForSelector('body[data-ready="true"]');
    const frame = await page.evaluate(async () => {
      // One real frame: start a grid experiment and catch its first frame off the WebSocket.
      const response = await fetch('/api/experiments', { method: 'POST', headers: { 'Content-Type': 'application/json' },
        body: JSON.stringify({ agent: 'q-learning', environment: 'grid', parameters: { 'experiment.episodes': '0' } }) });
      const { id } = await response.json();
      const svg = await new Promise((resolve) => {
        const socket = new WebSocket(`ws://${location.host}/ws`);
        socket.onopen = () => socket.send(JSON.stringify({ type: 'subscribe', id }));
        socket.onmessage = (event) => {
          const message = JSON.parse(event.data);
          if (message.type === 'frame') { socket.close(); resolve(message.svg); }
        };
      });
      await fetch(`/api/experiments/${id}/stop`, { method: 'POST' });
      return svg;
    });
    const result = await page.evaluate(async ([svg, repetitions]) => {
      const { LearningCurve } = await import('/chart.js');
      const chart = new LearningCurve(document.body.appendChild(document.createElement('div')), 'bench');
      const k = 1024;
      const bins = Array.from({ length: 512 }, (_, j) => [j * k + 1, (j + 1) * k, -Math.sqrt(j * k), -Math.sqrt(j * k) - 5,
                                                          -Math.sqrt(j * k) + 5]);
      const curveStart = performance.now();
      for (let r = 0; r < repetitions; r += 1) {
        chart.set({ bins, episodes_per_bin: k, episodes: 512 * k });
        chart.draw();
      }
      const curveMs = (performance.now() - curveStart) / repetitions;
      const img = document.body.appendChild(document.createElement('img'));
      const frameStart = performance.now();
      for (let r = 0; r < repetitions; r += 1) {
        img.src = 'data:image/svg+xml;charset=utf-8,' + encodeURIComponent(svg.replace('</svg>', `<!-- ${r} --></svg>`));
        await img.decode();
      }
      const frameMs = (performance.now() - frameStart) / repetitions;
      return { curveMs, frameMs, bins: chart.bins.length, frameBytes: svg.length };
    }, [frame, kRepetitions]);
    console.log(`curve: ${result.curveMs.toFixed(3)} ms per whole-curve message set and drawn ` +
                `(${result.bins} bins); frame: ${result.frameMs.toFixed(3)} ms per ${result.frameBytes}-byte ` +
                `SVG set and decoded (means of ${kRepetitions})`);
    return 0;
  });
}

run(main);
