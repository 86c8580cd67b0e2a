// rlbridge ui: dotRL's experiment window as a page. Pick an environment (grouped by problem
// type), an agent that fits it, set parameters, start experiments side by side and watch them.

import { api, LiveChannel, ServerError } from './api.js';
import { createEditorGroup, parameterPath } from './params.js';
import { ExperimentCard } from './experiment_card.js';
import { renderSessions } from './sessions.js';

const byId = (id) => document.getElementById(id);
const environmentSelect = byId('environment');
const agentSelect = byId('agent');
const seedInput = byId('seed');
const parameterBox = byId('parameters');
const formMessage = byId('form-message');
const cardsBox = byId('experiments');
const connection = byId('connection');

const state = {
  components: { agents: [], environments: [], experiment: { parameters: [] } },
  groups: [],            // editor groups of the form
  cards: new Map(),      // id -> ExperimentCard
  started: new Map(),    // id -> problem type we asked for, to find the right parameter lists
};

const key = (component) => `${component.problem_type}/${component.name}`;
const findComponent = (list, name, problemType) =>
  list.find((c) => c.name === name && (!problemType || c.problem_type === problemType)) ||
  list.find((c) => c.name === name);

function say(text, kind) {
  formMessage.textContent = text;
  formMessage.className = `message ${kind}`;
  formMessage.setAttribute('role', kind === 'error' ? 'alert' : 'status');
}

function fillEnvironments() {
  environmentSelect.replaceChildren();
  const groups = new Map();
  for (const environment of state.components.environments) {
    if (!groups.has(environment.problem_type)) {
      const group = document.createElement('optgroup');
      group.label = `${environment.problem_type} (state-action)`;
      groups.set(environment.problem_type, group);
      environmentSelect.appendChild(group);
    }
    const option = document.createElement('option');
    option.value = key(environment);
    option.textContent = environment.name + (environment.presenter ? '' : ' (no drawing)');
    option.title = environment.description || '';
    groups.get(environment.problem_type).appendChild(option);
  }
  const grid = state.components.environments.find((e) => e.name === 'grid');
  if (grid) environmentSelect.value = key(grid);
}

function selectedEnvironment() {
  return state.components.environments.find((e) => key(e) === environmentSelect.value);
}
function selectedAgent() {
  const environment = selectedEnvironment();
  return environment && findComponent(state.components.agents, agentSelect.value, environment.problem_type);
}

// Bumped on every environment change, so an answer to an older pick is dropped.
let fitsRequest = 0;

async function fillAgents() {
  const environment = selectedEnvironment();
  if (!environment) return;
  const previous = agentSelect.value;
  const request = ++fitsRequest;
  const form = byId('new-experiment');
  form.dataset.loading = 'true';  // tests (and styles) wait for the editors of this pick
  let names;
  try {
    // fits names agents for any registration of that environment name; keep this problem type's.
    names = (await api.fits(environment.name)).agents
      .filter((name) => state.components.agents.some((a) => a.name === name && a.problem_type === environment.problem_type));
  } catch (error) {
    say(error.message, 'error');
    names = [];
  }
  if (request !== fitsRequest) return;
  delete form.dataset.loading;
  agentSelect.replaceChildren();
  for (const name of names) {
    const agent = findComponent(state.components.agents, name, environment.problem_type);
    const option = document.createElement('option');
    option.value = option.textContent = name;
    option.title = agent ? agent.description || '' : '';
    agentSelect.appendChild(option);
  }
  const preferred = [previous, 'q-learning'].find((name) => names.includes(name));
  if (preferred) agentSelect.value = preferred;
  byId('environment-help').textContent = environment.description || '';
  fillParameters();
}

// The form is rebuilt for each pick; what the user typed stays wherever the same parameter is
// still there (the environment's and experiment's fields when only the agent changes, and so on).
function fillParameters() {
  const edited = new Map();
  for (const group of state.groups)
    for (const editor of group.editors)
      if (!editor.isDefault()) edited.set(`${group.owner}|${editor.path}`, editor.value());
  const environment = selectedEnvironment();
  const agent = selectedAgent();
  byId('agent-help').textContent = agent ? agent.description || '' : 'no agent fits this environment';
  state.groups = [
    createEditorGroup(`Environment: ${environment ? environment.name : '–'}`, 'environment',
                      environment ? environment.parameters : []),
    createEditorGroup(`Agent: ${agent ? agent.name : '–'}`, 'agent', agent ? agent.parameters : []),
    createEditorGroup('Experiment', 'experiment', state.components.experiment.parameters),
  ];
  const owners = [environment && key(environment), agent && key(agent), 'experiment'];
  state.groups.forEach((group, i) => {
    group.owner = owners[i];
    for (const editor of group.editors) {
      const text = edited.get(`${group.owner}|${editor.path}`);
      if (text !== undefined) editor.restore(text);
    }
  });
  parameterBox.replaceChildren(...state.groups.map((g) => g.fieldset));
}

async function startExperiment(event) {
  event.preventDefault();
  const environment = selectedEnvironment();
  const agent = selectedAgent();
  if (!environment || !agent) {
    say('pick an environment and an agent that fits it', 'error');
    return;
  }
  const parameters = {};
  for (const group of state.groups)
    for (const editor of group.editors)
      if (!editor.isDefault()) parameters[editor.path] = editor.value();
  const spec = { agent: agent.name, environment: environment.name, problem_type: environment.problem_type,
                 parameters };
  const seed = seedInput.value.trim();
  // A seed the browser can hold exactly goes as a number; anything else as typed, so the server's
  // message says what is wrong with it.
  if (seed !== '') spec.seed = /^\d+$/.test(seed) && Number.isSafeInteger(Number(seed)) ? Number(seed) : seed;
  const button = byId('start');
  button.disabled = true;
  try {
    const { id } = await api.start(spec);
    state.started.set(id, environment.problem_type);
    say(`started ${id}: ${agent.name} on ${environment.name}`, 'ok');
    await refreshExperiments();
    // The new card may be below the fold, where it would get no frames: bring it on screen.
    const card = state.cards.get(id);
    if (card) card.root.scrollIntoView({ block: 'nearest' });
  } catch (error) {
    say(error instanceof ServerError ? error.message : `request failed: ${error.message}`, 'error');
    // Where the user looks: the refusal beside the Start button, not somewhere below the fold.
    byId('form-message').scrollIntoView({ block: 'nearest' });
  } finally {
    button.disabled = false;
  }
}

function componentsOf(experiment) {
  const problemType = experiment.problem_type || state.started.get(experiment.id);
  return {
    agent: findComponent(state.components.agents, experiment.agent, problemType),
    environment: findComponent(state.components.environments, experiment.environment, problemType),
  };
}

// The parameters a running experiment accepts: those changeable at any time.
function changeableParameters(experiment) {
  const { agent, environment } = componentsOf(experiment);
  const list = [];
  const add = (prefix, parameters) => {
    for (const parameter of parameters || [])
      if (parameter.changeable !== 'before-start') list.push({ path: parameterPath(prefix, parameter), parameter });
  };
  add('agent', agent && agent.parameters);
  add('environment', environment && environment.parameters);
  add('experiment', state.components.experiment.parameters);
  return list;
}

function showExperiments(experiments) {
  // The list is whole: a card whose experiment is not in it was closed.
  const listed = new Set(experiments.map((experiment) => experiment.id));
  for (const [id, card] of state.cards) {
    if (listed.has(id)) continue;
    card.remove();
    state.cards.delete(id);
  }
  for (const experiment of experiments) {
    const card = state.cards.get(experiment.id);
    if (card) {
      card.update(experiment);
      continue;
    }
    const { environment } = componentsOf(experiment);
    const created = new ExperimentCard({ ...experiment, presenter: environment && environment.presenter },
                                       changeableParameters(experiment), channel);
    state.cards.set(experiment.id, created);
    cardsBox.append(created.root);
  }
  byId('no-experiments').hidden = state.cards.size > 0;
}

async function refreshExperiments() {
  try {
    showExperiments(await api.experiments());
  } catch (error) {
    say(error.message, 'error');
  }
}

function onLiveMessage(message) {
  const card = message.id !== undefined ? state.cards.get(message.id) : undefined;
  switch (message.type) {
    case 'experiments':
      if (Array.isArray(message.experiments)) showExperiments(message.experiments);
      break;
    case 'stats':
      if (card) card.onStats(message);
      break;
    case 'curve':
      if (card) card.onCurve(message);
      break;
    case 'frame':
      if (card) card.onFrame(message);
      break;
    case 'sessions':
      renderSessions(byId('sessions-table'), byId('no-sessions'), message.sessions);
      break;
    case 'error':
      console.warn('rlbridge ui server:', message.message);
      break;
    default:
      break;
  }
}

function showTab(name) {
  for (const tab of document.querySelectorAll('[role="tab"]')) {
    const selected = tab.dataset.tab === name;
    tab.setAttribute('aria-selected', String(selected));
    byId(tab.getAttribute('aria-controls')).hidden = !selected;
  }
}

function onConnection(open) {
  // Every connection starts with the whole curve so far, so what an earlier one sent goes.
  if (open) for (const card of state.cards.values()) card.curve.clear();
  connection.textContent = open ? 'live' : 'reconnecting…';
  connection.className = open ? 'connection open' : 'connection closed';
}

// Opened once the components are known: the greeting's experiments become cards at once, so the
// curves that follow them have somewhere to go.
let channel = null;

async function main() {
  for (const tab of document.querySelectorAll('[role="tab"]'))
    tab.addEventListener('click', () => showTab(tab.dataset.tab));
  environmentSelect.addEventListener('change', fillAgents);
  agentSelect.addEventListener('change', fillParameters);
  byId('new-experiment').addEventListener('submit', startExperiment);
  try {
    state.components = await api.components();
  } catch (error) {
    say(`cannot read the components: ${error.message}`, 'error');
    return;
  }
  state.components.experiment = state.components.experiment || { parameters: [] };
  channel = new LiveChannel(onLiveMessage, onConnection);
  if (!state.components.environments.length) {
    // `rlbridge core --ui` runs no experiments of its own: only its sessions are worth showing.
    byId('tab-experiments').hidden = true;
    document.querySelector('h1 span').textContent = 'RL-Glue core';
    showTab('sessions');
    document.body.dataset.ready = 'true';
    return;
  }
  fillEnvironments();
  await fillAgents();
  await refreshExperiments();
  document.body.dataset.ready = 'true';
}

main();
