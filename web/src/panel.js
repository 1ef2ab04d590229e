// SPDX-License-Identifier: BSD-3-Clause
// The viewer's side panel: playback controls, ghosts, the list of steps, the plan's statistics,
// the objects with their colours.
import { objectColor } from './shapes.js';

function el(tag, attributes = {}, ...children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) {
    if (key.startsWith('on')) node.addEventListener(key.slice(2), value);
    else node.setAttribute(key, value);
  }
  for (const child of children) node.append(child);
  return node;
}

// Button icons as inline SVG paths (a 16x16 box), so they do not depend on the system's fonts.
const ICONS = {
  first: 'M3 3h2v10H3zM13 3v10L6 8z',
  previous: 'M12 3v10L5 8z',
  play: 'M4 3v10l9-5z',
  pause: 'M4 3h3v10H4zM9 3h3v10H9z',
  next: 'M4 3v10l7-5z',
  last: 'M11 3h2v10h-2zM3 3v10l7-5z',
};

function icon(name) {
  const svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
  svg.setAttribute('viewBox', '0 0 16 16');
  svg.setAttribute('width', '14');
  svg.setAttribute('height', '14');
  const path = document.createElementNS('http://www.w3.org/2000/svg', 'path');
  path.setAttribute('d', ICONS[name]);
  path.setAttribute('fill', 'currentColor');
  svg.appendChild(path);
  return svg;
}

function xyz(pose) {
  return `(${pose.slice(0, 3).map((v) => v.toFixed(3)).join(', ')})`;
}

function checkbox(label, onchange, checked = false) {
  const input = el('input', { type: 'checkbox', onchange: () => onchange(input.checked) });
  input.checked = checked;
  return el('label', {}, input, ` ${label}`);
}

const STAT_LABELS = {
  solve_time: ['solve time', (v) => `${v.toFixed(2)} s`],
  simplify_time: ['simplify time', (v) => `${v.toFixed(2)} s`],
  raw_length: ['raw length', String],
  length: ['length', String],
  nodes: ['tree nodes', String],
  stability_checks: ['stability checks', String],
  motion_plans: ['motion plans', String],
};

/// The step shown at frame f ('start' / 'goal' frames of a problem-only view have step -1).
function describeFrame(viewer, f) {
  const { data } = viewer;
  const frame = data.frames[f];
  if (frame.step < 0) return `${frame.phase} arrangement`;
  const step = data.plan.steps[frame.step];
  return `step ${frame.step + 1}/${data.plan.steps.length} · ${frame.phase} · ${data.objects[step.object].name}`;
}

export function buildPanel(viewer) {
  const { data } = viewer;
  const plan = data.plan;
  const last = viewer.frameCount - 1;

  const playButton = el('button', { id: 'sast-play', title: 'play / pause (space)',
    onclick: () => (viewer.playing ? viewer.pause() : viewer.play()) }, icon('play'));
  const speed = el('select', { id: 'sast-speed', title: 'playback speed',
    onchange: () => { viewer.speed = Number(speed.value); } },
  ...[0.25, 0.5, 1, 2, 4, 8].map((s) => el('option', { value: s }, `${s}×`)));
  speed.value = '1';
  const slider = el('input', { id: 'sast-frame', type: 'range', min: 0, max: last, step: 1, value: 0,
    oninput: () => viewer.setFrame(Number(slider.value)) });
  const frameLabel = el('div', { class: 'sast-frame-label' });
  const jump = (delta) => viewer.setFrame(Math.round(viewer.time) + delta);

  const panel = el('aside', { id: 'sast-panel' },
    el('h1', {}, data.problem || 'sast'),
    el('p', { class: 'sast-sub' }, plan
      ? `${plan.solved ? 'solved' : 'unsolved'} plan · ${plan.steps.length} steps · seed ${plan.seed}`
      : 'problem only: frame 0 is the start, frame 1 the goal arrangement'),
    el('div', { class: 'sast-controls' },
      el('button', { title: 'first frame', onclick: () => viewer.setFrame(0) }, icon('first')),
      el('button', { title: 'previous frame (←)', onclick: () => jump(-1) }, icon('previous')),
      playButton,
      el('button', { title: 'next frame (→)', onclick: () => jump(1) }, icon('next')),
      el('button', { title: 'last frame', onclick: () => viewer.setFrame(last) }, icon('last')),
      speed),
    slider, frameLabel,
    el('div', { class: 'sast-toggles' },
      checkbox('start ghosts', (on) => viewer.setGhost('start', on)),
      checkbox('goal ghosts', (on) => viewer.setGhost('goal', on)),
      checkbox('robot', (on) => viewer.setRobotVisible(on), true)));

  const items = [];
  if (plan) {
    const list = el('ol', { class: 'sast-steps' });
    plan.steps.forEach((step, k) => {
      const name = data.objects[step.object].name;
      const from = data.arrangements[k][step.object];
      const to = data.arrangements[k + 1][step.object];
      const on = (support) => (support ? ` on ${support}` : '');
      const item = el('li', { title: 'show this step', onclick: () => viewer.setFrame(step.frame) },
        el('b', {}, name), `${on(step.from_on)} → ${on(step.to_on) || ' elsewhere'}`,
        el('div', { class: 'sast-where' }, `${xyz(from)} → ${xyz(to)}`));
      items.push(item);
      list.append(item);
    });
    panel.append(el('h2', {}, 'Steps'), list);

    const table = el('table', { class: 'sast-stats' });
    for (const [key, [label, format]] of Object.entries(STAT_LABELS)) {
      if (key in plan.stats) table.append(el('tr', {}, el('td', {}, label), el('td', {}, format(plan.stats[key]))));
    }
    table.append(el('tr', {}, el('td', {}, 'frames'), el('td', {}, String(viewer.frameCount))));
    if (viewer.timed) {
      const seconds = viewer.secondsAt(viewer.frameCount - 1).toFixed(1);
      table.append(el('tr', {}, el('td', {}, 'execution (real time)'), el('td', {}, `${seconds} s`)));
    }
    panel.append(el('h2', {}, 'Statistics'), table);
  }
  const objects = el('ul', { class: 'sast-objects' });
  data.objects.forEach((object, o) => {
    const swatch = el('span', { class: 'sast-swatch', style: `background:#${objectColor(o).getHexString()}` });
    objects.append(el('li', {}, swatch, el('b', {}, object.name), ` ${object.shape.type}`,
      el('div', { class: 'sast-where' }, `${xyz(data.start[o])} → ${xyz(data.goal[o])}`)));
  });
  panel.append(el('h2', {}, 'Objects: start → goal'), objects);
  panel.append(el('p', { class: 'sast-help' }, 'drag: orbit · right-drag: pan · wheel: zoom · space: play/pause'));

  let shownStep = -2;
  viewer.listeners.push(() => {
    playButton.replaceChildren(icon(viewer.playing ? 'pause' : 'play'));
    slider.value = String(viewer.frame);
    const clock = viewer.timed ? ` · ${viewer.secondsAt(viewer.time).toFixed(2)} s` : '';
    frameLabel.textContent = `frame ${viewer.frame}/${last}${clock} · ${describeFrame(viewer, viewer.frame)}`;
    const step = data.frames[viewer.frame].step;
    if (step !== shownStep) {
      items.forEach((item, k) => item.classList.toggle('current', k === step));
      if (items[step]) items[step].scrollIntoView({ block: 'nearest' });
      shownStep = step;
    }
  });
  viewer.setTime(viewer.time);  // fill in the labels

  window.addEventListener('keydown', (event) => {
    if (event.target.tagName === 'INPUT' && event.target.type !== 'checkbox') return;
    if (event.key === ' ') { event.preventDefault(); viewer.playing ? viewer.pause() : viewer.play(); }
    if (event.key === 'ArrowLeft') jump(-1);
    if (event.key === 'ArrowRight') jump(1);
  });
  return panel;
}
