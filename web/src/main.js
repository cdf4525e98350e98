// The page: the request form, the 3D view, the player, the word timeline and the downloads.
import { unzipSync } from "fflate";
import { ApiError, generate, getModel, listModels } from "./api.js";
import { AvatarPlayer, buildMannequin, parseVRMAnimation, posesOfGLB, posesOnVRM, userAvatarPlayers } from "./avatar.js";
import { parseBvh } from "./bvh.js";
import { Player } from "./player.js";
import { LiveSession } from "./live_session.js";
import { encodeWav, Recorder } from "./recorder.js";
import { COLOURS, SkeletonView } from "./skeleton.js";
import { Timeline } from "./timeline.js";
import { parseWords, segmentsFromFrames, speakingModes } from "./words.js";

const $ = (id) => document.getElementById(id);
const page = {
  audio: null, // {blob, name}
  words: null, // {blob, name, list | null}
  models: [],
  rigs: new Map(), // "model@version" -> rig
  bvhCache: new Map(), // "model@version#seed" -> {text, filename}
  vrma: [], // per sample of the answer: {bytes, filename}, its VRM Animation
  answer: null,
  request: null,
  continueFrom: null, // the next request's continue_from: the last answer's first sample's token (Continue)
};

function setState(state, message = "") {
  document.body.dataset.state = state;
  $("status").textContent = message;
  $("generate").disabled = state === "generating";
}

function showError(error) {
  const box = $("error");
  box.hidden = false;
  box.textContent = error instanceof ApiError ? error.describe() : `Error: ${error.message || error}`;
  setState("error", "");
}

function clearError() {
  $("error").hidden = true;
  $("error").textContent = "";
}

// --- models ------------------------------------------------------------------------------
async function loadModels() {
  try {
    page.models = await listModels();
  } catch (error) {
    showError(error);
    return;
  }
  const select = $("model");
  const fallback = page.models.find((m) => m.is_default);
  const options = [new Option(fallback ? `default (${fallback.name})` : "default", "default")];
  for (const m of page.models) {
    const state = m.ready ? `v${m.version}` : `not ready: ${m.reason || "loading"}`;
    options.push(new Option(`${m.name} (${state})`, m.name));
  }
  select.replaceChildren(...options);
  describeModel();
}

function selectedModel() {
  const value = $("model").value;
  return value === "default" ? page.models.find((m) => m.is_default) : page.models.find((m) => m.name === value);
}

function describeModel() {
  const m = selectedModel();
  if (!m) {
    $("model-info").textContent = "";
    return;
  }
  $("model-info").textContent = `${m.joints.length} joints at ${m.fps} fps; at most ${m.limits.max_num_samples} samples ` +
    `and ${m.limits.max_audio_seconds} s of audio`;
  $("num-samples").max = String(m.limits.max_num_samples);
  const styles = (m.styles || []).map((s) => new Option(`${s.name}: ${s.description}`, s.name));
  $("style").replaceChildren(new Option(styles.length ? "as the model draws" : "(this model names no styles)", ""),
                             ...styles);
  $("style").disabled = styles.length === 0;
}

// --- inputs ------------------------------------------------------------------------------
$("audio-file").addEventListener("change", () => {
  const file = $("audio-file").files[0];
  page.audio = file ? { blob: file, name: file.name } : null;
  $("record-status").textContent = file ? "" : "or record from the microphone";
});

$("words-file").addEventListener("change", async () => {
  const file = $("words-file").files[0];
  page.words = null;
  if (!file) return;
  let list = null;
  try {
    list = parseWords(await file.text(), file.name);
  } catch (error) {
    console.warn("could not read the words file for the timeline:", error);
  }
  page.words = { blob: file, name: file.name, list };
});

$("avatar-file").addEventListener("change", () => {
  const file = $("avatar-file").files[0];
  page.avatar = file ? { blob: file, name: file.name } : null;
});

const recorder = new Recorder();
let live = null; // the LiveSession animating the skeletons while the microphone records
$("record").addEventListener("click", async () => {
  const button = $("record");
  try {
    if (!recorder.recording) {
      await recorder.start();
      live = await startLive();
      button.classList.add("on");
      button.textContent = "■ Stop";
      $("record-status").textContent = "recording…";
    } else {
      button.disabled = true;
      const wav = await recorder.stop();
      if (live) await live.stop();
      live = null;
      button.disabled = false;
      button.classList.remove("on");
      button.textContent = "● Record";
      page.audio = { blob: wav, name: "recording.wav" };
      $("audio-file").value = "";
      $("record-status").textContent = `recorded ${((wav.size - 44) / 32000).toFixed(1)} s (16 kHz WAV)`;
    }
  } catch (error) {
    button.disabled = false;
    button.classList.remove("on");
    button.textContent = "● Record";
    showError(new Error(`microphone: ${error.message}`));
  }
});

$("model").addEventListener("change", describeModel);

/**
 * Stream the microphone to the live WebSocket and pose the skeletons with each frame as it comes
 * (one sample, the seed field's seed); the recording's WAV still fills the form for Generate.
 */
async function startLive() {
  const seedText = $("seed").value.trim();
  const start = { lookahead_seconds: 0.5, ...(seedText === "" ? {} : { seed: parseInt(seedText, 10) }) };
  let rig = null;
  let samples = null;
  let began = 0;
  const session = new LiveSession($("model").value, start, {
    header: (header) => {
      const key = `${header.model}@${header.version}`;
      // the rest translations: a BVH answer for half a second of silence (see rigFor)
      const silence = { model: key, audio: encodeWav(new Float32Array(8000), 16000), audioName: "silence.wav",
                        words: null, wordsName: null, transcript: null, numSamples: 1, seed: header.seeds[0],
                        temperature: "" };
      rig = rigFor(key, header.seeds[0], silence);
      samples = header.seeds.map((seed) => ({ seed, frames: [] }));
      began = performance.now();
    },
    frames: async (startFrame, chunk) => {
      chunk.forEach((frames, i) => samples[i].frames.push(...frames));
      const resolved = await rig;
      if (!view.samples || view.samples !== samples) {
        $("result").hidden = false;
        view.build(resolved, samples);
        view.resize();
      }
      const last = startFrame + chunk[0].length - 1;
      view.showFrame(last);
      $("live-status").textContent = `live: ${last + 1} frames after ${((performance.now() - began) / 1000).toFixed(1)} s`;
    },
    end: (message) => { $("live-status").textContent = `live: ${message.frames} frames, ended`; },
    error: (error) => showError(error),
  });
  await session.open();
  window.bodyformer.live = session;
  return session;
}

// --- the answer --------------------------------------------------------------------------
const view = new SkeletonView($("view"), $("labels"), $("tooltip"));
const timeline = new Timeline($("timeline"), (t) => player.seek(t));
const player = new Player($("audio"), {
  play: $("play"), scrub: $("scrub"), clock: $("clock"), speed: $("speed"), frame: $("frame"),
}, (frame, time) => {
  if (frame !== null) view.showFrame(frame);
  timeline.setTime(time);
});

/** The skeleton for `model@version`: from GET /v1/models/{model} if it has offsets, else a BVH answer. */
async function rigFor(key, seed, request = page.request) {
  if (page.rigs.has(key)) return page.rigs.get(key);
  let rig = null;
  const info = await getModel(key);
  if (Array.isArray(info.offsets)) {
    rig = { names: info.joints, parents: info.parents, offsets: info.offsets,
            translations: info.rest_translations || info.offsets, endSites: info.end_sites || [] };
  } else {
    const bvh = await generate({ ...request, model: key, numSamples: 1, seed }, "bvh");
    page.bvhCache.set(`${key}#${seed}`, bvh);
    rig = parseBvh(bvh.text);
  }
  page.rigs.set(key, rig);
  return rig;
}

function check(rig, answer) {
  const same = rig.names.length === answer.joints.length && rig.names.every((n, j) => n === answer.joints[j]);
  if (!same) throw new Error(`the BVH skeleton's joints do not match the answer's (${rig.names.length} vs ${answer.joints.length})`);
}

$("request").addEventListener("submit", async (event) => {
  event.preventDefault();
  clearError();
  if (!page.audio) {
    showError(new Error("choose an audio file or record some speech first"));
    return;
  }
  const seedText = $("seed").value.trim();
  page.request = {
    model: $("model").value,
    audio: page.audio.blob,
    audioName: page.audio.name,
    words: page.words ? page.words.blob : null,
    wordsName: page.words ? page.words.name : null,
    transcript: $("transcript").value.trim() || null,
    numSamples: parseInt($("num-samples").value, 10) || 1,
    seed: seedText === "" ? null : parseInt(seedText, 10),
    temperature: $("temperature").value.trim(),
    style: $("style").value || undefined,
    styleReference: $("style-reference").files[0] || undefined,
    continueFrom: page.continueFrom || undefined,
  };
  page.continueFrom = null;
  setState("generating", `generating ${page.request.numSamples} sample(s)…`);
  const started = performance.now();
  try {
    const answer = await generate(page.request, "json");
    const key = `${answer.model}@${answer.version}`;
    setState("generating", "loading the skeleton…");
    const rig = await rigFor(key, answer.samples[0].seed);
    check(rig, answer);
    show(answer, key, rig);
    setState("generating", "dressing the mannequins…");
    const avatars = await loadAvatars(answer, key);
    const seconds = ((performance.now() - started) / 1000).toFixed(1);
    setState("ready", `${answer.samples.length} sample(s) from ${key}, ${answer.samples[0].frames.length} frames at ${answer.fps} fps, made in ${seconds} s${avatars}`);
    $("continue").hidden = !answer.samples[0].continuation;
  } catch (error) {
    showError(error);
  }
});

function show(answer, key, rig) {
  page.answer = answer;
  $("result").hidden = false;
  const frames = answer.samples[0].frames.length;
  if (page.audioUrl) URL.revokeObjectURL(page.audioUrl);
  page.audioUrl = URL.createObjectURL(page.request.audio);
  view.build(rig, answer.samples);
  view.resize();
  player.load(page.audioUrl, answer.fps, frames);
  // The timeline: words and modes from the answer when it has them, else from the uploaded file.
  const duration = frames / answer.fps;
  const words = answer.words || (page.request.words && page.words && page.words.list) || [];
  let segments = [];
  let note = "";
  if (Array.isArray(answer.modes)) {
    segments = segmentsFromFrames(answer.modes, answer.fps);
    note = answer.has_words ? "speaking modes from the word timings, as the service computed them"
                            : "no word timings: the service took the modes from voice activity";
  } else if (words.length) {
    segments = speakingModes(words, duration);
    note = "modes computed here from the word timings (0.5 s pause splits utterances)";
  } else note = answer.has_words ? "" : "no word timings: the service took modes from voice activity (not in the answer)";
  // where the word times came from, and what the service repaired in them
  const source = answer.words_format === "transcript" ? "aligned by the service from the transcript"
    : answer.words_format ? `read as ${answer.words_format}` : "";
  $("timeline-note").textContent = source ? `${note}; word times ${source}` : note;
  const warnings = answer.warnings || [];
  $("word-warnings").replaceChildren(...warnings.map((line) => Object.assign(document.createElement("li"),
                                                                             { textContent: line })));
  $("word-warnings").hidden = warnings.length === 0;
  timeline.set(words, segments, duration);
  downloads(answer, key);
}

/**
 * The skinned mannequins: the same request as VRM Animation (a .vrma, or a zip of one per sample),
 * each played through three-vrm on a mannequin built from its rest skeleton. Returns a note for
 * the status line; a model whose skeleton is not humanoid shows the skeletons alone.
 */
async function loadAvatars(answer, key) {
  page.vrma = [];
  if (page.avatar) return loadUserAvatar(answer, key);
  let file;
  try {
    file = await generate({ ...page.request, model: key, numSamples: answer.samples.length, seed: answer.samples[0].seed }, "vrma");
  } catch (error) {
    if (!(error instanceof ApiError) || error.status !== 400) throw error;
    view.setAvatars([], answer.fps);
    return `; no mannequins: ${error.detail}`;
  }
  const bytes = new Uint8Array(await file.blob.arrayBuffer());
  const files = file.filename.endsWith(".zip") ? unzipSync(bytes) : { [file.filename]: bytes };
  page.vrma = answer.samples.map((sample) => {
    const filename = Object.keys(files).find((name) => name.endsWith(`-seed${sample.seed}.vrma`));
    return { bytes: files[filename], filename };
  });
  const avatars = await Promise.all(page.vrma.map(async ({ bytes: vrma }, i) => {
    const { animation, gltf } = await parseVRMAnimation(vrma.slice().buffer);
    return new AvatarPlayer(buildMannequin(gltf, COLOURS[i % COLOURS.length]), animation);
  }));
  view.setAvatars(avatars, answer.fps);
  return "; mannequins from the VRM Animation answer";
}

// --- downloads ---------------------------------------------------------------------------
function save(blob, filename) {
  const url = URL.createObjectURL(blob);
  const link = document.createElement("a");
  link.href = url;
  link.download = filename;
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}

/** A download button: `file()` resolves to {text | blob | bytes, filename}; an error shows on the page. */
function downloadButton(label, className, file, type) {
  const button = document.createElement("button");
  button.type = "button";
  button.textContent = label;
  button.className = className;
  button.addEventListener("click", async () => {
    clearError();
    button.disabled = true;
    try {
      const { text, blob, bytes, filename } = await file();
      save(blob || new Blob([text ?? bytes], { type }), filename);
    } catch (error) {
      showError(error);
    } finally {
      button.disabled = false;
    }
  });
  return button;
}

function downloads(answer, key) {
  const request = page.request;
  const items = answer.samples.map((sample, i) => {
    const item = document.createElement("li");
    item.append(`Sample ${i + 1} (seed ${sample.seed})`);
    // The server's files are authoritative: the same request for this sample's seed alone
    // (sample i uses seed + i, so seed = sample.seed with one sample is the same motion).
    const alone = { ...request, model: key, numSamples: 1, seed: sample.seed };
    const bvh = downloadButton("BVH", "download-bvh", async () => {
      const cacheKey = `${key}#${sample.seed}`;
      if (!page.bvhCache.has(cacheKey)) page.bvhCache.set(cacheKey, await generate(alone, "bvh"));
      return page.bvhCache.get(cacheKey);
    }, "text/plain");
    bvh.dataset.sample = String(i);
    const glb = downloadButton("GLB", "download-glb", () => generate(alone, "glb"), "model/gltf-binary");
    const vrma = downloadButton("VRMA", "download-vrma", async () => {
      if (!page.vrma[i]) throw new Error("this model's skeleton has no VRM humanoid, so no VRM Animation");
      return page.vrma[i];
    }, "model/gltf-binary");
    const json = downloadButton("JSON", "download-json", async () => ({
      text: JSON.stringify({ ...answer, samples: [sample] }),
      filename: `${answer.model}-v${answer.version}-seed${sample.seed}.json`,
    }), "application/json");
    item.append(bvh, glb, vrma, json);
    return item;
  });
  $("downloads").replaceChildren(...items);
}

// For the browser tests and the devtools console.
/** Your character: the same request with your avatar as a GLB answer (your file, one animation a sample), each
 *  sample played on its own copy of your character beside its skeleton. */
async function loadUserAvatar(answer, key) {
  const file = await generate({ ...page.request, model: key, numSamples: answer.samples.length, seed: answer.samples[0].seed,
                                avatar: page.avatar.blob, avatarName: page.avatar.name }, "glb");
  view.setAvatars(await userAvatarPlayers(await file.blob.arrayBuffer()), answer.fps);
  return `; your character ${page.avatar.name} gesturing`;
}

// Continue: the next audio (chosen after this answer) goes on from where the first sample ended, in its style.
$("continue").addEventListener("click", () => {
  page.continueFrom = page.answer.samples[0].continuation;
  $("request").requestSubmit();
});

window.bodyformer = { page, view, player, timeline, avatars: { posesOnVRM, posesOfGLB } };
setState("idle");
loadModels();
