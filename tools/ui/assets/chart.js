// A learning curve drawn as inline SVG: episode on x, episode return on y, axes with round ticks.
// Built with createElementNS, so no text is ever parsed as markup.

const SVG = 'http://www.w3.org/2000/svg';
const kWidth = 320, kHeight = 190;                                  // viewBox units
const kMargin = { left: 46, right: 14, top: 10, bottom: 32 };
const kTickCount = 5;                                               // about this many per axis

function element(name, attributes, parent) {
  const node = document.createElementNS(SVG, name);
  for (const [key, value] of Object.entries(attributes)) node.setAttribute(key, String(value));
  if (parent) parent.appendChild(node);
  return node;
}

// Ticks at 1, 2 or 5 times a power of ten covering [low, high] (Heckbert, "Nice numbers for graph
// labels", Graphics Gems 1990).
export function niceTicks(low, high, count = kTickCount) {
  if (!(high > low)) {
    const pad = Math.abs(low) > 0 ? Math.abs(low) * 0.1 : 1;
    low -= pad;
    high += pad;
  }
  const rough = (high - low) / count;
  const power = Math.pow(10, Math.floor(Math.log10(rough)));
  const fraction = rough / power;
  const step = (fraction < 1.5 ? 1 : fraction < 3 ? 2 : fraction < 7 ? 5 : 10) * power;
  const first = Math.floor(low / step) * step;
  const last = Math.ceil(high / step) * step;
  const ticks = [];
  for (let value = first; value <= last + step / 2; value += step) ticks.push(Number(value.toPrecision(12)));
  return ticks;
}

// Short tick labels: 2500, 40k, 1.5M, 0.001; long ones would run into their neighbours.
function label(value) {
  const magnitude = Math.abs(value);
  const short = (number) => String(Number(number.toPrecision(3)));
  if (magnitude >= 1e6) return short(value / 1e6) + 'M';
  if (magnitude >= 1e4) return short(value / 1e3) + 'k';
  if (magnitude !== 0 && magnitude < 1e-3) return value.toExponential(0);
  return String(Number(value.toPrecision(4)));
}

// The server bins every episode (core/reporting/curve_bins.h) and sends the whole binned curve each
// time: [first episode, last episode, mean, min, max] per bin of k episodes. The card draws those
// bins as they are, the mean as the line and min..max as a band, so what it shows is the CSV's
// episodes, none left out, however fast the run.
export class LearningCurve {
  // `caption` (optional) is told how many episodes a point stands for.
  constructor(container, title, caption) {
    this.caption = caption;
    this.pending = false;
    this.clear();
    this.svg = element('svg', {
      viewBox: `0 0 ${kWidth} ${kHeight}`, class: 'curve', role: 'img', 'aria-label': title,
    }, container);
    this.draw();
  }

  // Forgets every point: a reconnected server sends the whole curve again.
  clear() {
    this.bins = [];
    this.episodesPerBin = 1;
    this.episodes = 0;
    if (this.svg) this.draw();
  }

  // A "curve" message: it replaces the curve. Drawing waits for the next animation frame, so a
  // burst of messages costs one redraw.
  set(message) {
    if (!Array.isArray(message.bins)) return;
    this.bins = message.bins.filter((bin) => Array.isArray(bin) && bin.length === 5 && bin.every(Number.isFinite));
    this.episodesPerBin = Number.isFinite(message.episodes_per_bin) ? message.episodes_per_bin : 1;
    this.episodes = Number.isFinite(message.episodes) ? message.episodes : 0;
    if (!this.pending) {
      this.pending = true;
      requestAnimationFrame(() => {
        this.pending = false;
        this.draw();
      });
    }
  }

  // [episode, mean, min, max] per drawn point: a bin's episodes' mean at their middle episode.
  drawn() {
    return this.bins.map(([first, last, mean, low, high]) => [(first + last) / 2, mean, low, high]);
  }

  draw() {
    const svg = this.svg;
    while (svg.firstChild) svg.removeChild(svg.firstChild);
    const points = this.drawn();
    const perBin = this.episodesPerBin;
    // What is drawn, for a reader's tools (and the browser test, which checks it against the CSV).
    svg.dataset.episodes = String(this.episodes);
    svg.dataset.episodesPerBin = String(perBin);
    svg.dataset.bins = JSON.stringify(this.bins);
    if (this.caption) {
      this.caption.textContent = perBin > 1
        ? `return per episode: mean of each ${perBin} episodes, band min–max (${this.episodes} episodes)`
        : `return per episode (${this.episodes} episodes)`;
    }
    const plotLeft = kMargin.left, plotRight = kWidth - kMargin.right;
    const plotTop = kMargin.top, plotBottom = kHeight - kMargin.bottom;
    element('rect', { x: plotLeft, y: plotTop, width: plotRight - plotLeft, height: plotBottom - plotTop,
                      class: 'plot-area' }, svg);

    let [xMin, xMax, yMin, yMax] = [0, 10, 0, 1];
    if (points.length) {
      [xMin, xMax, yMin, yMax] = [Infinity, -Infinity, Infinity, -Infinity];
      for (const [x, , low, high] of points) {
        xMin = Math.min(xMin, x);
        xMax = Math.max(xMax, x);
        yMin = Math.min(yMin, low);
        yMax = Math.max(yMax, high);
      }
    }
    // A little room above and below, so a flat curve at its limit does not hide in the axis.
    const yPad = (yMax - yMin) * 0.05;
    const xTicks = niceTicks(xMin, xMax);
    const yTicks = niceTicks(yMin - yPad, yMax + yPad);
    const [x0, x1] = [xTicks[0], xTicks[xTicks.length - 1]];
    const [y0, y1] = [yTicks[0], yTicks[yTicks.length - 1]];
    const sx = (x) => plotLeft + ((x - x0) / (x1 - x0)) * (plotRight - plotLeft);
    const sy = (y) => plotBottom - ((y - y0) / (y1 - y0)) * (plotBottom - plotTop);

    for (const tick of xTicks) {
      const x = sx(tick);
      element('line', { x1: x, y1: plotTop, x2: x, y2: plotBottom, class: 'grid' }, svg);
      element('line', { x1: x, y1: plotBottom, x2: x, y2: plotBottom + 4, class: 'axis' }, svg);
      element('text', { x, y: plotBottom + 15, class: 'tick', 'text-anchor': 'middle' }, svg).textContent = label(tick);
    }
    for (const tick of yTicks) {
      const y = sy(tick);
      element('line', { x1: plotLeft, y1: y, x2: plotRight, y2: y, class: 'grid' }, svg);
      element('line', { x1: plotLeft - 4, y1: y, x2: plotLeft, y2: y, class: 'axis' }, svg);
      element('text', { x: plotLeft - 6, y: y + 3, class: 'tick', 'text-anchor': 'end' }, svg).textContent = label(tick);
    }
    element('line', { x1: plotLeft, y1: plotBottom, x2: plotRight, y2: plotBottom, class: 'axis' }, svg);
    element('line', { x1: plotLeft, y1: plotTop, x2: plotLeft, y2: plotBottom, class: 'axis' }, svg);
    element('text', { x: (plotLeft + plotRight) / 2, y: kHeight - 3, class: 'axis-title', 'text-anchor': 'middle' },
            svg).textContent = 'episode';
    element('text', { x: 10, y: (plotTop + plotBottom) / 2, class: 'axis-title', 'text-anchor': 'middle',
                      transform: `rotate(-90 10 ${(plotTop + plotBottom) / 2})` }, svg).textContent = 'return';

    if (points.length === 0) {
      element('text', { x: (plotLeft + plotRight) / 2, y: (plotTop + plotBottom) / 2, class: 'empty',
                        'text-anchor': 'middle' }, svg).textContent = 'waiting for the first episode';
      return;
    }
    const xy = (x, y) => `${sx(x).toFixed(1)},${sy(y).toFixed(1)}`;
    if (perBin > 1) {
      const band = points.map(([x, , , high]) => xy(x, high))
        .concat(points.slice().reverse().map(([x, , low]) => xy(x, low)));
      element('polygon', { points: band.join(' '), class: 'band' }, svg);
    }
    element('polyline', { points: points.map(([x, y]) => xy(x, y)).join(' '), class: 'line' }, svg);
  }
}
