// Word timings for the timeline, read client side from the file the user uploaded (the JSON
// answer does not carry them), and the speaking modes they imply (bodyformer/speech/modes.py).

export const MODE_NS = 0, MODE_SS = 1, MODE_LS = 2;
export const MODE_NAMES = ["NS", "SS", "LS"];
const LONG_SPEAKING_SECONDS = 2.0; // bodyformer/constants.py
export const DEFAULT_PAUSE = 0.5; // seconds of silence that end an utterance

const seconds = (value) => {
  if (typeof value === "number") return value;
  if (typeof value === "string") return parseFloat(value.replace(/s$/, ""));
  if (value && typeof value === "object") return Number(value.seconds || 0) + Number(value.nanos || 0) / 1e9;
  return NaN;
};

function fromList(list) {
  return list.map((w) => ({
    word: String(w.word ?? w.text ?? "").trim(),
    start: seconds(w.start ?? w.start_time ?? w.startTime ?? w.startOffset),
    end: seconds(w.end ?? w.end_time ?? w.endTime ?? w.endOffset),
  }));
}

function fromJson(data) {
  if (Array.isArray(data) && data.length && data[0] && data[0].alternatives) data = { results: data };
  if (data && Array.isArray(data.results)) { // Google STT
    return fromList(data.results.flatMap((r) => (r.alternatives && r.alternatives[0] ? r.alternatives[0].words || [] : [])));
  }
  if (data && Array.isArray(data.words)) return fromList(data.words);
  if (Array.isArray(data)) return fromList(data);
  throw new Error("no word list in this JSON");
}

function fromTextGrid(text) {
  // Long and short formats alike: drop "[n]" indices, then read strings and numbers in order.
  const tokens = [...text.replace(/\[\d+\]/g, "").matchAll(/"((?:[^"]|"")*)"|(-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?)/g)]
    .map((m) => (m[1] !== undefined ? { s: m[1].replace(/""/g, '"') } : { n: parseFloat(m[2]) }));
  const tiers = [];
  for (let i = 0; i < tokens.length; i++) {
    if (tokens[i].s === "IntervalTier" && tokens[i + 1] && tokens[i + 1].s !== undefined) {
      const name = tokens[i + 1].s, count = tokens[i + 4].n, intervals = [];
      let k = i + 5;
      for (let c = 0; c < count; c++, k += 3) intervals.push({ start: tokens[k].n, end: tokens[k + 1].n, word: tokens[k + 2].s.trim() });
      tiers.push({ name, intervals });
      i = k - 1;
    }
  }
  const tier = tiers.find((t) => /word/i.test(t.name)) || tiers[tiers.length - 1];
  if (!tier) throw new Error("no interval tier in this TextGrid");
  return tier.intervals.filter((w) => w.word);
}

function fromTsv(text) {
  return text.split(/\r?\n/).filter((line) => line.trim()).map((line) => {
    const [start, end, ...word] = line.split("\t");
    return { word: word.join(" ").trim(), start: parseFloat(start), end: parseFloat(end) };
  });
}

/** Words [{word, start, end}] from any of the service's formats; throws on what it cannot read. */
export function parseWords(text, filename = "") {
  const trimmed = text.trim();
  let words;
  if (/^File type\s*=\s*"ooTextFile"/.test(trimmed) || /\.textgrid$/i.test(filename)) words = fromTextGrid(text);
  else if (trimmed.startsWith("[") || trimmed.startsWith("{")) words = fromJson(JSON.parse(trimmed));
  else words = fromTsv(text);
  words = words.filter((w) => Number.isFinite(w.start) && Number.isFinite(w.end));
  return words.sort((a, b) => a.start - b.start);
}

/** Mode segments [{mode, start, end}] covering [0, duration]: utterances split at pauses, LS when long. */
export function speakingModes(words, duration, pause = DEFAULT_PAUSE) {
  const utterances = [];
  let end = -Infinity;
  for (const w of words) {
    if (w.start - end >= pause) utterances.push({ start: w.start, end: w.end });
    const last = utterances[utterances.length - 1];
    last.end = Math.max(last.end, w.end);
    end = Math.max(end, w.end);
  }
  const segments = [];
  let t = 0;
  for (const u of utterances) {
    if (u.start > t) segments.push({ mode: MODE_NS, start: t, end: u.start });
    segments.push({ mode: u.end - u.start > LONG_SPEAKING_SECONDS ? MODE_LS : MODE_SS, start: u.start, end: u.end });
    t = u.end;
  }
  if (t < duration) segments.push({ mode: MODE_NS, start: t, end: duration });
  return segments;
}

/** Mode segments from per-frame modes (if the answer carries them): [0,1,1,2,...] at fps. */
export function segmentsFromFrames(modes, fps) {
  const segments = [];
  modes.forEach((mode, i) => {
    const value = typeof mode === "string" ? MODE_NAMES.indexOf(mode) : mode;
    const last = segments[segments.length - 1];
    if (last && last.mode === value) last.end = (i + 1) / fps;
    else segments.push({ mode: value, start: i / fps, end: (i + 1) / fps });
  });
  return segments;
}
