// One SVG panel per channel (d3): every design's curve over the travel, and a marker at the
// travel the slider shows.
import { axisBottom, axisLeft } from 'd3-axis';
import { scaleLinear } from 'd3-scale';
import { select, selectAll } from 'd3-selection';
import { line } from 'd3-shape';

import { designColour } from './format.js';

const WIDTH = 420;
const HEIGHT = 230;
const MARGIN = { top: 8, right: 12, bottom: 30, left: 56 };

export class CurvePanels {
  constructor(designs, channels) {
    this.designs = designs;
    this.channels = channels;
    this.markers = [];
  }

  // A panel for `name` in `container`; nothing when no design has a finite value of it.
  add(container, name) {
    const series = this.designs
      .map((design, index) => ({
        index,
        label: design.label,
        points: (design.curves && design.curves[name] ? design.curves[name] : [])
          .map((y, i) => [design.travel[i], y])
          .filter(([, y]) => y !== null && Number.isFinite(y)),
      }))
      .filter((s) => s.points.length > 0);
    if (series.length === 0) return;
    const all = series.flatMap((s) => s.points);
    const xs = all.map((p) => p[0]);
    const ys = all.map((p) => p[1]);
    let [y0, y1] = [Math.min(...ys), Math.max(...ys)];
    if (y1 - y0 < 1e-9) [y0, y1] = [y0 - 1, y1 + 1];
    const x = scaleLinear().domain([Math.min(...xs), Math.max(...xs)])
      .range([MARGIN.left, WIDTH - MARGIN.right]);
    const y = scaleLinear().domain([y0, y1]).nice().range([HEIGHT - MARGIN.bottom, MARGIN.top]);

    const channel = this.channels[name] || {};
    const panel = select(container).append('div').attr('class', 'panel').attr('data-channel', name);
    panel.append('h3').text(`${name}${channel.unit ? ` (${channel.unit})` : ''}`)
      .attr('title', channel.definition || '');
    if (series.length > 1) {
      const legend = panel.append('div').attr('class', 'curve-legend');
      for (const s of series) {
        const item = legend.append('span').attr('data-design', s.index);
        item.append('i').style('border-top-color', designColour(s.index))
          .style('border-top-style', s.index === 0 ? 'dashed' : 'solid');
        item.append('span').text(s.label);
      }
    }
    const svg = panel.append('svg').attr('viewBox', `0 0 ${WIDTH} ${HEIGHT}`)
      .attr('role', 'img').attr('aria-label', `${name} over the wheel travel`);
    svg.append('g').attr('class', 'axis')
      .attr('transform', `translate(0,${HEIGHT - MARGIN.bottom})`).call(axisBottom(x).ticks(8));
    svg.append('g').attr('class', 'axis').attr('transform', `translate(${MARGIN.left},0)`)
      .call(axisLeft(y).ticks(6));
    svg.append('text').attr('x', WIDTH - MARGIN.right).attr('y', HEIGHT - 2)
      .attr('text-anchor', 'end').attr('font-size', 10).attr('fill', '#5b6470')
      .text('wheel travel, mm (+ = bump)');
    const path = line().x((p) => x(p[0])).y((p) => y(p[1]));
    for (const s of series) {
      svg.append('path').attr('class', 'curve').attr('data-design', s.index).attr('fill', 'none')
        .attr('stroke', designColour(s.index)).attr('stroke-width', s.index === 0 ? 1.5 : 2)
        .attr('stroke-dasharray', s.index === 0 && series.length > 1 ? '5 3' : null)
        .attr('d', path(s.points))
        .append('title').text(s.label);
    }
    const marker = svg.append('line').attr('class', 'marker')
      .attr('y1', MARGIN.top).attr('y2', HEIGHT - MARGIN.bottom);
    this.markers.push({ marker, x });
  }

  // Shows or hides design `index`'s curves and legend entries.
  setVisible(index, visible) {
    selectAll(`.panel [data-design="${index}"]`).style('display', visible ? null : 'none');
  }

  // Moves every panel's marker to `travel` (mm).
  mark(travel) {
    for (const { marker, x } of this.markers) marker.attr('x1', x(travel)).attr('x2', x(travel));
  }
}
