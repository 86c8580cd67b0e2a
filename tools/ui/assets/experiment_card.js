// One running (or finished) experiment, live: its numbers, its learning curve, the presenter's
// drawing of the environment, and the controls dotRL's experiment window had.

import { api, ServerError } from './api.js';
import { LearningCurve } from './chart.js';
import { domainText } from './params.js';

function make(tag, attributes = {}, text) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) {
    if (key === 'class') node.className = value;
    else node.setAttribute(key, value);
  }
  if (text !== undefined) node.textContent = text;
  return node;
}

function formatRate(value) {
  if (!Number.isFinite(value)) return '–';
  return value >= 1000 ? Math.round(value).toLocaleString('en-US') : value.toFixed(1);
}

export class ExperimentCard {
  // experiment: {id, agent, environment, status, error?}; changeable: [{path, parameter}] a running
  // experiment accepts; channel: the LiveChannel for frame subscriptions.
  constructor(experiment, changeable, channel) {
    this.id = experiment.id;
    this.channel = channel;
    this.subscribed = false;
    const prefix = `exp-${this.id}`;
    const root = make('article', { class: 'card', id: prefix, 'data-id': this.id,
                                   'aria-label': `experiment ${this.id}` });
    this.root = root;

    const header = make('header', { class: 'card-header' });
    header.appendChild(make('h2', {}, `${this.id} · ${experiment.agent} on ${experiment.environment}`));
    this.statusBadge = make('span', { class: 'status', id: `${prefix}-status`, 'aria-label': 'status' });
    header.appendChild(this.statusBadge);
    root.appendChild(header);

    const stats = make('dl', { class: 'stats' });
    const stat = (name, title) => {
      const wrapper = make('div');
      wrapper.append(make('dt', {}, title));
      const value = make('dd', { id: `${prefix}-${name}`, 'aria-label': title }, '–');
      wrapper.append(value);
      stats.append(wrapper);
      return value;
    };
    this.episodeValue = stat('episode', 'episode');
    this.stepsValue = stat('steps', 'steps');
    this.rateValue = stat('rate', 'steps/s');
    this.seedValue = stat('seed', 'seed');
    root.appendChild(stats);

    const views = make('div', { class: 'views' });
    const curveBox = make('figure', { class: 'curve-box', id: `${prefix}-curve` });
    const curveCaption = make('figcaption');
    this.curve = new LearningCurve(curveBox, `learning curve of ${this.id}`, curveCaption);
    curveBox.appendChild(curveCaption);
    const frameBox = make('figure', { class: 'frame-box' });
    // The presenter's SVG goes in as an image: an <img> never runs scripts or reaches the page.
    this.frame = make('img', { id: `${prefix}-frame`, class: 'frame', alt: `environment of ${this.id}`,
                               'data-frames': '0' });
    const noFrame = make('p', { class: 'frame-empty' },
                         experiment.presenter === false ? 'this environment has no drawing' : 'no drawing yet');
    this.frameCaption = make('figcaption', {}, 'environment');
    frameBox.append(this.frame, noFrame, this.frameCaption);
    views.append(curveBox, frameBox);
    root.appendChild(views);

    root.appendChild(this.buildParameterBox(prefix, changeable));

    const controls = make('div', { class: 'controls' });
    const presentLabel = make('label', { class: 'toggle', for: `${prefix}-present` });
    this.presentToggle = make('input', { type: 'checkbox', id: `${prefix}-present`, role: 'switch' });
    presentLabel.append(this.presentToggle, document.createTextNode(' Present policy'));
    this.presentToggle.addEventListener('change', () => this.present(this.presentToggle.checked));
    this.stopButton = make('button', { type: 'button', id: `${prefix}-stop`, class: 'danger' }, 'Stop');
    this.stopButton.addEventListener('click', () => this.stop());
    const csv = make('a', { href: api.reportUrl(this.id), id: `${prefix}-csv`,
                            download: `${this.id}-report.csv` }, 'CSV');
    const plot = make('a', { href: api.plotUrl(this.id), id: `${prefix}-plot`, target: '_blank',
                             rel: 'noopener' }, 'Plot');
    // The run as `rlbridge run` repeats it (the manifest's "rerun"): on the clipboard, and visible in
    // the card's message where the clipboard is refused.
    this.copyButton = make('button', { type: 'button', id: `${prefix}-copy-run` }, 'Copy as rlbridge run');
    this.copyButton.addEventListener('click', () => this.copyRerun());
    // A finished card can go (its files stay on disk), leaving room for more experiments.
    this.closeButton = make('button', { type: 'button', id: `${prefix}-close`, disabled: '' }, 'Close');
    this.closeButton.addEventListener('click', () => this.act(() => api.close(this.id), 'closed'));
    controls.append(presentLabel, this.stopButton, csv, plot, this.copyButton, this.closeButton);
    root.appendChild(controls);

    this.message = make('p', { class: 'message', id: `${prefix}-message`, role: 'status' });
    root.appendChild(this.message);

    this.update(experiment);
    // Frames cost the server a drawing each, so ask for them only while the card is on screen
    // (scrolled away or on another tab: no frames).
    this.visible = false;
    this.visibility = new IntersectionObserver((entries) => {
      this.visible = entries[entries.length - 1].isIntersecting;
      this.refreshSubscription();
    });
    this.visibility.observe(root);
  }

  // The card leaves the page (its experiment was closed).
  remove() {
    this.visibility.disconnect();
    if (this.subscribed) this.channel.unsubscribe(this.id);
    this.root.remove();
  }

  refreshSubscription() {
    // A finished run's subscription costs the server nothing and brings its last frame.
    const wanted = this.visible;
    if (wanted === this.subscribed) return;
    this.subscribed = wanted;
    if (wanted) this.channel.subscribe(this.id);
    else this.channel.unsubscribe(this.id);
  }

  buildParameterBox(prefix, changeable) {
    const form = make('form', { class: 'change', id: `${prefix}-change`, 'aria-label': 'change a parameter' });
    const select = make('select', { id: `${prefix}-change-path`, 'aria-label': 'parameter' });
    for (const { path, parameter } of changeable) {
      const option = make('option', { value: path }, path);
      option.title = `${domainText(parameter)} · ${parameter.description || ''}`;
      select.appendChild(option);
    }
    const value = make('input', { type: 'text', id: `${prefix}-change-value`, 'aria-label': 'new value',
                                  spellcheck: 'false', placeholder: 'new value' });
    const fillCurrent = () => {
      const entry = changeable.find((c) => c.path === select.value);
      value.placeholder = entry ? `${domainText(entry.parameter)}` : 'new value';
    };
    select.addEventListener('change', fillCurrent);
    fillCurrent();
    const apply = make('button', { type: 'submit', id: `${prefix}-change-apply` }, 'Change');
    form.append(select, value, apply);
    form.addEventListener('submit', async (event) => {
      event.preventDefault();
      const path = select.value, text = value.value.trim();
      await this.act(() => api.changeParameter(this.id, path, text), `accepted: ${path} = ${text} (applied between two steps)`);
    });
    if (!changeable.length) apply.disabled = true;
    return form;
  }

  // Runs one request; says what happened in the card, with the server's words on a refusal.
  async act(request, successText) {
    try {
      await request();
      this.say(successText, 'ok');
      return true;
    } catch (error) {
      this.say(error instanceof ServerError ? error.message : `request failed: ${error.message}`, 'error');
      return false;
    }
  }

  say(text, kind) {
    this.message.textContent = text;
    this.message.className = `message ${kind}`;
    this.message.setAttribute('role', kind === 'error' ? 'alert' : 'status');
  }

  async present(on) {
    const done = await this.act(() => api.present(this.id, on), on ? 'presenting the policy' : 'learning view');
    this.showPresenting(done ? on : !on);
  }

  // While presenting, the frames show the not-learning policy's copy of the environment.
  showPresenting(on) {
    this.presentToggle.checked = on;
    this.frameCaption.textContent = on ? 'environment · policy presentation (not learning)' : 'environment';
  }

  async stop() {
    this.stopButton.disabled = true;
    let ended;
    const done = await this.act(async () => { ({ ended } = (await api.stop(this.id)) || {}); }, 'stopped');
    if (!done) this.stopButton.disabled = false;
    // The server waits 2 s for the run to stop; a step waiting on a remote peer can take longer.
    else if (ended === false) this.say('stop requested: the run ends after its current step', 'ok');
  }

  async copyRerun() {
    if (!this.rerun) return;
    try {
      await navigator.clipboard.writeText(this.rerun);
      this.say(`copied: ${this.rerun}`, 'ok');
    } catch {
      this.say(this.rerun, 'ok');
    }
  }

  update(experiment) {
    if (typeof experiment.seed === 'string') this.seedValue.textContent = experiment.seed;
    if (typeof experiment.rerun === 'string') {
      this.rerun = experiment.rerun;
      this.copyButton.title = experiment.rerun;
      this.copyButton.dataset.command = experiment.rerun;
    }
    if (typeof experiment.presenting === 'boolean') this.showPresenting(experiment.presenting);
    if (Number.isFinite(experiment.episode)) this.episodeValue.textContent = String(experiment.episode);
    if (Number.isFinite(experiment.total_steps))
      this.stepsValue.textContent = experiment.total_steps.toLocaleString('en-US');
    this.setStatus(experiment.status);
    if (experiment.error) this.say(experiment.error, 'error');
  }

  setStatus(status) {
    if (!status || status === this.status) return;
    this.status = status;
    this.statusBadge.textContent = status;
    this.statusBadge.className = `status ${status}`;
    this.root.dataset.status = status;
    if (status !== 'running') {
      this.stopButton.disabled = true;
      this.closeButton.disabled = false;
      this.presentToggle.disabled = true;
      for (const control of this.root.querySelectorAll('form.change select, form.change input, form.change button'))
        control.disabled = true;
    }
    if (this.visibility) this.refreshSubscription();
  }

  onStats(message) {
    if (Number.isFinite(message.episode)) this.episodeValue.textContent = String(message.episode);
    if (Number.isFinite(message.total_steps)) this.stepsValue.textContent = message.total_steps.toLocaleString('en-US');
    this.setStatus(message.status);
    // A finished run has no rate; its last message says 0.
    this.rateValue.textContent = this.status === 'running' ? formatRate(message.steps_per_second) : '–';
  }

  onCurve(message) {
    this.curve.set(message);
  }

  onFrame(message) {
    if (typeof message.svg !== 'string') return;
    this.frame.src = 'data:image/svg+xml;charset=utf-8,' + encodeURIComponent(message.svg);
    this.frame.dataset.frames = String(Number(this.frame.dataset.frames) + 1);
  }
}
