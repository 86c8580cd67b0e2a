// Parameter editors built from the server's parameter metadata (name, type, default, min, max,
// choices, description, changeable). The page only hints at bounds; the server decides, and its
// message is what the user reads when it refuses.

function numberOrNull(value) {
  if (value === null || value === undefined || value === '') return null;
  const number = Number(value);
  return Number.isFinite(number) ? number : null;
}

// "[0, 1]", "[0, inf)", "epsilon-greedy | boltzmann": the domain as `rlbridge list` shows it.
export function domainText(parameter) {
  if (Array.isArray(parameter.choices) && parameter.choices.length) return parameter.choices.join(' | ');
  if (parameter.type === 'bool') return 'true | false';
  if (parameter.type === 'int' || parameter.type === 'double') {
    const min = numberOrNull(parameter.min), max = numberOrNull(parameter.max);
    return `${min === null ? '(-inf' : '[' + min}, ${max === null ? 'inf)' : max + ']'}`;
  }
  return 'any text';
}

// Why the text would be refused, or null; the server has the last word.
export function boundsHint(parameter, text) {
  if (parameter.type !== 'int' && parameter.type !== 'double') return null;
  const value = Number(text);
  if (text.trim() === '' || !Number.isFinite(value)) return 'not a number';
  if (parameter.type === 'int' && !Number.isInteger(value)) return 'not a whole number';
  const min = numberOrNull(parameter.min), max = numberOrNull(parameter.max);
  if ((min !== null && value < min) || (max !== null && value > max)) return `outside ${domainText(parameter)}`;
  return null;
}

// The path a request names: "agent.alpha", "environment.discount", "experiment.episodes" (the
// experiment's own list may already carry its prefix).
export function parameterPath(prefix, parameter) {
  return parameter.name.startsWith(`${prefix}.`) ? parameter.name : `${prefix}.${parameter.name}`;
}

let editorCount = 0;

// One labelled input for a parameter; value() is its text as the server takes it.
export function createEditor(parameter, path) {
  const id = `param-${path.replace(/[^A-Za-z0-9_-]/g, '-')}-${++editorCount}`;
  const row = document.createElement('div');
  row.className = 'param';
  const label = document.createElement('label');
  label.htmlFor = id;
  label.textContent = parameter.name.replace(/^experiment\./, '');
  label.title = parameter.description || '';
  const defaultText = String(parameter.default ?? '');

  let input;
  if (Array.isArray(parameter.choices) && parameter.choices.length) {
    input = document.createElement('select');
    for (const choice of parameter.choices) {
      const option = document.createElement('option');
      option.value = option.textContent = String(choice);
      input.appendChild(option);
    }
    input.value = defaultText;
  } else if (parameter.type === 'bool') {
    input = document.createElement('input');
    input.type = 'checkbox';
    input.checked = defaultText === 'true';
  } else {
    input = document.createElement('input');
    input.type = 'text';
    input.inputMode = parameter.type === 'int' ? 'numeric' : parameter.type === 'double' ? 'decimal' : 'text';
    input.value = defaultText;
    input.spellcheck = false;
  }
  input.id = id;
  input.name = path;
  input.dataset.path = path;
  input.title = parameter.description || '';

  const help = document.createElement('small');
  help.className = 'help';
  help.id = `${id}-help`;
  help.textContent = `${domainText(parameter)} · ${parameter.description || ''}` +
                     (parameter.changeable === 'before-start' ? ' · fixed once started' : '');
  input.setAttribute('aria-describedby', help.id);

  const hint = document.createElement('small');
  hint.className = 'hint';
  hint.setAttribute('aria-live', 'polite');

  const value = () => (input.type === 'checkbox' ? String(input.checked) : input.value.trim());
  const refreshHint = () => {
    const problem = boundsHint(parameter, value());
    hint.textContent = problem ? `${problem}; the server will refuse it` : '';
    input.setAttribute('aria-invalid', problem ? 'true' : 'false');
  };
  input.addEventListener('input', refreshHint);
  input.addEventListener('change', refreshHint);

  // Puts back a value typed earlier (the form is rebuilt when the agent or environment changes).
  const restore = (text) => {
    if (input.type === 'checkbox') input.checked = text === 'true';
    else input.value = text;
    refreshHint();
  };

  row.append(label, input, hint, help);
  return { row, input, path, value, restore, isDefault: () => value() === defaultText };
}

// A fieldset of editors for one component ("agent", "environment" or "experiment" prefix).
export function createEditorGroup(title, prefix, parameters) {
  const fieldset = document.createElement('fieldset');
  fieldset.className = 'params';
  const legend = document.createElement('legend');
  legend.textContent = title;
  fieldset.appendChild(legend);
  const editors = [];
  for (const parameter of parameters || []) {
    const editor = createEditor(parameter, parameterPath(prefix, parameter));
    editors.push(editor);
    fieldset.appendChild(editor.row);
  }
  if (!editors.length) {
    const none = document.createElement('p');
    none.className = 'muted';
    none.textContent = 'no parameters';
    fieldset.appendChild(none);
  }
  return { fieldset, editors };
}
