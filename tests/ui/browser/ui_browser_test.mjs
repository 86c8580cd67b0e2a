// The rlbridge ui page in a real browser: the system's headless Chromium driven by playwright-core.
// Starts `rlbridge ui --port 0`, reads its listening line, and does what a user does: start an
// experiment (grid + q-learning) and a second one beside it, watch the curve grow and the drawing
// change, change a parameter, try an invalid value and see the server's own message, present the
// policy, stop, download the CSV (the report file itself) and the plot, with the URL's token on every
// call. Screenshots go to --out.
//
//   node ui_browser_test.mjs --rlbridge build/tools/rlbridge --modules DIR --out DIR [--chromium PATH]
//
// Exit 0 = passed, 1 = failed, 77 = skipped (no Chromium, and CI is not set).

import fs from 'node:fs';
import path from 'node:path';
import { check, parseArguments, run, selectComponents, startExperiment, withUiPage } from './ui_session.mjs';

async function main() {
  const options = parseArguments(process.argv.slice(2), { chromium: '/usr/bin/chromium' }, ['rlbridge', 'modules', 'out']);
  const out = path.resolve(options.out);
  return withUiPage({ ...options, out, viewport: { width: 1500, height: 980 } }, async (page, url) => {
    const pageErrors = [];
    page.on('pageerror', (error) => pageErrors.push(error.message));
    // Refused requests are logged by Chromium as failed loads; those are expected here (the test
    // provokes them). Anything else logged as an error is a defect of the page.
    page.on('console', (message) => {
      if (message.type() === 'error' && !message.text().startsWith('Failed to load resource'))
        pageErrors.push(message.text());
    });

    // A server bound beyond loopback prints its URL with ?token=...; this one, on loopback, ignores
    // it, which lets the test check that the page passes it on: every API call and the WebSocket.
    const token = 'a11ce0f7e57b0b5e';
    const calls = [];
    page.on('request', (request) => calls.push(request.url()));
    page.on('websocket', (socket) => calls.push(socket.url()));
    await page.goto(`${url}?token=${token}`);
    await page.waitForSelector('body[data-ready="true"]');
    await page.waitForSelector('#connection.open');

    // Components grouped by problem type; the grid's fitting agents include q-learning.
    const groups = await page.$$eval('#environment optgroup', (nodes) => nodes.map((n) => n.label));
    check(groups.some((label) => label.startsWith('int-int')), `no int-int group among ${groups.join(', ')}`);
    await selectComponents(page, 'int-int/grid', 'q-learning');

    // What the user typed in the environment's and experiment's fields stays when the agent changes.
    const episodesDefault = await page.inputValue('[name="experiment.episodes"]');
    await page.fill('[name="experiment.episodes"]', '1234');
    await page.selectOption('#agent', 'sarsa');
    const kept = await page.inputValue('[name="experiment.episodes"]');
    check(kept === '1234', `experiment.episodes became '${kept}' when the agent changed`);
    await page.selectOption('#agent', 'q-learning');
    await page.fill('[name="experiment.episodes"]', episodesDefault);

    // An out-of-bounds value at start: the page hints, the server refuses with the CLI's words.
    await page.fill('[name="agent.beta"]', '-1');
    check(await page.getAttribute('[name="agent.beta"]', 'aria-invalid') === 'true', 'no bounds hint for beta = -1');
    await page.click('#start');
    const refusal = await page.waitForSelector('#form-message.error');
    const refusalText = await refusal.textContent();
    const direct = await page.evaluate(async () => {
      const response = await fetch('/api/experiments' + window.location.search, {
        method: 'POST', headers: { 'Content-Type': 'application/json' },
        body: JSON.stringify({ agent: 'q-learning', environment: 'grid', parameters: { 'agent.beta': '-1' } }),
      });
      return { status: response.status, body: await response.json() };
    });
    check(direct.status === 400, `the server accepted beta = -1 (HTTP ${direct.status})`);
    check(refusalText === direct.body.error, `the page shows '${refusalText}', the server said '${direct.body.error}'`);
    console.log(`refused at start, verbatim: ${refusalText}`);

    // Start grid + q-learning for good, with no episode limit so it runs until we stop it, and
    // sarsa beside it, as a user comparing agents would.
    const id = await startExperiment(page, {
      environment: 'int-int/grid', agent: 'q-learning', seed: 7,
      parameters: { 'agent.beta': '0.1', 'experiment.episodes': '0' },
    });
    console.log(`started ${id}`);
    const at = (suffix) => `#exp-${id}-${suffix}`;
    // The second one is bounded, so that it leaves the CPU to the rest of the test after a few seconds.
    const second = await startExperiment(page, {
      environment: 'int-int/grid', agent: 'sarsa',
      parameters: { 'experiment.episodes': '0', 'experiment.total_steps': '3000000' },
    });
    check(await page.$$eval('article.card', (cards) => cards.length) === 2, 'the two experiments are not side by side');
    await page.waitForSelector(`#exp-${second}:is([data-status="running"], [data-status="completed"])`);

    // Live: the curve gains points and the environment drawing changes.
    await page.waitForFunction((selector) => Number(document.querySelector(selector).dataset.episodes) >= 5,
                               `${at('curve')} svg`);
    await page.waitForFunction((selector) => Number(document.querySelector(selector).dataset.frames) >= 1, at('frame'));
    const firstFrame = await page.getAttribute(at('frame'), 'src');
    check(firstFrame.startsWith('data:image/svg+xml'), `the frame is not an SVG image: ${firstFrame.slice(0, 40)}`);
    await page.waitForFunction(([selector, first]) => document.querySelector(selector).getAttribute('src') !== first,
                               [at('frame'), firstFrame]);
    const frameDrawn = await page.$eval(at('frame'), (img) => img.complete && img.naturalWidth > 0);
    check(frameDrawn, 'the environment frame did not decode as an image');
    await page.waitForFunction((selector) => Number(document.querySelector(selector).textContent.replace(/,/g, '')) > 0,
                               at('rate'));
    console.log(`curve ${await page.getAttribute(`${at('curve')} svg`, 'data-episodes')} episodes, ` +
                `steps/s ${await page.textContent(at('rate'))}`);

    // A parameter change while it runs is accepted...
    await page.selectOption(at('change-path'), 'agent.beta');
    await page.fill(at('change-value'), '0.2');
    await page.click(at('change-apply'));
    await page.waitForSelector(`${at('message')}.ok`);
    check((await page.textContent(at('message'))).includes('accepted'), 'the change of agent.beta was not accepted');
    // ...and an invalid one shows the server's message verbatim.
    await page.fill(at('change-value'), '11');
    await page.click(at('change-apply'));
    await page.waitForSelector(`${at('message')}.error`);
    const changeRefusal = await page.textContent(at('message'));
    const directChange = await page.evaluate(async (experiment) => {
      const response = await fetch(`/api/experiments/${experiment}/parameters` + window.location.search, {
        method: 'POST', headers: { 'Content-Type': 'application/json' },
        body: JSON.stringify({ path: 'agent.beta', value: '11' }),
      });
      return { status: response.status, body: await response.json() };
    }, id);
    check(directChange.status === 400, `the server accepted agent.beta = 11 (HTTP ${directChange.status})`);
    check(changeRefusal === directChange.body.error,
          `the card shows '${changeRefusal}', the server said '${directChange.body.error}'`);
    console.log(`refused while running, verbatim: ${changeRefusal}`);

    // Present the policy: accepted, and frames keep coming.
    await page.check(at('present'));
    await page.waitForSelector(`${at('message')}.ok`);
    const listed = await page.evaluate(async () => (await fetch('/api/experiments' + window.location.search)).json());
    check(listed.find((experiment) => experiment.id === id).presenting === true, `the server is not presenting ${id}`);
    const framesBefore = Number(await page.getAttribute(at('frame'), 'data-frames'));
    await page.waitForFunction(([selector, before]) => Number(document.querySelector(selector).dataset.frames) > before,
                               [at('frame'), framesBefore]);
    await page.screenshot({ path: path.join(out, 'ui.png') });

    // Stop: the card says so and its controls are disabled.
    await page.click(at('stop'));
    await page.waitForSelector(`#exp-${id}[data-status="stopped"]`);
    check(await page.isDisabled(at('stop')), 'Stop is still enabled after stopping');
    await page.waitForFunction((selector) => document.querySelector(selector).textContent === 'stopped', at('message'));

    // The CSV download: a header and whole rows, as many fields in each as in the header.
    const [download] = await Promise.all([page.waitForEvent('download'), page.click(at('csv'))]);
    const csvPath = path.join(out, `${id}-report.csv`);
    await download.saveAs(csvPath);
    const lines = fs.readFileSync(csvPath, 'utf8').split('\n');
    check(lines[lines.length - 1] === '', 'the CSV does not end with a newline (a cut row)');
    lines.pop();
    const header = lines[0].split(',');
    check(header.includes('episode') && header.includes('episode_return'), `unexpected CSV header: ${lines[0]}`);
    check(lines.length > 1, 'the CSV has no rows');
    const cut = lines.findIndex((line) => line.split(',').length !== header.length);
    check(cut === -1, `CSV row ${cut + 1} is not whole: '${lines[cut]}'`);
    // After the stop the report is final: the download is that file, byte for byte (API.md: DIR/ID/episodes.csv).
    const onDisk = fs.readFileSync(path.join(out, 'runs', id, 'episodes.csv'));
    check(onDisk.equals(fs.readFileSync(csvPath)), 'the downloaded CSV differs from the report file the server wrote');
    console.log(`CSV: ${lines.length - 1} whole rows, the same bytes as the report file`);

    // The plot link gives the learning curve as SVG.
    const plot = await page.evaluate(async (href) => {
      const response = await fetch(href);
      return { status: response.status, type: response.headers.get('content-type'), text: await response.text() };
    }, await page.getAttribute(at('plot'), 'href'));
    check(plot.status === 200 && plot.type.startsWith('image/svg+xml') && plot.text.includes('<svg'),
          `the plot link answered ${plot.status} ${plot.type}`);

    await page.screenshot({ path: path.join(out, 'ui-stopped.png'), fullPage: true });
    check(pageErrors.length === 0, `errors in the page: ${pageErrors.join(' | ')}`);
    const api = calls.filter((call) => /\/(api\/|ws\b)/.test(new URL(call).pathname));
    check(api.some((call) => call.startsWith('ws:')), 'no WebSocket seen');
    const bare = api.filter((call) => new URL(call).searchParams.get('token') !== token);
    check(bare.length === 0, `requests without the page's token: ${bare.slice(0, 3).join(', ')}`);
    console.log(`PASS; screenshots in ${out}`);
    return 0;
  });
}

run(main);
