// The record's tables and summary, written with textContent only: no text of the record is ever
// parsed as markup.
import { formatValue } from './format.js';

function element(tag, text, className) {
  const node = document.createElement(tag);
  if (text !== undefined) node.textContent = text;
  if (className) node.className = className;
  return node;
}

export function renderTables(container, tables) {
  for (const table of tables) {
    container.appendChild(element('h2', table.title));
    const wrap = element('div', undefined, 'table-wrap');
    const node = element('table');
    const head = node.createTHead().insertRow();
    for (const column of table.columns) head.appendChild(element('th', column));
    const body = node.createTBody();
    for (const row of table.rows) {
      const tr = body.insertRow();
      row.forEach((value, k) => {
        const td = element('td', formatValue(value));
        // An envelope use above 100 % is a joint outside its envelope.
        if (/envelope use/.test(table.columns[k]) && typeof value === 'number' && value > 100) {
          td.className = 'outside';
        }
        tr.appendChild(td);
      });
    }
    wrap.appendChild(node);
    container.appendChild(wrap);
  }
}

export function renderSummary(list, summary) {
  for (const [key, value] of summary) {
    list.appendChild(element('dt', key));
    list.appendChild(element('dd', formatValue(value)));
  }
}

export function renderFailures(container, designs) {
  for (const design of designs) {
    if (design.complete) continue;
    container.appendChild(
      element('p', `${design.label}: ${design.failure || 'does not assemble over the whole travel'}`,
              'failure'));
  }
}
