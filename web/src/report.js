// The page's script: reads the report's data (suspopt report wrote it into the page) and builds
// the 3D view, the curves, the tables and the travel slider. window.suspoptReport tells a test
// (or the console) that the page is drawn and lets it move the slider.
import { CurvePanels } from './curve_panels.js';
import { designColour, formatValue } from './format.js';
import { SceneView } from './scene_view.js';
import { renderFailures, renderSummary, renderTables } from './tables.js';

const data = JSON.parse(document.getElementById('report-data').textContent);
const CRITERIA = ['d_track_mm', 'd_wheelbase_mm', 'd_toe_deg', 'd_camber_deg'];

document.title = data.title;
document.getElementById('title').textContent = data.title;
document.getElementById('subtitle').textContent =
  `${data.source}: ${data.designs.map((d) => d.label).join(' vs ')}` +
  (data.note ? ` (${data.note})` : '');

// The slider runs over every travel a design reached, ascending.
const travels = [...new Set(data.designs.flatMap((d) => d.travel))].sort((a, b) => a - b);
const slider = document.getElementById('travel');
const readout = document.getElementById('travel-value');
slider.max = String(Math.max(travels.length - 1, 0));
slider.value = String(Math.max(travels.indexOf(0), 0));

renderFailures(document.getElementById('failures'), data.designs);
const panels = new CurvePanels(data.designs, data.channels);
for (const name of data.channel_order) {
  panels.add(document.getElementById(CRITERIA.includes(name) ? 'curves' : 'other-curves'), name);
}
renderTables(document.getElementById('tables'), data.tables);
renderSummary(document.getElementById('summary'), data.summary);

const view = travels.length > 0 ? new SceneView(document.getElementById('scene'), data) : null;

// The legend: a check box per design. With many (a Pareto front's best designs) only the initial
// design and the first result start shown.
const legend = document.getElementById('legend');
data.designs.forEach((design, index) => {
  const item = document.createElement('label');
  const box = document.createElement('input');
  box.type = 'checkbox';
  box.checked = data.designs.length <= 3 || index <= 1;
  const swatch = document.createElement('i');
  swatch.style.background = designColour(data.designs.length > 1 ? index : 1);
  item.append(box, swatch, document.createTextNode(design.label));
  legend.appendChild(item);
  const apply = () => {
    panels.setVisible(index, box.checked);
    if (view) view.setVisible(index, box.checked);
  };
  box.addEventListener('change', apply);
  if (!box.checked) apply();
});

function setPosition(index) {
  const i = Math.min(Math.max(Math.round(index), 0), travels.length - 1);
  slider.value = String(i);
  const travel = travels[i];
  readout.textContent = formatValue(travel);
  panels.mark(travel);
  if (view) view.show(travel);
  return travel;
}
slider.addEventListener('input', () => setPosition(Number(slider.value)));
if (travels.length > 0) setPosition(Number(slider.value));

window.suspoptReport = { ready: true, positions: travels.length, setPosition };
