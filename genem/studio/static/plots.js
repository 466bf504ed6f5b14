// The timeline lane (which skill ran when, from trace.json) and the channel plots with time ticks, on canvases.

const COLOURS = ["#2563eb", "#db2777", "#059669", "#d97706", "#7c3aed", "#0891b2", "#dc2626", "#4b5563",
                 "#65a30d", "#9333ea"];
const LEFT = 92, RIGHT = 12;

function setup(canvas) {
  const dpr = window.devicePixelRatio || 1;
  const w = canvas.clientWidth || 600, h = canvas.clientHeight || canvas.height;
  if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
    canvas.width = Math.round(w * dpr);
    canvas.height = Math.round(h * dpr);
  }
  const ctx = canvas.getContext("2d");
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, w, h);
  ctx.font = "11px system-ui, sans-serif";
  return { ctx, w, h };
}

function ticks(ctx, x0, x1, y0, y1, duration, labels = true) {
  const step = duration > 30 ? 5 : duration > 12 ? 2 : duration > 4 ? 1 : 0.5;
  ctx.strokeStyle = "#eceef2";
  ctx.fillStyle = "#9ca3af";
  ctx.textAlign = "center";
  for (let t = 0; t <= duration + 1e-9; t += step) {
    const x = x0 + ((x1 - x0) * t) / Math.max(duration, 1e-6);
    ctx.beginPath(); ctx.moveTo(x, y0); ctx.lineTo(x, y1); ctx.stroke();
    if (labels) ctx.fillText(`${+t.toFixed(1)}s`, x, y1 + 10);
  }
  ctx.textAlign = "left";
}

/** The calls of the trace in lanes: the program's own calls (and the motifs and learned skills it calls) on the
 * first, the robot skills they are made of below. */
export function lanes(calls) {
  const top = [], inner = [];
  let open = null;
  for (const c of calls) {
    const end = c.t_end ?? c.t_start;
    const nested = open && c.t_start >= open.t_start - 1e-9 && end <= (open.t_end ?? open.t_start) + 1e-9 && c !== open;
    if (nested) inner.push(c); else top.push(c);
    if (!nested && c.learned) open = c;
    else if (!nested) open = null;
  }
  return { top, inner };
}

export class Timeline {
  constructor(canvas, onSeek) {
    this.canvas = canvas;
    this.calls = [];
    this.duration = 0;
    this.t = 0;
    canvas.addEventListener("click", (e) => {
      const r = canvas.getBoundingClientRect();
      const x = e.clientX - r.left;
      if (this.duration > 0 && x >= LEFT) onSeek(((x - LEFT) / (r.width - LEFT - RIGHT)) * this.duration);
    });
  }

  load(calls, duration) {
    this.calls = calls || [];
    this.duration = duration || 0;
    const { top, inner } = lanes(this.calls);
    this.top = top; this.inner = inner;
    const names = [...new Set(this.calls.map((c) => c.skill))];
    this.colour = Object.fromEntries(names.map((n, i) => [n, COLOURS[i % COLOURS.length]]));
    this.draw();
  }

  /** The calls running at time t (for the program highlight). */
  at(t) {
    return this.calls.filter((c) => c.t_start <= t + 1e-9 && t < (c.t_end ?? c.t_start) + 1e-9);
  }

  setTime(t) { this.t = t; this.draw(); }

  draw() {
    const { ctx, w, h } = setup(this.canvas);
    const x0 = LEFT, x1 = w - RIGHT, d = Math.max(this.duration, 1e-6);
    ticks(ctx, x0, x1, 2, h - 14, this.duration);
    const rows = [["program", this.top || []], ["robot skills", this.inner || []]];
    const rowH = (h - 18) / rows.length;
    rows.forEach(([label, calls], r) => {
      const y = 2 + r * rowH;
      ctx.fillStyle = "#6b7280";
      ctx.fillText(label, 6, y + rowH / 2 + 4);
      for (const c of calls) {
        const a = x0 + ((x1 - x0) * c.t_start) / d;
        const b = Math.max(a + 2, x0 + ((x1 - x0) * (c.t_end ?? c.t_start)) / d);
        ctx.fillStyle = this.colour[c.skill] || "#888";
        ctx.globalAlpha = 0.85;
        ctx.fillRect(a, y + 3, b - a, rowH - 6);
        ctx.globalAlpha = 1;
        if (b - a > 30) {
          ctx.fillStyle = "#fff";
          ctx.save();
          ctx.beginPath(); ctx.rect(a, y, b - a - 2, rowH); ctx.clip();
          ctx.fillText(c.skill, a + 3, y + rowH / 2 + 4);
          ctx.restore();
        }
      }
    });
    const x = x0 + ((x1 - x0) * this.t) / d;
    ctx.strokeStyle = "#111827";
    ctx.beginPath(); ctx.moveTo(x, 0); ctx.lineTo(x, h - 14); ctx.stroke();
  }
}

export class Plots {
  constructor(canvas, onSeek) {
    this.canvas = canvas;
    this.traj = null;
    this.t = 0;
    canvas.addEventListener("click", (e) => {
      const r = canvas.getBoundingClientRect();
      const x = e.clientX - r.left;
      if (this.traj && x >= LEFT) onSeek(((x - LEFT) / (r.width - LEFT - RIGHT)) * this.duration);
    });
  }

  load(traj) {
    this.traj = traj;
    this.duration = traj ? traj.t[traj.t.length - 1] || 0 : 0;
    this.draw();
  }

  setTime(t) { this.t = t; this.draw(); }

  draw() {
    const { ctx, w, h } = setup(this.canvas);
    const traj = this.traj;
    if (!traj) return;
    const names = Object.keys(traj.channels).filter((n) => !n.startsWith("light_"));
    const rows = names.length + 1;  // + the light strip's colour
    const rowH = (h - 16) / rows;
    const x0 = LEFT, x1 = w - RIGHT, d = Math.max(this.duration, 1e-6), t = traj.t;
    ticks(ctx, x0, x1, 0, h - 14, this.duration);
    names.forEach((name, r) => {
      const v = traj.channels[name];
      let lo = Math.min(...v), hi = Math.max(...v);
      if (hi - lo < 1e-6) { lo -= 0.5; hi += 0.5; }
      const y0 = r * rowH + 3, y1 = (r + 1) * rowH - 3;
      ctx.fillStyle = "#374151";
      ctx.fillText(name, 6, y0 + rowH / 2);
      ctx.fillStyle = "#9ca3af";
      ctx.fillText(`${+hi.toFixed(2)}`, LEFT - 34, y0 + 8);
      ctx.fillText(`${+lo.toFixed(2)}`, LEFT - 34, y1);
      ctx.strokeStyle = COLOURS[r % COLOURS.length];
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      for (let i = 0; i < t.length; i++) {
        const x = x0 + ((x1 - x0) * t[i]) / d;
        const y = y1 - ((y1 - y0) * (v[i] - lo)) / (hi - lo);
        if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
      }
      ctx.stroke();
      ctx.lineWidth = 1;
    });
    const r = names.length, y0 = r * rowH + 3;
    ctx.fillStyle = "#374151";
    ctx.fillText("light", 6, y0 + rowH / 2);
    const lr = traj.channels.light_r, lg = traj.channels.light_g, lb = traj.channels.light_b;
    if (lr) {
      for (let i = 0; i < t.length; i++) {
        const a = x0 + ((x1 - x0) * t[i]) / d, b = x0 + ((x1 - x0) * (t[i + 1] ?? d)) / d;
        const c = (x) => Math.round(255 * Math.min(1, Math.max(0, x)));
        ctx.fillStyle = lr[i] + lg[i] + lb[i] > 0.02 ? `rgb(${c(lr[i])},${c(lg[i])},${c(lb[i])})` : "#e5e7eb";
        ctx.fillRect(a, y0, b - a + 0.5, rowH - 6);
      }
    }
    const x = x0 + ((x1 - x0) * this.t) / d;
    ctx.strokeStyle = "#111827";
    ctx.beginPath(); ctx.moveTo(x, 0); ctx.lineTo(x, h - 14); ctx.stroke();
  }
}
