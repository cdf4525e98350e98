// The word timeline under the animation: speaking-mode bands (NS/SS/LS), words, a playhead.
// Click or drag to seek. Longer speech shows a window of VIEW_SECONDS that follows the playhead,
// so words stay wide enough to read; a word's label is drawn only where it fits in its box.
import { MODE_NAMES } from "./words.js";

const BAND = ["#e3e6ec", "#ffd98a", "#9ec5ff"];
const VIEW_SECONDS = 10;
const LEAD = 0.3; // the playhead sits this far into the window

export class Timeline {
  constructor(canvas, onSeek) {
    this.canvas = canvas;
    this.words = [];
    this.segments = [];
    this.duration = 1;
    this.time = 0;
    this.labels = []; // the word labels drawn last time: {word, left, right} in CSS pixels
    let dragging = false;
    const seek = (e) => {
      const rect = canvas.getBoundingClientRect();
      const { start, span } = this.view();
      onSeek(start + ((e.clientX - rect.left) / rect.width) * span);
    };
    canvas.addEventListener("pointerdown", (e) => { dragging = true; canvas.setPointerCapture(e.pointerId); seek(e); });
    canvas.addEventListener("pointermove", (e) => { if (dragging) seek(e); });
    canvas.addEventListener("pointerup", () => { dragging = false; });
    new ResizeObserver(() => this.draw()).observe(canvas);
  }

  set(words, segments, duration) {
    this.words = words;
    this.segments = segments;
    this.duration = duration || 1;
    this.draw();
  }

  setTime(time) {
    if (time === this.time) return;
    this.time = time;
    this.draw();
  }

  // The shown stretch of time: all of it, or VIEW_SECONDS around the playhead.
  view() {
    const span = Math.min(this.duration, VIEW_SECONDS);
    const start = Math.min(Math.max(this.time - LEAD * span, 0), this.duration - span);
    return { start, span };
  }

  draw() {
    const canvas = this.canvas;
    const ratio = window.devicePixelRatio || 1;
    const width = canvas.clientWidth, height = canvas.clientHeight;
    if (!width || !height) return;
    if (canvas.width !== Math.round(width * ratio)) canvas.width = Math.round(width * ratio);
    if (canvas.height !== Math.round(height * ratio)) canvas.height = Math.round(height * ratio);
    const g = canvas.getContext("2d");
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    g.clearRect(0, 0, width, height);
    const { start, span } = this.view();
    const x = (t) => ((t - start) / span) * width;
    // Mode bands: the top half.
    const bandHeight = 22;
    g.font = "11px system-ui, sans-serif";
    g.textBaseline = "middle";
    for (const s of this.segments) {
      g.fillStyle = BAND[s.mode] || "#eee";
      g.fillRect(x(s.start), 0, Math.max(1, x(s.end) - x(s.start)), bandHeight);
      if (x(s.end) - x(s.start) > 24) {
        g.fillStyle = "#3a4460";
        g.fillText(MODE_NAMES[s.mode], x(s.start) + 4, bandHeight / 2);
      }
    }
    // Words: boxes on the lower half, the text clipped to each box.
    const top = bandHeight + 6, wordHeight = height - top - 16;
    this.labels = [];
    for (const w of this.words) {
      if (w.end < start || w.start > start + span) continue;
      const a = x(w.start), b = Math.max(a + 2, x(w.end));
      const active = this.time >= w.start && this.time < w.end;
      g.fillStyle = active ? "#2457c5" : "#dde6f7";
      g.fillRect(a, top, b - a - 1, wordHeight);
      const textWidth = g.measureText(w.word).width;
      if (textWidth + 5 <= b - a) {
        g.fillStyle = active ? "#fff" : "#1d2330";
        g.fillText(w.word, a + 3, top + wordHeight / 2);
        this.labels.push({ word: w.word, left: a + 3, right: a + 3 + textWidth });
      }
    }
    if (!this.words.length) {
      g.fillStyle = "#68708a";
      g.fillText("no word timings", 6, top + wordHeight / 2);
    }
    // Seconds ticks.
    g.fillStyle = "#68708a";
    g.textBaseline = "bottom";
    for (let t = Math.ceil(start); t <= start + span; t += 1) {
      g.fillRect(x(t), height - 12, 1, 4);
      g.fillText(`${t}s`, x(t) + 2, height);
    }
    // Playhead.
    g.fillStyle = "#c62828";
    g.fillRect(x(this.time) - 1, 0, 2, height);
  }
}
