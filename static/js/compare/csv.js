// The per-run figures as CSV (RFC 4180: comma separated, quoted where needed, CRLF line ends).

export const COLUMNS = ["planner", "seed", "status", "solved", "path_length", "nodes", "edges",
  "iterations", "collision_checks", "elapsed_s", "reason"];

function cell(v) {
  if (v === null || v === undefined) return "";
  const s = String(v);
  return /[",\r\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

export function toCsv(rows, columns = COLUMNS) {
  return [columns, ...rows.map((r) => columns.map((c) => r[c]))].map((line) => line.map(cell).join(",")).join("\r\n") + "\r\n";
}
