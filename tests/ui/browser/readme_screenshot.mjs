// The README's picture of `rlbridge ui` (docs/images/ui.png): Q-learning and SARSA side by side on
// the Cichosz grid, and an actor-critic on the mountain car, each with its live curve and its
// environment drawn by the presenter.
//
//   node tests/ui/browser/readme_screenshot.mjs --rlbridge build/tools/rlbridge \
//       --modules build/tests/ui/browser/npm/node_modules --out build/tests/ui/browser/readme \
//       --png docs/images/ui.png
//
// (`ctest -R ui_browser` installs the modules first.)

import path from 'node:path';
import { parseArguments, run, startExperiment, withUiPage } from './ui_session.mjs';

// A small learning rate spreads the grid agents' learning over thousands of episodes, so their
// curves show it while they run.
const kSlowGrid = { 'environment.grid_type': 'cichosz-phd', 'agent.beta': '0.002', 'experiment.episodes': '0' };
const kExperiments = [
  { environment: 'int-int/grid', agent: 'q-learning', seed: 1, parameters: kSlowGrid, points: 3000 },
  { environment: 'int-int/grid', agent: 'sarsa', seed: 1, parameters: kSlowGrid, points: 3000 },
  { environment: 'double-int/mountain-car', agent: 'actor-critic', seed: 1, parameters: { 'experiment.episodes': '0' },
    points: 10 },
];

async function main() {
  const options = parseArguments(process.argv.slice(2), { chromium: '/usr/bin/chromium' },
                                 ['rlbridge', 'modules', 'out', 'png']);
  const out = path.resolve(options.out);
  return withUiPage({ ...options, out, viewport: { width: 1600, height: 1000 } }, async (page, url) => {
    await page.goto(url);
    await page.waitForSelector('body[data-ready="true"]');
    const started = [];
    for (const experiment of kExperiments) started.push({ id: await startExperiment(page, experiment), ...experiment });
    // Every card has drawn its environment and has a curve worth looking at; the slowest first, so
    // the grids' curves are caught while their learning still fills the plot.
    for (const { id, points } of started.reverse()) {
      await page.waitForFunction((selector) => document.querySelector(selector).hasAttribute('src'), `#exp-${id}-frame`);
      await page.waitForFunction(([selector, enough]) => Number(document.querySelector(selector).dataset.episodes) >= enough,
                                 [`#exp-${id}-curve svg`, points]);
    }
    await page.$eval('#new-experiment', (form) => { form.scrollTop = 0; });
    await page.screenshot({ path: path.resolve(options.png) });
    console.log(`wrote ${options.png}`);
    return 0;
  });
}

run(main);
