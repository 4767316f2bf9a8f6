// Sortable tables: a click (or Enter) on a column's header orders the rows by that column, ascending, then
// descending on the next click. The order of rows is the only thing the page's script changes: a cell's
// value is its data-value attribute (the exact number the harness wrote) or the number its text starts
// with; cells without either sort last, and a column with no number at all sorts as text.

const NUMBER = /^[-+]?\d+(\.\d+)?(e[-+]?\d+)?(?=$|[\s(%x×\]†*])/i;

function cellValue(cell) {
  if (!cell) return null;
  if (cell.dataset.value !== undefined) return Number(cell.dataset.value);
  const m = cell.textContent.trim().match(NUMBER);
  return m ? Number(m[0]) : null;
}

export function sortTable(table, column, direction) {
  const body = table.tBodies[0];
  const rows = [...body.rows];
  const values = rows.map((r) => cellValue(r.cells[column]));
  const numeric = values.some((v) => v !== null);
  const sign = direction === 'desc' ? -1 : 1;
  const order = rows.map((row, i) => ({ row, i, v: values[i], t: (row.cells[column] || {}).textContent || '' }));
  order.sort((a, b) => {
    if (numeric) {
      if (a.v === null || b.v === null) return a.v === b.v ? a.i - b.i : a.v === null ? 1 : -1;
      return a.v === b.v ? a.i - b.i : sign * (a.v - b.v);
    }
    return sign * a.t.localeCompare(b.t) || a.i - b.i;
  });
  for (const { row } of order) body.appendChild(row);
  const head = table.tHead.rows[0];
  for (const th of head.cells) {
    th.removeAttribute('aria-sort');
    delete th.dataset.sorted;
  }
  head.cells[column].dataset.sorted = direction;
  head.cells[column].setAttribute('aria-sort', direction === 'desc' ? 'descending' : 'ascending');
}

export function makeTablesSortable(root = document) {
  for (const table of root.querySelectorAll('table')) {
    if (!table.tHead || !table.tBodies.length) continue;
    table.classList.add('sortable');
    [...table.tHead.rows[0].cells].forEach((th, column) => {
      th.tabIndex = 0;
      th.title = 'sort by this column';
      const sort = () => sortTable(table, column, th.dataset.sorted === 'asc' ? 'desc' : 'asc');
      th.addEventListener('click', sort);
      th.addEventListener('keydown', (e) => {
        if (e.key === 'Enter' || e.key === ' ') {
          e.preventDefault();
          sort();
        }
      });
    });
  }
}
