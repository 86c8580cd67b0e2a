// A run faster than the page's frame rate (grid + Q-learning, 20 000 episodes in about a second):
// the card's curve must be the CSV's episodes, every one, binned. The test reads the bins the card
// drew (the curve's data-bins: [first episode, last episode, mean, min, max] per bin of
// data-episodes-per-bin episodes) and computes the same bins from the report file by plain
// chunking; then it reloads the page and checks that the whole curve comes back. Then the run's
// record: the card shows the seed the server picked, and its "copy as rlbridge run" command is the
// manifest's. Last the lifecycle: the finished card closes (its files stay), and a server
// restarted on the same --out starts its experiments under new ids.
//
//   node ui_fast_run_browser_test.mjs --rlbridge build/tools/rlbridge --modules DIR --out DIR [--chromium PATH]
//
// Exit 0 = passed, 1 = failed, 77 = skipped (no Chromium, and CI is not set).

import fs from 'node:fs';
import path from 'node:path';
import { check, parseArguments, run, startExperiment, withUiPage } from './ui_session.mjs';

const kEpisodes = 20000;

// The report's returns in bins of k episodes: [first, last, mean, min, max] each.
function chunked(csvPath, k) {
  const rows = fs.readFileSync(csvPath, 'utf8').trim().split('\n');
  const header = rows.shift().split(',');
  const [episodeColumn, returnColumn] = [header.indexOf('episode'), header.indexOf('episode_return')];
  const bins = [];
  for (let start = 0; start < rows.length; start += k) {
    const chunk = rows.slice(start, start + k).map((row) => row.split(','));
    const values = chunk.map((cells) => Number(cells[returnColumn]));
    let sum = 0;
    for (const value of values) sum += value;
    bins.push([Number(chunk[0][episodeColumn]), Number(chunk[chunk.length - 1][episodeColumn]), sum / values.length,
               Math.min(...values), Math.max(...values)]);
  }
  return { bins, episodes: rows.length };
}

function compare(drawn, expected, when) {
  check(drawn.bins.length === expected.bins.length,
        `${when}: the card drew ${drawn.bins.length} bins, the CSV in bins of ${drawn.perBin} gives ${expected.bins.length}`);
  for (let j = 0; j < expected.bins.length; ++j)
    for (let c = 0; c < 5; ++c)
      check(Math.abs(drawn.bins[j][c] - expected.bins[j][c]) <= 1e-9 * Math.max(1, Math.abs(expected.bins[j][c])),
            `${when}: bin ${j} is ${JSON.stringify(drawn.bins[j])}, the CSV gives ${JSON.stringify(expected.bins[j])}`);
}

async function drawnCurve(page, selector) {
  return page.$eval(selector, (svg) => ({
    bins: JSON.parse(svg.dataset.bins), perBin: Number(svg.dataset.episodesPerBin), episodes: Number(svg.dataset.episodes),
  }));
}

async function main() {
  const options = parseArguments(process.argv.slice(2), { chromium: '/usr/bin/chromium' }, ['rlbridge', 'modules', 'out']);
  const out = path.resolve(options.out);
  return withUiPage({ ...options, out, viewport: { width: 1300, height: 900 } }, async (page, url, session) => {
    const pageErrors = [];
    page.on('pageerror', (error) => pageErrors.push(error.message));
    await page.goto(url);
    await page.waitForSelector('body[data-ready="true"]');
    await page.waitForSelector('#connection.open');
    const id = await startExperiment(page, {
      environment: 'int-int/grid', agent: 'q-learning', parameters: { 'experiment.episodes': String(kEpisodes) },
    });
    const selector = `#exp-${id}-curve svg`;
    await page.waitForSelector(`#exp-${id}[data-status="completed"]`);
    // The last curve message may follow the status by one tick.
    await page.waitForFunction(([s, n]) => Number(document.querySelector(s).dataset.episodes) === n, [selector, kEpisodes]);
    const live = await drawnCurve(page, selector);
    const expected = chunked(path.join(out, 'runs', id, 'episodes.csv'), live.perBin);
    check(expected.episodes === kEpisodes, `the CSV has ${expected.episodes} rows, not ${kEpisodes}`);
    check(live.bins[0][0] === 1 && live.bins[live.bins.length - 1][1] === kEpisodes,
          `the curve spans episodes ${live.bins[0][0]}..${live.bins[live.bins.length - 1][1]}, not 1..${kEpisodes}`);
    compare(live, expected, 'live');
    const caption = await page.textContent(`#exp-${id}-curve figcaption`);
    check(caption.includes(`each ${live.perBin} episodes`), `the caption '${caption}' does not say ${live.perBin} episodes a point`);
    console.log(`live: ${live.bins.length} bins of ${live.perBin} episodes = the CSV's ${kEpisodes} rows; '${caption}'`);
    await page.screenshot({ path: path.join(out, 'ui-fast-curve.png') });

    await page.reload();
    await page.waitForSelector('body[data-ready="true"]');
    await page.waitForSelector('#connection.open');
    await page.waitForFunction(([s, n]) => document.querySelector(s) && Number(document.querySelector(s).dataset.episodes) === n,
                               [selector, kEpisodes]);
    compare(await drawnCurve(page, selector), expected, 'after a reload');
    console.log('after a reload: the same bins, from episode 1');
    // The record: the seed the server picked (none was typed) and the command that repeats the run.
    const manifest = JSON.parse(fs.readFileSync(path.join(out, 'runs', id, 'manifest.json'), 'utf8'));
    check(manifest.status === 'complete', `the manifest says '${manifest.status}'`);
    const seedShown = await page.textContent(`#exp-${id}-seed`);
    check(seedShown === String(manifest.seed), `the card shows seed '${seedShown}', the manifest ${manifest.seed}`);
    const command = await page.getAttribute(`#exp-${id}-copy-run`, 'data-command');
    check(command === manifest.rerun && command.includes(`--seed ${manifest.seed}`),
          `the card's command '${command}' is not the manifest's '${manifest.rerun}'`);
    console.log(`seed ${seedShown}; copy as: ${command}`);

    // Close the finished card: it goes, its files stay.
    await page.click(`#exp-${id}-close`);
    await page.waitForSelector(`#exp-${id}`, { state: 'detached' });
    check(fs.existsSync(path.join(out, 'runs', id, 'episodes.csv')), 'closing deleted the report');

    // A restart on the same folder: new experiments start, under ids not used before.
    session.server.stop();
    await session.server.exit.catch(() => {});
    const restarted = session.spawn(['ui', '--port', '0', '--out', path.join(out, 'runs')]);
    const restartedUrl = await restarted.waitForLine(/^rlbridge ui: listening on (http:\/\/\S+)$/);
    await page.goto(restartedUrl);
    await page.waitForSelector('body[data-ready="true"]');
    await page.waitForSelector('#connection.open');
    const next = await startExperiment(page, {
      environment: 'int-int/grid', agent: 'q-learning', seed: 1, parameters: { 'experiment.episodes': '100' },
    });
    check(next !== id, `the restarted server reused id ${id}`);
    await page.waitForSelector(`#exp-${next}[data-status="completed"]`);
    console.log(`after a restart on the same --out: started ${next}`);

    check(pageErrors.length === 0, `errors in the page: ${pageErrors.join(' | ')}`);
    console.log('PASS');
    return 0;
  });
}

run(main);
